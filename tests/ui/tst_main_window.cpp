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
#include "ui/sessions/recording_details_bar.hpp"
#include "ui/sessions/session_browser.hpp"
#include "ui/message_banner.hpp"
#include "ui/plots/live_plots.hpp"
#include "ui/plots/plot_timeline.hpp"
#include "ui/plots/sample_history.hpp"
#include "ui/plots/time_plot.hpp"

#include <QAbstractButton>
#include <QApplication>
#include <QComboBox>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QTimer>
#include <QMenuBar>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QToolBar>
#include <QTableWidget>
#include <algorithm>
#include <cmath>
#include <QTest>

#include "posicast/version.hpp"
#include "tests/common/own_settings.hpp"
#include "tests/ui/main_window_fixture.hpp"

using namespace posicast::ui;
namespace engine = posicast::engine;
using posicast::ui::testing::showOnRig;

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

// The value of channel `channel` in the plots' history at the frame of `tick` (NaN when not stored).
double historyValue(const MainWindow& w, std::size_t channel, std::uint64_t tick)
{
    const SampleHistory& h = w.livePlots()->history();
    const long i = h.nearestIndex(tick);
    if (i < 0 || h.ticks()[static_cast<std::size_t>(i)] != tick)
        return std::nan("");
    return h.channel(channel)[static_cast<std::size_t>(i)];
}

