// posicast-cli tune as a user runs it: JSON numbers against the hand derivation of
// tst_delayed_input_tuning (Eq. 17-18), which guard acted, human output, German, and exit 2 with one
// line naming each bad value.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTest>

#include "tests/common/processes.hpp"

#include <cmath>
#include <numbers>

namespace {
using Result = posicast::test::CliResult;
Result run(const QStringList& args)
{
    return posicast::test::runCli(QStringList{QStringLiteral("tune")} + args);
}
QJsonObject runJson(const QStringList& args)
{
    return posicast::test::runCliJson(QStringList{QStringLiteral("tune")} + args);
}
double number(const QJsonObject& o, const char* key) { return o.value(QLatin1String(key)).toDouble(); }
} // namespace

class TestCliTune : public QObject {
    Q_OBJECT
private slots:
    void seedStartInJson()
    {
        // A = 1, B = 0, default M: wn = 12, zeta 1 -> 0.9, T = pi/(12 sqrt(0.19)) = 0.600609 s.
        const QJsonObject o = runJson({QStringLiteral("--A"), QStringLiteral("1"), QStringLiteral("--B"), QStringLiteral("0")});
        QCOMPARE(number(o, "naturalFrequency"), 12.0);
        QCOMPARE(number(o, "damping"), 0.9);
        QCOMPARE(number(o, "rawDamping"), 1.0);
        QVERIFY(std::abs(number(o, "delay") - std::numbers::pi / (12.0 * std::sqrt(0.19))) < 1e-12);
        QVERIFY(std::abs(number(o, "k1") - 0.998479) < 1e-6);
        QCOMPARE(o.value(QStringLiteral("guards")).toArray(), QJsonArray{QStringLiteral("zetaMax")});
    }

    void plantAndGuardsInJson()
    {
        // wn = 15, zeta = 0.05 (A = 0.64, B = -0.1, Eq. 13 by hand): T = pi/(15 sqrt(0.9975)), no guard.
        QJsonObject o = runJson({QStringLiteral("--A"), QStringLiteral("0.64"), QStringLiteral("--B"), QStringLiteral("-0.1")});
        QVERIFY(std::abs(number(o, "naturalFrequency") - 15.0) < 1e-12);
        QVERIFY(std::abs(number(o, "damping") - 0.05) < 1e-12);
        QVERIFY(std::abs(number(o, "delay") - std::numbers::pi / (15.0 * std::sqrt(0.9975))) < 1e-12);
        QVERIFY(o.value(QStringLiteral("guards")).toArray().isEmpty());
        // A below a chosen A_min = 0.04: wn = 12/0.2 = 60; zeta = (0 + 12)/60 = 0.2.
        o = runJson({QStringLiteral("--A"), QStringLiteral("0.01"), QStringLiteral("--B"), QStringLiteral("0"),
                     QStringLiteral("--a-min"), QStringLiteral("0.04")});
        QVERIFY(std::abs(number(o, "naturalFrequency") - 60.0) < 1e-12);
        QVERIFY(std::abs(number(o, "damping") - 0.2) < 1e-12);
        QCOMPARE(o.value(QStringLiteral("guards")).toArray(), QJsonArray{QStringLiteral("aMin")});
        // Another model, M = 400/(s^2 + 28 s + 400) (wm = 20, zeta_m = 0.7), A = 4: wn = 10, zeta = 14/10 -> 0.8.
        o = runJson({QStringLiteral("--A"), QStringLiteral("4"), QStringLiteral("--B"), QStringLiteral("0"),
                     QStringLiteral("--model"), QStringLiteral("20,0.7"), QStringLiteral("--zeta-max"), QStringLiteral("0.8")});
        QVERIFY(std::abs(number(o, "naturalFrequency") - 10.0) < 1e-12);
        QVERIFY(std::abs(number(o, "rawDamping") - 1.4) < 1e-12);
        QCOMPARE(number(o, "damping"), 0.8);
    }

    void humanOutputNamesTheGuard()
    {
        const Result r = run({QStringLiteral("--A"), QStringLiteral("-0.5"), QStringLiteral("--B"), QStringLiteral("0")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains(QStringLiteral("A_min")), qPrintable(r.out));
        QVERIFY(r.out.contains(QStringLiteral("T = 0.0263118 s")));
        const Result none = run({QStringLiteral("--A"), QStringLiteral("0.64"), QStringLiteral("--B"), QStringLiteral("-0.1")});
        QVERIFY2(none.out.contains(QStringLiteral("No guard acted.")), qPrintable(none.out));
        QProcess p;
        p.start(QStringLiteral(POSICAST_CLI_PATH), {QStringLiteral("--lang"), QStringLiteral("de"), QStringLiteral("tune"),
                                                    QStringLiteral("--A"), QStringLiteral("1"), QStringLiteral("--B"),
                                                    QStringLiteral("0")});
        p.waitForFinished(60000);
        const QString german = QString::fromUtf8(p.readAllStandardOutput());
        QVERIFY2(german.contains(QStringLiteral("Referenzmodell")), qPrintable(german));
    }

    void badValuesExitTwoNamingThem_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("named");
        const QString a = QStringLiteral("--A"), b = QStringLiteral("--B");
        QTest::newRow("nan A") << QStringList{a, QStringLiteral("nan"), b, QStringLiteral("0")} << QStringLiteral("'nan'");
        QTest::newRow("text B") << QStringList{a, QStringLiteral("1"), b, QStringLiteral("x")} << QStringLiteral("'x'");
        QTest::newRow("missing B") << QStringList{a, QStringLiteral("1")} << QStringLiteral("--B");
        QTest::newRow("zeta-max 1") << QStringList{a, QStringLiteral("1"), b, QStringLiteral("0"), QStringLiteral("--zeta-max"), QStringLiteral("1")}
                                    << QStringLiteral("zeta_max = 1");
        QTest::newRow("a-min 0") << QStringList{a, QStringLiteral("1"), b, QStringLiteral("0"), QStringLiteral("--a-min"), QStringLiteral("0")}
                                 << QStringLiteral("A_min = 0");
        QTest::newRow("model wm") << QStringList{a, QStringLiteral("1"), b, QStringLiteral("0"), QStringLiteral("--model"), QStringLiteral("-3,1")}
                                  << QStringLiteral("wm = -3");
        QTest::newRow("model shape") << QStringList{a, QStringLiteral("1"), b, QStringLiteral("0"), QStringLiteral("--model"), QStringLiteral("12")}
                                     << QStringLiteral("'12'");
    }
    void badValuesExitTwoNamingThem()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, named);
        const QString problem = posicast::test::usageErrorProblem(run(args), named);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
    }
};

QTEST_GUILESS_MAIN(TestCliTune)
#include "tst_cli_tune.moc"
