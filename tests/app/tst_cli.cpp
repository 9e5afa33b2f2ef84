// posicast-cli as a user types it: version, help (of subcommands too), --check, unknown commands and flags,
// the --lang switch.
#include <QDir>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include "posicast/version.hpp"

namespace {
struct Result {
    int exitCode;
    QString out;
    QString err;
};
Result run(const QStringList& args, const QString& program = QStringLiteral(POSICAST_CLI_PATH))
{
    QProcess p;
    p.start(program, args);
    p.waitForFinished(60000);
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}
} // namespace

class TestCli : public QObject {
    Q_OBJECT
private slots:
    void versionExitsZero()
    {
        const Result r = run({QStringLiteral("--version")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains(QString::fromLatin1(posicast::kVersion)));
        const Result gui = run({QStringLiteral("--version")}, QStringLiteral(POSICAST_GUI_PATH));
        QCOMPARE(gui.exitCode, 0);
        QVERIFY(gui.out.contains(QString::fromLatin1(posicast::kVersion)));
    }
    void helpListsSubcommands()
    {
        const Result r = run({QStringLiteral("--help")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains(QStringLiteral("demo")), qPrintable(r.out));
    }
    void unknownSubcommandExitsTwoNamingIt()
    {
        const Result r = run({QStringLiteral("bogus")});
        QCOMPARE(r.exitCode, 2);
        QCOMPARE(r.err.trimmed().count(QLatin1Char('\n')), 0); // one line
        QVERIFY2(r.err.contains(QStringLiteral("'bogus'")), qPrintable(r.err));
    }
    void unknownFlagExitsTwoNamingIt()
    {
        const Result top = run({QStringLiteral("--frobnicate")});
        QCOMPARE(top.exitCode, 2);
        QVERIFY2(top.err.contains(QStringLiteral("--frobnicate")), qPrintable(top.err));
        const Result sub = run({QStringLiteral("demo"), QStringLiteral("--frobnicate")});
        QCOMPARE(sub.exitCode, 2);
        QCOMPARE(sub.err.trimmed().count(QLatin1Char('\n')), 0);
        QVERIFY2(sub.err.contains(QStringLiteral("frobnicate")), qPrintable(sub.err));
    }
    // A subcommand's help names it as the user types it (not its first argument, not its action's option).
    void subcommandHelpNamesIt()
    {
        const Result sessions = run({QStringLiteral("sessions"), QStringLiteral("--help")});
        QCOMPARE(sessions.exitCode, 0);
        QVERIFY2(sessions.out.startsWith(QStringLiteral("Usage: posicast-cli sessions [options]\n")), qPrintable(sessions.out));
        const Result list = run({QStringLiteral("sessions"), QStringLiteral("list"), QStringLiteral("--help")});
        QVERIFY2(list.out.startsWith(QStringLiteral("Usage: posicast-cli sessions list [options]\n")), qPrintable(list.out));
        const Result bounds = run({QStringLiteral("qft"), QStringLiteral("bounds"), QStringLiteral("--help")});
        QCOMPARE(bounds.exitCode, 0);
        QVERIFY2(bounds.out.startsWith(QStringLiteral("Usage: posicast-cli qft bounds [options]\n")), qPrintable(bounds.out));
    }
    // --check runs a command's checks alone: a day-long recorded run is checked in well under its length,
    // nothing is recorded, and a bad value is refused as without --check.
    void checkStopsBeforeTheWork()
    {
        QTemporaryDir dir;
        QProcess p;
        p.setWorkingDirectory(dir.path());
        p.start(QStringLiteral(POSICAST_CLI_PATH), {QStringLiteral("--check"), QStringLiteral("run"), QStringLiteral("--rig"),
                                                    QStringLiteral("pendulum"), QStringLiteral("--duration"), QStringLiteral("86400"),
                                                    QStringLiteral("--record"), QStringLiteral("--db"), QStringLiteral("new.posicast")});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 0);
        QVERIFY(QString::fromUtf8(p.readAllStandardOutput()).contains(QStringLiteral("nothing was run")));
        QVERIFY(QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden).isEmpty());
        const Result bad = run({QStringLiteral("--check"), QStringLiteral("run"), QStringLiteral("--duration"), QStringLiteral("1e7")});
        QCOMPARE(bad.exitCode, 2);
        QVERIFY2(bad.err.contains(QStringLiteral("--duration: 1e+07 is outside [0.001, 86400] s")), qPrintable(bad.err));
    }
    void germanByFlag()
    {
        const Result r = run({QStringLiteral("--lang"), QStringLiteral("de"), QStringLiteral("bogus")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(QStringLiteral("unbekannter Befehl")), qPrintable(r.err));
    }
    void germanBySystemLocale()
    {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("LANG"), QStringLiteral("de_DE.UTF-8"));
        env.insert(QStringLiteral("LC_ALL"), QStringLiteral("de_DE.UTF-8"));
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(POSICAST_CLI_PATH), {QStringLiteral("bogus")});
        p.waitForFinished(60000);
        QVERIFY(QString::fromUtf8(p.readAllStandardError()).contains(QStringLiteral("unbekannter Befehl")));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
