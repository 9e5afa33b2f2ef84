// The real-time worker on a serial rig served by posicast-rigd: however a run ends - the user's stop,
// the emergency stop (posted to the worker, or tripped straight from another thread as the GUI does), the
// end of the experiment - the rig receives STOP, acknowledges it and applies its safe value, and rigd
// says so. Also the worker's timing statistics on a real run: every tick's lateness is measured, the
// policy is named, and the ticks and skipped deadlines add up to the wall time. Then the rig-clocked path
// (rigd --clock rig): a run paced by the rig's telemetry, and after an emergency stop or a fault (rigd
// killed) a worker that waits on its own deadlines instead of spinning on a rig that answers at once;
// nothing is recorded from the fault tick on.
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
    bool start(const QString& clock = QStringLiteral("stepped"))
    {
        link = dir.filePath(QStringLiteral("arm"));
        return test::startRigd(rigd, {QStringLiteral("--rig"), QStringLiteral("arm"), QStringLiteral("--link"), link,
                                      QStringLiteral("--timeout"), QStringLiteral("3"), QStringLiteral("--clock"), clock});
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
    options.recorderQueueCapacity = 1 << 16;   // 2 min at 500 Hz: nothing reads it during a test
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
    bool start(bool untilStopped, const QString& clock = QStringLiteral("stepped"))
    {
        if (!served.start(clock))
            return false;
        auto serial = connectTo(served.link);
        rig = serial.get();
        worker = makeEngine(std::move(serial), untilStopped);
        worker->start();
        return true;
    }
    // Started until stopped, and past its first 128 ticks.
    bool startRunning(const QString& clock = QStringLiteral("stepped"))
    {
        if (!start(true, clock))
            return false;
        waitForTicks(*worker, 128);
        return true;
    }
    bool rigdSays(const QList<QByteArray>& texts) { return test::rigdSays(served.rigd, served.log, texts); }
};

// After the worker saw a fault: over the next 0.5 s of wall time it makes ticks at its own rate (500 Hz),
// not as fast as a rig that answers at once lets it; and the recorder queue holds the ticks before the
// fault only. Returns what is wrong, empty if nothing.
QString pacedAfterTheFault(engine::Engine& worker)
{
    for (int i = 0; i < 400 && !worker.statistics().rigFaulted; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (!worker.statistics().rigFaulted)
        return QStringLiteral("no fault seen");
    waitForTicks(worker, worker.statistics().ticks + 64);        // the tick count is published every 64 ticks
    const auto t0 = std::chrono::steady_clock::now();
    const std::uint64_t ticks0 = worker.statistics().ticks;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    const std::uint64_t ticks1 = worker.statistics().ticks;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::uint64_t firstFault = worker.statistics().firstFaultTick;
    worker.stop();
    // 500 Hz over s, give or take the 64 ticks of publishing (a spinning worker makes thousands).
    const double expected = 500.0 * s;
    if (double(ticks1 - ticks0) > expected + 64.0 || double(ticks1 - ticks0) < 0.5 * expected - 64.0)
        return QStringLiteral("%1 ticks in %2 s after the fault (500 Hz: %3)").arg(ticks1 - ticks0).arg(s).arg(expected);
    engine::Frame f;
    std::uint64_t recorded = 0;
    while (worker.recorderFrames()->pop(f)) {
        if (f.tick >= firstFault || (f.flags & engine::kRigFault))
            return QStringLiteral("tick %1 recorded; the fault came at tick %2").arg(f.tick).arg(firstFault);
        ++recorded;
    }
    if (recorded != firstFault)
        return QStringLiteral("%1 ticks recorded before the fault at tick %2").arg(recorded).arg(firstFault);
    return {};
}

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

    // Rig-clocked: the rig's telemetry paces the worker (no deadlines of its own), 500 ticks a second.
    void aRigClockedRunIsPacedByTheRig()
    {
        ServedRun run;
        QVERIFY(run.start(false, QStringLiteral("rig")));
        run.worker->waitUntilFinished();
        const engine::EngineStatistics st = run.worker->statistics();
        QCOMPARE(st.ticks, std::uint64_t{500});
        QVERIFY(st.timing.pacedByRig);
        QCOMPARE(st.timing.lateness.count, std::uint64_t{0});             // it never slept on a deadline
        QVERIFY2(st.wallTimeS >= 0.9 && st.wallTimeS <= 1.3, qPrintable(QString::number(st.wallTimeS)));
        QVERIFY(run.rig->waitForStopAcknowledged(run.rig->stopWaitS()));
        QVERIFY(run.rigdSays({"running", "STOP received", "safe value applied"}));
    }

    // After the emergency stop a rig-clocked rig answers at once (it is faulted): the worker waits on its
    // own deadlines from the fault tick on instead of spinning, and records nothing from that tick on.
    void afterAnEmergencyStopARigClockedWorkerWaits()
    {
        ServedRun run;
        QVERIFY(run.startRunning(QStringLiteral("rig")));
        QVERIFY(run.worker->post(engine::Command::of(engine::Command::Kind::EmergencyStop)));
        QVERIFY(run.rig->waitForStopAcknowledged(run.rig->stopWaitS()));
        const QString problem = pacedAfterTheFault(*run.worker);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        QVERIFY(run.rigdSays({"running", "STOP received", "safe value applied"}));
    }

    // The same after a fault: rigd killed, the line closed.
    void afterAFaultARigClockedWorkerWaits()
    {
        ServedRun run;
        QVERIFY(run.startRunning(QStringLiteral("rig")));
        run.served.rigd.kill();
        run.served.rigd.waitForFinished();
        const QString problem = pacedAfterTheFault(*run.worker);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        QVERIFY(QString::fromStdString(run.rig->faultMessage()).contains(QStringLiteral("closed")));
        QVERIFY(!run.rig->waitForStopAcknowledged(run.rig->stopWaitS()));   // no STOP can go out
    }

    // The user's Stop on a rig-clocked rig: STOP, acknowledged.
    void theUsersStopOnARigClockedRigIsAcknowledged()
    {
        ServedRun run;
        QVERIFY(run.startRunning(QStringLiteral("rig")));
        QVERIFY(run.rigdSays({"running"}));
        run.worker->stop();
        QVERIFY(run.rig->waitForStopAcknowledged(run.rig->stopWaitS()));
        QCOMPARE(run.rig->safeStateText(true), std::string("the rig acknowledged STOP"));
        QVERIFY(run.rigdSays({"running", "STOP received", "safe value applied"}));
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
