// What posicast-cli (and posicast) refuse, and that a refusal leaves every file as it was: each case of a
// bad argument or a bad library exits with one clear line, and the files beside it are compared by hash
// and by listing before and after. An export killed with SIGKILL mid-write leaves the previous file intact.
#include "tests/common/processes.hpp"
#include "tests/storage/library_tools.hpp"
#include "tests/storage/recording_fixture.hpp"

#include <signal.h>

#include <QDir>
#include <QElapsedTimer>
#include <QRegularExpression>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace posicast;
using namespace posicast::storage;
using posicast::test::runCli;
namespace fx = posicast::storage::testing;
using fx::sha256;

namespace {
SessionInfo session() { return fx::armSession("refusals"); }

// One line on stderr (the message), nothing else.
bool oneLine(const QString& err)
{
    return err.trimmed().count(QLatin1Char('\n')) == 0 && !err.trimmed().isEmpty();
}
} // namespace

class TestCliRefusals : public QObject {
    Q_OBJECT
private slots:
    void badArgumentsExitWithOneLine_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("status");
        QTest::addColumn<QString>("expected");
        QTest::newRow("sessions show -1") << QStringList{"sessions", "show", "-1", "--db", "LIB"} << 2
                                          << "'-1' is not a session id";
        QTest::newRow("--lang without a value") << QStringList{"--lang"} << 2 << "--lang needs a language code";
        QTest::newRow("--lang before the command, no value")
            << QStringList{"sessions", "list", "--db", "LIB", "--lang"} << 2 << "--lang needs a language code";
        QTest::newRow("--db a folder") << QStringList{"sessions", "list", "--db", "DIR"} << 1 << "is a folder";
        QTest::newRow("run --record --db a folder")
            << QStringList{"run", "--rig", "arm", "--duration", "0.1", "--record", "--db", "DIR"} << 1 << "is a folder";
        QTest::newRow("--db without --record") << QStringList{"run", "--rig", "arm", "--duration", "0.1", "--db", "DIR/new.posicast"}
                                               << 2 << "give --record too";
        QTest::newRow("list a mistyped library") << QStringList{"sessions", "list", "--db", "DIR/typo.sqlite"} << 1
                                                 << "there is no session library at";
        QTest::newRow("delete from a mistyped library") << QStringList{"sessions", "delete", "1", "--db", "DIR/typo.sqlite"}
                                                        << 1 << "there is no session library at";
        QTest::newRow("show from a mistyped library") << QStringList{"sessions", "show", "1", "--db", "DIR/typo.sqlite"}
                                                      << 1 << "there is no session library at";
        QTest::newRow("verify a mistyped library") << QStringList{"sessions", "verify", "--db", "DIR/typo.sqlite"}
                                                   << 1 << "there is no session library at";
        QTest::newRow("whatif from a mistyped library")
            << QStringList{"sessions", "whatif", "1", "--shaper", "zv", "--db", "DIR/typo.sqlite"} << 1
            << "there is no session library at";
    }
    void badArgumentsExitWithOneLine()
    {
        QFETCH(QStringList, args);
        QFETCH(int, status);
        QFETCH(QString, expected);
        const fx::RecordedLibrary lib(100, session());
        const auto before = fx::snapshot(lib.dir.path());
        for (QString& a : args)
            a.replace(QLatin1String("LIB"), lib.path).replace(QLatin1String("DIR"), lib.dir.path());
        const auto r = runCli(args);
        QCOMPARE(r.exitCode, status);
        QVERIFY2(r.err.contains(expected), qPrintable(r.err));
        QVERIFY2(oneLine(r.err), qPrintable(r.err));
        QCOMPARE(fx::snapshot(lib.dir.path()), before); // nothing created, changed or truncated
    }

    void theWorkbenchRefusesAnUnknownOption()
    {
        if (QString::fromUtf8(POSICAST_GUI_PATH).isEmpty())
            QSKIP("the workbench is not built in this configuration (POSICAST_BUILD_GUI=OFF)");
        QProcess gui;
        QElapsedTimer clock;
        clock.start();
        gui.start(QStringLiteral(POSICAST_GUI_PATH), {QStringLiteral("--bogus")});
        QVERIFY(gui.waitForFinished(15000));
        QCOMPARE(gui.exitCode(), 2);
        const QString err = QString::fromUtf8(gui.readAllStandardError());
        QVERIFY2(err.contains(QStringLiteral("unknown option '--bogus'")), qPrintable(err));
        QVERIFY2(oneLine(err), qPrintable(err));
        gui.start(QStringLiteral(POSICAST_GUI_PATH), {QStringLiteral("--lang")});
        QVERIFY(gui.waitForFinished(15000));
        QCOMPARE(gui.exitCode(), 2);
    }

    void badLibrariesAreRefusedUntouched_data()
    {
        QTest::addColumn<QString>("damage");
        QTest::addColumn<QString>("expected");
        QTest::addColumn<bool>("wholeLibrary"); // else one session's row: deleting it or recording more is fine
        QTest::newRow("another program's database, WAL") << "PRAGMA application_id=1234; PRAGMA journal_mode=WAL"
                                                         << "not a Posicast session database" << true;
        QTest::newRow("newer schema, WAL") << "PRAGMA journal_mode=WAL; PRAGMA user_version=7"
                                           << "newer Posicast (schema 7" << true;
        QTest::newRow("no event table") << "DROP TABLE event" << "no table 'event'" << true;
        QTest::newRow("frame_count -1") << "UPDATE session SET frame_count = -1" << "frame_count = -1" << false;
        QTest::newRow("last_tick INT64_MAX") << "UPDATE session SET last_tick = 9223372036854775807"
                                             << "last_tick = 9223372036854775807" << false;
    }
    void badLibrariesAreRefusedUntouched()
    {
        QFETCH(QString, damage);
        QFETCH(QString, expected);
        QFETCH(bool, wholeLibrary);
        const fx::RecordedLibrary lib(500, session());
        fx::sqlOnFile(lib.path, damage.toUtf8().constData());
        QFile(lib.path + QStringLiteral("-wal")).remove(); // as a cleanly closed file
        QFile(lib.path + QStringLiteral("-shm")).remove();
        const auto before = fx::snapshot(lib.dir.path());
        const QString out = lib.dir.filePath(QStringLiteral("out.csv"));
        QList<QStringList> commands{
            {"sessions", "show", "1", "--db", lib.path},
            {"sessions", "list", "--db", lib.path},
            {"sessions", "verify", "--db", lib.path},
            {"sessions", "export", "1", "--format", "csv", "--out", out, "--db", lib.path},
            {"sessions", "export", "1", "--format", "mat", "--out", out, "--db", lib.path},
            {"sessions", "whatif", "1", "--shaper", "zv", "--db", lib.path}};
        if (wholeLibrary)
            commands += QList<QStringList>{{"sessions", "delete", "1", "--db", lib.path},
                                           {"run", "--rig", "arm", "--duration", "0.2", "--record", "--db", lib.path}};
        for (const QStringList& args : commands) {
            const auto r = runCli(args);
            QVERIFY2(r.exitCode == 1, qPrintable(args.join(QLatin1Char(' ')) + QStringLiteral(": ") + r.err));
            QVERIFY2((r.err + r.out).contains(expected), qPrintable(args.join(QLatin1Char(' ')) + QStringLiteral(": ") + r.err));
            QCOMPARE(fx::snapshot(lib.dir.path()), before);
        }
    }

    void aDamagedChunkIsReportedAndNotExported()
    {
        const fx::RecordedLibrary lib(3000, session());
        // A flipped bit in the samples of the chunk of "y" that starts at tick 1024 (1 kHz: 1.024 s).
        fx::sqlOnFile(lib.path, "UPDATE chunk_samples SET samples = "
                 "substr(samples, 1, 99) || (CASE WHEN substr(samples, 100, 1) = x'00' THEN x'01' ELSE x'00' END) "
                 "|| substr(samples, 101) WHERE t0 = 1024 AND signal = (SELECT id FROM signal WHERE name = 'y')");
        auto r = runCli({"sessions", "verify", "--db", lib.path});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.out.contains(QStringLiteral("signal 'y', ticks 1024-2047 (1.024-2.048 s): checksum mismatch")), qPrintable(r.out));
        r = runCli({"sessions", "verify", "1", "--db", lib.path, "--json"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.out.contains(QStringLiteral("\"firstTick\":1024")), qPrintable(r.out));

        const QString out = lib.dir.filePath(QStringLiteral("arm.csv"));
        QFile previous(out);
        QVERIFY(previous.open(QIODevice::WriteOnly));
        previous.write("the previous export\n");
        previous.close();
        const auto before = fx::snapshot(lib.dir.path());
        for (const char* format : {"csv", "mat"}) {
            r = runCli({"sessions", "export", "1", "--format", QString::fromLatin1(format), "--out", out, "--db", lib.path});
            QCOMPARE(r.exitCode, 1);
            QVERIFY2(r.err.contains(QStringLiteral("ticks 1024-2047 (1.024-2.048 s)")), qPrintable(r.err));
            QCOMPARE(fx::snapshot(lib.dir.path()), before);
        }
    }

    void aKilledExportLeavesThePreviousFile()
    {
        // 200 s at 1 kHz: a CSV of about 60 MB, some seconds to write
        const fx::RecordedLibrary lib(200000, session(), "long.posicast");
        int kept = 0;
        for (int k = 0; k < 5; ++k) {
            const QString format = k % 2 == 0 ? QStringLiteral("csv") : QStringLiteral("mat");
            const QString out = lib.dir.filePath(QStringLiteral("export.") + format);
            if (!QFile::exists(out))
                QCOMPARE(runCli({"sessions", "export", "1", "--format", format, "--out", out, "--db", lib.path}, 300000).exitCode, 0);
            const QByteArray before = sha256(out);
            QProcess p;
            p.start(QStringLiteral(POSICAST_CLI_PATH), {"sessions", "export", "1", "--format", format, "--out", out, "--db", lib.path});
            QVERIFY(p.waitForStarted());
            // Kill it once the temporary file beside the target holds some megabytes.
            bool writing = false;
            for (int i = 0; i < 3000 && !writing && p.state() == QProcess::Running; ++i) {
                for (const QFileInfo& f : QDir(lib.dir.path()).entryInfoList(QDir::Files | QDir::Hidden))
                    writing = writing || (f.fileName().startsWith(QStringLiteral(".export.")) && f.size() > (2 << 20));
                if (!writing)
                    QThread::msleep(2);
            }
            QVERIFY2(writing, "the export finished before it could be killed");
            ::kill(static_cast<pid_t>(p.processId()), SIGKILL);
            QVERIFY(p.waitForFinished());
            QCOMPARE(p.exitStatus(), QProcess::CrashExit);
            kept += sha256(out) == before ? 1 : 0;
            // The killed process could not remove its temporary file; nothing else is touched.
            for (const QFileInfo& f : QDir(lib.dir.path()).entryInfoList(QDir::Files | QDir::Hidden))
                if (f.fileName().startsWith(QStringLiteral(".export.")))
                    QFile::remove(f.filePath());
        }
        QCOMPARE(kept, 5);
    }

    void aLibraryOnAReadOnlyFilesystemCanBeListed()
    {
        // The folder bind-mounted read-only in a mount namespace of its own (needs CAP_SYS_ADMIN).
        // WAL mode in its header, no -wal file: SQLite alone cannot open it here
        const fx::RecordedLibrary lib(1500, session());
        const QString cli = QStringLiteral(POSICAST_CLI_PATH);
        QProcess p;
        const fx::ReadOnlyMount mount = fx::runOnReadOnlyMount(
            p, lib.dir.path(), QStringLiteral("'%1' sessions list --db '%2' && '%1' sessions verify --db '%2'").arg(cli, lib.path));
        if (mount == fx::ReadOnlyMount::Unavailable)
            QSKIP("cannot mount a read-only folder here (unshare -m needs CAP_SYS_ADMIN)");
        QVERIFY2(mount == fx::ReadOnlyMount::Done, "the bind mount is not read-only");
        const QString out = QString::fromUtf8(p.readAllStandardOutput());
        QVERIFY2(p.exitCode() == 0, qPrintable(out + QString::fromUtf8(p.readAllStandardError())));
        QVERIFY2(out.contains(QStringLiteral("   1  ")) && out.contains(QStringLiteral(" chunks ok")),
                 qPrintable(out));
    }

    void aFullDiskKeepsWhatFitsAndThePreviousExport()
    {
        // A real full disk: a 3 MB tmpfs in a mount namespace of its own (needs CAP_SYS_ADMIN).
        const fx::RecordedLibrary lib(20000, session()); // a CSV of about 6 MB
        const QString disk = lib.dir.filePath(QStringLiteral("disk"));
        QVERIFY(QDir().mkpath(disk));
        const QString cli = QStringLiteral(POSICAST_CLI_PATH);
        const QString script =
            QStringLiteral("mount -t tmpfs -o size=3m none '%1' || exit 77; "
                           "printf 'the previous export\n' > '%1/old.csv'; "
                           "'%2' run --rig arm --duration 600 --record --db '%1/run.posicast' >/dev/null 2>'%4'; "
                           "echo \"run=$?\"; cat '%4'; echo; '%2' sessions list --db '%1/run.posicast'; "
                           "rm -f '%1/run.posicast'*; dd if=/dev/zero of='%1/filler' bs=1k count=1500 2>/dev/null; "
                           "'%2' sessions export 1 --format csv --out '%1/old.csv' --db '%3' 2>&1; echo \"export=$?\"; "
                           "cat '%1/old.csv'; ls -a '%1'")
                .arg(disk, cli, lib.path, lib.dir.filePath(QStringLiteral("run.err"))); // not on the full disk
        QProcess p;
        p.start(QStringLiteral("unshare"), {QStringLiteral("-m"), QStringLiteral("sh"), QStringLiteral("-c"), script});
        if (!p.waitForFinished(300000) || p.exitCode() == 77 || p.error() == QProcess::FailedToStart)
            QSKIP("cannot mount a small tmpfs here (unshare -m needs CAP_SYS_ADMIN)");
        const QString out = QString::fromUtf8(p.readAllStandardOutput());
        // The headless run (300 000 ticks, 33 MB of samples) stops on the full disk, says so once, and the
        // session keeps the frames that fit (about 3 MB / 112 B, less the library's own pages).
        QVERIFY2(out.contains(QStringLiteral("run=1")), qPrintable(out));
        QCOMPARE(out.count(QStringLiteral("Recording stopped")), 1);
        QVERIFY2(out.contains(QStringLiteral("frames after them were not recorded")), qPrintable(out));
        const QRegularExpressionMatch kept =
            QRegularExpression(QStringLiteral("keeps the (\\d+) frames")).match(out);
        QVERIFY2(kept.hasMatch() && kept.captured(1).toLongLong() > 5000, qPrintable(out));
        QVERIFY2(out.contains(QStringLiteral("stopped on error")), qPrintable(out));
        // The export that does not fit fails and leaves the previous file and no temporary behind.
        QVERIFY2(out.contains(QStringLiteral("export=1")), qPrintable(out));
        QVERIFY2(out.contains(QStringLiteral("the previous export")), qPrintable(out));
        QVERIFY2(!out.contains(QStringLiteral(".old.csv.")), qPrintable(out));
    }

    void aLongRunDoesNotReserveItsWholeLength()
    {
        // A day at 500 Hz (the longest run --duration allows; 1e7 s is refused by its range): once a
        // reserve of 43 million frames up front; now it runs in bounded memory (and is stopped).
        QProcess p;
        p.start(QStringLiteral(POSICAST_CLI_PATH), {"run", "--rig", "arm", "--duration", "86400"});
        QVERIFY(p.waitForStarted());
        QVERIFY(!p.waitForFinished(3000));
        QFile status(QStringLiteral("/proc/%1/status").arg(p.processId()));
        QVERIFY(status.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(status.readAll());
        const qsizetype at = text.indexOf(QStringLiteral("VmRSS:"));
        const double rssKb = text.mid(at + 6).trimmed().section(QLatin1Char(' '), 0, 0).toDouble();
        p.kill();
        p.waitForFinished();
        QVERIFY2(rssKb > 0 && rssKb < 2e6, qPrintable(QString::number(rssKb)));
    }
};

QTEST_GUILESS_MAIN(TestCliRefusals)
#include "tst_cli_refusals.moc"
