#pragma once
// A fixed, allocation-free histogram of durations [ns] with percentiles, for the real-time loops' timing
// (wake-up lateness, compute time, exchange wait). Log-linear bins as in HdrHistogram: values below 32 ns
// are exact, above that each power of two is split into 32 bins, so a percentile is within 1/32 (3.1 %)
// of the true value, from 0 to 2^40 ns (18 min). The maximum is kept exactly.
//
// One writer (the loop's thread: add() is a few integer operations and relaxed stores, never allocates,
// locks or throws); any thread may read (summary(), counts()): each bin is consistent, the set nearly so.

#include <array>
#include <atomic>
#include <bit>
#include <cstdint>

namespace posicast::rig {

// Percentiles of one histogram, in seconds.
struct TimingSummary {
    std::uint64_t count = 0;
    double p50S = 0.0;
    double p99S = 0.0;
    double p999S = 0.0;   // p99.9
    double maxS = 0.0;
    double meanS = 0.0;
};

class TimingHistogram {
public:
    static constexpr int kSubBits = 5;                          // 32 bins per power of two
    static constexpr int kSub = 1 << kSubBits;
    static constexpr int kTopBit = 40;                          // values up to 2^40 ns
    static constexpr int kBins = kSub * (kTopBit - kSubBits + 2);

    // The bin of a value [ns]; negative values count as 0, values beyond the range in the last bin.
    static constexpr int binOf(std::int64_t ns) noexcept
    {
        if (ns < kSub)
            return ns < 0 ? 0 : static_cast<int>(ns);
        const auto v = static_cast<std::uint64_t>(ns);
        const int msb = 63 - std::countl_zero(v);
        if (msb > kTopBit)
            return kBins - 1;
        const int shift = msb - kSubBits;
        return kSub * (shift + 1) + static_cast<int>((v >> shift) - kSub);
    }
    // The largest value [ns] that falls into bin (its upper edge).
    static constexpr std::int64_t upperEdgeOf(int bin) noexcept
    {
        if (bin < kSub)
            return bin;
        const int shift = bin / kSub - 1;
        const std::int64_t mantissa = kSub + bin % kSub;
        return ((mantissa + 1) << shift) - 1;
    }

    void add(std::int64_t ns) noexcept
    {
        if (ns < 0)
            ns = 0;
        bump(m_bins[static_cast<std::size_t>(binOf(ns))], 1);
        bump(m_count, 1);
        bump(m_sumNs, static_cast<std::uint64_t>(ns));
        if (static_cast<std::uint64_t>(ns) > m_maxNs.load(std::memory_order_relaxed))
            m_maxNs.store(static_cast<std::uint64_t>(ns), std::memory_order_relaxed);
    }

    void reset() noexcept
    {
        for (auto& b : m_bins)
            b.store(0, std::memory_order_relaxed);
        m_count.store(0, std::memory_order_relaxed);
        m_sumNs.store(0, std::memory_order_relaxed);
        m_maxNs.store(0, std::memory_order_relaxed);
    }

    std::uint64_t count() const noexcept { return m_count.load(std::memory_order_relaxed); }
    std::int64_t maxNs() const noexcept { return static_cast<std::int64_t>(m_maxNs.load(std::memory_order_relaxed)); }

    // The nearest-rank q-quantile (0 < q <= 1) [ns]: the upper edge of the bin holding the ceil(q n)-th
    // smallest value, never more than the maximum; 0 when empty.
    std::int64_t quantileNs(double q) const noexcept
    {
        const std::uint64_t n = count();
        if (n == 0)
            return 0;
        double rankD = q * static_cast<double>(n);
        auto rank = static_cast<std::uint64_t>(rankD);
        if (static_cast<double>(rank) < rankD)
            ++rank;
        if (rank < 1)
            rank = 1;
        std::uint64_t seen = 0;
        for (int b = 0; b < kBins; ++b) {
            seen += m_bins[static_cast<std::size_t>(b)].load(std::memory_order_relaxed);
            if (seen >= rank) {
                const std::int64_t edge = upperEdgeOf(b);
                return edge < maxNs() ? edge : maxNs();
            }
        }
        return maxNs();
    }

    TimingSummary summary() const noexcept
    {
        TimingSummary s;
        s.count = count();
        s.p50S = 1e-9 * static_cast<double>(quantileNs(0.50));
        s.p99S = 1e-9 * static_cast<double>(quantileNs(0.99));
        s.p999S = 1e-9 * static_cast<double>(quantileNs(0.999));
        s.maxS = 1e-9 * static_cast<double>(maxNs());
        s.meanS = s.count ? 1e-9 * static_cast<double>(m_sumNs.load(std::memory_order_relaxed)) / static_cast<double>(s.count) : 0.0;
        return s;
    }

    // How many values lie in [edgesNs[i], edgesNs[i+1]) for each i, the last bin open-ended; edges
    // ascending, counted by the bins that start in each interval (a bin straddling an edge goes below it).
    template <std::size_t N>
    std::array<std::uint64_t, N> counts(const std::array<std::int64_t, N>& edgesNs) const noexcept
    {
        std::array<std::uint64_t, N> out{};
        std::size_t k = 0;
        for (int b = 0; b < kBins; ++b) {
            const std::int64_t lower = b == 0 ? 0 : upperEdgeOf(b - 1) + 1;
            while (k + 1 < N && lower >= edgesNs[k + 1])
                ++k;
            out[k] += m_bins[static_cast<std::size_t>(b)].load(std::memory_order_relaxed);
        }
        return out;
    }

private:
    // Single writer: a load and a store, no read-modify-write on the bus.
    static void bump(std::atomic<std::uint64_t>& a, std::uint64_t by) noexcept
    {
        a.store(a.load(std::memory_order_relaxed) + by, std::memory_order_relaxed);
    }

    std::array<std::atomic<std::uint64_t>, kBins> m_bins{};
    std::atomic<std::uint64_t> m_count{0};
    std::atomic<std::uint64_t> m_sumNs{0};
    std::atomic<std::uint64_t> m_maxNs{0};
};

} // namespace posicast::rig
