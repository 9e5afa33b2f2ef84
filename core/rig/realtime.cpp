#include "core/rig/realtime.hpp"
#include "core/control/number_text.hpp"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#ifdef __linux__
#include <pthread.h>
#include <fcntl.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>
#endif

namespace posicast::rig {

std::string ThreadReport::describe() const
{
    std::string s = fifo ? "SCHED_FIFO " + control::numberText(priority) : "SCHED_OTHER nice " + control::numberText(nice);
    if (memoryLocked)
        s += ", memory locked";
    if (cpuLatencyHeld)
        s += ", wake-up latency held at 0 us";
    if (cpu >= 0)
        s += ", CPU " + control::numberText(cpu);
    if (spinTailS > 0.0)
        s += ", spin " + control::numberText(static_cast<long>(std::lround(spinTailS * 1e6))) + " us";
    return s;
}

control::Status RealTimeSettings::validate() const
{
    using control::checkRange;
    return control::firstFailure({checkRange("priority", priority, kPriority), checkRange("cpu", cpu, kCpu),
                                  checkRange("spinTailS", spinTailS, kSpinTailS)});
}

void validate(const RealTimeSettings& s)
{
    s.validate().orThrow();
#ifdef __linux__
    const long cpus = ::sysconf(_SC_NPROCESSORS_CONF);
    if (s.cpu >= cpus)
        throw std::invalid_argument(control::message("cpu: CPU ", s.cpu, " does not exist (this machine has 0 ... ", cpus - 1,
                                                     ", or -1 for any)"));
#endif
}

namespace {

void append(std::string& to, const std::string& what)
{
    if (!to.empty())
        to += "; ";
    to += what;
}

#ifdef __linux__
// Touches a stack region so that its pages are resident (and locked, under mlockall) before the loop.
[[gnu::noinline]] void prefaultStack()
{
    constexpr std::size_t kBytes = 256 * 1024;
    volatile unsigned char stack[kBytes];
    for (std::size_t i = 0; i < kBytes; i += 4096)
        stack[i] = 0;
    [[maybe_unused]] const unsigned char last = stack[kBytes - 1];
}

bool lockMemory(std::string& problems)
{
    // With a finite RLIMIT_MEMLOCK, MCL_FUTURE would make later allocations fail once the limit is reached.
    rlimit limit{};
    if (::geteuid() != 0 && ::getrlimit(RLIMIT_MEMLOCK, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
        append(problems, "memory not locked: RLIMIT_MEMLOCK is " + control::numberText(limit.rlim_cur / 1024) + " KiB, not unlimited");
        return false;
    }
    // MCL_ONFAULT (Linux 4.4): lock pages as they are touched rather than every mapped byte at once.
    if (::mlockall(MCL_CURRENT | MCL_FUTURE | MCL_ONFAULT) == 0)
        return true;
    if (::mlockall(MCL_CURRENT | MCL_FUTURE) == 0)
        return true;
    append(problems, std::string("memory not locked: ") + std::strerror(errno));
    return false;
}

// The kernel's PM QoS request for CPU wake-up latency: a value written to /dev/cpu_dma_latency holds while
// the file stays open. Without it an idle CPU may enter a deep C-state (or a guest's halt-poll may give up)
// and the worker's wake-up comes tens of microseconds late. One request per real-time thread, closed when
// the thread ends, so it lasts exactly as long as the run.
class CpuLatencyRequest {
public:
    CpuLatencyRequest() = default;
    CpuLatencyRequest(const CpuLatencyRequest&) = delete;
    CpuLatencyRequest& operator=(const CpuLatencyRequest&) = delete;
    ~CpuLatencyRequest() { release(); }

    bool hold(std::string& problems)
    {
        release();
        const int fd = ::open("/dev/cpu_dma_latency", O_WRONLY | O_CLOEXEC);
        const std::int32_t zeroUs = 0;
        if (fd >= 0 && ::write(fd, &zeroUs, sizeof zeroUs) == static_cast<ssize_t>(sizeof zeroUs)) {
            m_fd = fd;
            return true;
        }
        const int e = errno;
        if (fd >= 0)
            ::close(fd);
        append(problems, std::string("wake-up latency not held at 0 us (/dev/cpu_dma_latency: ") + std::strerror(e)
                             + "; it is root's: give a group write access to it with a udev rule, see docs/engine.md)");
        return false;
    }

    void release() noexcept
    {
        if (m_fd >= 0)
            ::close(m_fd);
        m_fd = -1;
    }

private:
    int m_fd = -1;
};

thread_local CpuLatencyRequest t_cpuLatency;

// The lowest nice value this thread may set: RLIMIT_NICE allows 20 - rlim_cur, CAP_SYS_NICE allows -20.
int bestNice()
{
    const pid_t tid = static_cast<pid_t>(::syscall(SYS_gettid));
    for (int n = -20; n < 0; ++n)
        if (::setpriority(PRIO_PROCESS, static_cast<id_t>(tid), n) == 0)
            return n;
    errno = 0;
    const int current = ::getpriority(PRIO_PROCESS, static_cast<id_t>(tid));
    return errno == 0 ? current : 0;
}
#endif

} // namespace

ThreadReport makeCurrentThreadRealTime(const RealTimeSettings& s)
{
    ThreadReport r;
    r.spinTailS = s.spinTailS;
#ifdef __linux__
    ::prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);   // wake at the deadline, not up to 50 us after it
    if (s.lockMemory) {
        r.memoryLocked = lockMemory(r.problems);
        prefaultStack();
    }
    if (s.holdCpuLatency)
        r.cpuLatencyHeld = t_cpuLatency.hold(r.problems);
    else
        t_cpuLatency.release();
    if (s.cpu >= 0) {
        cpu_set_t set;
        CPU_ZERO(&set);
        CPU_SET(static_cast<unsigned>(s.cpu), &set);
        const int e = ::pthread_setaffinity_np(::pthread_self(), sizeof set, &set);
        if (e == 0)
            r.cpu = s.cpu;
        else
            append(r.problems, "not pinned to CPU " + control::numberText(s.cpu) + ": " + std::strerror(e));
    }
    if (s.fifo) {
        sched_param p{};
        p.sched_priority = s.priority;
        const int e = ::pthread_setschedparam(::pthread_self(), SCHED_FIFO, &p);
        if (e == 0) {
            r.fifo = true;
            r.priority = s.priority;
            return r;
        }
        append(r.problems, std::string("SCHED_FIFO refused (") + std::strerror(e)
                               + "; allow it with RLIMIT_RTPRIO, e.g. @realtime - rtprio 99 in limits.conf, or CAP_SYS_NICE)");
    } else {
        sched_param p{};
        ::pthread_setschedparam(::pthread_self(), SCHED_OTHER, &p);
    }
    r.nice = bestNice();
#else
    append(r.problems, "real-time scheduling is only implemented on Linux");
#endif
    return r;
}

RealTimeSettings servingSettings(const RealTimeSettings& worker)
{
    RealTimeSettings s = worker;
    s.priority = worker.priority < 99 ? worker.priority + 1 : 99;
    s.cpu = -1;
    s.spinTailS = 0.0;
    return s;
}

std::int64_t monotonicNowNs() noexcept
{
#ifdef __linux__
    timespec t{};
    ::clock_gettime(CLOCK_MONOTONIC, &t);
    return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
#else
    return 0;
#endif
}

void sleepUntilNs(std::int64_t deadlineNs, std::int64_t spinTailNs) noexcept
{
#ifdef __linux__
    const std::int64_t sleepTo = deadlineNs - spinTailNs;
    timespec t{};
    t.tv_sec = static_cast<time_t>(sleepTo / 1'000'000'000);
    t.tv_nsec = static_cast<long>(sleepTo % 1'000'000'000);
    while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, nullptr) == EINTR) {
    }
    if (spinTailNs > 0)
        while (monotonicNowNs() < deadlineNs) {
        }
#else
    (void)deadlineNs;
    (void)spinTailNs;
#endif
}

DeadlinePacer::DeadlinePacer(std::int64_t periodNs, std::int64_t spinTailNs) noexcept
    : m_period(periodNs > 0 ? periodNs : 1), m_spinTail(spinTailNs < 0 ? 0 : (spinTailNs > m_period ? m_period : spinTailNs))
{
}

void DeadlinePacer::start() noexcept
{
    m_next = monotonicNowNs();
    m_missed = m_skipped = 0;
}

DeadlinePacer::Wake DeadlinePacer::wait() noexcept
{
    Wake w;
    w.deadlineNs = m_next;
    if (monotonicNowNs() < m_next)
        sleepUntilNs(m_next, m_spinTail);
    w.startNs = monotonicNowNs();
    w.latenessNs = w.startNs > m_next ? w.startNs - m_next : 0;
    // Skip and keep the phase: the deadlines that passed while this tick was due are not made up for.
    const auto passed = static_cast<std::uint64_t>(w.latenessNs / m_period);
    if (passed > 0) {
        w.missed = true;
        w.skipped = passed;
        ++m_missed;
        m_skipped += passed;
    }
    m_next += static_cast<std::int64_t>(passed + 1) * m_period;
    return w;
}

} // namespace posicast::rig
