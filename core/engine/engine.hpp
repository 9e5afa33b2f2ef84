#pragma once
// The real-time worker: one thread runs a Pipeline tick after tick, paced on absolute deadlines of a
// steady clock (RealTime, for the GUI) or as fast as it can (AsFastAsPossible, for the CLI and tests).
// Commands go in through a lock-free queue and are applied at tick boundaries; frames come out through
// two single-producer/single-consumer queues, one for the UI and one for the recorder.
//
// RealTime: the worker never waits on a full frame queue; it drops the frame and counts it.
// AsFastAsPossible: there is no deadline to protect, so the worker waits for its consumers instead of
// dropping (a headless run keeps every frame, and the same seed gives the same frames).
//
// Real time (docs/engine.md "Pacing"): the worker makes itself a real-time thread (rig/realtime.hpp:
// SCHED_FIFO when permitted, else the best nice value; memory locked; optional CPU and spin tail) and
// sleeps to absolute deadlines; a tick that wakes more than one period late skips the deadlines it missed
// and keeps the phase, counts them and sets kLateTick in its frame. A rig that paces the loop itself
// (rig-clocked serial) is waited for instead, until it faults (or the emergency stop trips it): a faulted
// rig answers at once, so from the fault tick on the worker sleeps on its own deadlines again and never
// spins. At the end the worker trips the rig: a serial rig gets STOP (retried until acknowledged).
//
// A fault (kRigFault: the rig faulted, the emergency stop, a trip from outside) ends what is recorded: the
// recorder queue gets the frames before the first fault tick only (nothing the rig did not measure, and a
// session's metrics cover its healthy part). The UI queue goes on getting frames (marked kRigFault) until
// the run ends, at the fault tick itself when EngineOptions::endAtFault (a headless run).
//
// Lifecycle (as Qt's Mandelbrot example's worker): start() spawns the thread, stop() asks it to finish
// the current tick and joins; the destructor stops. One thread (the owner's, e.g. the GUI thread) posts.

#include "core/engine/commands.hpp"
#include "core/engine/frame.hpp"
#include "core/engine/period_stats.hpp"
#include "core/engine/pipeline.hpp"
#include "core/engine/spsc_queue.hpp"
#include "core/rig/realtime.hpp"
#include "core/rig/timing_histogram.hpp"

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

namespace posicast::engine {

enum class Pacing { RealTime, AsFastAsPossible };

struct EngineOptions {
    Pacing pacing = Pacing::RealTime;
    std::size_t uiQueueCapacity = 8192;         // frames (8 s at 1 kHz)
    std::size_t recorderQueueCapacity = 0;      // 0: no recorder queue (recorderFrames() is null)
    std::size_t commandQueueCapacity = 64;
    bool stopAtDuration = true;                 // finish after the experiment's duration (false: until stop())
    bool endAtFault = false;                    // finish at the first fault tick (after handing it to the UI queue)
    rig::RealTimeSettings realTime;             // the worker thread's policy under Pacing::RealTime
};

// The worker's timing, per tick (RealTime pacing; empty as fast as possible).
struct TimingStatistics {
    rig::TimingSummary lateness;       // wake-up lateness: tick start - its deadline
    rig::TimingSummary compute;        // the pipeline step without the wait for the rig
    rig::TimingSummary exchangeWait;   // the wait for the rig inside exchange()
    std::uint64_t missedDeadlines = 0; // ticks that woke more than one period after their deadline
    std::uint64_t skippedTicks = 0;    // deadlines skipped by those (the phase is kept)
    std::string policy;                // what the worker got, e.g. "SCHED_FIFO 80, memory locked"
    std::string policyProblems;        // what it asked for and was refused; empty if nothing
    bool pacedByRig = false;           // the rig's clock paced the loop (no deadlines of its own)
    // The lateness histogram on kLatenessEdgesNs (the last bin open-ended), for a small plot.
    static constexpr std::array<std::int64_t, 10> kLatenessEdgesNs{0, 10'000, 20'000, 50'000, 100'000, 200'000,
                                                                   500'000, 1'000'000, 2'000'000, 5'000'000};
    std::array<std::uint64_t, 10> latenessCounts{};
};

// A snapshot of the worker's own measurements, readable from any thread.
struct EngineStatistics {
    std::uint64_t ticks = 0;           // updated every 64 ticks and at the end
    double nominalPeriodS = 0.0;
    double meanPeriodS = 0.0;          // measured between tick starts [s]
    double jitterS = 0.0;              // standard deviation of the period [s]
    double maxDeviationS = 0.0;        // largest |period - nominal| [s]
    std::uint64_t overruns = 0;        // ticks that started more than one period late (timing.missedDeadlines)
    double meanStepS = 0.0;            // compute time of one pipeline step [s]
    double maxStepS = 0.0;
    std::uint64_t uiDropped = 0;       // frames the UI queue refused
    std::uint64_t recorderDropped = 0;
    std::uint64_t commandsApplied = 0;
    std::uint64_t commandsRefused = 0; // post() found the command queue full
    double wallTimeS = 0.0;            // since start()
    bool running = false;
    bool finished = false;             // reached the experiment's duration
    bool rigFaulted = false;
    std::uint64_t firstFaultTick = 0;  // the first tick with kRigFault (valid when rigFaulted); the recorder
                                       // queue got the ticks before it only
    TimingStatistics timing;
};

class Engine {
public:
    Engine(std::unique_ptr<Pipeline> pipeline, const EngineOptions& options);
    ~Engine();
    Engine(const Engine&) = delete;
    Engine& operator=(const Engine&) = delete;

