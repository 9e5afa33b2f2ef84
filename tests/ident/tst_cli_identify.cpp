// posicast-cli calibrate and identify as a user runs them: the simulated arm's modes found by a sweep,
// against the closed-loop modes `modes` computes from its model; the same record identified again from a
// CSV file; clear refusals.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include "tests/common/processes.hpp"

#include <cmath>

using posicast::test::runCli;
using posicast::test::runCliJson;

class TestCliIdentify : public QObject {
    Q_OBJECT
private slots:
    void calibrateFindsTheArmsModelModes()
    {
        // The model's modes are the linearised arm; the simulation adds encoder quantisation and noise, which
        // the identification sees (docs/identification.md: +0.19, +0.10, -0.05 % in wn). Tolerances: 1 % in
        // wn, 15 % in zeta; and the first-ranked shaper leaves under 5 % in the measured spectrum.
        const QJsonObject model = runCliJson({QStringLiteral("modes"), QStringLiteral("--rig"), QStringLiteral("arm")});
        const QJsonArray computed = model.value(QStringLiteral("computed")).toArray();
        QCOMPARE(computed.size(), 3);
        const QJsonObject id = runCliJson({QStringLiteral("calibrate"), QStringLiteral("--rig"), QStringLiteral("arm")});
        const QJsonArray modes = id.value(QStringLiteral("modes")).toArray();
        QCOMPARE(modes.size(), 3);
        for (int i = 0; i < 3; ++i) {
            const QJsonObject m = modes[i].toObject(), c = computed[i].toObject();
            const double wn = m.value(QStringLiteral("naturalFrequency")).toDouble();
            const double zeta = m.value(QStringLiteral("damping")).toDouble();
            QVERIFY2(std::abs(wn / c.value(QStringLiteral("wn")).toDouble() - 1.0) < 0.01, qPrintable(QString::number(wn)));
            QVERIFY2(std::abs(zeta / c.value(QStringLiteral("zeta")).toDouble() - 1.0) < 0.15, qPrintable(QString::number(zeta)));
            QVERIFY(std::abs(m.value(QStringLiteral("frequencyHz")).toDouble() * 2.0 * M_PI - wn) < 1e-9 * wn);
            QVERIFY(m.value(QStringLiteral("naturalFrequencySigma")).toDouble() > 0.0);
            QVERIFY(m.value(QStringLiteral("dampingSigma")).toDouble() > 0.0);
        }
        const QJsonArray shapers = id.value(QStringLiteral("shapers")).toArray();
        QVERIFY(shapers.size() >= 7);
        QVERIFY(shapers[0].toObject().value(QStringLiteral("predictedVibration")).toDouble() < 0.05);
        QVERIFY(!shapers[0].toObject().value(QStringLiteral("reason")).toString().isEmpty());
    }

    void identifyReadsACsvRecord()
    {
        QTemporaryDir dir;
        const QString csv = dir.filePath(QStringLiteral("frames.csv"));
        QCOMPARE(runCli({QStringLiteral("run"), QStringLiteral("--rig"), QStringLiteral("arm"), QStringLiteral("--shaper"),
                         QStringLiteral("off"), QStringLiteral("--frames"), csv})
                     .exitCode,
                 0);
        // A step experiment excites the first mode well: found within 1 % of the model's 12.709 rad/s.
        const QJsonObject id = runCliJson({QStringLiteral("identify"), QStringLiteral("--csv"), csv, QStringLiteral("--input"),
                                        QStringLiteral("r"), QStringLiteral("--output"), QStringLiteral("acc"),
                                        QStringLiteral("--rate"), QStringLiteral("500")});
        const QJsonArray modes = id.value(QStringLiteral("modes")).toArray();
        QVERIFY(!modes.isEmpty());
        QVERIFY(std::abs(modes[0].toObject().value(QStringLiteral("naturalFrequency")).toDouble() / 12.709 - 1.0) < 0.01);

        const auto refused = runCli({QStringLiteral("identify"), QStringLiteral("--csv"), csv, QStringLiteral("--input"),
                                     QStringLiteral("r"), QStringLiteral("--output"), QStringLiteral("nope"), QStringLiteral("--rate"),
                                     QStringLiteral("500")});
        QCOMPARE(refused.exitCode, 2);
        QVERIFY2(refused.err.contains(QStringLiteral("nope")), qPrintable(refused.err));
        const auto both = runCli({QStringLiteral("identify")});
        QCOMPARE(both.exitCode, 2);
        const auto band = runCli({QStringLiteral("calibrate"), QStringLiteral("--from"), QStringLiteral("5"), QStringLiteral("--to"),
                                  QStringLiteral("2")});
        QCOMPARE(band.exitCode, 2);
        QVERIFY2(band.err.contains(QStringLiteral("5")), qPrintable(band.err));
    }
};

QTEST_GUILESS_MAIN(TestCliIdentify)
#include "tst_cli_identify.moc"
