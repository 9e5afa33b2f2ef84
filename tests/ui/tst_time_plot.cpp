// The shared time view of the live plots (live, pause, zoom about a point, pan with clamping) and what a
// plot shows: the crosshair's readout of the sample under it, the y range covering every visible sample,
// and decimation keeping the drawing to at most four points per pixel column. Expected numbers are worked
// out by hand in the comments.
#include "ui/plots/live_plots.hpp"
#include "ui/plots/plot_timeline.hpp"
#include "ui/plots/sample_history.hpp"
#include "ui/plots/time_plot.hpp"

#include <QImage>
#include <QPainter>
#include <QTest>

using namespace posicast::ui;

class TestTimePlot : public QObject {
    Q_OBJECT
private slots:
    void liveViewFollowsTheNewestTick()
    {
        PlotTimeline t;
        t.setSampleRate(1000.0);
        t.setWindowSeconds(10.0);
        t.setNewestTick(20000);
        // Live: the last 10 s = 10 000 ticks, ending just after the newest.
        QCOMPARE(t.viewEnd(), std::uint64_t{20001});
        QCOMPARE(t.viewBegin(), std::uint64_t{10001});
        // Early in a run the view still spans a full window from tick 0, filling from the left.
        t.setNewestTick(50);
        QCOMPARE(t.viewBegin(), std::uint64_t{0});
        QCOMPARE(t.viewEnd(), std::uint64_t{10000});
    }
    void zoomKeepsTheAnchorAndPanClamps()
    {
        PlotTimeline t;
        t.setSampleRate(1000.0);
        t.setWindowSeconds(10.0);
        t.setNewestTick(20000);
        t.zoom(0.5, 15001);   // anchor at the middle of [10001, 20001): new span 5000 about it
        QVERIFY(!t.isLive());
        QCOMPARE(t.viewBegin(), std::uint64_t{12501});
        QCOMPARE(t.viewEnd(), std::uint64_t{17501});
        t.pan(-1000.0);
        QCOMPARE(t.viewBegin(), std::uint64_t{11501});
        QCOMPARE(t.viewEnd(), std::uint64_t{16501});
        // The rig keeps running: newer ticks do not move a paused view.
        t.setNewestTick(30000);
        QCOMPARE(t.viewEnd(), std::uint64_t{16501});
        t.pan(1e9);   // never past the newest frame
        QCOMPARE(t.viewEnd(), std::uint64_t{30001});
        t.pan(-1e9);  // never before tick 0
        QCOMPARE(t.viewBegin(), std::uint64_t{0});
        t.goLive();
        QCOMPARE(t.viewEnd(), std::uint64_t{30001});
        QCOMPARE(t.viewBegin(), std::uint64_t{20001});
    }
    void crosshairReadsTheSampleUnderIt()
    {
        posicast::engine::FrameLayout layout{1000.0, {{"r", "rad", "reference"}, {"y", "rad", "position"}}};
        LivePlots plots;
        plots.startRun(layout);
        for (std::uint64_t k = 0; k < 3000; ++k) {
            posicast::engine::Frame f;
            f.tick = k;
            f.channelCount = 2;
            f.values[0] = 2.0 * static_cast<double>(k);   // r = 2 k
            f.values[1] = k < 1500 ? -0.3 : 0.7;
            plots.append(f);
        }
        plots.refresh();
        plots.timeline()->setCursorTick(1234);
        TimePlot* position = plots.plots().front();
        QImage image(600, 200, QImage::Format_ARGB32_Premultiplied);
        QPainter painter(&image);
        position->paintPlot(painter, image.rect());   // the readout has the precision of the axis shown
        const QString text = position->readoutText();
        QVERIFY2(text.contains(QStringLiteral("t = 1.234 s")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("= 2468.")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("= -0.3")), qPrintable(text));
        QVERIFY2(!text.contains(QStringLiteral("= 2470")), qPrintable(text));
    }
    // Measured +-0.7 under desired +-7 spikes: the axis fits the series that count for the scale, a hidden
    // series counts for nothing, Shift+wheel fixes a range and "fit to visible data" fits again.
    void theAxisFitsTheSeriesInScale()
    {
        posicast::engine::FrameLayout layout{1000.0, {{"acc", "g", "measured"}, {"acc_desired", "g", "desired"}}};
        SampleHistory history(2000, 2);
        for (std::uint64_t k = 0; k < 2000; ++k) {
            posicast::engine::Frame f;
            f.tick = k;
            f.channelCount = 2;
            f.values[0] = k % 2 == 0 ? 0.7 : -0.7;
            f.values[1] = k == 1000 ? 7.0 : k == 1001 ? -7.0 : 0.0;
            history.append(f);
        }
        PlotTimeline timeline;
        timeline.setWindowSeconds(2.0);
        timeline.setNewestTick(1999);
        TimePlot plot(&history, &timeline);
        plot.setSeries({{"measured", 0, Qt::blue, Qt::SolidLine, true}, {"desired", 1, Qt::red, Qt::DashLine, false}});
        QImage image(600, 200, QImage::Format_ARGB32_Premultiplied);
        const auto paint = [&] {
            QPainter painter(&image);
            plot.paintPlot(painter, image.rect());
        };
        paint();
        // 0.7 plus the 5 % margin (0.07) is 0.77, snapped up to the grid: below 1, far below 7.
        QVERIFY2(plot.shownMax() >= 0.7 && plot.shownMax() < 1.0, qPrintable(QString::number(plot.shownMax())));
        plot.setSeriesInScale(1, true);
        paint();
        QVERIFY(plot.shownMax() >= 7.0 && plot.shownMin() <= -7.0);
        plot.setSeriesVisible(1, false);   // hidden: not drawn, not in the scale
        paint();
        QVERIFY(plot.shownMax() < 1.0);
        plot.setValueRange(-0.25, 0.5);
        paint();
        QVERIFY(!plot.isFittedToData());
        QCOMPARE(plot.shownMin(), -0.25);
        QCOMPARE(plot.shownMax(), 0.5);
        plot.fitToVisibleData();
        paint();
        QVERIFY(plot.isFittedToData() && plot.shownMax() >= 0.7 && plot.shownMax() < 1.0);
    }

