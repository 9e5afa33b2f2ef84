// The frame queue out of the real-time worker: order kept, full queue drops and counts, two threads.
#include "core/engine/spsc_queue.hpp"
#include "core/engine/period_stats.hpp"

#include <QTest>

#include <thread>

using namespace posicast::engine;

class TestSpscQueue : public QObject {
    Q_OBJECT
private slots:
    void keepsOrderAndCountsDrops()
    {
        SpscQueue<int> q(3);
        QVERIFY(q.push(1));
        QVERIFY(q.push(2));
        QVERIFY(q.push(3));
        QVERIFY(!q.push(4)); // full: dropped, not blocked
        QCOMPARE(q.dropped(), std::uint64_t{1});
        QCOMPARE(q.sizeApprox(), std::size_t{3});
        int v = 0;
        QVERIFY(q.pop(v));
        QCOMPARE(v, 1);
        QVERIFY(q.push(5));
        for (int expected : {2, 3, 5}) {
            QVERIFY(q.pop(v));
            QCOMPARE(v, expected);
        }
        QVERIFY(!q.pop(v));
        // A producer that may wait tries without dropping: nothing more is counted.
        SpscQueue<int> w(1);
        QVERIFY(w.tryPush(1));
        QVERIFY(!w.tryPush(2));
        QCOMPARE(w.dropped(), std::uint64_t{0});
    }
    void twoThreadsSeeEveryItemInOrder()
    {
        constexpr int n = 200000;
        SpscQueue<int> q(64);
        std::thread producer([&] {
            for (int i = 0; i < n; ++i)
                while (!q.push(i)) {
                    std::this_thread::yield();
                }
        });
        int expected = 0;
        int v = 0;
        while (expected < n) {
            if (q.pop(v)) {
                QCOMPARE(v, expected);
                ++expected;
            }
        }
        producer.join();
        QCOMPARE(expected, n);
    }
    void periodStatisticsByHand()
    {
        PeriodStats s(0.002);            // 500 Hz
        for (double p : {0.002, 0.0021, 0.0019, 0.005})
            s.add(p);
        // mean = 0.011 / 4 = 0.00275; sample std: deviations -0.00075, -0.00065, -0.00085, 0.00225
        QVERIFY(std::abs(s.meanPeriodS() - 0.00275) < 1e-15);
        const double var = (0.00075 * 0.00075 + 0.00065 * 0.00065 + 0.00085 * 0.00085 + 0.00225 * 0.00225) / 3.0;
        QVERIFY(std::abs(s.jitterS() - std::sqrt(var)) < 1e-12);
        QCOMPARE(s.overruns(), std::uint64_t{1}); // only 5 ms exceeds twice the period
        QVERIFY(std::abs(s.maxDeviationS() - 0.003) < 1e-15);
    }
};

QTEST_APPLESS_MAIN(TestSpscQueue)
#include "tst_spsc_queue.moc"
