// The Run statistics dock shows the worker's timing as it is given (percentiles in µs, missed deadlines
// and skipped ticks, the policy and what was refused), draws the lateness histogram from its counts, and
// hands back the real-time settings chosen in it.
#include "ui/docks/stats_dock.hpp"

#include <QComboBox>
#include <QSpinBox>
#include <QTest>

using namespace posicast;

class TestStatsDock : public QObject {
    Q_OBJECT
private slots:
    void showsTheTimingAsGiven()
    {
        ui::StatsDock dock;
        engine::EngineStatistics s;
        s.nominalPeriodS = 1e-3;
        s.meanPeriodS = 1e-3;
        s.overruns = 3;
        s.timing.policy = "SCHED_FIFO 80, memory locked";
        s.timing.lateness = {1000, 40e-6, 500e-6, 2e-3, 6.5e-3, 60e-6};
        s.timing.compute = {1000, 2e-6, 9e-6, 9e-6, 70e-6, 3e-6};
        s.timing.exchangeWait = {1000, 300e-6, 900e-6, 1e-3, 1.2e-3, 350e-6};
        s.timing.skippedTicks = 7;
        s.timing.latenessCounts = {0, 5, 800, 150, 30, 10, 2, 1, 1, 1};
        dock.showStatistics(s);
        const QString text = dock.text();
        QVERIFY2(text.contains(QStringLiteral("Pacing: SCHED_FIFO 80, memory locked")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("Lateness: p50 40 µs, p99 500 µs, p99.9 2000 µs, max 6500 µs")), qPrintable(text));
        QVERIFY(text.contains(QStringLiteral("Missed deadlines: 3 (7 ticks skipped)")));
        QVERIFY(text.contains(QStringLiteral("Compute: p50 2 µs, p99 9 µs, max 70 µs")));
        QVERIFY(text.contains(QStringLiteral("Rig wait: p50 300 µs, p99 900 µs, max 1200 µs")));
        auto* histogram = dock.findChild<ui::LatenessHistogram*>(QStringLiteral("latenessHistogram"));
        QVERIFY(histogram);
        QCOMPARE(histogram->counts(), s.timing.latenessCounts);

        s.timing.policy = "SCHED_OTHER nice -20";
        s.timing.policyProblems = "SCHED_FIFO refused";
        dock.showStatistics(s);
        QVERIFY(dock.text().contains(QStringLiteral("Pacing: SCHED_OTHER nice -20 (SCHED_FIFO refused)")));
        dock.clear();
        QVERIFY(dock.text().contains(QStringLiteral("Lateness: –")));
        QCOMPARE(histogram->counts(), ui::LatenessHistogram::Counts{});
    }

    void handsBackTheRealTimeSettings()
    {
        ui::StatsDock dock;
        const rig::RealTimeSettings defaults;
        QCOMPARE(dock.realTimeSettings().fifo, defaults.fifo);
        QCOMPARE(dock.realTimeSettings().priority, defaults.priority);
        QCOMPARE(dock.realTimeSettings().cpu, -1);
        QCOMPARE(dock.realTimeSettings().spinTailS, 0.0);
        dock.findChild<QComboBox*>(QStringLiteral("realTimePolicy"))->setCurrentIndex(1);
        dock.findChild<QSpinBox*>(QStringLiteral("realTimePriority"))->setValue(42);
        dock.findChild<QSpinBox*>(QStringLiteral("realTimeSpinTail"))->setValue(50);
        const rig::RealTimeSettings s = dock.realTimeSettings();
        QVERIFY(!s.fifo);
        QCOMPARE(s.priority, 42);
        QCOMPARE(s.spinTailS, 50e-6);
        rig::validate(s);
    }
};

QTEST_MAIN(TestStatsDock)
#include "tst_stats_dock.moc"
