// posicast-cli calibrate and identify as a user runs them: the simulated arm's modes found by a sweep,
// against the closed-loop modes `modes` computes from its model; the same record identified again from a
// CSV file; a calibration recorded with --record re-analysed by identify --session (over the band it kept,
// or the one given); a calibration of a serial rig (posicast-rigd serving the pendulum), which is told to stop at the end; clear refusals.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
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
            QVERIFY2(std::abs(wn / c.value(QStringLiteral("naturalFrequency")).toDouble() - 1.0) < 0.01, qPrintable(QString::number(wn)));
            QVERIFY2(std::abs(zeta / c.value(QStringLiteral("damping")).toDouble() - 1.0) < 0.15, qPrintable(QString::number(zeta)));
            QVERIFY(std::abs(m.value(QStringLiteral("frequencyHz")).toDouble() * 2.0 * M_PI - wn) < 1e-9 * wn);
            QVERIFY(m.value(QStringLiteral("naturalFrequencySigma")).toDouble() > 0.0);
            QVERIFY(m.value(QStringLiteral("dampingSigma")).toDouble() > 0.0);
        }
        const QJsonArray shapers = id.value(QStringLiteral("shapers")).toArray();
        QVERIFY(shapers.size() >= 7);
        QVERIFY(shapers[0].toObject().value(QStringLiteral("predictedVibration")).toDouble() < 0.05);
        QVERIFY(!shapers[0].toObject().value(QStringLiteral("reason")).toString().isEmpty());
    }

    void calibrateRecordsASessionThatIdentifyReadsAgain()
    {
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("sessions.sqlite"));
        const QJsonObject calibrated = runCliJson({QStringLiteral("calibrate"), QStringLiteral("--rig"), QStringLiteral("pendulum"),
                                                QStringLiteral("--to"), QStringLiteral("5"), QStringLiteral("--duration"),
                                                QStringLiteral("60"), QStringLiteral("--record"), QStringLiteral("--db"), db});
        const QJsonArray modes = calibrated.value(QStringLiteral("modes")).toArray();
        QVERIFY(!modes.isEmpty());
        // The session holds the run's every sample: the same records, the same modes to the last digit.
        const QJsonObject again = runCliJson({QStringLiteral("identify"), QStringLiteral("--session"), QStringLiteral("1"),
                                           QStringLiteral("--db"), db, QStringLiteral("--from"), QStringLiteral("0.2"),
                                           QStringLiteral("--to"), QStringLiteral("5")});
        const QJsonArray reread = again.value(QStringLiteral("modes")).toArray();
        QCOMPARE(reread.size(), modes.size());
        for (int i = 0; i < modes.size(); ++i)
            QCOMPARE(reread[i].toObject().value(QStringLiteral("naturalFrequency")).toDouble(),
                     modes[i].toObject().value(QStringLiteral("naturalFrequency")).toDouble());
        // Without --from and --to: the band the calibration kept with it (0.2-5 Hz), the same modes again.
        const QJsonArray ownBand = runCliJson({QStringLiteral("identify"), QStringLiteral("--session"), QStringLiteral("1"),
                                               QStringLiteral("--db"), db})
                                       .value(QStringLiteral("modes"))
                                       .toArray();
        QCOMPARE(ownBand.size(), modes.size());
        for (int i = 0; i < modes.size(); ++i)
            QCOMPARE(ownBand[i].toObject().value(QStringLiteral("naturalFrequency")).toDouble(),
                     modes[i].toObject().value(QStringLiteral("naturalFrequency")).toDouble());
        // The pendulum's first mode, against its linearised model (docs/identification.md: -0.8 %); 5 %.
        const QJsonObject model = runCliJson({QStringLiteral("modes"), QStringLiteral("--rig"), QStringLiteral("pendulum")});
        const double wn = model.value(QStringLiteral("computed")).toArray()[0].toObject().value(QStringLiteral("naturalFrequency")).toDouble();
        QVERIFY(std::abs(modes[0].toObject().value(QStringLiteral("naturalFrequency")).toDouble() / wn - 1.0) < 0.05);
        const auto noRecord = runCli({QStringLiteral("calibrate"), QStringLiteral("--db"), db});
        QCOMPARE(noRecord.exitCode, 2);
    }

    void aRecordedSweepExperimentIsIdentified()
    {
        // The built-in arm-sweep experiment (0.2-50 Hz, 60 s, 0.1 rad), run and recorded as an ordinary
        // session: identify --session finds the arm's first mode within 1 % of the model's (the calibrate
        // case's tolerance: the same excitation and rig), and the session's event names the program.
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("sessions.sqlite"));
        const posicast::test::CliResult run = runCli({QStringLiteral("run"), QStringLiteral("--experiment"),
                                                      QStringLiteral("builtin:arm-sweep"), QStringLiteral("--record"),
                                                      QStringLiteral("--db"), db, QStringLiteral("--json")});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        const QJsonObject id = runCliJson({QStringLiteral("identify"), QStringLiteral("--session"), QStringLiteral("1"),
                                        QStringLiteral("--db"), db});
        const QJsonArray modes = id.value(QStringLiteral("modes")).toArray();
        QVERIFY2(!modes.isEmpty(), qPrintable(QJsonDocument(id).toJson()));
        const QJsonObject model = runCliJson({QStringLiteral("modes"), QStringLiteral("--rig"), QStringLiteral("arm")});
        const double wn = model.value(QStringLiteral("computed")).toArray()[0].toObject().value(QStringLiteral("naturalFrequency")).toDouble();
        const double found = modes[0].toObject().value(QStringLiteral("naturalFrequency")).toDouble();
        QVERIFY2(std::abs(found / wn - 1.0) < 0.01, qPrintable(QStringLiteral("%1 against %2 rad/s").arg(found).arg(wn)));
        const QJsonObject session = runCliJson({QStringLiteral("sessions"), QStringLiteral("show"), QStringLiteral("1"),
                                             QStringLiteral("--db"), db});
        const QJsonObject program = session.value(QStringLiteral("experiment")).toObject().value(QStringLiteral("program")).toObject();
        QCOMPARE(program.value(QStringLiteral("kind")).toString(), QStringLiteral("sweep"));
        QCOMPARE(program.value(QStringLiteral("toHz")).toDouble(), 50.0);
        bool named = false;
        for (const QJsonValue e : session.value(QStringLiteral("events")).toArray())
            named = named || e.toObject().value(QStringLiteral("payload")).toObject().value(QStringLiteral("program")).toString()
                                 == QLatin1String("sweep");
        QVERIFY2(named, qPrintable(QJsonDocument(session).toJson()));
    }

    void calibrateRunsOnASerialRigAndStopsIt()
    {
        QTemporaryDir dir;
        const QString link = dir.filePath(QStringLiteral("tty"));
        QProcess rigd;
        QVERIFY(posicast::test::startRigd(rigd, {QStringLiteral("--rig"), QStringLiteral("pendulum"), QStringLiteral("--link"), link}));
        // 30 s in real time over 0.2-5 Hz: the pendulum's third mode (3.16 Hz) is resolved well (docs: -1 %).
        const posicast::test::CliResult r =
            runCli({QStringLiteral("calibrate"), QStringLiteral("--rig"), QStringLiteral("serial:") + link, QStringLiteral("--to"),
                    QStringLiteral("5"), QStringLiteral("--duration"), QStringLiteral("30"), QStringLiteral("--json")},
                   120000);
        QByteArray log;
        const bool stopped = posicast::test::rigdSays(rigd, log, {"STOP received", "safe value applied"});
        posicast::test::stopProcess(rigd);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(stopped, log.constData());
        const QJsonObject id = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(id.value(QStringLiteral("rig")).toString(), QStringLiteral("serial:") + link);
        // What the line carried is in the result; the rig's acknowledgement of STOP among it.
        const QJsonObject line = id.value(QStringLiteral("serial")).toObject();
        QVERIFY2(line.value(QStringLiteral("stopAcknowledged")).toBool(), qPrintable(r.out));
        QVERIFY2(line.value(QStringLiteral("telemetryReceived")).toDouble() >= 30000.0, qPrintable(r.out));   // 30 s at 1 kHz
        const QJsonObject model = runCliJson({QStringLiteral("modes"), QStringLiteral("--rig"), QStringLiteral("pendulum")});
        const double third = model.value(QStringLiteral("computed")).toArray()[2].toObject().value(QStringLiteral("naturalFrequency")).toDouble();
        bool found = false;
        for (const QJsonValue m : id.value(QStringLiteral("modes")).toArray())
            found = found || std::abs(m.toObject().value(QStringLiteral("naturalFrequency")).toDouble() / third - 1.0) < 0.03;
        QVERIFY2(found, qPrintable(r.out));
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
