// posicast-cli shaper and sensitivity as a user runs them: JSON numbers against hand formulas, the
// sampled taps, human output with units, German, and exit 2 with one line naming each bad value.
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
using posicast::test::runCli;
using posicast::test::runCliJson;
} // namespace

class TestCliShaper : public QObject {
    Q_OBJECT
private slots:
    void zvJsonMatchesSeedEquation1()
    {
        const QJsonObject o = runCliJson({QStringLiteral("shaper"), QStringLiteral("--method"), QStringLiteral("zv"),
                                       QStringLiteral("--mode"), QStringLiteral("10,0.1"), QStringLiteral("--rate"),
                                       QStringLiteral("100")});
        const QJsonArray impulses = o.value(QStringLiteral("impulses")).toArray();
        QCOMPARE(impulses.size(), 2);
        const double k = std::exp(-0.1 * std::numbers::pi / std::sqrt(0.99));
        const double t = std::numbers::pi / (10.0 * std::sqrt(0.99)); // 0.31574 s = 31.574 samples at 100 Hz
        QVERIFY(std::abs(impulses[1].toObject().value(QStringLiteral("time")).toDouble() - t) < 1e-12);
        QVERIFY(std::abs(impulses[0].toObject().value(QStringLiteral("amplitude")).toDouble() - 1.0 / (1.0 + k)) < 1e-12);
        const QJsonArray taps = o.value(QStringLiteral("taps")).toArray();
        QCOMPARE(taps.size(), 3);
        const double fraction = t * 100.0 - 31.0;
        QCOMPARE(taps[1].toObject().value(QStringLiteral("delay")).toInt(), 31);
        QVERIFY(std::abs(taps[1].toObject().value(QStringLiteral("gain")).toDouble() - (1.0 - fraction) * k / (1.0 + k)) < 1e-12);
        QVERIFY(std::abs(taps[2].toObject().value(QStringLiteral("gain")).toDouble() - fraction * k / (1.0 + k)) < 1e-12);
        // 10 rad/s at 100 Hz is 63 samples per period: the split leaves a small residual, not zero.
        const double sampledV = o.value(QStringLiteral("sampledResidualVibration")).toArray()[0].toDouble();
        QVERIFY2(sampledV > 0.0 && sampledV < 0.001, qPrintable(QString::number(sampledV)));
    }
    void threeModeZvdHas27Impulses()
    {
        const QJsonObject o = runCliJson({QStringLiteral("shaper"), QStringLiteral("--method"), QStringLiteral("zvd"),
                                       QStringLiteral("--mode"), QStringLiteral("2.83,0.0935"), QStringLiteral("--mode"),
                                       QStringLiteral("6.82,0.215"), QStringLiteral("--mode"), QStringLiteral("17.1,0.0813")});
        const QJsonArray impulses = o.value(QStringLiteral("impulses")).toArray();
        QCOMPARE(impulses.size(), 27);
        double sum = 0.0;
        for (const auto& p : impulses)
            sum += p.toObject().value(QStringLiteral("amplitude")).toDouble();
        QVERIFY(std::abs(sum - 1.0) < 1e-12);
    }
    void sensitivityOfUndampedZv()
    {
        // V(r) = |cos(pi r / 2)| for the undamped ZV.
        const QJsonObject o = runCliJson({QStringLiteral("sensitivity"), QStringLiteral("--method"), QStringLiteral("zv"),
                                       QStringLiteral("--mode"), QStringLiteral("10,0"), QStringLiteral("--from"),
                                       QStringLiteral("0.5"), QStringLiteral("--to"), QStringLiteral("1.5"),
                                       QStringLiteral("--points"), QStringLiteral("5")});
        const QJsonArray ratios = o.value(QStringLiteral("ratios")).toArray();
        const QJsonArray v = o.value(QStringLiteral("modes")).toArray()[0].toObject().value(QStringLiteral("residualVibration")).toArray();
        QCOMPARE(ratios.size(), 5);
        for (int i = 0; i < 5; ++i)
            QVERIFY(std::abs(v[i].toDouble() - std::abs(std::cos(std::numbers::pi * ratios[i].toDouble() / 2.0))) < 1e-12);
    }
    void humanOutputHasUnitsAndGerman()
    {
        const QStringList args{QStringLiteral("shaper"), QStringLiteral("--method"), QStringLiteral("ei"),
                               QStringLiteral("--vtol"), QStringLiteral("0.05"), QStringLiteral("--mode"),
                               QStringLiteral("10,0.05"), QStringLiteral("--rate"), QStringLiteral("500")};
        const Result r = runCli(args);
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains(QStringLiteral("rad/s")) && r.out.contains(QStringLiteral("time [s]"))
                     && r.out.contains(QStringLiteral("500 Hz")),
                 qPrintable(r.out));
        const Result de = runCli(QStringList{QStringLiteral("--lang"), QStringLiteral("de")} + args);
        QVERIFY2(de.out.contains(QStringLiteral("Zeit [s]")) && de.out.contains(QStringLiteral("Abgetastet")), qPrintable(de.out));
    }
    void badValuesExitTwoNamingThem_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("named");
        const QString s = QStringLiteral("shaper");
        QTest::newRow("zeta 1") << QStringList{s, "--method", "zv", "--mode", "10,1"} << QStringLiteral("--mode: '10,1': zeta: 1 is outside [0, 1)");
        QTest::newRow("negative zeta") << QStringList{s, "--method", "zvd", "--mode", "10,-0.2"} << QStringLiteral("zeta: -0.2 is outside [0, 1)");
        QTest::newRow("wn 0") << QStringList{s, "--method", "zv", "--mode", "0,0.1"} << QStringLiteral("omega_n: 0 is outside [0.01, 100000] rad/s");
        // 1e-308 rad/s would space the impulses 3e308 s apart: one impulse inside any horizon, no shaping
        QTest::newRow("wn 1e-308") << QStringList{s, "--mode", "1e-308,0.1", "--method", "zv"}
                                   << QStringLiteral("--mode: '1e-308,0.1': omega_n: 1e-308 is outside [0.01, 100000] rad/s");
        QTest::newRow("nan") << QStringList{s, "--method", "zv", "--mode", "nan,0.1"} << QStringLiteral("'nan'");
        QTest::newRow("vtol") << QStringList{s, "--method", "ei", "--vtol", "0.4", "--mode", "10,0.1"} << QStringLiteral("V = 0.4");
        QTest::newRow("ei zeta") << QStringList{s, "--method", "ei", "--mode", "10,0.5"} << QStringLiteral("zeta = 0.5");
        QTest::newRow("method") << QStringList{s, "--method", "zvx", "--mode", "10,0.1"} << QStringLiteral("'zvx'");
        QTest::newRow("mode form") << QStringList{s, "--method", "zv", "--mode", "10"} << QStringLiteral("'10'");
        QTest::newRow("rate") << QStringList{s, "--method", "zv", "--mode", "10,0.1", "--rate", "0"} << QStringLiteral("rate = 0");
        QTest::newRow("no mode") << QStringList{s, "--method", "zv"} << QStringLiteral("--mode");
        QTest::newRow("points") << QStringList{"sensitivity", "--method", "zv", "--mode", "10,0.1", "--points", "1"}
                                << QStringLiteral("points = 1");
        QTest::newRow("from") << QStringList{"sensitivity", "--method", "zv", "--mode", "10,0.1", "--from", "-1"}
                              << QStringLiteral("from = -1");
    }
    void badValuesExitTwoNamingThem()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, named);
        const QString problem = posicast::test::usageErrorProblem(runCli(args), named);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
    }
};

QTEST_GUILESS_MAIN(TestCliShaper)
#include "tst_cli_shaper.moc"