// The mnemonic letter of a text ("St&op" -> 'o'), 0 without one ("&&" is a literal ampersand).
QChar mnemonicOf(const QString& text)
{
    for (qsizetype i = 0; i + 1 < text.size(); ++i)
        if (text[i] == QLatin1Char('&')) {
            if (text[i + 1] != QLatin1Char('&'))
                return text[i + 1].toLower();
            ++i;
        }
    return {};
}

} // namespace

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { posicast::test::useOwnSettings(); }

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
        const QList<QKeySequence> stopKeys = w.findChild<QAction*>(QStringLiteral("actionEmergencyStop"))->shortcuts();
        QVERIFY(stopKeys.contains(QKeySequence(Qt::Key_Escape)) && stopKeys.contains(QKeySequence(Qt::Key_F12)));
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

    void recordingIsOffAfterOneRecordedRunUnlessEveryRun()
    {
        QTemporaryDir dir;
        const QString library = dir.filePath(QStringLiteral("library.posicast"));
        MainWindow w;
        w.setSessionLibrary(library);
        auto* recordNext = w.findChild<QAction*>(QStringLiteral("actionRecord"));
        auto* recordEvery = w.findChild<QAction*>(QStringLiteral("actionRecordEveryRun"));
        QLabel* rec = w.recordingIndicator();
        QVERIFY(!rec->text().contains(QStringLiteral("REC")));
        recordNext->setChecked(true);
        QVERIFY2(rec->text().contains(QStringLiteral("REC next run")), qPrintable(rec->text()));
        QVERIFY(w.connectRig(RigDock::RigChoice::SimulatedArm));
        auto oneRun = [&] {
            QVERIFY(w.startRun());
            QTRY_VERIFY_WITH_TIMEOUT(w.framesReceived() > 100, 10000);
        };
        oneRun();
        QVERIFY(w.recorder() != nullptr);
        QCOMPARE(rec->text(), QStringLiteral("● REC"));   // on screen while it records
        w.stopRun();
        QVERIFY(!recordNext->isChecked());
        QVERIFY(!rec->text().contains(QStringLiteral("REC")));
        oneRun();   // the second run is not recorded
        QVERIFY(w.recorder() == nullptr);
        QVERIFY(!rec->text().contains(QStringLiteral("REC")));
        w.stopRun();
        recordEvery->setChecked(true);
        QVERIFY2(rec->text().contains(QStringLiteral("REC every run")), qPrintable(rec->text()));
        for (int run = 0; run < 2; ++run) {
            oneRun();
            QVERIFY(w.recorder() != nullptr);
            QCOMPARE(rec->text(), QStringLiteral("● REC"));
            w.stopRun();
            QVERIFY(recordEvery->isChecked());
        }
        posicast::storage::SessionStore store(library.toStdString());
        QCOMPARE(store.list().size(), std::size_t{3});   // the first run and the two "every run" runs
    }

    void aRecordingIsNamedTaggedAndAnnotatedBeforeDuringAndAfter()
    {
        QTemporaryDir dir;
        const QString library = dir.filePath(QStringLiteral("library.posicast"));
        MainWindow w;
        w.setSessionLibrary(library);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        RecordingDetailsBar* bar = w.recordingDetails();
        QVERIFY(!bar->isVisibleTo(&w));   // nothing to record: nothing asked
        // Choosing to record asks, without a dialog: the strip shows and the cursor is in the name.
        w.findChild<QAction*>(QStringLiteral("actionRecord"))->trigger();
        QVERIFY(bar->isVisibleTo(&w));
        QVERIFY(QApplication::activeModalWidget() == nullptr);
        QTRY_VERIFY(bar->nameEdit()->hasFocus());
        // Before the run: tags and notes (the name left empty, so the default one is used).
        bar->tagsEdit()->setText(QStringLiteral("payload 200 g, zvd trial"));
        emit bar->tagsEdit()->editingFinished();
        bar->notesEdit()->setText(QStringLiteral("before lunch"));
        emit bar->notesEdit()->editingFinished();
        QVERIFY(w.connectRig(RigDock::RigChoice::SimulatedArm));
        QVERIFY(w.startRun());
        QVERIFY(w.recorder() != nullptr);
        const qint64 id = w.recorder()->sessionId();
        // The default name says rig, method and when: "arm, ZV adaptive, 2026-12-15 20:31".
        const QString defaultName = bar->nameEdit()->text();
        const QString today = QDate::currentDate().toString(QStringLiteral("yyyy-MM-dd"));
        QVERIFY2(defaultName.startsWith(QStringLiteral("arm, ")) && defaultName.contains(today)
                     && defaultName != QStringLiteral("arm gui"),
                 qPrintable(defaultName));
        const QString method = QString::fromLatin1(posicast::control::shaperMethodInfo(w.shapingDock()->method()).title.data());
        QVERIFY2(defaultName.contains(method), qPrintable(defaultName + QStringLiteral(" / ") + method));
        QTRY_VERIFY_WITH_TIMEOUT(w.framesReceived() > 100, 10000);
        // During the run: renamed in place; it reaches the library while the run goes on.
        bar->nameEdit()->setText(QStringLiteral("arm, step response, trial 3"));
        emit bar->nameEdit()->editingFinished();
        QVERIFY(w.workbench()->isRunning());
        QTRY_VERIFY_WITH_TIMEOUT(posicast::storage::SessionStore(library.toStdString(), posicast::storage::Database::Mode::ReadOnlyLive)
                                         .get(id).name == "arm, step response, trial 3",
                                 5000);
        w.stopRun();
        {
            posicast::storage::SessionStore store(library.toStdString());
            const auto s = store.get(id);
            QCOMPARE(QString::fromStdString(s.name), QStringLiteral("arm, step response, trial 3"));
            QCOMPARE(QString::fromStdString(s.notes), QStringLiteral("before lunch"));
            const std::vector<std::string> expected{"gui", "payload 200 g", "zvd trial"};
            std::vector<std::string> tags = s.tags;
            std::sort(tags.begin(), tags.end());
            QCOMPARE(tags, expected);
        }
        // The next recording gets its own name and notes; the tags stay.
        QVERIFY(bar->nameEdit()->text().isEmpty() && bar->notesEdit()->text().isEmpty());
        QCOMPARE(w.workbench()->recordingDetails().tags.size(), 3);
        // Afterwards: edited in the session browser.
        w.findChild<QAction*>(QStringLiteral("actionBrowseSessions"))->trigger();
        SessionBrowser* browser = w.sessionBrowser();
        QVERIFY(browser);
        browser->selectSessions({id});
        QCOMPARE(browser->nameEdit()->text(), QStringLiteral("arm, step response, trial 3"));
        browser->notesEdit()->setPlainText(QStringLiteral("before lunch; the encoder slipped at 4 s"));
        browser->saveDetails();
        QCOMPARE(QString::fromStdString(posicast::storage::SessionStore(library.toStdString()).get(id).notes),
                 QStringLiteral("before lunch; the encoder slipped at 4 s"));
        browser->close();
    }

    void aProgramChangedMidRunAppliesFromTheCommandedR()
    {
        // The arm runs the knob-only program at r = 0 with a fixed ZV design. Mid-run the Reference dock is
        // switched to its square wave (0 <-> 0.5 rad, period 8 s by default): the dock applies it (no
        // restart needed), r holds 0 for the program's first second, then goes to 0.5, and r_shaped never
        // jumps by more than the shaper lets a step through in one tick (its largest impulse times 0.5).
        MainWindow w;
        QVERIFY(showOnRig(w, RigDock::RigChoice::SimulatedArm));
        w.shapingDock()->setMethod(posicast::control::ShaperMethod::Zv);
        w.shapingDock()->setAdaptiveOn(false);
        w.shapingDock()->setShaperOn(true);
        w.referenceDock()->setProgramKind(ReferenceProgramChoice::Kind::Knob);
        QVERIFY(w.startRun());
        QTRY_VERIFY_WITH_TIMEOUT(w.framesReceived() > 250, 10000);
        const std::size_t r = static_cast<std::size_t>(channelOf(w, engine::channel::kReference));
        const std::size_t shaped = static_cast<std::size_t>(channelOf(w, engine::channel::kShapedReference));
        double largestImpulse = 0.0;
        for (const posicast::control::Impulse& i : w.engine()->pipeline().initialShaper().impulses.impulses())
            largestImpulse = std::max(largestImpulse, std::abs(i.amplitude));
        QVERIFY(largestImpulse > 0.0 && largestImpulse < 1.0);
        w.referenceDock()->setProgramKind(ReferenceProgramChoice::Kind::SquareWave);
        QTRY_VERIFY_WITH_TIMEOUT(w.referenceDock()->programStatus()->isVisible(), 3000);
        QVERIFY2(w.referenceDock()->programStatus()->text().contains(QStringLiteral("Program changed")),
                 qPrintable(w.referenceDock()->programStatus()->text()));
        QTRY_VERIFY_WITH_TIMEOUT(w.lastFrame().values[r] > 0.4, 10000);
        w.stopRun();
        const SampleHistory& h = w.livePlots()->history();
        std::size_t first = h.size();
        for (std::size_t i = 0; i < h.size(); ++i)
            if (h.channel(r)[i] != 0.0) {
                first = i;
                break;
            }
        QVERIFY(first < h.size());
        QCOMPARE(h.channel(r)[first], 0.5);
        // The program started from the r then commanded (0), held for 1 s: a step, not a jump at the change.
        std::size_t changed = h.size();
        for (const auto& e : w.livePlots()->events())
            if (e.label.startsWith(QStringLiteral("program")))
                changed = static_cast<std::size_t>(std::max<long>(0, h.nearestIndex(e.tick)));
        QVERIFY(changed < first);
        const double rate = w.engine()->layout().sampleRateHz;
        const double heldS = double(h.ticks()[first] - h.ticks()[changed]) / rate;
        QVERIFY2(std::abs(heldS - 1.0) < 0.1, qPrintable(QString::number(heldS)));
        for (std::size_t i = 1; i < h.size(); ++i)
            if (h.ticks()[i] == h.ticks()[i - 1] + 1)
                QVERIFY2(std::abs(h.channel(shaped)[i] - h.channel(shaped)[i - 1]) <= largestImpulse * 0.5 + 1e-12,
                         qPrintable(QStringLiteral("tick %1").arg(h.ticks()[i])));
    }

    void theSessionBrowserIsOneWindowThatRefreshesItself()
    {
        QTemporaryDir dir;
        const QString library = dir.filePath(QStringLiteral("library.posicast"));
        MainWindow w;
        w.setSessionLibrary(library);
        auto* browse = w.findChild<QAction*>(QStringLiteral("actionBrowseSessions"));
        browse->trigger();
        SessionBrowser* browser = w.sessionBrowser();
        QVERIFY(browser && browser->isVisible());
        QCOMPARE(browser->table()->rowCount(), 0);
        browse->trigger();
        QCOMPARE(w.sessionBrowser(), browser);   // the same window, not a second one
        const QWidgetList tops = QApplication::topLevelWidgets();
        QCOMPARE(std::count_if(tops.begin(), tops.end(),
                               [](const QWidget* t) { return qobject_cast<const SessionBrowser*>(t) && t->isVisible(); }),
                 1);
        w.findChild<QAction*>(QStringLiteral("actionRecord"))->setChecked(true);
        QVERIFY(w.connectRig(RigDock::RigChoice::SimulatedArm));
        QVERIFY(w.startRun());
        QTRY_VERIFY_WITH_TIMEOUT(w.framesReceived() > 100, 10000);
        w.stopRun();
        QCOMPARE(browser->table()->rowCount(), 1);   // the session just recorded, without a reload by hand
        browser->close();
    }

    void escClosingAPopupLeavesTheEmergencyStopUntripped()
    {
        MainWindow w;
        QVERIFY(showOnRig(w, RigDock::RigChoice::SimulatedArm));
        QVERIFY(w.startRun());
        QTRY_VERIFY(w.framesReceived() > 50);
        auto* method = w.shapingDock()->findChild<QComboBox*>(QStringLiteral("shaperMethod"));
        const int chosen = method->currentIndex();
        method->showPopup();
        QTRY_VERIFY(QApplication::activePopupWidget() != nullptr);
        QTest::keyClick(QApplication::activePopupWidget(), Qt::Key_Escape);
        QTRY_VERIFY(QApplication::activePopupWidget() == nullptr);   // Esc closed the drop-down ...
        QCOMPARE(method->currentIndex(), chosen);
        const std::uint64_t after = w.lastFrame().tick;
        QTRY_VERIFY(w.lastFrame().tick > after + 50);
        QVERIFY(!w.emergencyStopTick().has_value());                 // ... and did not trip the rig
        QVERIFY(!(w.lastFrame().flags & engine::kEmergencyStop));
        QCOMPARE(w.rigDock()->state(), RigDock::State::Running);
        // F12 works even with a drop-down open (and Esc with nothing open still does: see below).
        method->showPopup();
        QTRY_VERIFY(QApplication::activePopupWidget() != nullptr);
        const std::uint64_t beforeF12 = w.framesReceived();
        QTRY_VERIFY(w.framesReceived() > beforeF12 + 50);   // the plots keep drawing with a drop-down open
        QTest::keyClick(QApplication::activePopupWidget(), Qt::Key_F12);
        QTRY_VERIFY(w.emergencyStopTick().has_value());
        QCOMPARE(w.rigDock()->state(), RigDock::State::EmergencyStopped);
        method->hidePopup();
        w.stopRun();
        QVERIFY(w.startRun());
        QTRY_VERIFY(w.framesReceived() > 20);
        QTest::keyClick(&w, Qt::Key_Escape);   // nothing open: Esc is the emergency stop
        QTRY_VERIFY(w.emergencyStopTick().has_value());
        w.stopRun();
    }

    void altSOpensSessionsAndMnemonicsDoNotClash()
    {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QApplication::setActiveWindow(&w);
        QTest::keyClick(&w, Qt::Key_S, Qt::AltModifier);
        auto* sessions = w.findChild<QMenu*>(QStringLiteral("menuSessions"));
        QTRY_COMPARE(QApplication::activePopupWidget(), static_cast<QWidget*>(sessions));
        QVERIFY(!w.engine());   // Alt+S did not start the rig
        sessions->close();
        // One mnemonic per letter across the menu bar and every button and buddy label of the window.
        QMap<QChar, QString> owners;
        QStringList clashes;
        auto claim = [&](const QString& text) {
            const QChar m = mnemonicOf(text);
            if (m.isNull())
                return;
            if (owners.contains(m))
                clashes << QStringLiteral("%1: %2 / %3").arg(m, owners[m], text);
            owners[m] = text;
        };
        for (QAction* menu : w.menuBar()->actions())
            claim(menu->text());
        for (QAbstractButton* b : w.findChildren<QAbstractButton*>())
            if (!qobject_cast<QToolBar*>(b->parentWidget()))
                claim(b->text());
        for (QLabel* l : w.findChildren<QLabel*>())
            if (l->buddy())
                claim(l->text());
        QVERIFY2(clashes.isEmpty(), qPrintable(clashes.join(QStringLiteral("; "))));
        // Every action in the menus shows a shortcut.
        QStringList without;
        for (QAction* menu : w.menuBar()->actions())
            for (QAction* a : menu->menu()->actions())
                if (!a->isSeparator() && a->shortcut().isEmpty())
                    without << a->text();
        QVERIFY2(without.isEmpty(), qPrintable(without.join(QStringLiteral(", "))));
    }

    void aRunStartsWhereTheRigIsNotAtTheKnob()
    {
        // The knob at 0.5 rad and the simulated arm at rest at 0: tick 0 commands no step. r, shaped r and u
        // start at 0, the knob moves to the r actually commanded, and turning it from there is shaped.
        MainWindow w;
        w.show();
        w.referenceDock()->setProgramKind(ReferenceProgramChoice::Kind::Knob);
        QVERIFY(w.connectRig(RigDock::RigChoice::SimulatedArm));
        w.referenceDock()->setKnobValue(0.5);
        QVERIFY(w.startRun());
        QTRY_VERIFY(w.framesReceived() > 100);
        QCOMPARE(w.livePlots()->history().ticks()[0], std::uint64_t{0});
        for (std::size_t ch : {std::size_t{engine::kChanReference}, std::size_t{engine::kChanShapedReference},
                               std::size_t{engine::kChanCommand}})
            for (std::uint64_t tick = 0; tick < 100; ++tick)
                QCOMPARE(historyValue(w, ch, tick), 0.0);
        QVERIFY(std::abs(w.referenceDock()->knobValue()) < 1e-9);
        const QList<QLabel*> labels = w.referenceDock()->findChildren<QLabel*>();
        QVERIFY2(std::any_of(labels.begin(), labels.end(),
                             [](const QLabel* l) { return l->text().startsWith(QStringLiteral("r = 0.000")); }),
                 "the readout shows the r commanded");
        w.stopRun();
    }

    void methodSwitchWhileHoldingMovesNeitherShapedRNorY()
    {
        // The arm held at -0.5 rad by the knob under a multi-mode ZVD with adaptation on, then switched to
        // pole/zero cancellation as the operator does in the Shaping dock. Noise bound: the encoder's
        // 2000 counts/rev quantise y to 2 pi / 2000 = 3.14 mrad; two counts are allowed.
        MainWindow w;
        w.show();
        w.referenceDock()->setProgramKind(ReferenceProgramChoice::Kind::Knob);
        w.shapingDock()->setMethod(posicast::control::ShaperMethod::Zvd);
        w.shapingDock()->setAdaptiveOn(true);
        w.shapingDock()->setShaperOn(true);
        QVERIFY(w.connectRig(RigDock::RigChoice::SimulatedArm));
        QVERIFY(w.shapingDock()->modes().size() >= 2);   // the arm's closed-loop modes: multi-mode
        QVERIFY(w.startRun());
        QTRY_VERIFY(w.framesReceived() > 10);
        emit w.referenceDock()->referenceSet(-0.5);
        QTRY_VERIFY_WITH_TIMEOUT(w.lastFrame().tick > 3500, 15000);   // 7 s at 500 Hz: settled
        const double held = w.lastFrame().values[engine::kChanPosition];
        QVERIFY2(std::abs(held + 0.5) < 0.02, qPrintable(QString::number(held)));
        QCOMPARE(w.lastFrame().values[engine::kChanShapedReference], -0.5);
        const std::uint64_t switchedAt = w.lastFrame().tick;
        w.shapingDock()->setMethod(posicast::control::ShaperMethod::PoleZero);
        QTRY_VERIFY_WITH_TIMEOUT(w.lastFrame().tick > switchedAt + 1000, 10000);   // 2 s after the switch
        const double encoderStep = 2.0 * M_PI / 2000.0;
        for (std::uint64_t tick = switchedAt; tick <= switchedAt + 1000; ++tick) {
            const double shaped = historyValue(w, engine::kChanShapedReference, tick);
            const double y = historyValue(w, engine::kChanPosition, tick);
            QVERIFY2(std::abs(shaped + 0.5) < 1e-9, qPrintable(QStringLiteral("tick %1: r_shaped %2").arg(tick).arg(shaped)));
            QVERIFY2(std::abs(y - held) <= 2.0 * encoderStep + 1e-12,
                     qPrintable(QStringLiteral("tick %1: y %2, held %3").arg(tick).arg(y).arg(held)));
        }
        QVERIFY(w.livePlots()->events().size() >= 1);   // the method change is marked on the plots
        // The Shaping dock says what runs now.
        QTRY_VERIFY2(w.shapingDock()->inUseText().startsWith(QStringLiteral("In use: Pole/zero cancellation")),
                     qPrintable(w.shapingDock()->inUseText()));
        w.stopRun();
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
        QVERIFY(showOnRig(w, RigDock::RigChoice::SimulatedArm));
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
        QVERIFY(showOnRig(w, RigDock::RigChoice::SimulatedArm));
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
        QVERIFY(showOnRig(w, RigDock::RigChoice::SimulatedPendulum));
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
        QVERIFY(showOnRig(w, RigDock::RigChoice::SimulatedArm));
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
