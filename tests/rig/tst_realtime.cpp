// The timing histogram and the deadline pacer of rig/realtime.hpp. Histogram: the bins against their
// definition (values below 32 ns exact, then 32 bins per power of two), nearest-rank percentiles of data
// whose exact percentiles are known in closed form, within the bins' 1/32 resolution. Pacer: a tick that
// wakes late by more than a period skips the deadlines it missed and the next one is back on the grid.
// Wake-up latency: the PM QoS request is held (the kernel's effective value reads 0) exactly while the
// thread that asked for it lives, or refused with a message naming the file.
#include "core/rig/realtime.hpp"
#include "core/rig/stall.hpp"
#include "core/rig/timing_histogram.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTest>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <thread>

namespace {

// How many of this process's file descriptors are open on /dev/cpu_dma_latency.
int latencyRequestsHeld()
{
    int n = 0;
    const QDir fds(QStringLiteral("/proc/self/fd"));
    for (const QString& fd : fds.entryList(QDir::System | QDir::NoDotAndDotDot))
        if (QFileInfo(fds.filePath(fd)).symLinkTarget() == QLatin1String("/dev/cpu_dma_latency"))
            ++n;
    return n;
}

// The kernel's effective request [us]: the smallest any process holds.
std::int32_t effectiveLatencyUs()
{
    QFile f(QStringLiteral("/dev/cpu_dma_latency"));
    std::int32_t us = -1;
    if (f.open(QIODevice::ReadOnly))
        f.read(reinterpret_cast<char*>(&us), sizeof us);
    return us;
}

} // namespace

using posicast::rig::DeadlinePacer;
using posicast::rig::TimingHistogram;

class TestRealTime : public QObject {
    Q_OBJECT
private slots:
    void binsFollowTheirDefinition()
    {
        for (std::int64_t v = 0; v < 32; ++v) {
            QCOMPARE(TimingHistogram::binOf(v), int(v));
            QCOMPARE(TimingHistogram::upperEdgeOf(int(v)), v);
        }
        QCOMPARE(TimingHistogram::binOf(-5), 0);
        // [64, 128) is split into 32 bins of width 2: 64 and 65 share one, 126 and 127 the last.
        QCOMPARE(TimingHistogram::binOf(64), TimingHistogram::binOf(65));
        QVERIFY(TimingHistogram::binOf(66) == TimingHistogram::binOf(64) + 1);
        QCOMPARE(TimingHistogram::upperEdgeOf(TimingHistogram::binOf(64)), std::int64_t{65});
        QCOMPARE(TimingHistogram::upperEdgeOf(TimingHistogram::binOf(127)), std::int64_t{127});
        QCOMPARE(TimingHistogram::binOf(128), TimingHistogram::binOf(127) + 1);
        // Every value lies in its bin: previous upper edge < v <= upper edge; widths at most v/32.
        for (std::int64_t v : {33LL, 100LL, 999LL, 1000LL, 123456LL, 1'000'000LL, 987'654'321LL, 1LL << 39}) {
            const int b = TimingHistogram::binOf(v);
            QVERIFY(TimingHistogram::upperEdgeOf(b - 1) < v && v <= TimingHistogram::upperEdgeOf(b));
            QVERIFY(TimingHistogram::upperEdgeOf(b) - TimingHistogram::upperEdgeOf(b - 1) <= v / 32 + 1);
        }
        QCOMPARE(TimingHistogram::binOf(std::int64_t{1} << 50), TimingHistogram::kBins - 1);
    }

    void percentilesOfKnownData()
    {
        // 1, 2, ..., 10000 us: the nearest-rank q-quantile is ceil(q n) us: p50 5000, p99 9900, p99.9 9990.
        TimingHistogram h;
        for (int k = 1; k <= 10000; ++k)
            h.add(std::int64_t{k} * 1000);
        const auto within = [](double got, double exact) { return got >= exact && got <= exact * (1.0 + 1.0 / 32.0); };
        const posicast::rig::TimingSummary s = h.summary();
        QCOMPARE(s.count, std::uint64_t{10000});
        QVERIFY2(within(s.p50S, 5000e-6), qPrintable(QString::number(s.p50S)));
        QVERIFY2(within(s.p99S, 9900e-6), qPrintable(QString::number(s.p99S)));
        QVERIFY2(within(s.p999S, 9990e-6), qPrintable(QString::number(s.p999S)));
        QCOMPARE(s.maxS, 10000e-6);                                   // exact
        QVERIFY(std::abs(s.meanS - 5000.5e-6) < 1e-12);               // (n + 1) / 2 us, exact sum
        // The histogram's coarse counts: [0, 1 ms) holds 999 values, [1, 2) ms 1000, [5 ms, inf) 5001.
        const std::array<std::int64_t, 4> edges{0, 1'000'000, 2'000'000, 5'000'000};
        const auto counts = h.counts(edges);
        QCOMPARE(counts[0] + counts[1] + counts[2] + counts[3], std::uint64_t{10000});
        // A bin straddling an edge counts below it: within one bin's width (<= 1/32) of the exact counts.
        QVERIFY(std::abs(double(counts[0]) - 999.0) <= 1000.0 / 32.0 + 1.0);
        QVERIFY(std::abs(double(counts[3]) - 5001.0) <= 5000.0 / 32.0 + 1.0);
        h.reset();
        QCOMPARE(h.summary().count, std::uint64_t{0});
        QCOMPARE(h.quantileNs(0.5), std::int64_t{0});
    }

