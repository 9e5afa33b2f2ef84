// The main window as a user meets it: menus, docks, and a live run on the simulated rigs - frames reach
// the plots and the readouts, the shaper toggles, the method switches, the emergency stop reaches the rig
// within one tick, errors show as a banner (never a modal dialog), settings survive a restart.
#include "core/engine/pipeline.hpp"
#include "ui/about_dialog.hpp"
#include "ui/docks/reference_dock.hpp"
#include "ui/docks/shaping_dock.hpp"
#include "ui/docks/stats_dock.hpp"
#include "ui/main_window.hpp"
#include "core/storage/session_store.hpp"
#include "ui/qft/qft_designer_window.hpp"
#include "ui/sessions/session_browser.hpp"
#include "ui/message_banner.hpp"
#include "ui/plots/live_plots.hpp"
#include "ui/plots/plot_timeline.hpp"
#include "ui/plots/time_plot.hpp"

#include <QApplication>
#include <QComboBox>
#include <QMessageBox>
#include <QTimer>
#include <QMenuBar>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <cmath>
#include <QTest>

#include "posicast/version.hpp"

using namespace posicast::ui;
namespace engine = posicast::engine;

namespace {

int channelOf(const MainWindow& w, const char* name) { return w.engine()->layout().indexOf(name); }

// Waits until a frame newer than `after` has been drained with the wanted shaper flag.
bool waitForShaperFlag(MainWindow& w, bool on, std::uint64_t after)
{
    return QTest::qWaitFor([&] {
        const engine::Frame& f = w.lastFrame();
        return f.tick > after && ((f.flags & engine::kShaperOn) != 0) == on;
    }, 5000);
}

} // namespace

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("PosicastTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_ui_main_window"));
        QSettings().clear();
    }

    void titleMenusAndStatusBar()
    {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCOMPARE(w.windowTitle(), QStringLiteral("Posicast"));
        QStringList menus;
        for (QAction* a : w.menuBar()->actions())
            menus << a->text();
        for (const char* menu : {"&File", "&Rig", "&View", "&Help"})
            QVERIFY2(menus.contains(QLatin1String(menu)), qPrintable(menus.join(',')));
        QVERIFY(w.findChild<QAction*>(QStringLiteral("actionAbout")) != nullptr);
        QVERIFY(!w.statusBar()->currentMessage().isEmpty());
        // The emergency stop is on Esc, the shaper toggle on F2.
        QCOMPARE(w.findChild<QAction*>(QStringLiteral("actionEmergencyStop"))->shortcut(), QKeySequence(Qt::Key_Escape));
        QCOMPARE(w.findChild<QAction*>(QStringLiteral("actionShaper"))->shortcut(), QKeySequence(Qt::Key_F2));
    }

    void toolsAndSessionsMenusOpenTheirWindows()
    {
        MainWindow w;
        QTemporaryDir dir;
        w.setSessionLibrary(dir.filePath(QStringLiteral("library.posicast")));
        w.findChild<QAction*>(QStringLiteral("actionQftDesigner"))->trigger();
        QVERIFY(w.qftDesigner() != nullptr && w.qftDesigner()->isVisible());
        w.findChild<QAction*>(QStringLiteral("actionBrowseSessions"))->trigger();
        QTRY_VERIFY(!QApplication::topLevelWidgets().isEmpty());
        bool browserShown = false;
        for (QWidget* top : QApplication::topLevelWidgets())
            browserShown = browserShown || (qobject_cast<posicast::ui::SessionBrowser*>(top) && top->isVisible());
        QVERIFY(browserShown);
        for (QWidget* top : QApplication::topLevelWidgets())
            if (top != &w)
                top->close();
    }

    void qftDesignGoesToTheRunningPendulum()
    {
        MainWindow w;
        w.findChild<QAction*>(QStringLiteral("actionQftDesigner"))->trigger();
        QAction* apply = w.qftDesigner()->findChild<QAction*>(QStringLiteral("actionApplyDesign"));
        QVERIFY(apply != nullptr);
        apply->trigger();   // nothing running: said so, nothing sent
        QVERIFY(w.banner()->text().contains(QStringLiteral("Start a rig first")));
        QVERIFY(w.connectRig(RigDock::RigChoice::SimulatedPendulum));
        QVERIFY(w.startRun());
        // The seed's F leaves [alpha, beta] at 20, 50 and 100 rad/s: the designer asks before the failing
        // design goes to the running rig; the user sends it anyway.
        bool asked = false;
        QTimer::singleShot(0, [&asked] {
            auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
            if (box && box->objectName() == QLatin1String("confirmFailingApply")) {
                asked = true;
                box->button(QMessageBox::Yes)->click();
            }
        });
        apply->trigger();
        QVERIFY(asked);
        QVERIFY2(w.statusBar()->currentMessage().contains(QStringLiteral("G and F")),
                 qPrintable(w.statusBar()->currentMessage()));
        QVERIFY2(w.qftDesigner()->applyResultText().startsWith(QStringLiteral("Applied")),
                 qPrintable(w.qftDesigner()->applyResultText()));   // the designer shows the result too
        // The shaper redesign is offered: the seed's G gives the pendulum's three closed-loop modes
        // (docs/rigs.md: 3.22, 11.68, 19.87 rad/s by the model), now in the Shaping dock's mode entries.
        w.shapingDock()->setMethod(posicast::control::ShaperMethod::Zvd);   // an impulse method shapes every entered mode
        const auto offered = w.shapingDock()->modes();
        QCOMPARE(offered.size(), std::size_t{3});
        QVERIFY(std::abs(offered[0].naturalFrequencyRadS - 3.22) < 0.01);
        QVERIFY(std::abs(offered[2].naturalFrequencyRadS - 19.87) < 0.01);
        QTRY_VERIFY_WITH_TIMEOUT(w.framesReceived() > 200, 20000);   // the loop keeps running on the new G, F
        QVERIFY(std::isfinite(w.lastFrame().values[0]));
        w.stopRun();
        w.qftDesigner()->close();
    }

    void recordsARunIntoTheLibrary()
    {
        QTemporaryDir dir;
        const QString library = dir.filePath(QStringLiteral("library.posicast"));
        MainWindow w;
        w.setSessionLibrary(library);
        w.findChild<QAction*>(QStringLiteral("actionRecord"))->setChecked(true);
        QVERIFY(w.connectRig(RigDock::RigChoice::SimulatedArm));
        QVERIFY(w.startRun());
        QVERIFY(w.recorder() != nullptr);
        QVERIFY(!w.findChild<QAction*>(QStringLiteral("actionRecord"))->isChecked());   // that was the next run
        QTRY_VERIFY_WITH_TIMEOUT(w.framesReceived() > 500, 20000);   // about a second at 500 Hz
        w.stopRun();
        const std::uint64_t received = w.framesReceived();
        QVERIFY(w.recorder() == nullptr);
        // Read back through the store: one complete session tagged "gui" with every frame the UI saw.
        posicast::storage::SessionStore store(library.toStdString());
        const auto sessions = store.list();
        QCOMPARE(sessions.size(), std::size_t{1});
        QVERIFY(!sessions.front().interrupted());
        QVERIFY(std::find(sessions.front().tags.begin(), sessions.front().tags.end(), "gui") != sessions.front().tags.end());
        QVERIFY2(sessions.front().frameCount >= static_cast<std::int64_t>(received),
                 qPrintable(QStringLiteral("%1 frames stored, %2 shown").arg(sessions.front().frameCount).arg(received)));
    }

    void aboutNamesVersionsAndLicences()
    {
        AboutDialog about;
        const QString text = about.aboutText();
        QVERIFY(text.contains(QString::fromLatin1(posicast::kVersion)));
        QVERIFY(text.contains(QString::fromLatin1(qVersion())));
        for (const char* licence : {"LGPL", "MPL 2.0", "public domain", "BSD"})
            QVERIFY2(text.contains(QLatin1String(licence)), licence);
    }

    void armRunFramesReachPlotsAndReadouts()
    {
        MainWindow w;
        w.resize(1366, 768);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.connectRig(RigDock::RigChoice::SimulatedArm));
        w.shapingDock()->setMethod(posicast::control::ShaperMethod::Zv);
        w.shapingDock()->setAdaptiveOn(true);
        w.shapingDock()->setShaperOn(true);
        w.referenceDock()->setProgramKind(ReferenceProgramChoice::Kind::Steps);
        QVERIFY(w.startRun());
        QVERIFY(w.engine()->isRunning());
        QCOMPARE(w.engine()->layout().sampleRateHz, 500.0);
        // The Steps program runs as the pipeline's repeating program: 0, +s, 0, -s from the dock's step size.
        const engine::ReferenceProgram& program = w.engine()->pipeline().experiment().reference;
        QCOMPARE(program.kind, engine::ReferenceProgram::Kind::Steps);
        QVERIFY(program.repeat);
        QCOMPARE(program.levels.size(), std::size_t{4});
        QCOMPARE(program.levels[0], -program.levels[2]);

        // Frames arrive in the history the plots draw, in real time (500 Hz).
        QTRY_VERIFY_WITH_TIMEOUT(w.framesReceived() > 250, 5000);
        const SampleHistory& history = w.livePlots()->history();
        QVERIFY(history.size() > 0);
        QCOMPARE(history.lastTick(), w.lastFrame().tick);
        TimePlot* position = w.findChild<TimePlot*>(QStringLiteral("positionPlot"));
        QVERIFY(position);
        position->repaint();
        QVERIFY2(position->pointsDrawn() > 0, "the position plot drew nothing");
        // Decimated: at most four points per pixel column for each series, however many samples.
        QVERIFY(position->pointsDrawn() <= 4 * static_cast<std::size_t>(position->width()) * position->series().size());

        // The readouts change while the estimator adapts (A starts at 1 and moves after the first steps).
        const QString before = w.shapingDock()->readoutText();
        QVERIFY(!before.contains(QStringLiteral("–")));
        QTRY_VERIFY_WITH_TIMEOUT(w.shapingDock()->readoutText() != before, 10000);
        // ZV (2 impulses per mode) on the arm's three closed-loop modes, entered on connecting: 2^3.
        QCOMPARE(w.shapingDock()->impulsesShown(), std::size_t{8});

        // Toggle the shaper off with the big button, on again with F2: the worker's frames follow.
        QVERIFY(waitForShaperFlag(w, true, 0));
        QTest::mouseClick(w.shapingDock()->toggleButton(), Qt::LeftButton);
        QVERIFY(!w.shapingDock()->shaperOn());
        QVERIFY2(waitForShaperFlag(w, false, w.lastFrame().tick), "shaper-off never reached the worker");
        QTest::keyClick(&w, Qt::Key_F2);
        QVERIFY(w.shapingDock()->shaperOn());
        QVERIFY2(waitForShaperFlag(w, true, w.lastFrame().tick), "F2 never reached the worker");

        // Switch method: ZVD on the arm's three modes has 3^3 impulses; on two modes ZV has four, ZVD nine;
        // frames keep coming.
        auto* method = w.findChild<QComboBox*>(QStringLiteral("shaperMethod"));
        method->setCurrentIndex(method->findData(static_cast<int>(posicast::control::ShaperMethod::Zvd)));
        QCOMPARE(w.shapingDock()->impulsesShown(), std::size_t{27});
        w.shapingDock()->setModes({{12.0, 0.05}, {60.0, 0.02}});
        method->setCurrentIndex(method->findData(static_cast<int>(posicast::control::ShaperMethod::Zv)));
        QCOMPARE(w.shapingDock()->impulsesShown(), std::size_t{4});
        method->setCurrentIndex(method->findData(static_cast<int>(posicast::control::ShaperMethod::Zvd)));
        QCOMPARE(w.shapingDock()->impulsesShown(), std::size_t{9});
        const std::uint64_t received = w.framesReceived();
        QTRY_VERIFY(w.framesReceived() > received + 50);
        QVERIFY(w.banner()->text().isEmpty());

        // Statistics show the loop rate.
        QTRY_VERIFY(w.statsDock()->text().contains(QStringLiteral("nominal 500 Hz")));

        // Pause: the view stops moving while frames keep arriving; live again follows the newest tick.
        PlotTimeline* timeline = w.livePlots()->timeline();
        timeline->setWindowSeconds(0.5);   // shorter than the run so far: the live view moves
        QTRY_VERIFY(timeline->viewEnd() == timeline->newestTick() + 1);
        timeline->pause();
        const std::uint64_t frozenEnd = timeline->viewEnd();
        const std::uint64_t atPause = w.framesReceived();
        QTRY_VERIFY(w.framesReceived() > atPause + 50);
        QCOMPARE(timeline->viewEnd(), frozenEnd);
        timeline->goLive();
        QTRY_VERIFY(timeline->viewEnd() > frozenEnd);
        w.stopRun();
        QVERIFY(!w.engine()->isRunning());
    }

    void emergencyStopReachesTheRigWithinOneTick()
    {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.connectRig(RigDock::RigChoice::SimulatedArm));
        QVERIFY(w.startRun());
        QTRY_VERIFY(w.framesReceived() > 100);
        // Drain, press Esc, and count what the worker produced meanwhile: the newest tick finished before the
        // command was queued is at most drained + queued. The tick under way then may have read the command
        // queue already; the one after it must carry the stop.
        w.refresh();
        const std::uint64_t drained = w.lastFrame().tick;
        QTest::keyClick(&w, Qt::Key_Escape);
        const std::uint64_t queued = w.engine()->uiFrames().sizeApprox();
        const std::uint64_t bound = drained + queued + 2;
        QTRY_VERIFY(w.emergencyStopTick().has_value());
        QVERIFY2(*w.emergencyStopTick() <= bound,
                 qPrintable(QStringLiteral("stop at tick %1, allowed up to %2").arg(*w.emergencyStopTick()).arg(bound)));
        QVERIFY(*w.emergencyStopTick() > drained);
        QVERIFY(!w.banner()->text().isEmpty());
        QCOMPARE(w.rigDock()->state(), RigDock::State::EmergencyStopped);
        // The rig stays in its safe state in every frame that follows.
        const std::uint64_t after = w.lastFrame().tick;
        QTRY_VERIFY(w.lastFrame().tick > after + 20);
        QVERIFY(w.lastFrame().flags & engine::kEmergencyStop);
        QVERIFY(w.lastFrame().flags & engine::kRigFault);   // the rig was tripped: it applies its safe command
        // The stop is latched for the run; a new run starts clear.
        w.stopRun();
        QVERIFY(w.startRun());
        QTRY_VERIFY(w.framesReceived() > 20);
        QVERIFY(!(w.lastFrame().flags & engine::kEmergencyStop));
        QVERIFY(!w.emergencyStopTick().has_value());
        w.stopRun();
    }

    void pendulumRunShowsThePayload()
    {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.connectRig(RigDock::RigChoice::SimulatedPendulum));
        w.shapingDock()->setAdaptiveOn(false);
        w.referenceDock()->setProgramKind(ReferenceProgramChoice::Kind::SquareWave);
        QVERIFY(w.startRun());
        QCOMPARE(w.engine()->layout().sampleRateHz, 1000.0);
        QTRY_VERIFY_WITH_TIMEOUT(w.framesReceived() > 500, 5000);
        const TimePlot* position = w.findChild<TimePlot*>(QStringLiteral("positionPlot"));
        bool payload = false;
        for (const PlotSeries& s : position->series())
            payload = payload || (s.channel == channelOf(w, engine::channel::kOutput));
        QVERIFY2(payload, "the payload position is not plotted");
        w.stopRun();
    }

    void badInputIsABannerNotAFreeze()
    {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.connectRig(RigDock::RigChoice::SimulatedArm));
        w.referenceDock()->setProgramKind(ReferenceProgramChoice::Kind::SetPoints);
        w.referenceDock()->setSetPointsText(QStringLiteral("0:0, 2:0.5, 1:oops"));
        QVERIFY(!w.startRun());
        QVERIFY2(w.banner()->text().contains(QStringLiteral("1:oops")), qPrintable(w.banner()->text()));
        QVERIFY(QApplication::activeModalWidget() == nullptr);
        QVERIFY(!w.engine() || !w.engine()->isRunning());
    }

    void setPointsParse()
    {
        std::vector<std::pair<double, double>> points;
        QString error;
        QVERIFY(ReferenceDock::parseSetPoints(QStringLiteral(" 0:0, 1.5:-0.25 ,3:1"), points, error));
        QCOMPARE(points.size(), std::size_t{3});
        QCOMPARE(points[1].first, 1.5);
        QCOMPARE(points[1].second, -0.25);
        QVERIFY(!ReferenceDock::parseSetPoints(QStringLiteral("0:0, 0:1"), points, error));
        QVERIFY(error.contains(QStringLiteral("0:1")));
        QVERIFY(!ReferenceDock::parseSetPoints(QString(), points, error));
    }

    void settingsSurviveARestart()
    {
        {
            MainWindow w;
            w.show();
            w.livePlots()->setWindowSeconds(30.0);
            w.rigDock()->setRigChoice(RigDock::RigChoice::SimulatedPendulum);
            w.shapingDock()->setMethod(posicast::control::ShaperMethod::Ei);
            w.close();
        }
        MainWindow again;
        QCOMPARE(again.livePlots()->timeline()->windowSeconds(), 30.0);
        QCOMPARE(again.rigDock()->rigChoice(), RigDock::RigChoice::SimulatedPendulum);
        QCOMPARE(again.shapingDock()->method(), posicast::control::ShaperMethod::Ei);
        QSettings().clear();
    }
};

QTEST_MAIN(TestMainWindow)
#include "tst_main_window.moc"
