// The replay and comparison windows on recorded step tests (tests/ui/sessions_fixture.hpp): the plots show
// the recorded samples of the window ending at the playhead, events are marked, playing advances and
// stops at the end, the zero-phase filter removes the noise without delaying the signal and is drawn over
// the raw trace, and the comparison's metrics match the closed forms of the simulated mode. On a recorded
// pendulum run: the payload is plotted, every axis has its unit, the export writes valid CSV and MAT files,
// the summary says what ran, and Compare measures the payload and names the sessions; a sweep (an excitation)
// has no step rows in Compare, only its acceleration (POSICAST_SCREENSHOT_DIR=FOLDER saves that window).
#include "core/storage/session_reader.hpp"
#include "tests/storage/library_tools.hpp"
#include "tests/storage/mat_reader.hpp"
#include "ui/plots/plot_timeline.hpp"
#include "ui/plots/time_plot.hpp"
#include "tests/ui/sessions_fixture.hpp"
#include "ui/sessions/compare_window.hpp"
#include "ui/sessions/filter_controls.hpp"
#include "ui/sessions/replay_window.hpp"
#include "ui/sessions/session_browser.hpp"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QImage>
#include <QPainter>
#include <QSlider>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace posicast;
using namespace posicast::ui;
namespace fx = posicast::ui::testing;

class TestSessionsReplay : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_db;
    std::int64_t m_unshaped = 0, m_shaped = 0, m_pendulumOff = 0, m_pendulumZvd = 0, m_pendulumSweep = 0;

