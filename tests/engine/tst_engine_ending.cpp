// How a run ends on a simulated rig (the serial ones: tst_engine_serial): from the first fault tick - here
// the emergency stop, which trips the rig - nothing more goes to the recorder queue, so a recording holds
// only what the rig measured while healthy; the UI queue gets the faulted ticks too (kRigFault), until
// Stop, or - EngineOptions::endAtFault, a headless run - the worker ends at the fault tick itself.
#include "core/engine/engine.hpp"
#include "core/engine/experiment.hpp"
#include "core/engine/pipeline.hpp"

#include <QTest>

#include <chrono>
#include <thread>
#include <vector>

using namespace posicast;

namespace {

std::unique_ptr<engine::Engine> makeArmWorker(bool endAtFault)
{
    engine::ExperimentConfig experiment = engine::loadExperimentConfig(QStringLiteral("builtin:arm-adaptive-zv"));
    experiment.durationS = 2.0;
    engine::EngineOptions options;
    options.pacing = engine::Pacing::RealTime;   // 500 Hz in real time: the emergency stop lands mid-run
    options.recorderQueueCapacity = 4096;        // more than the run's 1000 frames: nothing waits on it
    options.endAtFault = endAtFault;
    options.realTime.lockMemory = false;
    return std::make_unique<engine::Engine>(
        std::make_unique<engine::Pipeline>(engine::loadRigConfig(QStringLiteral("arm")), experiment), options);
}

// Started, and the emergency stop posted once 128 ticks have run.
void runIntoAnEmergencyStop(engine::Engine& worker)
{
    worker.start();
    for (int i = 0; i < 400 && worker.statistics().ticks < 128; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    QVERIFY(worker.post(engine::Command::of(engine::Command::Kind::EmergencyStop)));
}

std::vector<engine::Frame> drain(engine::SpscQueue<engine::Frame>& q)
{
    std::vector<engine::Frame> frames;
    engine::Frame f;
    while (q.pop(f))
        frames.push_back(f);
    return frames;
}

} // namespace

class TestEngineEnding : public QObject {
    Q_OBJECT
private slots:
    void nothingIsRecordedFromTheFaultTickOn()
    {
        const auto worker = makeArmWorker(false);
        runIntoAnEmergencyStop(*worker);
        worker->waitUntilFinished();   // the experiment's 2 s
        const engine::EngineStatistics st = worker->statistics();
        QVERIFY(st.rigFaulted);
        QCOMPARE(st.ticks, std::uint64_t{1000});
        const std::vector<engine::Frame> recorded = drain(*worker->recorderFrames());
        const std::vector<engine::Frame> shown = drain(worker->uiFrames());
        QCOMPARE(shown.size(), std::size_t{1000});
        // The UI saw the fault tick and every tick after it, each flagged; the recorder the ticks before.
        QVERIFY(st.firstFaultTick >= 128 && st.firstFaultTick < 1000);
        QCOMPARE(recorded.size(), std::size_t(st.firstFaultTick));
        for (std::size_t k = 0; k < recorded.size(); ++k) {
            QCOMPARE(recorded[k].tick, std::uint64_t(k));
            QCOMPARE(recorded[k].flags & engine::kRigFault, 0u);
        }
        for (const engine::Frame& f : shown)
            QCOMPARE((f.flags & engine::kRigFault) != 0, f.tick >= st.firstFaultTick);
        QCOMPARE(worker->statistics().recorderDropped, std::uint64_t{0});
    }

    void endAtFaultEndsTheRunAtTheFaultTick()
    {
        const auto worker = makeArmWorker(true);
        const auto began = std::chrono::steady_clock::now();
        runIntoAnEmergencyStop(*worker);
        worker->waitUntilFinished();
        const double wallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
        const engine::EngineStatistics st = worker->statistics();
        QVERIFY(st.rigFaulted);
        QVERIFY(!st.finished);                                // ended by the fault, not the duration
        QCOMPARE(st.ticks, st.firstFaultTick + 1);            // the fault tick was the last
        const std::vector<engine::Frame> shown = drain(worker->uiFrames());
        QCOMPARE(shown.size(), std::size_t(st.ticks));
        QVERIFY(shown.back().flags & engine::kRigFault);
        QCOMPARE(drain(*worker->recorderFrames()).size(), std::size_t(st.firstFaultTick));
        QVERIFY2(wallS < 1.9, qPrintable(QStringLiteral("%1 s").arg(wallS)));   // long before the 2 s
    }
};

QTEST_GUILESS_MAIN(TestEngineEnding)
#include "tst_engine_ending.moc"