    void rangeCoversTheDataAndDecimationBoundsThePoints()
    {
        posicast::engine::FrameLayout layout{1000.0, {{"y", "rad", "position"}}};
        LivePlots plots;
        plots.startRun(layout);
        plots.setWindowSeconds(30.0);
        for (std::uint64_t k = 0; k < 30000; ++k) {
            posicast::engine::Frame f;
            f.tick = k;
            f.channelCount = 1;
            f.values[0] = (k % 2 == 0) ? -0.3 : 0.7;   // alternates every sample: a solid band
            plots.append(f);
        }
        plots.refresh();
        TimePlot* plot = plots.plots().front();
        QImage image(800, 200, QImage::Format_ARGB32_Premultiplied);
        QPainter painter(&image);
        plot->paintPlot(painter, image.rect());
        QVERIFY(plot->shownMin() <= -0.3);
        QVERIFY(plot->shownMax() >= 0.7);
        QVERIFY(plot->shownMax() - plot->shownMin() < 2.0);   // snapped to the grid, not blown up
        QVERIFY(plot->pointsDrawn() > 0);
        QVERIFY(plot->pointsDrawn() <= 4u * 800u);           // 30 000 samples, at most 4 per column
        // The baseline draws every sample in view: the last 2 s = 2000 of them.
        plots.setWindowSeconds(2.0);
        plot->setDecimation(false);
        plot->paintPlot(painter, image.rect());
        QCOMPARE(plot->pointsDrawn(), std::size_t{2000});
    }
};

QTEST_MAIN(TestTimePlot)
#include "tst_time_plot.moc"