private slots:
    void initTestCase()
    {
        m_db = m_dir.filePath(QStringLiteral("lib.posicast"));
        m_unshaped = fx::recordStep(m_db.toStdString(), "unshaped step", false);
        m_shaped = fx::recordStep(m_db.toStdString(), "ZV step", true);
        m_pendulumOff = fx::recordPendulum(m_db.toStdString(), 6.0, false);
        m_pendulumZvd = fx::recordPendulum(m_db.toStdString(), 6.0, true);
        m_pendulumSweep = fx::recordPendulum(m_db.toStdString(), 6.0, false, "builtin:pendulum-sweep");
    }

    void chartsShowTheWindowEndingAtThePlayhead()
    {
        ReplayWindow w(m_db, m_unshaped);
        QVERIFY2(w.isValid(), qPrintable(w.errorText()));
        QCOMPARE(w.durationS(), 6.0);
        w.setWindowS(2.0);
        w.seek(3.0);
        QCOMPARE(w.playheadS(), 3.0);
        // The view ends just after the playhead's tick: ticks 1001..3000.
        const QList<QPointF> y = w.shownPoints(QStringLiteral("y"));
        QCOMPARE(y.size(), 2000);
        QCOMPARE(y.front().x(), 1.001);
        QCOMPARE(y.back().x(), 3.0);
        for (const QPointF& p : y) {
            const auto tick = static_cast<std::uint64_t>(std::lround(p.x() * fx::kRateHz));
            QCOMPARE(p.y(), fx::sampleAt(tick, false).y);
        }
        QCOMPARE(w.eventMarkersShown(), 1); // the note at 2.5 s
        w.seek(0.4);
        QCOMPARE(w.eventMarkersShown(), 2); // the reference program and the shaper toggle at 0 s
        w.setWindowS(0.0);                  // whole session: every sample loaded, at most 4 points a column drawn
        QCOMPARE(w.shownPoints(QStringLiteral("acc")).size(), 6000);
        QImage image(800, 200, QImage::Format_ARGB32_Premultiplied);
        QPainter painter(&image);
        w.plotOf(QStringLiteral("acc"))->paintPlot(painter, image.rect());
        QVERIFY(w.plotOf(QStringLiteral("acc"))->pointsDrawn() <= 4 * 800);
        w.seek(100.0);
        QCOMPARE(w.playheadS(), 6.0);
    }

    void playAdvancesAndStopsAtTheEnd()
    {
        ReplayWindow w(m_db, m_unshaped);
        w.seek(1.0);
        w.setSpeed(2.0);
        QElapsedTimer clock;
        clock.start();
        w.setPlaying(true);
        QVERIFY(w.isPlaying());
        QTest::qWait(500);
        w.setPlaying(false);
        // The playhead moves by speed x the time that passed until the last timer tick before the pause (on
        // a busy machine that tick may come late, so only the upper bound is tight).
        const double elapsedS = static_cast<double>(clock.elapsed()) / 1000.0;
        QVERIFY2(w.playheadS() <= 1.0 + 2.0 * elapsedS + 1e-9 && w.playheadS() > 1.0,
                 qPrintable(QStringLiteral("%1 after %2 s").arg(w.playheadS()).arg(elapsedS)));
        w.seek(5.9);
        w.setPlaying(true);
        QTRY_VERIFY_WITH_TIMEOUT(!w.isPlaying(), 3000);
        QCOMPARE(w.playheadS(), 6.0);
    }

    void filterRemovesNoiseWithoutDelay()
    {
        ReplayWindow w(m_db, m_unshaped);
        w.setWindowS(2.0);
        w.seek(3.0);
        const auto errorToClean = [&] {
            double sum = 0;
            const QList<QPointF> acc = w.shownPoints(QStringLiteral("acc"), w.filterControls()->isOn());
            for (const QPointF& p : acc) {
                const auto tick = static_cast<std::uint64_t>(std::lround(p.x() * fx::kRateHz));
                sum += std::pow(p.y() - fx::sampleAt(tick, false).accCleanG, 2);
            }
            return std::sqrt(sum / acc.size());
        };
        const double raw = errorToClean();
        // Uniform noise of amplitude a has RMS a / sqrt 3.
        QVERIFY2(std::abs(raw - fx::kNoiseG / std::sqrt(3.0)) < 0.1 * fx::kNoiseG, qPrintable(QString::number(raw)));
        w.filterControls()->setFilter(true, 5, 50.0);
        const double filtered = errorToClean();
        // The raw trace stays under the filtered one, and is still the raw one.
        QCOMPARE(w.shownPoints(QStringLiteral("acc")).size(), w.shownPoints(QStringLiteral("acc"), true).size());
        QStringList names;
        for (const PlotSeries& series : w.plotOf(QStringLiteral("acc"))->series())
            names << series.name;
        QVERIFY2(names.filter(QStringLiteral("(raw)")).size() == 1 && names.filter(QStringLiteral("(filtered)")).size() == 1,
                 qPrintable(names.join(QStringLiteral(", "))));
        // 50 Hz keeps the 2 Hz mode and passes ~10 % of the white noise's band (its power ~ 0.1): a phase lag
        // of even one sample at 2 Hz would leave ~0.0035 g of error, more than the noise.
        QVERIFY2(filtered < 0.45 * raw, qPrintable(QStringLiteral("%1 vs %2").arg(filtered).arg(raw)));
    }

    void comparisonMetricsMatchTheMode()
    {
        CompareWindow w(m_db, m_unshaped, m_shaped);
        QVERIFY2(w.isValid(), qPrintable(w.errorText()));
        // Unshaped: the overshoot of a second-order step, 100 exp(-zeta pi / sqrt(1 - zeta^2)) = 85.4 %.
        const double overshoot = 100.0 * std::exp(-fx::kZeta * std::numbers::pi / std::sqrt(1 - fx::kZeta * fx::kZeta));
        QVERIFY(w.metricsA().firstStep() && w.metricsB().firstStep());
        const auto& a = *w.metricsA().firstStep();
        const auto& b = *w.metricsB().firstStep();
        QVERIFY2(std::abs(100.0 * a.overshoot - overshoot) < 0.05, qPrintable(QString::number(100.0 * a.overshoot)));
        // ZV on the exact mode: y reaches 1 at t = T and stays there; no overshoot, only the noise remains.
        QVERIFY2(100.0 * b.overshoot < 0.01, qPrintable(QString::number(100.0 * b.overshoot)));
        QVERIFY(w.metricsB().residualAcceleration <= fx::kNoiseG + 1e-12);
        QVERIFY(w.metricsA().residualAcceleration > 50 * fx::kNoiseG);
        QVERIFY(b.residualRms < 1e-9);   // y is exactly 1 after the ZV's second impulse
        QVERIFY(a.residualRms > 0.05);
        QTableWidget* table = w.metricsTable();
        QCOMPARE(table->rowCount(), 5);
        QCOMPARE(table->item(0, 0)->text(), QString::number(100.0 * a.overshoot, 'f', 1));
        QCOMPARE(table->verticalHeaderItem(1)->text(), QStringLiteral("Settling time (3 % band) [s]"));
        QCOMPARE(table->item(1, 0)->text(), QStringLiteral("not settled")); // 4 / (zeta wn) = 6.4 s > the record
        QVERIFY(table->item(4, 2)->text().toDouble() < 0.5); // RMS ratio B / A
    }

    void comparisonOfASweepSaysItHasNoSteps()
    {
        CompareWindow w(m_db, m_pendulumSweep, m_pendulumOff);
        QVERIFY2(w.isValid(), qPrintable(w.errorText()));
        QVERIFY(w.metricsA().steps.empty());
        QCOMPARE(w.metricsA().stepsNotMeasured, std::string("sweep"));
        QVERIFY(w.metricsB().firstStep());   // the square wave's steps are measured as before
        QTableWidget* table = w.metricsTable();
        for (int row = 0; row < 3; ++row) {
            QCOMPARE(table->item(row, 0)->text(), QStringLiteral("no steps: sine sweep (excitation)"));
            QCOMPARE(table->item(row, 2)->text(), QStringLiteral("–"));
        }
        QCOMPARE(table->item(0, 1)->text(), QString::number(100.0 * w.metricsB().firstStep()->overshoot, 'f', 1));
        // The RMS acceleration of the sweep is kept: the recorded acc, summed here.
        const storage::SessionReader sweep(m_db.toStdString(), m_pendulumSweep);
        const std::vector<double> acc =
            sweep.samples(sweep.signalIndex(engine::channel::kAcceleration), sweep.firstTick(), sweep.endTick()).values;
        double squares = 0.0;
        for (double a : acc)
            squares += a * a;
        QCOMPARE(table->item(4, 0)->text(), QString::number(std::sqrt(squares / static_cast<double>(acc.size())), 'f', 4));
        QVERIFY2(w.stepsNote().contains(QStringLiteral("has no steps: its reference is a sine sweep, an excitation"))
                     && w.stepsNote().contains(QStringLiteral("Open in Calibrate")) && w.stepsNote().contains(w.legendA()),
                 qPrintable(w.stepsNote()));
        QVERIFY(!w.stepsNote().contains(w.legendB()));

        CompareWindow stepwise(m_db, m_pendulumOff, m_pendulumZvd);
        QVERIFY(stepwise.stepsNote().isEmpty());

        // POSICAST_SCREENSHOT_DIR=FOLDER: the window as drawn, to look at.
        if (const QString folder = qEnvironmentVariable("POSICAST_SCREENSHOT_DIR"); !folder.isEmpty()) {
            w.show();
            QTest::qWait(300);
            QVERIFY(w.grab().save(QDir(folder).filePath(QStringLiteral("compare-sweep.png"))));
        }
    }

    void aClickOnTheSliderJumpsThere()
    {
        ReplayWindow w(m_db, m_unshaped);
        w.resize(1280, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.seek(0.5);
        QSlider* slider = w.slider();
        // At three quarters of the groove: 4.5 s of 6 s, to within the handle's width.
        QTest::mouseClick(slider, Qt::LeftButton, {}, QPoint(slider->width() * 3 / 4, slider->height() / 2));
        const double handleS = 6.0 * 40.0 / slider->width();
        QVERIFY2(std::abs(w.playheadS() - 4.5) < handleS, qPrintable(QString::number(w.playheadS())));
    }

    void thePendulumReplaysEveryChannelWithUnits()
    {
        ReplayWindow w(m_db, m_pendulumZvd);
        QVERIFY2(w.isValid(), qPrintable(w.errorText()));
        w.setWindowS(5.0);
        w.seek(6.0);
        // The payload on the position plot, with the slider, in metres.
        TimePlot* position = w.plotOf(QStringLiteral("out"));
        QVERIFY(position && position == w.plotOf(QStringLiteral("y")));
        QVERIFY(position->isVisibleTo(&w));
        bool payload = false;
        for (const PlotSeries& s : position->series())
            payload = payload || (s.name == QStringLiteral("payload position") && s.visible && s.channel >= 0);
        QVERIFY(payload);
        QCOMPARE(position->property("mixedUnits").toBool(), false);
        QVERIFY(!w.shownPoints(QStringLiteral("out")).isEmpty());
        // After the step at 1 s the payload moves towards 0.3 m.
        QVERIFY(w.shownPoints(QStringLiteral("out")).back().y() > 0.1);
        // Every recorded channel has a plot, and every plot an axis unit.
        for (const char* channel : {"r", "r_shaped", "u", "y", "acc", "acc_desired", "A", "B", "wn", "zeta", "T", "K1",
                                    "theta1", "theta2"})
            QVERIFY2(w.plotOf(QString::fromLatin1(channel)), channel);
        // No trace twice: the applied force is u, one series (the simulation's force channel is not recorded).
        QVERIFY(!w.plotOf(QStringLiteral("force")));
        QStringList drawn;
        for (TimePlot* p : w.plots())
            for (const PlotSeries& s : p->series())
                drawn << s.name;
        QCOMPARE(drawn.removeDuplicates(), 0);
        QCOMPARE(w.plotOf(QStringLiteral("u"))->series().size(), std::size_t(1));
        for (TimePlot* p : w.plots())
            QVERIFY2(!p->accessibleName().isEmpty() && p->property("mixedUnits").isValid(), qPrintable(p->accessibleName()));
        QImage image(800, 200, QImage::Format_ARGB32_Premultiplied);
        for (TimePlot* p : w.plots()) {
            QPainter painter(&image);
            p->paintPlot(painter, image.rect());
        }
        QCOMPARE(w.plotOf(QStringLiteral("acc"))->property("mixedUnits").toBool(), false);
        // The desired acceleration does not set the acceleration axis.
        for (const PlotSeries& s : w.plotOf(QStringLiteral("acc"))->series())
            QCOMPARE(s.inScale, s.name != QStringLiteral("desired acceleration"));
        // Hidden channels can be shown.
        TimePlot* angles = w.plotOf(QStringLiteral("theta1"));
        QVERIFY(!angles->isVisibleTo(&w));
        w.setChannelShown(QStringLiteral("theta1"), true);
        QVERIFY(angles->isVisibleTo(&w));
    }

    void eventsAreStoredByKeyAndShownInWords()
    {
        // The pendulum session's start events: stored with stable keys (the same in every language) ...
        posicast::storage::SessionReader reader(m_db.toStdString(), m_pendulumZvd);
        QStringList kinds;
        for (const posicast::storage::Event& e : reader.events())
            kinds << QString::fromStdString(e.kind);
        QVERIFY(kinds.contains(QStringLiteral("reference_program")) && kinds.contains(QStringLiteral("method_changed"))
                && kinds.contains(QStringLiteral("shaper_toggled")));
        // ... and shown in words, on the event list and beside the markers on every plot.
        const auto text = [](const char* kind, const char* payload) {
            return describeEvent({0, kind, payload});
        };
        QCOMPARE(text("reference_program", R"({"program":"square_wave"})"), QStringLiteral("program: square wave"));
        QCOMPARE(text("reference_program", R"({"program":"square"})"), QStringLiteral("program: square wave"));
        QCOMPARE(text("reference_program", R"({"program":"set_points","fromSession":7})"),
                 QStringLiteral("program: set points from session 7"));
        QCOMPARE(text("method_changed", R"({"method":"zvd"})"), QStringLiteral("method: ZVD"));
        QCOMPARE(text("method_changed", R"({"method":"zv"})"), QStringLiteral("method: ZV / delayed input"));
        QCOMPARE(text("parameter_changed", R"({"name":"adaptive_start_s","value":2})"),
                 QStringLiteral("adaptation from t = 2 s"));
        QCOMPARE(text("shaper_toggled", R"({"on":true})"), QStringLiteral("shaper on"));
        QCOMPARE(text("excitation", R"({"excitation":"sweep","fromHz":0.2,"toHz":5,"durationS":30,"amplitude":0.05})"),
                 QStringLiteral("excitation: sine sweep, 0.2 to 5 Hz, 30 s, amplitude 0.05"));
        QCOMPARE(text("some_future_kind", R"({"x":1})"), QStringLiteral(R"(some future kind ({"x":1}))"));
        ReplayWindow w(m_db, m_pendulumZvd);
        QVERIFY2(w.isValid(), qPrintable(w.errorText()));
        for (TimePlot* p : w.plots()) {
            QStringList labels;
            for (const PlotMarker& m : p->markers()) {
                QVERIFY2(!m.label.isEmpty() && !m.label.contains(QLatin1Char('_')), qPrintable(m.label));
                labels << m.label;
            }
            QVERIFY2(labels.contains(QStringLiteral("program: square wave")) && labels.contains(QStringLiteral("method: ZVD")),
                     qPrintable(labels.join(QStringLiteral(" | "))));
        }
    }

    void theSummarySaysWhatRan()
    {
        ReplayWindow w(m_db, m_pendulumZvd);
        const QString text = w.summaryHtml();
        // builtin:pendulum-square-zvd: ZVD on the three model modes, square wave of 0.3 m, period 40 s, from 1 s.
        QVERIFY2(text.contains(QStringLiteral("ZVD on 3 modes")), qPrintable(text));
        // The first closed-loop mode, 3.2203 rad/s, zeta 0.1238 (tests/rig/data/make_pendulum_reference.py).
        QVERIFY2(text.contains(QStringLiteral("3.22 rad/s (ζ 0.124)")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("square wave 0 + 0.3, period 40 s, from 1 s")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("G(s) = (1956 s + 3161) / (s<sup>2</sup> + 46.63 s + 509.3)")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("until stopped")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("wake-up lateness")), qPrintable(text));
        QVERIFY2(!text.contains(QStringLiteral("86400")), qPrintable(text));
    }

    void exportWritesCsvAndMat()
    {
        ReplayWindow w(m_db, m_pendulumZvd);
        QTemporaryDir dir;
        const QString csv = dir.filePath(QStringLiteral("run.csv"));
        QCOMPARE(w.exportTo(csv), QString());
        QFile csvFile(csv);
        QVERIFY(csvFile.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = csvFile.readAll().split('\n');
        QVERIFY2(lines.front().startsWith("tick,t [s],r [m],"), lines.front().constData());
        QVERIFY(lines.front().contains(",out [m],"));
        // One row per recorded frame: 6 s at 1 kHz, a header, and the last line's newline.
        QCOMPARE(lines.size(), 6000 + 2);
        const QString mat = dir.filePath(QStringLiteral("run.mat"));
        QCOMPARE(w.exportTo(mat), QString());
        QFile matFile(mat);
        QVERIFY(matFile.open(QIODevice::ReadOnly));
        const auto vars = posicast::storage::testing::parseMat(matFile.readAll());
        QVERIFY2(!vars.empty(), "not a well-formed level-5 MAT-file");
        QCOMPARE(vars.at("out").rows, 6000u);
        QCOMPARE(vars.at("t").values.at(1000), 1.0);
        // A file that cannot be written is an error naming it; nothing is left behind.
        const QString bad = dir.filePath(QStringLiteral("no/such/dir/run.csv"));
        QVERIFY2(w.exportTo(bad).contains(QStringLiteral("no/such/dir")), qPrintable(w.exportTo(bad)));
    }

    void comparisonNamesTheSessionsAndMeasuresThePayload()
    {
        CompareWindow w(m_db, m_pendulumOff, m_pendulumZvd);
        QVERIFY2(w.isValid(), qPrintable(w.errorText()));
        QCOMPARE(w.measuredChannel(), QStringLiteral("out"));
        QVERIFY2(w.legendA().startsWith(QStringLiteral("A: pendulum builtin:pendulum-square-zvd (#%1, ").arg(m_pendulumOff)),
                 qPrintable(w.legendA()));
        QVERIFY(w.legendB().contains(QStringLiteral("#%1").arg(m_pendulumZvd)));
        QCOMPARE(w.metricsTable()->horizontalHeaderItem(0)->text(), w.legendA());
        QStringList legends;
        for (const PlotSeries& s : w.plots().front()->series())
            legends << s.name;
        QVERIFY(legends.contains(w.legendA()) && legends.contains(w.legendB()));
        QString title;
        for (const QLabel* label : w.findChildren<QLabel*>())
            if (label->text().startsWith(QStringLiteral("The first step")))
                title = label->text();
        QVERIFY2(title.contains(QStringLiteral("payload position")) && title.contains(QStringLiteral("±3 %")), qPrintable(title));
        // The 0.3 m step on the payload: unshaped it overshoots, the ZVD shaper on the three modes leaves
        // less than a fifth of it (seed 001 Fig. 10).
        QVERIFY(w.metricsA().firstStep() && w.metricsB().firstStep());
        const double unshaped = w.metricsA().firstStep()->overshoot;
        const double shaped = w.metricsB().firstStep()->overshoot;
        QVERIFY2(unshaped > 0.05 && shaped < 0.2 * unshaped, qPrintable(QStringLiteral("%1 %2").arg(unshaped).arg(shaped)));
        // Measuring the slider instead changes the numbers.
        w.setMeasuredChannel(QStringLiteral("y"));
        QCOMPARE(w.measuredChannel(), QStringLiteral("y"));
        QVERIFY(w.metricsA().firstStep()->overshoot != unshaped);
    }

    void unreadableFilesShowTheReason()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("x.posicast"));
        ReplayWindow missing(m_db, 999);
        QVERIFY(!missing.isValid());
        QVERIFY(missing.errorText().contains(QStringLiteral("999")));
        CompareWindow none(path, 1, 2);
        QVERIFY(!none.isValid());
    }

    void aDamagedChunkIsShownWithItsTimeRange()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("damaged.posicast"));
        QVERIFY(QFile::copy(m_db, path));
        // One flipped bit in the last chunk of "y" of the unshaped session.
        posicast::storage::testing::sqlOnFile(
            path, qPrintable(QStringLiteral(
                      "UPDATE chunk_samples SET samples = (CASE WHEN substr(samples, 1, 1) = x'00' THEN x'01' ELSE x'00' END) "
                      "|| substr(samples, 2) WHERE rowid = (SELECT d.rowid FROM chunk_samples d JOIN signal s ON s.id = d.signal "
                      "WHERE s.session = %1 AND s.name = 'y' ORDER BY d.t0 DESC LIMIT 1)").arg(m_unshaped)));
        ReplayWindow w(path, m_unshaped);
        QVERIFY2(w.isValid(), qPrintable(w.errorText()));
        w.setWindowS(2.0);
        w.seek(6.0); // the window reads the samples of the last chunk
        QString status;
        for (const QLabel* label : w.findChildren<QLabel*>())
            if (label->text().contains(QStringLiteral("damaged")))
                status = label->text();
        QVERIFY2(status.contains(QStringLiteral("signal 'y', ticks ")), qPrintable(status));
        QVERIFY2(status.contains(QStringLiteral(" s): checksum mismatch")), qPrintable(status));
        QVERIFY(!w.shownPoints(QStringLiteral("acc")).isEmpty()); // the other signals are drawn
    }

    // Not a check: with POSICAST_SCREENSHOT_SECONDS=N (under a real display), shows each window for N s
    // after printing "SHOW <name>", for docs/img/ (see docs/storage.md); POSICAST_SCREENSHOT_DB adds a
    // replay of session 1 of that library.
    void showForScreenshots()
    {
        const int seconds = qEnvironmentVariableIntValue("POSICAST_SCREENSHOT_SECONDS");
        if (seconds <= 0)
            QSKIP("POSICAST_SCREENSHOT_SECONDS is not set");
        const auto show = [&](QWidget& w, const char* name) {
            w.setGeometry(0, 0, 1280, 800);
            w.show();
            QTest::qWait(300);
            std::printf("SHOW %s\n", name);
            std::fflush(stdout);
            QTest::qWait(seconds * 1000);
            w.hide();
        };
        ReplayWindow pendulum(m_db, m_pendulumZvd);
        pendulum.setWindowS(0.0);
        pendulum.seek(6.0);
        pendulum.filterControls()->setFilter(true, 5, 50.0);
        show(pendulum, "replay_pendulum");
        CompareWindow comparePendulum(m_db, m_pendulumOff, m_pendulumZvd);
        show(comparePendulum, "compare_pendulum");
        ReplayWindow replay(m_db, m_unshaped);
        replay.setWindowS(5.0);
        replay.seek(5.0);
        show(replay, "replay");
        replay.filterControls()->setFilter(true, 5, 50.0);
        show(replay, "replay_filtered");
        CompareWindow compare(m_db, m_unshaped, m_shaped);
        show(compare, "compare");
        CompareWindow compareSweep(m_db, m_pendulumSweep, m_pendulumOff);
        show(compareSweep, "compare_sweep");
        SessionBrowser browser(m_db);
        browser.selectSessions({m_shaped});
        show(browser, "browser");
        // POSICAST_SCREENSHOT_DB: also session 1 of that library (e.g. from posicast-cli run --record).
        const QString recorded = qEnvironmentVariable("POSICAST_SCREENSHOT_DB");
        if (!recorded.isEmpty()) {
            ReplayWindow run(recorded, 1);
            run.setWindowS(0.0);
            run.seek(run.durationS());
            run.filterControls()->setFilter(true, 5, 50.0);
            show(run, "replay_recorded_run");
        }
    }
};

QTEST_MAIN(TestSessionsReplay)
#include "tst_sessions_replay.moc"
