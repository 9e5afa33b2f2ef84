#include "core/engine/engine.hpp"

#include <chrono>
#include <cmath>

namespace posicast::engine {
namespace {
using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d)
{
    return std::chrono::duration<double>(d).count();
}
} // namespace

Engine::Engine(std::unique_ptr<Pipeline> pipeline, const EngineOptions& options)
    : m_pipeline(std::move(pipeline)), m_options(options),
      m_ui(std::make_unique<SpscQueue<Frame>>(options.uiQueueCapacity)),
      m_recorder(options.recorderQueueCapacity > 0 ? std::make_unique<SpscQueue<Frame>>(options.recorderQueueCapacity)
                                                   : nullptr),
      m_commands(std::make_unique<SpscQueue<Command>>(options.commandQueueCapacity))
{
    rig::validate(options.realTime);
}

Engine::~Engine()
{
    stop();
}

void Engine::start()
{
    if (m_running.load(std::memory_order_acquire))
        return;
    if (m_thread.joinable())
        m_thread.join();   // a worker that ended by itself
    m_stopRequested.store(false, std::memory_order_release);
    m_finished.store(false, std::memory_order_release);
    m_threadReported.store(false, std::memory_order_release);
    m_running.store(true, std::memory_order_release);
    m_thread = std::thread([this] { run(); });
}

void Engine::stop()
{
    m_stopRequested.store(true, std::memory_order_release);
    if (m_thread.joinable())
        m_thread.join();
}

void Engine::waitUntilFinished()
{
    if (m_thread.joinable())
        m_thread.join();
}

bool Engine::resetPipeline()
{
    if (m_running.load(std::memory_order_acquire))
        return false;
    if (m_thread.joinable())
        m_thread.join();
    m_pipeline->reset();
    m_finished.store(false, std::memory_order_release);
    return true;
}

bool Engine::post(const Command& command)
{
    if (m_commands->push(command))
        return true;
    m_commandsRefused.fetch_add(1, std::memory_order_relaxed);
    return false;
}

EngineStatistics Engine::statistics() const
{
    EngineStatistics s;
    s.ticks = m_ticks.load(std::memory_order_relaxed);
    s.nominalPeriodS = 1.0 / m_pipeline->sampleRateHz();
    s.meanPeriodS = m_meanPeriod.load(std::memory_order_relaxed);
    s.jitterS = m_jitter.load(std::memory_order_relaxed);
    s.maxDeviationS = m_maxDeviation.load(std::memory_order_relaxed);
    s.overruns = m_overruns.load(std::memory_order_relaxed);
    s.meanStepS = m_meanStep.load(std::memory_order_relaxed);
    s.maxStepS = m_maxStep.load(std::memory_order_relaxed);
    s.uiDropped = m_ui->dropped();
    s.recorderDropped = m_recorder ? m_recorder->dropped() : 0;
    s.commandsApplied = m_commandsApplied.load(std::memory_order_relaxed);
    s.commandsRefused = m_commandsRefused.load(std::memory_order_relaxed);
    s.wallTimeS = m_wallTime.load(std::memory_order_relaxed);
    s.running = m_running.load(std::memory_order_acquire);
    s.finished = m_finished.load(std::memory_order_acquire);
    s.rigFaulted = m_rigFaulted.load(std::memory_order_acquire);
    s.firstFaultTick = m_firstFaultTick.load(std::memory_order_relaxed);
    TimingStatistics& t = s.timing;
    t.lateness = m_lateness.summary();
    t.compute = m_compute.summary();
    t.exchangeWait = m_exchangeWait.summary();
    t.missedDeadlines = m_missed.load(std::memory_order_relaxed);
    t.skippedTicks = m_skipped.load(std::memory_order_relaxed);
    t.latenessCounts = m_lateness.counts(TimingStatistics::kLatenessEdgesNs);
    if (m_threadReported.load(std::memory_order_acquire)) {
        t.pacedByRig = m_pacedByRig;
        t.policy = m_threadReport.describe() + (m_pacedByRig ? ", paced by the rig's telemetry" : "");
        t.policyProblems = m_threadReport.problems;
    } else {
        t.policy = m_options.pacing == Pacing::RealTime ? "not started" : "as fast as possible (not paced)";
    }
    return s;
}

