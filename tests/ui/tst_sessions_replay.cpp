// The replay and comparison windows on recorded step tests (tests/ui/sessions_fixture.hpp): the charts show
// the recorded samples of the window ending at the playhead, events are marked, playing advances and
// stops at the end, the zero-phase filter removes the noise without delaying the signal, and the
// comparison's metrics match the closed forms of the simulated mode.
#include "tests/storage/library_tools.hpp"
#include "tests/ui/sessions_fixture.hpp"
#include "ui/sessions/compare_window.hpp"
#include "ui/sessions/filter_controls.hpp"
#include "ui/sessions/replay_window.hpp"
#include "ui/sessions/session_browser.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QLineSeries>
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
    std::int64_t m_unshaped = 0, m_shaped = 0;

private slots:
    void initTestCase()
    {
        m_db = m_dir.filePath(QStringLiteral("lib.posicast"));
        m_unshaped = fx::recordStep(m_db.toStdString(), "unshaped step", false);
        m_shaped = fx::recordStep(m_db.toStdString(), "ZV step", true);
    }

    void chartsShowTheWindowEndingAtThePlayhead()
    {
        ReplayWindow w(m_db, m_unshaped);
        QVERIFY2(w.isValid(), qPrintable(w.errorText()));
        QCOMPARE(w.durationS(), 6.0);
        w.setWindowS(2.0);
        w.seek(3.0);
        QCOMPARE(w.playheadS(), 3.0);
        const QList<QPointF> y = w.series(QStringLiteral("y"))->points();
        QCOMPARE(y.size(), 2001); // ticks 1000..3000: few enough to draw every sample
        QCOMPARE(y.front().x(), 1.0);
        QCOMPARE(y.back().x(), 3.0);
        for (const QPointF& p : y) {
            const auto tick = static_cast<std::uint64_t>(std::lround(p.x() * fx::kRateHz));
            QCOMPARE(p.y(), fx::sampleAt(tick, false).y);
        }
        QCOMPARE(w.eventMarkersShown(), 1); // the note at 2.5 s
        w.seek(0.4);
        QCOMPARE(w.eventMarkersShown(), 2); // the reference program and the shaper toggle at 0 s
        w.setWindowS(0.0);                  // whole session
        QVERIFY(w.series(QStringLiteral("acc"))->points().size() <= 2 * 1200);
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
            const QList<QPointF> acc = w.series(QStringLiteral("acc"))->points();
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
        QVERIFY(!w.series(QStringLiteral("acc"))->points().isEmpty()); // the other signals are drawn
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
        ReplayWindow replay(m_db, m_unshaped);
        replay.setWindowS(5.0);
        replay.seek(5.0);
        show(replay, "replay");
        replay.filterControls()->setFilter(true, 5, 50.0);
        show(replay, "replay_filtered");
        CompareWindow compare(m_db, m_unshaped, m_shaped);
        show(compare, "compare");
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