    const FrameLayout& layout() const { return m_pipeline->layout(); }
    const Pipeline& pipeline() const { return *m_pipeline; }   // read its configuration; do not step it
    const EngineOptions& options() const { return m_options; }

    void start();                  // no-op if running
    void stop();                   // finishes the current tick, joins; no-op if not running
    void waitUntilFinished();      // blocks until the worker ends by itself (stopAtDuration) or is stopped
    bool isRunning() const noexcept { return m_running.load(std::memory_order_acquire); }
    // Back to tick 0 (Pipeline::reset: same seed, emergency stop cleared). Only while stopped; returns
    // false (and does nothing) while the worker runs.
    bool resetPipeline();

    // From the owner thread only. false if the command queue is full (the command is not applied).
    bool post(const Command& command);

    SpscQueue<Frame>& uiFrames() { return *m_ui; }
    SpscQueue<Frame>* recorderFrames() { return m_recorder.get(); }

    EngineStatistics statistics() const;

private:
    void run() noexcept;

    std::unique_ptr<Pipeline> m_pipeline;
    EngineOptions m_options;
    std::unique_ptr<SpscQueue<Frame>> m_ui;
    std::unique_ptr<SpscQueue<Frame>> m_recorder;
    std::unique_ptr<SpscQueue<Command>> m_commands;
    std::thread m_thread;
    std::atomic<bool> m_running{false};
    std::atomic<bool> m_stopRequested{false};
    std::atomic<bool> m_finished{false};
    std::atomic<std::uint64_t> m_commandsRefused{0};

    // Published by the worker (relaxed atomics: each value is consistent, the set is nearly so).
    std::atomic<std::uint64_t> m_ticks{0};
    std::atomic<double> m_meanPeriod{0.0}, m_jitter{0.0}, m_maxDeviation{0.0};
    std::atomic<std::uint64_t> m_overruns{0}, m_commandsApplied{0};
    std::atomic<double> m_meanStep{0.0}, m_maxStep{0.0}, m_wallTime{0.0};
    std::atomic<bool> m_rigFaulted{false};
    std::atomic<std::uint64_t> m_firstFaultTick{0};
    rig::TimingHistogram m_lateness, m_compute, m_exchangeWait;
    std::atomic<std::uint64_t> m_missed{0}, m_skipped{0};
    rig::ThreadReport m_threadReport;               // written by the worker before m_threadReported
    std::atomic<bool> m_threadReported{false};
    bool m_pacedByRig = false;
};

} // namespace posicast::engine
