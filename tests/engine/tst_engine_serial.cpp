// The real-time worker on a serial rig served by posicast-rigd: however a run ends - the user's stop,
// the emergency stop (posted to the worker, or tripped straight from another thread as the GUI does), the
// end of the experiment - the rig receives STOP, acknowledges it and applies its safe value, and rigd
// says so. Also the worker's timing statistics on a real run: every tick's lateness is measured, the
// policy is named, and the ticks and skipped deadlines add up to the wall time.
#include "core/engine/engine.hpp"
#include "core/engine/experiment.hpp"
#include "core/engine/pipeline.hpp"
#include "core/rig/serial_rig.hpp"

#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include "tests/common/processes.hpp"

#include <chrono>
#include <thread>

using namespace posicast;

namespace {

struct Served {
    QTemporaryDir dir;
    QProcess rigd;
    QByteArray log;
    QString link;
    bool start()
    {
        link = dir.filePath(QStringLiteral("arm"));
        return test::startRigd(rigd, {QStringLiteral("--rig"), QStringLiteral("arm"), QStringLiteral("--link"), link,
                                      QStringLiteral("--timeout"), QStringLiteral("3")});
    }
    ~Served() { test::stopProcess(rigd); }
};

std::unique_ptr<engine::Engine> makeEngine(std::unique_ptr<rig::SerialRig> serial, bool untilStopped)
{
    engine::ExperimentConfig experiment = engine::loadExperimentConfig(QStringLiteral("builtin:arm-adaptive-zv"));
    experiment.durationS = 1.0;
    engine::EngineOptions options;
    options.pacing = engine::Pacing::RealTime;
    options.stopAtDuration = !untilStopped;
    return std::make_unique<engine::Engine>(
        std::make_unique<engine::Pipeline>(engine::loadRigConfig(QStringLiteral("arm")), experiment, std::move(serial)), options);
}

std::unique_ptr<rig::SerialRig> connectTo(const QString& link)
{
    rig::SerialRigOptions o;
    o.portName = link;
    return std::make_unique<rig::SerialRig>(o);
}

void waitForTicks(const engine::Engine& e, std::uint64_t ticks)
{
    for (int i = 0; i < 400 && e.statistics().ticks < ticks; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

// rigd serving the arm, a serial rig connected to it and a started worker driving it (destroyed in
// reverse: the worker stops before rigd does).
struct ServedRun {
    Served served;
    rig::SerialRig* rig = nullptr;
    std::unique_ptr<engine::Engine> worker;
    bool start(bool untilStopped)
    {
        if (!served.start())
            return false;
        auto serial = connectTo(served.link);
        rig = serial.get();
        worker = makeEngine(std::move(serial), untilStopped);
        worker->start();
        return true;
    }
    // Started until stopped, and past its first 128 ticks.
    bool startRunning()
    {
        if (!start(true))
            return false;
        waitForTicks(*worker, 128);
        return true;
    }
    bool rigdSays(const QList<QByteArray>& texts) { return test::rigdSays(served.rigd, served.log, texts); }
};

} // namespace

class TestEngineSerial : public QObject {
    Q_OBJECT
private slots:
    void theUsersStopSendsStopAndTheRigGoesSafe()
    {
        ServedRun run;
        QVERIFY(run.startRunning());
        rig::SerialRig* rig = run.rig;
        engine::Engine* worker = run.worker.get();
        QVERIFY(run.rigdSays({"running"}));
        worker->stop();
        QVERIFY(rig->waitForStopAcknowledged(3.0));
        QVERIFY(run.rigdSays({"running", "STOP received", "safe value applied"}));
    }

    void thePostedEmergencyStopSendsStop()
    {
        ServedRun run;
        QVERIFY(run.startRunning());
        rig::SerialRig* rig = run.rig;
        engine::Engine* worker = run.worker.get();
        QVERIFY(worker->post(engine::Command::of(engine::Command::Kind::EmergencyStop)));
        // STOP goes out at once, while the worker still runs (it keeps ticking on the safe value).
        const bool acked = rig->waitForStopAcknowledged(3.0);
        run.rigdSays({"safe value applied"});
        QVERIFY2(acked, qPrintable(QStringLiteral("%1 STOPs sent, %2 acknowledged; rigd: %3")
                                       .arg(rig->statistics().stopsSent).arg(rig->statistics().stopsAcknowledged)
                                       .arg(QString::fromUtf8(run.served.log))));
        QVERIFY(worker->isRunning());
        QVERIFY2(run.rigdSays({"running", "STOP received", "safe value applied"}), run.served.log.constData());
        worker->stop();
    }

    // The GUI's emergency stop trips the rig straight from its own thread, not through the queue.
    void aTripFromAnotherThreadSendsStopWhileTheWorkerRuns()
    {
        ServedRun run;
        QVERIFY(run.startRunning());
        rig::SerialRig* rig = run.rig;
        engine::Engine* worker = run.worker.get();
        std::thread gui([rig] { rig->trip("emergency stop"); });
        gui.join();
        QVERIFY(rig->waitForStopAcknowledged(3.0));
        QVERIFY(rig->faulted());
        QVERIFY(QString::fromStdString(rig->faultMessage()).contains(QStringLiteral("emergency stop")));
        QVERIFY(run.rigdSays({"running", "STOP received", "safe value applied"}));
        waitForTicks(*worker, worker->statistics().ticks + 64);
        QVERIFY(worker->statistics().rigFaulted);   // the worker saw the fault: its frames carry kRigFault
        worker->stop();
    }

    // The experiment's end; and the timing of that real-time run.
    void theEndOfTheRunSendsStopAndTheTimingAddsUp()
    {
        ServedRun run;
        QVERIFY(run.start(false));
        rig::SerialRig* rig = run.rig;
        engine::Engine* worker = run.worker.get();
        worker->waitUntilFinished();
        const bool acked = rig->waitForStopAcknowledged(3.0);
        QVERIFY2(acked, qPrintable(QStringLiteral("%1 STOPs sent, %2 acknowledged")
                                       .arg(rig->statistics().stopsSent).arg(rig->statistics().stopsAcknowledged)));
        QVERIFY(run.rigdSays({"running", "STOP received", "safe value applied"}));

        const engine::EngineStatistics st = worker->statistics();
        QCOMPARE(st.ticks, std::uint64_t{500});                          // 1 s at 500 Hz
        const engine::TimingStatistics& t = st.timing;
        QCOMPARE(t.lateness.count, st.ticks);                            // every tick woke on a deadline
        QCOMPARE(t.exchangeWait.count, st.ticks);
        QVERIFY(t.policy.rfind("SCHED_", 0) == 0);
        QVERIFY(!t.pacedByRig);                                          // rigd is stepped
        QVERIFY(t.lateness.p50S <= t.lateness.p99S && t.lateness.p99S <= t.lateness.p999S && t.lateness.p999S <= t.lateness.maxS);
        QVERIFY(t.missedDeadlines <= t.skippedTicks);                    // each miss skips at least one deadline
        // The grid: ticks + skipped deadlines periods of 2 ms, the last tick within a period or so of the end.
        const double gridS = double(st.ticks + t.skippedTicks) * 0.002;
        QVERIFY2(st.wallTimeS >= gridS - 0.002 && st.wallTimeS <= gridS + 0.05,
                 qPrintable(QStringLiteral("wall %1 s, grid %2 s").arg(st.wallTimeS).arg(gridS)));
        // A stepped rig answers within the tick: the median wait is below one period.
        QVERIFY(t.exchangeWait.p50S < 0.002);
    }
};

QTEST_GUILESS_MAIN(TestEngineSerial)
#include "tst_engine_serial.moc"