void Engine::run() noexcept
{
    const double periodS = 1.0 / m_pipeline->sampleRateHz();
    const auto periodNs = static_cast<std::int64_t>(std::llround(periodS * 1e9));
    const bool realTime = m_options.pacing == Pacing::RealTime;
    rig::Rig& drive = m_pipeline->rig();
    const bool rigClocked = drive.pacesTheLoop();
    const bool pacedByRig = realTime && rigClocked;
    if (realTime) {
        m_threadReport = rig::makeCurrentThreadRealTime(m_options.realTime);
        m_pacedByRig = pacedByRig;
        m_threadReported.store(true, std::memory_order_release);
    }
    m_lateness.reset();
    m_compute.reset();
    m_exchangeWait.reset();
    rig::DeadlinePacer pacer(periodNs, static_cast<std::int64_t>(std::llround(m_options.realTime.spinTailS * 1e9)));
    PeriodStats stats(periodS);
    Frame frame;
    Command command;
    double stepSum = 0.0;
    double stepMax = 0.0;
    std::uint64_t steps = 0;
    std::uint64_t applied = 0;
    bool faultSeen = false;
    // Whether the worker sleeps on its own deadlines: in real time unless the rig's clock paces the loop,
    // and also after a rig-clocked rig faulted (it answers at once then, so the worker would spin).
    bool ownClock = realTime && !pacedByRig;

    const Clock::time_point begin = Clock::now();
    Clock::time_point previousStart = begin;
    pacer.start();
    // In real time a full queue drops the frame (counted): the deadline comes first. When nothing waits on
    // the clock (AsFastAsPossible) the worker waits for room instead, and only a stop request while it
    // waits drops (and counts) the frame.
    const auto deliver = [&](SpscQueue<Frame>& q) {
        if (realTime) {
            q.push(frame);
            return;
        }
        while (!q.tryPush(frame)) {
            if (m_stopRequested.load(std::memory_order_relaxed)) {
                q.push(frame);
                return;
            }
            std::this_thread::yield();
        }
    };
    const auto publish = [&] {
        m_ticks.store(steps, std::memory_order_relaxed);
        m_commandsApplied.store(applied, std::memory_order_relaxed);
        m_meanPeriod.store(stats.meanPeriodS(), std::memory_order_relaxed);
        m_jitter.store(stats.jitterS(), std::memory_order_relaxed);
        m_maxDeviation.store(stats.maxDeviationS(), std::memory_order_relaxed);
        m_overruns.store(pacer.missed(), std::memory_order_relaxed);
        m_missed.store(pacer.missed(), std::memory_order_relaxed);
        m_skipped.store(pacer.skipped(), std::memory_order_relaxed);
        m_meanStep.store(steps ? stepSum / double(steps) : 0.0, std::memory_order_relaxed);
        m_maxStep.store(stepMax, std::memory_order_relaxed);
        m_wallTime.store(seconds(Clock::now() - begin), std::memory_order_relaxed);
    };

    while (!m_stopRequested.load(std::memory_order_relaxed)) {
        if (m_options.stopAtDuration && m_pipeline->finished()) {
            m_finished.store(true, std::memory_order_release);
            break;
        }
        bool late = false;
        if (ownClock) {
            const rig::DeadlinePacer::Wake wake = pacer.wait();
            if (realTime) {
                m_lateness.add(wake.latenessNs);
                late = wake.missed;
            }
        }
        const Clock::time_point start = Clock::now();
        if (steps > 0)
            stats.add(seconds(start - previousStart));
        previousStart = start;

        while (m_commands->pop(command)) {   // at the tick boundary
            m_pipeline->apply(command);
            ++applied;
        }
        m_pipeline->step(frame);
        const auto stepNs = std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - start).count();
        const std::int64_t waitNs = drive.lastWaitNs();
        if (realTime) {
            m_compute.add(stepNs - waitNs);
            m_exchangeWait.add(waitNs);
        }
        const double stepS = 1e-9 * static_cast<double>(stepNs);
        stepSum += stepS;
        stepMax = stepS > stepMax ? stepS : stepMax;
        ++steps;
        if (late)
            frame.flags |= kLateTick;

        if ((frame.flags & kRigFault) != 0 && !faultSeen) {
            faultSeen = true;
            m_firstFaultTick.store(frame.tick, std::memory_order_relaxed);
            m_rigFaulted.store(true, std::memory_order_release);
            if (!ownClock && (realTime || rigClocked)) {
                ownClock = true;
                pacer.start();       // the grid from now: the next tick follows at once, then one a period
            }
        }
        deliver(*m_ui);
        if (m_recorder && !faultSeen)   // the fault tick and after: not what the rig measured
            deliver(*m_recorder);
        if ((steps & 63u) == 0)
            publish();
        if (faultSeen && m_options.endAtFault)
            break;
    }
    // However the worker ends - duration, stop(), a fault - the rig is left safe: a serial rig gets STOP.
    drive.trip("the run ended");
    publish();
    m_running.store(false, std::memory_order_release);
}

} // namespace posicast::engine
