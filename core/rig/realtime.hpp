#pragma once
// Real-time threads and deadline pacing, shared by the engine's worker, the serial rig's I/O thread,
// posicast-rigd's loop and `posicast-cli latency` (docs/engine.md "Pacing").
//
// makeCurrentThreadRealTime(): SCHED_FIFO at the requested priority when RLIMIT_RTPRIO or CAP_SYS_NICE
// allows it, otherwise SCHED_OTHER at the best nice value allowed; memory locked (mlockall) and the
// stack prefaulted when permitted; optionally pinned to one CPU; the CPUs' wake-up latency held at 0 us
// (the kernel's PM QoS request, /dev/cpu_dma_latency, as cyclictest holds it) for as long as the thread
// lives, when permitted. It says what it got (ThreadReport).
//
// DeadlinePacer: absolute deadlines t0 + k h on CLOCK_MONOTONIC, slept with clock_nanosleep(TIMER_ABSTIME)
// in an EINTR loop, optionally the last part spun. The missed-deadline policy is "skip and keep the
// phase": a wake-up more than one period after its deadline is a missed deadline; the deadlines that
// passed meanwhile are skipped (counted), the tick runs at once, and the next one is back on the grid.

#include "core/control/parameter_range.hpp"

#include <cstdint>
#include <string>

namespace posicast::rig {

struct RealTimeSettings {
    bool fifo = true;              // ask for SCHED_FIFO (false: SCHED_OTHER, the best nice value)
    int priority = 80;             // SCHED_FIFO priority, 1 ... 99
    int cpu = -1;                  // pin the thread to this CPU; -1: any
    double spinTailS = 0.0;        // busy-wait this long before each deadline instead of sleeping [s]; 0: off
    bool lockMemory = true;        // mlockall and prefault the stack, when permitted
    bool holdCpuLatency = true;    // ask the kernel for 0 us CPU wake-up latency while the thread runs, when permitted

    static constexpr control::Range kPriority{1.0, 99.0, ""};
    static constexpr control::Range kCpu{-1.0, 1023.0, ""};         // -1: any; whether it exists: validate() below
    static constexpr control::Range kSpinTailS{0.0, 0.1, "s"};
    // The ranges above (keys as experiment files spell them: "priority", "cpu", "spinTailS").
    control::Status validate() const;
};

// What a thread actually got.
struct ThreadReport {
    bool fifo = false;             // SCHED_FIFO is active
    int priority = 0;              // its SCHED_FIFO priority
    int nice = 0;                  // the nice value under SCHED_OTHER
    bool memoryLocked = false;
    bool cpuLatencyHeld = false;   // the 0 us wake-up latency request is held (released when the thread ends)
    int cpu = -1;                  // pinned to this CPU, -1: not pinned
    double spinTailS = 0.0;
    std::string problems;          // what was asked for and refused, for people; empty if nothing

    // "SCHED_FIFO 80" or "SCHED_OTHER nice -20", then ", memory locked", ", wake-up latency held at 0 us",
    // ", CPU 1", ", spin 50 us".
    std::string describe() const;
};

// Validates settings for this machine (std::invalid_argument naming the bad value: settings.validate()'s
// ranges, then a CPU the machine does not have).
void validate(const RealTimeSettings& settings);

// Applies settings to the calling thread. Design time (may allocate); never throws for a refused policy,
// it falls back and says so. The wake-up latency request is the thread's: it ends with the thread (or with
// the thread's next call).
ThreadReport makeCurrentThreadRealTime(const RealTimeSettings& settings);

// The settings of a thread that serves a real-time thread (the serial I/O thread for the worker): the same
// policy one priority above (at most 99), not pinned, no spin tail.
RealTimeSettings servingSettings(const RealTimeSettings& worker);

std::int64_t monotonicNowNs() noexcept;

// Sleeps until the absolute CLOCK_MONOTONIC time deadlineNs (clock_nanosleep, TIMER_ABSTIME, EINTR loop),
// spinning the last spinTailNs of it.
void sleepUntilNs(std::int64_t deadlineNs, std::int64_t spinTailNs = 0) noexcept;

class DeadlinePacer {
public:
    // periodNs > 0; spinTailNs >= 0 (clamped to the period).
    DeadlinePacer(std::int64_t periodNs, std::int64_t spinTailNs = 0) noexcept;

    // The grid starts now: the first wait() returns at once with the deadline now.
    void start() noexcept;

    struct Wake {
        std::int64_t deadlineNs = 0;   // the deadline this tick was due at
        std::int64_t startNs = 0;      // when wait() returned
        std::int64_t latenessNs = 0;   // startNs - deadlineNs, >= 0
        std::uint64_t skipped = 0;     // deadlines skipped before this tick (0 unless missed)
        bool missed = false;           // woke more than one period after the deadline
    };
    // Sleeps until the next deadline on the grid. Never allocates, locks or throws.
    Wake wait() noexcept;

    std::int64_t periodNs() const noexcept { return m_period; }
    std::uint64_t missed() const noexcept { return m_missed; }
    std::uint64_t skipped() const noexcept { return m_skipped; }

private:
    std::int64_t m_period;
    std::int64_t m_spinTail;
    std::int64_t m_next = 0;           // the next deadline [ns]
    std::uint64_t m_missed = 0;
    std::uint64_t m_skipped = 0;
};

} // namespace posicast::rig
