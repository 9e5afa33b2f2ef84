// Min/max decimation against a brute-force computation, and the ring buffer it reads from.
// The brute force assigns samples to columns by scanning, for every column, the tick interval it covers
// (p * span <= (t - begin) * width < (p + 1) * span), an O(samples x columns) formulation independent of
// the one-pass division in the code under test.
#include "ui/plots/decimation.hpp"
#include "ui/plots/sample_history.hpp"

#include <QTest>

#include <cmath>
#include <limits>
#include <random>

using namespace posicast::ui;

namespace {

struct Expected {
    std::uint32_t count = 0;
    double first = 0, last = 0, min = 0, max = 0;
};

std::vector<Expected> bruteForce(const std::vector<std::uint64_t>& ticks, const std::vector<double>& values,
                                 TickWindow w, std::size_t width)
{
    std::vector<Expected> out(width);
    const std::uint64_t span = w.end - w.begin;
    for (std::size_t p = 0; p < width; ++p) {
        std::vector<double> in;
        for (std::size_t i = 0; i < ticks.size(); ++i) {
            if (ticks[i] < w.begin || ticks[i] >= w.end || !std::isfinite(values[i]))
                continue;
            const std::uint64_t scaled = (ticks[i] - w.begin) * width;
            if (scaled >= p * span && scaled < (p + 1) * span)
                in.push_back(values[i]);
        }
        if (in.empty())
            continue;
        out[p] = {static_cast<std::uint32_t>(in.size()), in.front(), in.back(),
                  *std::min_element(in.begin(), in.end()), *std::max_element(in.begin(), in.end())};
    }
    return out;
}

void compare(const std::vector<PixelColumn>& got, const std::vector<Expected>& want)
{
    QCOMPARE(got.size(), want.size());
    for (std::size_t p = 0; p < got.size(); ++p) {
        QCOMPARE(got[p].count, want[p].count);
        if (want[p].count == 0)
            continue;
        QCOMPARE(got[p].first, want[p].first);
        QCOMPARE(got[p].last, want[p].last);
        QCOMPARE(got[p].min, want[p].min);
        QCOMPARE(got[p].max, want[p].max);
    }
}

} // namespace

class TestDecimation : public QObject {
    Q_OBJECT
private slots:
    void matchesBruteForceOnRandomSignals()
    {
        std::mt19937 rng(7);
        std::normal_distribution<double> noise(0.0, 1.0);
        std::uniform_int_distribution<int> gap(1, 3);   // dropped frames leave gaps in the ticks
        for (int trial = 0; trial < 20; ++trial) {
            std::vector<std::uint64_t> ticks;
            std::vector<double> values;
            std::uint64_t t = 100 + static_cast<std::uint64_t>(trial);
            for (int i = 0; i < 3000; ++i) {
                ticks.push_back(t);
                values.push_back(i % 97 == 0 ? std::numeric_limits<double>::quiet_NaN()
                                             : std::sin(0.01 * i) + 0.2 * noise(rng));
                t += static_cast<std::uint64_t>(gap(rng));
            }
            const TickWindow window{ticks[500] + 3, ticks[2900]};
            for (std::size_t width : {1u, 7u, 333u, 1000u, 5000u}) {
                compare(decimateMinMax(ticks, values, window, width), bruteForce(ticks, values, window, width));
            }
        }
    }
    void everySampleInsideTheWindowIsCountedOnce()
    {
        std::vector<std::uint64_t> ticks(30000);
        std::vector<double> values(30000);
        for (std::size_t i = 0; i < ticks.size(); ++i) {
            ticks[i] = i;
            values[i] = static_cast<double>(i % 11);
        }
        // A 30 s window at 1 kHz on a 1280-pixel plot: 23.4 samples per column.
        const auto cols = decimateMinMax(ticks, values, {0, 30000}, 1280);
        std::uint64_t total = 0;
        for (const PixelColumn& c : cols) {
            total += c.count;
            QVERIFY(c.count == 23 || c.count == 24);
            QCOMPARE(c.min, 0.0);    // 11-periodic sawtooth: every column of >= 11 samples spans 0..10
            QCOMPARE(c.max, 10.0);
        }
        QCOMPARE(total, std::uint64_t{30000});
    }
    void peaksSurviveDecimation()
    {
        // One sample spike in 60 000: a brute-force drawing shows it, so must the decimated one.
        std::vector<std::uint64_t> ticks(60000);
        std::vector<double> values(60000, 0.0);
        for (std::size_t i = 0; i < ticks.size(); ++i)
            ticks[i] = i;
        values[41234] = 5.0;
        const auto cols = decimateMinMax(ticks, values, {0, 60000}, 800);
        const std::size_t column = 41234 * 800 / 60000;
        QCOMPARE(cols[column].max, 5.0);
        for (std::size_t p = 0; p < cols.size(); ++p)
            if (p != column)
                QCOMPARE(cols[p].max, 0.0);
    }
    void emptyInputsGiveEmptyColumns()
    {
        const auto cols = decimateMinMax({}, {}, {0, 10}, 4);
        QCOMPARE(cols.size(), std::size_t{4});
        for (const PixelColumn& c : cols)
            QCOMPARE(c.count, 0u);
    }
    void historyWrapsAndKeepsOrder()
    {
        SampleHistory h(5, 2);
        QVERIFY(h.empty());
        for (std::uint64_t t = 0; t < 8; ++t) {
            posicast::engine::Frame f;
            f.tick = t;
            f.channelCount = 2;
            f.values[0] = static_cast<double>(t);
            f.values[1] = -static_cast<double>(t);
            h.append(f);
        }
        QCOMPARE(h.size(), std::size_t{5});
        QCOMPARE(h.firstTick(), std::uint64_t{3});
        QCOMPARE(h.lastTick(), std::uint64_t{7});
        const auto ticks = h.ticks();
        const auto v = h.channel(1);
        QCOMPARE(ticks.older.size() + ticks.newer.size(), std::size_t{5});
        for (std::size_t i = 0; i < 5; ++i) {
            QCOMPARE(ticks[i], std::uint64_t{3 + i});
            QCOMPARE(v[i], -static_cast<double>(3 + i));
        }
        QCOMPARE(h.nearestIndex(0), 0L);
        QCOMPARE(h.nearestIndex(5), 2L);
        QCOMPARE(h.nearestIndex(100), 4L);
        // Stored ticks 3..7 at positions 0..4, wrapped across the two runs.
        QCOMPARE(h.firstIndexFrom(0), std::size_t{0});
        QCOMPARE(h.firstIndexFrom(6), std::size_t{3});
        QCOMPARE(h.firstIndexFrom(8), std::size_t{5});
        // Decimating the two runs one after the other equals decimating the unwrapped data.
        std::vector<std::uint64_t> flatTicks;
        std::vector<double> flatValues;
        for (std::size_t i = 0; i < 5; ++i) {
            flatTicks.push_back(ticks[i]);
            flatValues.push_back(v[i]);
        }
        std::vector<PixelColumn> cols(3);
        accumulateMinMax(ticks.older, v.older, {3, 8}, cols);
        accumulateMinMax(ticks.newer, v.newer, {3, 8}, cols);
        const auto want = bruteForce(flatTicks, flatValues, {3, 8}, 3);
        compare(cols, want);
    }
    void historyRejectsBadSizes()
    {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SampleHistory(0, 3));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SampleHistory(10, 33));
    }
};

QTEST_MAIN(TestDecimation)
#include "tst_decimation.moc"