    void aLateTickSkipsTheMissedDeadlinesAndKeepsThePhase()
    {
        const std::int64_t period = 2'000'000;   // 2 ms
        DeadlinePacer pacer(period);
        pacer.start();
        const DeadlinePacer::Wake first = pacer.wait();
        QVERIFY(!first.missed);
        const std::int64_t origin = first.deadlineNs;
        // Stall 7 ms: the next deadline (origin + 2 ms) is 5 ms or more in the past when wait() is called.
        std::this_thread::sleep_for(std::chrono::milliseconds(7));
        const DeadlinePacer::Wake late = pacer.wait();
        QVERIFY(late.missed);
        QCOMPARE(late.deadlineNs, origin + period);
        QVERIFY(late.latenessNs >= 5'000'000);
        QCOMPARE(late.skipped, std::uint64_t(late.latenessNs / period));   // the deadlines that passed meanwhile
        const DeadlinePacer::Wake next = pacer.wait();
        // Back on the grid origin + k period, right after the skipped ones.
        QCOMPARE(next.deadlineNs, origin + std::int64_t(late.skipped + 2) * period);
        QVERIFY(pacer.missed() >= 1 && pacer.skipped() >= late.skipped);
    }

    void settingsAreValidated()
    {
        posicast::rig::RealTimeSettings s;
        posicast::rig::validate(s);
        s.priority = 0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, posicast::rig::validate(s));
        s.priority = 80;
        s.cpu = 100000;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, posicast::rig::validate(s));
        s.cpu = -1;
        s.spinTailS = -1e-6;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, posicast::rig::validate(s));
        QCOMPARE(posicast::rig::servingSettings(posicast::rig::RealTimeSettings{}).priority, 81);
    }

    void theWakeUpLatencyRequestLastsAsLongAsTheThread()
    {
        if (!QFileInfo::exists(QStringLiteral("/dev/cpu_dma_latency")))
            QSKIP("this kernel has no /dev/cpu_dma_latency");
        const int before = latencyRequestsHeld();
        posicast::rig::RealTimeSettings s;
        s.fifo = false;
        s.lockMemory = false;
        posicast::rig::ThreadReport report;
        int whileHeld = -1;
        std::int32_t effectiveWhileHeld = -1;
        std::thread([&] {
            report = posicast::rig::makeCurrentThreadRealTime(s);
            whileHeld = latencyRequestsHeld();
            effectiveWhileHeld = effectiveLatencyUs();
        }).join();
        if (!report.cpuLatencyHeld) {
            // Not root and no udev rule: refused, said, and the thread went on.
            QVERIFY2(report.problems.find("/dev/cpu_dma_latency") != std::string::npos, report.problems.c_str());
            QCOMPARE(whileHeld, before);
        } else {
            QCOMPARE(whileHeld, before + 1);
            QCOMPARE(effectiveWhileHeld, 0);
            QVERIFY(report.describe().find("wake-up latency held at 0 us") != std::string::npos);
        }
        QCOMPARE(latencyRequestsHeld(), before);   // released with the thread

        s.holdCpuLatency = false;
        std::thread([&] {
            report = posicast::rig::makeCurrentThreadRealTime(s);
            whileHeld = latencyRequestsHeld();
        }).join();
        QVERIFY(!report.cpuLatencyHeld);
        QCOMPARE(whileHeld, before);
        QVERIFY(report.problems.find("/dev/cpu_dma_latency") == std::string::npos);
    }

    // A watcher's own stall moves the last-heard times on by it, never past now; a short gap does not.
    void aWatchersOwnStallIsNotThePeersSilence()
    {
        using std::chrono::milliseconds;
        const std::chrono::steady_clock::time_point t0{};
        std::chrono::steady_clock::time_point look = t0, recent = t0 + milliseconds(150), old = t0 - milliseconds(1000);
        posicast::rig::excuseOwnStall(t0 + milliseconds(200), look, {&recent, &old});   // a 200 ms stall
        QVERIFY(look == t0 + milliseconds(200));
        QVERIFY(recent == t0 + milliseconds(200));   // 150 + 200 ms, held at now
        QVERIFY(old == t0 - milliseconds(800));      // -1000 + 200 ms
        posicast::rig::excuseOwnStall(t0 + milliseconds(230), look, {&recent, &old});   // 30 ms: no stall
        QVERIFY(look == t0 + milliseconds(230));
        QVERIFY(recent == t0 + milliseconds(200));
        QVERIFY(old == t0 - milliseconds(800));
    }
};

QTEST_GUILESS_MAIN(TestRealTime)
#include "tst_realtime.moc"
