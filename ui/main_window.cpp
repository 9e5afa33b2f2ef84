#include "ui/main_window.hpp"

#include "core/control/impulse_shapers.hpp"
#include "core/engine/pipeline.hpp"
#include "core/qft/controller.hpp"
#include "core/rig/serial_rig.hpp"
#include "core/storage/session_store.hpp"
#include "ui/about_dialog.hpp"
#include "ui/emergency_stop_keys.hpp"
#include "ui/docks/reference_dock.hpp"
#include "ui/docks/shaping_dock.hpp"
#include "ui/docks/stats_dock.hpp"
#include "ui/message_banner.hpp"
#include "ui/plots/live_plots.hpp"
#include "ui/plots/plot_timeline.hpp"
#include "ui/workbench/locale_number.hpp"
#include "ui/qft/qft_designer_window.hpp"
#include "ui/calibrate/calibrate_window.hpp"
#include "ui/robustness/robustness_window.hpp"
#include "ui/sessions/lab_browser.hpp"
#include "ui/sessions/recording_details_bar.hpp"
#include "ui/sessions/session_browser.hpp"

#include <QApplication>
#include <QCoreApplication>
#include <QCloseEvent>
#include <QLabel>
#include <QMenuBar>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

namespace posicast::ui {

namespace {

using engine::Command;
using Kind = engine::Command::Kind;

// The knob's span for each rig, in its position unit: the arm's shaft [rad], the pendulum's payload [m].
constexpr double kArmKnobRangeRad = 1.5;
constexpr double kPendulumKnobRangeM = 0.5;
// Of the Workbench's 40 Hz batches: the plots repaint on every second (20 Hz), the readouts on every fourth.
constexpr int kPlotEveryBatches = 2;
constexpr int kReadoutsEveryBatches = 4;
constexpr qint64 kRetunedDesignRedrawMs = 500;   // the retuned sequence and its sensitivity, at most 2 Hz

double channelValue(const engine::Frame& f, const engine::FrameLayout& layout, const char* name)
{
    const int i = layout.indexOf(name);
    return i >= 0 && static_cast<std::uint32_t>(i) < f.channelCount ? f.values[static_cast<std::size_t>(i)]
                                                                    : std::nan("");
}

// Modes as the Shaping dock lists them, the first `most` of them.
std::vector<ModeEntry> modeEntries(const std::vector<control::Mode>& modes, std::size_t most = std::numeric_limits<std::size_t>::max())
{
    std::vector<ModeEntry> entries;
    for (const control::Mode& m : modes)
        if (entries.size() < most)
            entries.push_back({m.naturalFrequency, m.damping});
    return entries;
}

// An action as the tests and the toolbar find it (by its object name), with its shortcut and tool tip.
QAction* named(QAction* action, const char* objectName, const QKeySequence& shortcut, const QString& toolTip = {})
{
    action->setObjectName(QString::fromLatin1(objectName));
    action->setShortcut(shortcut);
    if (!toolTip.isEmpty())
        action->setToolTip(toolTip);
    return action;
}

// A tool window this window keeps one of: shown in front, with the focus.
void bringToFront(QWidget* window)
{
    window->show();
    window->raise();
    window->activateWindow();
}

} // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    setWindowTitle(tr("Posicast"));
    setObjectName(QStringLiteral("PosicastMainWindow"));
    setDockNestingEnabled(true);

    auto* central = new QWidget(this);
    m_banner = new MessageBanner(central);
    m_plots = new LivePlots(central);
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(m_banner);
    layout->addWidget(m_plots, 1);
    setCentralWidget(central);

    m_workbench = new Workbench(this);
    m_recordingDetails = new RecordingDetailsBar(m_workbench, central);
    layout->insertWidget(1, m_recordingDetails);
    createDocks();
    createActions();
    createMenus();
    connectWorkbench();

    m_recIndicator = new QLabel(this);
    m_recIndicator->setObjectName(QStringLiteral("recordingIndicator"));
    statusBar()->addPermanentWidget(m_recIndicator);
    showRecordingState();
    statusBar()->showMessage(tr("Ready"));
    // Until the user has sized it: the whole of a small screen (1366x768), a comfortable part of a large one.
    if (const QScreen* screen = QGuiApplication::primaryScreen()) {
        const QSize available = screen->availableGeometry().size();
        resize(std::min(available.width(), 1600), std::min(available.height(), 1000));
    }
    m_defaultState = saveState();
    restoreSettings();
}

MainWindow::~MainWindow()
{
    // The run ends (the rig tripped) here, before the views go: the workbench is a child of this window and
    // would otherwise end it from QObject's destructor, reporting to views already destroyed.
    m_workbench->disconnect(this);
    m_workbench->shutDown();
}

void MainWindow::createDocks()
{
    m_rigDock = new RigDock(this);
    m_referenceDock = new ReferenceDock(this);
    m_statsDock = new StatsDock(this);
    m_shapingDock = new ShapingDock(this);
    addDockWidget(Qt::LeftDockWidgetArea, m_rigDock);
    addDockWidget(Qt::LeftDockWidgetArea, m_referenceDock);
    addDockWidget(Qt::LeftDockWidgetArea, m_statsDock);
    addDockWidget(Qt::RightDockWidgetArea, m_shapingDock);
    resizeDocks({m_rigDock, m_shapingDock}, {250, 320}, Qt::Horizontal);

    connect(m_rigDock, &RigDock::connectRequested, this, &MainWindow::connectRig);
    connect(m_rigDock, &RigDock::startRequested, this, &MainWindow::startRun);
    connect(m_rigDock, &RigDock::stopRequested, this, &MainWindow::stopRun);
    connect(m_rigDock, &RigDock::cancelConnectRequested, m_workbench, &Workbench::cancelConnect);

    connect(m_shapingDock, &ShapingDock::shaperToggled, this, &MainWindow::toggleShaper);
    connect(m_shapingDock, &ShapingDock::shaperDesignRequested, this, &MainWindow::sendShaperDesign);
    connect(m_shapingDock, &ShapingDock::robustnessRequested, this, &MainWindow::openRobustness);
    connect(m_shapingDock, &ShapingDock::adaptiveToggled, this, [this](bool on) {
        m_workbench->setAdaptive(on);
        if (!on && m_workbench->isRunning())
            showShaperDesign(m_sentDesign);   // the worker returns to the last design sent (commands.hpp)
        updateInUse();
    });
    connect(m_shapingDock, &ShapingDock::freezeToggled, this, [this](bool frozen) {
        post(Command::of(frozen ? Kind::Freeze : Kind::Unfreeze));
        updateInUse();
    });
    connect(m_shapingDock, &ShapingDock::resetRequested, this, [this] {
        if (!post(Command::of(Kind::ResetEstimates)))
            return;
        statusBar()->showMessage(m_shapingDock->frozen()
                                     ? tr("Estimates reset to A = 1, B = 0 and frozen there: no adaptive tuning until "
                                          "Freeze is cleared")
                                     : tr("Estimates reset to A = 1, B = 0: they are learnt again from here"),
                                 8000);
    });
    connect(m_shapingDock, &ShapingDock::postponeRequested, m_workbench, &Workbench::postponeAdaptation);

    connect(m_referenceDock, &ReferenceDock::referenceSet, this,
            [this](double value) { post(Command::of(Kind::SetReference, value)); });
    connect(m_referenceDock, &ReferenceDock::programResumed, this,
            [this] { post(Command::of(Kind::ResumeProgram)); });
    connect(m_referenceDock, &ReferenceDock::programChanged, this, &MainWindow::changeProgram);
}

void MainWindow::createActions()
{
    m_actConnect = named(new QAction(tr("&Connect"), this), "actionConnect", QKeySequence(tr("Ctrl+K")));
    connect(m_actConnect, &QAction::triggered, this, [this] { connectRig(m_rigDock->rigChoice()); });

    m_actStart = named(new QAction(tr("&Start"), this), "actionStart", QKeySequence(Qt::Key_F5),
                       tr("Start a run on the rig (F5)"));
    connect(m_actStart, &QAction::triggered, this, &MainWindow::startRun);

    m_actStop = named(new QAction(tr("St&op"), this), "actionStop", QKeySequence(Qt::SHIFT | Qt::Key_F5),
                      tr("Stop the run (Shift+F5)"));
    connect(m_actStop, &QAction::triggered, this, &MainWindow::stopRun);

    m_actShaper = named(new QAction(tr("S&haper on"), this), "actionShaper", QKeySequence(Qt::Key_F2),
                        tr("Shaped or raw reference into the loop (F2)"));
    m_actShaper->setCheckable(true);
    m_actShaper->setShortcutContext(Qt::ApplicationShortcut);
    connect(m_actShaper, &QAction::triggered, this, &MainWindow::toggleShaper);

    // No shortcut of its own: EmergencyStopKeys gives it F12 always, Esc when no popup or editor has it.
    m_actEmergency = named(new QAction(tr("&EMERGENCY STOP"), this), "actionEmergencyStop", QKeySequence(),
                           tr("Put the rig in its safe state at once (F12 always; Esc when no drop-down, "
                              "dialog or editor is open)"));
    new EmergencyStopKeys(m_actEmergency, this);
    connect(m_actEmergency, &QAction::triggered, this, &MainWindow::emergencyStop);

    m_actRecord = named(new QAction(tr("&Record the next run"), this), "actionRecord", QKeySequence(Qt::CTRL | Qt::Key_R),
                        tr("Record the next run (that one only) as a session in the library (Ctrl+R)"));
    m_actRecordEvery = named(new QAction(tr("Record &every run"), this), "actionRecordEveryRun",
                             QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R),
                             tr("Record each run as a session until this is turned off (Ctrl+Shift+R)"));
    m_actLive = named(new QAction(tr("&Live plots"), this), "actionLive", QKeySequence(Qt::Key_F9),
                      tr("Follow the newest data, or pause the plots to inspect them (F9)"));
    for (QAction* choice : {m_actRecord, m_actRecordEvery, m_actLive})
        choice->setCheckable(true);
    m_actLive->setChecked(true);
    connect(m_actLive, &QAction::toggled, m_plots->timeline(), &PlotTimeline::setLive);
    connect(m_plots->timeline(), &PlotTimeline::liveChanged, m_actLive, &QAction::setChecked);

    auto* toolbar = addToolBar(tr("Run"));
    toolbar->setObjectName(QStringLiteral("runToolBar"));
    toolbar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    toolbar->addAction(m_actConnect);
    toolbar->addAction(m_actStart);
    toolbar->addAction(m_actStop);
    toolbar->addSeparator();
    toolbar->addAction(m_actShaper);
    toolbar->addAction(m_actLive);
    toolbar->addSeparator();
    toolbar->addAction(m_actEmergency);
    if (QWidget* button = toolbar->widgetForAction(m_actEmergency)) {
        button->setObjectName(QStringLiteral("emergencyStopButton"));
        button->setStyleSheet(QStringLiteral("QToolButton { background: #c62828; color: white; font-weight: bold;"
                                             " padding: 4px 14px; border-radius: 3px; }"));
    }
    connect(m_actRecord, &QAction::toggled, m_workbench, &Workbench::setRecordNextRun);
    // Choosing to record asks for the session's name, tags and notes in the strip above the plots.
    for (QAction* choice : {m_actRecord, m_actRecordEvery})
        connect(choice, &QAction::triggered, this, [this](bool on) {
            if (on)
                m_recordingDetails->ask();
        });
    connect(m_workbench, &Workbench::recordNextRunChanged, m_actRecord, &QAction::setChecked);
    connect(m_actRecordEvery, &QAction::toggled, this, [this](bool on) {
        m_workbench->setRecordEveryRun(on);
        showRecordingState();
    });
    showWorkbenchState(m_workbench->state(), m_workbench->stateDetail());
}

void MainWindow::createMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* quit = file->addAction(tr("&Quit"), this, &MainWindow::quit);
    quit->setShortcutContext(Qt::ApplicationShortcut);   // from the tool windows too
    quit->setShortcuts(QKeySequence::keyBindings(QKeySequence::Quit).isEmpty()
                           ? QList<QKeySequence>{QKeySequence(Qt::CTRL | Qt::Key_Q)}
                           : QKeySequence::keyBindings(QKeySequence::Quit));
    quit->setObjectName(QStringLiteral("actionQuit"));

    QMenu* rig = menuBar()->addMenu(tr("&Rig"));
    rig->addAction(m_actConnect);
    rig->addAction(m_actStart);
    rig->addAction(m_actStop);
    rig->addSeparator();
    rig->addAction(m_actShaper);
    rig->addSeparator();
    rig->addAction(m_actEmergency);

    m_viewMenu = menuBar()->addMenu(tr("&View"));
    m_viewMenu->addAction(m_actLive);
    m_viewMenu->addSeparator();
    int dockKey = Qt::Key_1;   // Ctrl+1 ... Ctrl+4 show or hide the docks
    for (QDockWidget* dock : {static_cast<QDockWidget*>(m_rigDock), static_cast<QDockWidget*>(m_shapingDock),
                              static_cast<QDockWidget*>(m_referenceDock), static_cast<QDockWidget*>(m_statsDock)}) {
        dock->toggleViewAction()->setShortcut(QKeySequence(Qt::CTRL | static_cast<Qt::Key>(dockKey++)));
        m_viewMenu->addAction(dock->toggleViewAction());
    }
    m_viewMenu->addSeparator();
    QAction* resetLayoutAction = m_viewMenu->addAction(tr("Reset &layout"), this, &MainWindow::resetLayout);
    resetLayoutAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));

    QMenu* tools = menuBar()->addMenu(tr("&Tools"));
    named(tools->addAction(tr("&QFT designer..."), this, &MainWindow::openQftDesigner), "actionQftDesigner",
          QKeySequence(Qt::CTRL | Qt::Key_D));
    named(tools->addAction(tr("&Robustness..."), this, &MainWindow::openRobustness), "actionRobustness",
          QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_U));
    named(tools->addAction(tr("&Calibrate..."), this, &MainWindow::openCalibrate), "actionCalibrate",
          QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_I));

    QMenu* sessions = menuBar()->addMenu(tr("&Sessions"));
    sessions->setObjectName(QStringLiteral("menuSessions"));
    sessions->addAction(m_actRecord);
    sessions->addAction(m_actRecordEvery);
    named(sessions->addAction(tr("&Name the recording..."), m_recordingDetails, &RecordingDetailsBar::ask),
          "actionNameRecording", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N),
          tr("Name, tags and notes of the recording under way or of the next one (Ctrl+Shift+N)"));
    named(sessions->addAction(tr("&Browse sessions..."), this, &MainWindow::openSessionBrowser), "actionBrowseSessions",
          QKeySequence(Qt::CTRL | Qt::Key_B));
    named(sessions->addAction(tr("&Lab library..."), this, &MainWindow::openLabBrowser), "actionLabLibrary",
          QKeySequence(Qt::CTRL | Qt::Key_L));

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    named(help->addAction(tr("&About Posicast"), this, &MainWindow::showAbout), "actionAbout", QKeySequence(Qt::Key_F1));
    QAction* aboutQt = help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
    aboutQt->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F1));
}

// ---- settings ----------------------------------------------------------------------------------------

void MainWindow::restoreSettings()
{
    QSettings s;
    restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(s.value(QStringLiteral("window/state")).toByteArray());
    m_rigDock->setRigChoice(static_cast<RigDock::RigChoice>(
        s.value(QStringLiteral("run/rig"), static_cast<int>(RigDock::RigChoice::SimulatedArm)).toInt()));
    m_rigDock->setSerialPort(s.value(QStringLiteral("run/serialPort")).toString());
    m_rigDock->setSerialBaudRate(s.value(QStringLiteral("run/serialBaud"), m_rigDock->serialBaudRate()).toInt());
    // The method by its registry name, so that a new entry in the table never shifts a stored choice.
    m_shapingDock->setMethod(control::parseShaperMethod(s.value(QStringLiteral("run/method")).toString().toStdString())
                                 .value_or(control::ShaperMethod::Zv));
    m_shapingDock->setAdaptiveOn(s.value(QStringLiteral("run/adaptive"), true).toBool());
    m_shapingDock->setShaperOn(s.value(QStringLiteral("run/shaperOn"), true).toBool());
    m_actShaper->setChecked(m_shapingDock->shaperOn());
    m_plots->setWindowSeconds(s.value(QStringLiteral("plots/windowS"), 10.0).toDouble());
    m_referenceDock->setProgramKind(static_cast<ReferenceProgramChoice::Kind>(
        s.value(QStringLiteral("run/program"), static_cast<int>(ReferenceProgramChoice::Kind::Steps)).toInt()));
}

void MainWindow::saveSettings() const
{
    QSettings s;
    s.setValue(QStringLiteral("window/geometry"), saveGeometry());
    s.setValue(QStringLiteral("window/state"), saveState());
    s.setValue(QStringLiteral("run/rig"), static_cast<int>(m_rigDock->rigChoice()));
    s.setValue(QStringLiteral("run/serialPort"), m_rigDock->serialPort());
    s.setValue(QStringLiteral("run/serialBaud"), m_rigDock->serialBaudRate());
    const std::string_view method = control::shaperMethodName(m_shapingDock->method());
    s.setValue(QStringLiteral("run/method"), QString::fromLatin1(method.data(), qsizetype(method.size())));
    s.setValue(QStringLiteral("run/adaptive"), m_shapingDock->adaptiveOn());
    s.setValue(QStringLiteral("run/shaperOn"), m_shapingDock->shaperOn());
    s.setValue(QStringLiteral("plots/windowS"), m_plots->timeline()->windowSeconds());
    s.setValue(QStringLiteral("run/program"), static_cast<int>(m_referenceDock->programKind()));
}

void MainWindow::resetLayout()
{
    restoreState(m_defaultState);
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        dock->show();
}

qft::QftDesignerWindow* MainWindow::qftDesigner() const
{
    return m_qftDesigner.data();
}

SessionBrowser* MainWindow::sessionBrowser() const { return m_sessionBrowser.data(); }

void MainWindow::openRobustness()
{
    if (!m_robustness) {
        m_robustness = new RobustnessWindow();
        m_robustness->setAttribute(Qt::WA_DeleteOnClose);
    }
    bringToFront(m_robustness);
}

CalibrateWindow* MainWindow::calibrateWindow() const { return m_calibrate.data(); }

void MainWindow::openCalibrate()
{
    if (!m_calibrate) {
        m_calibrate = new CalibrateWindow(m_workbench);
        m_calibrate->setAttribute(Qt::WA_DeleteOnClose);
        connect(m_calibrate, &CalibrateWindow::shaperChosen, this, &MainWindow::useCalibratedShaper);
    }
    bringToFront(m_calibrate);
}

void MainWindow::useCalibratedShaper(const ident::ShaperCandidate& candidate)
{
    // The measured modes replace the adaptive estimate (docs/identification.md, "Calibrate, then run").
    m_shapingDock->setAdaptiveOn(false);
    m_workbench->setAdaptive(false);
    const std::vector<ModeEntry> modes = modeEntries(candidate.modes);
    m_shapingDock->setModes(modes);
    m_shapingDock->setEiTolerance(candidate.spec.tolerableVibration);
    {
        const QSignalBlocker quiet(m_shapingDock);   // one design below, not one per control set
        m_shapingDock->setMethod(candidate.spec.method);
    }
    sendShaperDesign();
    if (!m_shapingDock->shaperOn())
        toggleShaper(true);
    if (modes.size() > std::size_t(ShapingDock::kMaxModes))
        showError(tr("The Shaping dock takes %1 modes: the shaper was designed for the lowest %1 of the %2 identified.")
                      .arg(ShapingDock::kMaxModes)
                      .arg(modes.size()));
}

void MainWindow::openQftDesigner()
{
    if (!m_qftDesigner) {
        m_qftDesigner = new qft::QftDesignerWindow();
        m_qftDesigner->setAttribute(Qt::WA_DeleteOnClose);
        connect(m_qftDesigner, &qft::QftDesignerWindow::designApplied, this, &MainWindow::applyLoopDesign);
        // the designer asks before a failing design goes to a running rig
        connect(m_workbench, &Workbench::runStarted, m_qftDesigner, [this] { m_qftDesigner->setRigRunning(true); });
        connect(m_workbench, &Workbench::runEnded, m_qftDesigner, [this] { m_qftDesigner->setRigRunning(false); });
    }
    m_qftDesigner->setRigRunning(m_workbench->isRunning());
    bringToFront(m_qftDesigner);
}

void MainWindow::applyLoopDesign(const posicast::qft::Controller& controller, const posicast::qft::Controller& prefilter)
{
    // the workbench says why it refuses on its problem signal: the designer shows it too
    QString refusal;
    const QMetaObject::Connection listening
        = connect(m_workbench, &Workbench::problem, this, [&refusal](const QString& text) { refusal = text; });
    const auto modes = m_workbench->setOuterLoop(prefilter.rational(), controller.rational());
    disconnect(listening);
    if (!modes) {
        if (m_qftDesigner)
            m_qftDesigner->showApplyResult(false, tr("Not applied: %1").arg(refusal));
        return;
    }
    // Offer the shaper redesign: the new closed loop's modes go into Shaping > Modes to shape, where
    // Apply modes designs the shaper for them.
    const std::vector<ModeEntry> entries = modeEntries(*modes, ShapingDock::kMaxModes);
    m_shapingDock->setModes(entries);
    statusBar()->showMessage(tr("New G and F sent to the rig (from the next tick). The new closed loop's %n mode(s) "
                                "are in Shaping > Modes to shape: Apply modes redesigns the shaper for them.",
                                nullptr, static_cast<int>(entries.size())),
                             15000);
    if (m_qftDesigner)
        m_qftDesigner->showApplyResult(true, tr("Applied: the rig runs the new G and F (from the next tick)."));
}

void MainWindow::openSessionBrowser()
{
    // One browser: a second Ctrl+B brings it to the front, up to date.
    if (!m_sessionBrowser) {
        m_sessionBrowser = new SessionBrowser(m_workbench->sessionLibrary());   // opens replay and comparison windows itself
        m_sessionBrowser->setAttribute(Qt::WA_DeleteOnClose);
        connect(m_sessionBrowser, &SessionBrowser::calibrateRequested, this, [this](qint64 sessionId) {
            const QString library = m_sessionBrowser->libraryPath();
            openCalibrate();
            if (!m_calibrate->identifySession(sessionId, library))
                showError(tr("Calibrate is busy with a calibration: open session %1 again when it is done.").arg(sessionId));
        });
    } else {
        m_sessionBrowser->reload();
    }
    bringToFront(m_sessionBrowser);
}

void MainWindow::openLabBrowser()
{
    auto* browser = new LabBrowser(QString(), m_workbench->sessionLibrary());   // the server of the lab settings
    browser->setAttribute(Qt::WA_DeleteOnClose);
    if (const storage::Recorder* recorder = m_workbench->recorder())
        browser->setRecordingSession(recorder->sessionId());
    browser->show();
}

void MainWindow::quit() { close(); }

void MainWindow::quitOnSignal(int signalNumber, const QString& signalName)
{
    if (m_workbench->recorder()) {
        const std::int64_t tick = m_workbench->framesReceived() > 0 ? std::int64_t(m_workbench->lastFrame().tick) : 0;
        m_workbench->addRecordingEvent({tick, storage::event_kind::kNote,
                                        QStringLiteral("{\"text\":\"interrupted: posicast received %1 (signal %2)\"}")
                                            .arg(signalName)
                                            .arg(signalNumber)
                                            .toStdString()});
    }
    statusBar()->showMessage(tr("%1 received: the run is stopped and the rig tripped before Posicast exits").arg(signalName));
    m_closeReason = Workbench::kTripSignal;
    quit();
}

void MainWindow::closeToolWindows()
{
    // The main window is the application: its tool windows (the QFT designer, Calibrate, the session
    // browser and the replay and comparison windows it opened, ...) close with it. Floating docks and
    // dialogs have a parent and are not among them.
    for (QWidget* top : QApplication::topLevelWidgets())
        if (top != this && !top->parentWidget() && top->isVisible() && !qobject_cast<MainWindow*>(top))
            top->close();
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    closeToolWindows();   // Calibrate among them: its excitation ends as on Stop
    m_workbench->shutDown(m_closeReason);   // the run ends and the rig is tripped, as on Stop
    if (m_workbench->isAwaitingStopAcknowledgement()) {
        // Until a serial rig has answered STOP or its timeout has passed (bounded, the event loop runs on);
        // showStopAcknowledgement() closes the window then.
        m_closeWhenAcknowledged = true;
        statusBar()->showMessage(tr("Closing once the rig has acknowledged STOP (at most %1 ms) ...")
                                     .arg(m_workbench->drivenSerialRig()->hello().timeoutMs));
        event->ignore();
        return;
    }
    saveSettings();
    event->accept();
}

// ---- running -----------------------------------------------------------------------------------------

void MainWindow::connectWorkbench()
{
    Workbench* w = m_workbench;
    connect(w, &Workbench::stateChanged, this, &MainWindow::showWorkbenchState);
    connect(w, &Workbench::connected, this, &MainWindow::showConnectedRig);
    connect(w, &Workbench::runStarted, this, &MainWindow::showRunStart);
    connect(w, &Workbench::framesArrived, this, &MainWindow::showFrames);
    connect(w, &Workbench::statisticsUpdated, m_statsDock, &StatsDock::showStatistics);
    connect(w, &Workbench::problem, this, &MainWindow::showError);
    connect(w, &Workbench::eventMarked, this, &MainWindow::markEvent);
    connect(w, &Workbench::runEnded, this, &MainWindow::showRunEnd);
    connect(w, &Workbench::recordNextRunChanged, this, &MainWindow::showRecordingState);
    connect(w, &Workbench::recordingChanged, this, [this](bool recording) {
        showRecordingState();
        if (!recording && m_sessionBrowser)
            m_sessionBrowser->reload();   // the session just closed shows at once (a serial run's once its STOP is answered)
    });
    connect(w, &Workbench::stopAcknowledgementChanged, this, &MainWindow::showStopAcknowledgement);
    connect(w, &Workbench::notice, this, [this](const QString& text, int timeoutMs) {
        statusBar()->showMessage(text, timeoutMs);
    });
}

rig::SerialRigOptions MainWindow::serialOptions() const
{
    rig::SerialRigOptions options;
    options.portName = m_rigDock->serialPort();
    options.baudRate = m_rigDock->serialBaudRate();
    return options;
}

bool MainWindow::connectRig(RigDock::RigChoice choice)
{
    m_rigDock->setRigChoice(choice);
    switch (choice) {
    case RigDock::RigChoice::SimulatedArm: return m_workbench->connectSimulated(Workbench::RigSource::SimulatedArm);
    case RigDock::RigChoice::SimulatedPendulum:
        return m_workbench->connectSimulated(Workbench::RigSource::SimulatedPendulum);
    case RigDock::RigChoice::SerialPort: return m_workbench->connectSerial(serialOptions());
    }
    return false;
}

void MainWindow::showConnectedRig()
{
    const engine::RigConfig& config = *m_workbench->rigConfig();
    const rig::RigInfo& info = m_workbench->rigInfo();
    // Start from the closed loop's own modes (the estimator takes over when adaptive is on).
    const std::vector<ModeEntry> modes = modeEntries(m_workbench->closedLoopModes());
    if (!modes.empty())
        m_shapingDock->setModes(modes);
    const QString unit = QString::fromStdString(info.channels[static_cast<std::size_t>(info.outputChannel)].unit);
    const double range = config.kind == engine::RigKind::Arm ? kArmKnobRangeRad : kPendulumKnobRangeM;
    m_referenceDock->setRange(-range, range, unit);
    m_banner->hide();
}

std::optional<engine::ExperimentConfig> MainWindow::experimentFromControls()
{
    ReferenceProgramChoice program;
    QString error;
    if (!m_referenceDock->program(program, error)) {
        showError(tr("Cannot start: %1").arg(error));
        return std::nullopt;
    }
    const engine::ReferenceProgram r = program.toReferenceProgram(m_referenceDock->knobValue());

    engine::ShaperSettings shaper;
    shaper.enabled = m_shapingDock->shaperOn();
    shaper.method = m_shapingDock->method();
    shaper.modes = engine::ModeSource::Custom;
    for (const ModeEntry& m : m_shapingDock->modes())
        shaper.customModes.push_back({m.naturalFrequencyRadS, m.damping});
    shaper.modeCount = static_cast<std::uint32_t>(shaper.customModes.size());
    shaper.eiTolerance = m_shapingDock->eiTolerance();

    engine::AdaptiveSettings adaptive;
    adaptive.enabled = m_shapingDock->adaptiveOn();
    adaptive.startS = m_shapingDock->postponeS();
    return Workbench::liveExperiment(r, shaper, adaptive);
}

bool MainWindow::startRun()
{
    if (m_workbench->isRunning())
        return true;
    const std::optional<engine::ExperimentConfig> experiment = experimentFromControls();
    if (!experiment)
        return false;
    // Start before Connect connects the rig the dock names first.
    if (!m_workbench->isConnected() && !m_workbench->isConnecting()) {
        if (m_rigDock->rigChoice() == RigDock::RigChoice::SerialPort)
            return m_workbench->connectSerial(serialOptions(), *experiment);
        if (!connectRig(m_rigDock->rigChoice()))
            return false;
    }
    m_workbench->setRealTimeSettings(m_statsDock->realTimeSettings());
    return m_workbench->start(*experiment);
}

void MainWindow::changeProgram()
{
    if (!m_workbench->isRunning())
        return;   // the next Start reads the dock
    ReferenceProgramChoice program;
    QString error;
    if (!m_referenceDock->program(program, error)) {
        m_referenceDock->showProgramRefused(error);
        return;
    }
    const engine::ReferenceProgram reference = program.toReferenceProgram(0.0);   // its start is the r commanded then
    const double rateHz = m_workbench->engine()->layout().sampleRateHz;
    Command command;
    try {
        const engine::RigConfig* rig = m_workbench->rigConfig();
        command = Command::setProgram(reference, rig ? engine::excitationBounds(*rig, rateHz) : engine::ExcitationBounds{});
    } catch (const std::exception& e) {
        m_referenceDock->showProgramRefused(QString::fromUtf8(e.what()));
        return;
    }
    if (post(command)) {
        const double changeS = double(m_workbench->lastFrame().tick + 1) / rateHz;
        m_referenceDock->showProgramApplied(changeS);
        m_referenceDock->followProgram(reference, changeS);
    }
}

void MainWindow::showRunStart()
{
    engine::Engine& engine = *m_workbench->engine();
    const rig::RigInfo& info = engine.pipeline().rigInfo();
    // Eq. 19's desired acceleration belongs to the arm's reference model (seed 000); the pendulum's outer
    // loop follows F and G instead, so it is not drawn there.
    m_plots->startRun(engine.layout(), {info.outputChannel != info.positionChannel, info.closesInnerLoop,
                                        m_workbench->isSerial()});
    m_batchesShown = 0;
    m_statsDock->clear();
    m_banner->hide();
    m_referenceDock->setRunning(true);
    m_referenceDock->followProgram(engine.pipeline().experiment().reference, 0.0);
    m_referenceDock->showCommandedReference(engine.pipeline().experiment().reference.initial);
    showDelayedInputPlot();
    if (m_shapingDock->frozen())
        engine.post(Command::of(Kind::Freeze));
    m_sentDesign = engine.pipeline().initialShaper();
    showShaperDesign(m_sentDesign);
}

void MainWindow::showRunEnd()
{
    m_plots->refresh();   // the last frames, whatever the repaint rate skipped
    m_referenceDock->setRunning(false);
}

void MainWindow::markEvent(std::uint64_t tick, Workbench::RunEvent kind, const QString& text)
{
    using E = Workbench::RunEvent;
    switch (kind) {
    case E::EmergencyStop: m_plots->addEvent(tick, tr("EMERGENCY STOP"), QColor(198, 40, 40)); break;
    case E::RigFault: m_plots->addEvent(tick, tr("rig fault"), QColor(198, 40, 40)); break;
    case E::ShaperChanged: m_plots->addEvent(tick, tr("shaper: %1").arg(text), QColor(0, 114, 178)); break;
    case E::OuterLoopChanged: m_plots->addEvent(tick, tr("new G, F"), QColor(204, 121, 167)); break;
    case E::ProgramChanged: m_plots->addEvent(tick, tr("program: %1").arg(text), QColor(0, 158, 115)); break;
    case E::StopAcknowledgement:   // short on the plots: the dock and the status bar say the rest (text)
        if (m_workbench->stopAcknowledgement() == Workbench::StopAcknowledgement::Missing)
            m_plots->addEvent(tick, tr("no STOP acknowledgement"), QColor(198, 40, 40));
        else
            m_plots->addEvent(tick, tr("STOP acknowledged"), QColor(0, 114, 178));
        break;
    }
}

void MainWindow::showRecordingState()
{
    const bool recording = m_workbench->recorder() != nullptr;
    if (recording) {
        m_recIndicator->setText(tr("● REC"));
        m_recIndicator->setStyleSheet(QStringLiteral("color: white; background: #c62828; font-weight: bold; padding: 0 6px;"));
        m_recIndicator->setToolTip(tr("This run is being recorded into %1").arg(m_workbench->sessionLibrary()));
    } else if (m_workbench->recordEveryRun() || m_workbench->recordNextRun()) {
        m_recIndicator->setText(m_workbench->recordEveryRun() ? tr("○ REC every run") : tr("○ REC next run"));
        m_recIndicator->setStyleSheet(QStringLiteral("color: #c62828; font-weight: bold; padding: 0 6px;"));
        m_recIndicator->setToolTip(tr("The next run will be recorded (Sessions menu)"));
    } else {
        m_recIndicator->setText(tr("not recording"));
        m_recIndicator->setStyleSheet(QStringLiteral("color: palette(mid); padding: 0 6px;"));
        m_recIndicator->setToolTip(tr("Sessions > Record the next run (Ctrl+R) or Record every run (Ctrl+Shift+R)"));
    }
}

void MainWindow::showDelayedInputPlot()
{
    // T and K1 are the delayed-input shaper's (seed 000 Eq. 17-18): a ZV shaper.
    m_plots->setDelayedInputShown(m_shapingDock->method() == control::ShaperMethod::Zv);
}

void MainWindow::stopRun() { m_workbench->stop(); }

void MainWindow::emergencyStop() { m_workbench->emergencyStop(); }

void MainWindow::refresh() { m_workbench->refresh(); }

void MainWindow::showWorkbenchState(Workbench::State state, const QString& detail)
{
    using S = Workbench::State;
    const bool running = state == S::Running || state == S::EmergencyStopped;
    const bool connecting = state == S::Connecting;
    m_actConnect->setEnabled(!running && !connecting);
    m_actStart->setEnabled(!running);
    m_actStop->setEnabled(running);
    m_actRecord->setEnabled(!running);   // the choice is made before a run
    m_actRecordEvery->setEnabled(!running);
    m_rigDock->setState(state, detail);
    if (state == S::EmergencyStopped) {
        showEmergencyStopBanner();
        return;
    }
    if (m_emergencyBannerShown) {   // the run it spoke of has ended: Stop (or a fault) said the rest
        m_emergencyBannerShown = false;
        m_banner->hide();
    }
    if (state == S::LinkLost)
        showError(detail);
}

void MainWindow::showEmergencyStopBanner()
{
    using A = Workbench::StopAcknowledgement;
    const QString next = tr("Stop (Shift+F5), check the rig, then start a new run.");
    QString text;
    switch (m_workbench->stopAcknowledgement()) {
    case A::None: text = tr("EMERGENCY STOP: the rig holds its safe state until this run ends."); break;
    case A::Waiting: text = tr("EMERGENCY STOP: STOP sent to the rig, waiting for its acknowledgement."); break;
    case A::Acknowledged:
        text = tr("EMERGENCY STOP: %1; it holds its safe state until this run ends.").arg(m_workbench->stopAcknowledgementText());
        break;
    case A::Missing: text = tr("EMERGENCY STOP: %1.").arg(m_workbench->stopAcknowledgementText()); break;
    }
    m_banner->showMessage(MessageBanner::Kind::Warning, text + QLatin1Char(' ') + next);
    m_emergencyBannerShown = true;
}

void MainWindow::showStopAcknowledgement(Workbench::StopAcknowledgement state, const QString& text)
{
    using A = Workbench::StopAcknowledgement;
    m_rigDock->showStopAcknowledgement(text, state == A::Missing);
    if (m_workbench->state() == Workbench::State::EmergencyStopped)
        showEmergencyStopBanner();
    else if (state == A::Missing)   // the rig may not be safe yet: said where it cannot be missed
        m_banner->showMessage(MessageBanner::Kind::Warning, tr("The rig did not answer STOP: %1.").arg(text));
    if (state == A::Waiting)
        statusBar()->showMessage(text);
    if (m_closeWhenAcknowledged && state != A::Waiting) {
        m_closeWhenAcknowledged = false;
        QMetaObject::invokeMethod(this, &QWidget::close, Qt::QueuedConnection);
    }
}

void MainWindow::toggleShaper(bool on)
{
    m_shapingDock->setShaperOn(on);
    m_actShaper->setChecked(on);
    post(Command::of(on ? Kind::ShaperOn : Kind::ShaperOff));
    if (on && m_shapingDock->method() == control::ShaperMethod::Off)
        statusBar()->showMessage(tr("Shaper on, but the method is Off: choose a method to shape r"), 5000);
    else
        statusBar()->showMessage(on ? tr("Shaper on") : tr("Shaper off"), 2000);
}

engine::ShaperSpec MainWindow::shaperSpecFromDock() const
{
    engine::ShaperSpec spec;
    spec.method = m_shapingDock->method();
    const std::vector<ModeEntry> modes = m_shapingDock->modes();
    spec.modeCount = static_cast<std::uint32_t>(std::min<std::size_t>(modes.size(), engine::kMaxShaperModes));
    for (std::size_t i = 0; i < spec.modeCount; ++i)
        spec.modes[i] = {modes[i].naturalFrequencyRadS, modes[i].damping};
    spec.eiTolerance = m_shapingDock->eiTolerance();
    return spec;
}

void MainWindow::sendShaperDesign()
{
    Command command;
    try {
        command = Command::setShaper(shaperSpecFromDock());
    } catch (const std::exception& e) {
        showError(tr("Shaper not changed: %1").arg(QString::fromLocal8Bit(e.what())));
        return;
    }
    post(command);
    m_sentDesign = command;
    showShaperDesign(command);
    showDelayedInputPlot();
    statusBar()->showMessage(tr("Shaper designed: %1").arg(m_designText), 6000);
}

namespace {

QString methodTitle(control::ShaperMethod method)
{
    return QCoreApplication::translate("posicast::control", control::shaperMethodInfo(method).label.data());
}

// The residual vibration of sequence on the design mode's damping, omega from 2 % of the first mode to
// 1.5 times the highest (so that every shaped mode is in view) [rad/s].
std::vector<QPointF> sensitivityPoints(const control::ImpulseSequence& sequence, const control::Mode& design,
                                       double highestRadS)
{
    std::vector<QPointF> curve;
    const double toRatio = 1.5 * highestRadS / design.naturalFrequency + 0.5;
    for (const control::SensitivityPoint& p : control::sensitivityCurve(sequence, design, 0.02, toRatio, 400))
        curve.emplace_back(p.frequencyRatio * design.naturalFrequency, p.residualVibration);
    return curve;
}

} // namespace

void MainWindow::showShaperDesign(const Command& setShaper)
{
    const engine::ShaperSpec& spec = setShaper.shaper;
    m_shownDesign = setShaper;
    if (spec.method == control::ShaperMethod::Off) {
        m_shapingDock->showNoSequence(tr("Shaping off: r passes unchanged"));
        m_displayedDesignFrequency = 0.0;
        m_designText = tr("Off: r passes unchanged.");
        updateInUse();
        return;
    }
    if (spec.method == control::ShaperMethod::PoleZero || spec.modeCount == 0) {
        m_shapingDock->showNoSequence(tr("Pole/zero: a filter, no impulses"));
        m_displayedDesignFrequency = 0.0;
        m_designText = tr("Pole/zero cancellation (seed 000 Eq. 12) for ωn = %1 rad/s, ζ = %2: A = %3, B = %4 s.")
                           .arg(localeNumber(spec.modes[0].naturalFrequency, 'f', 2), localeNumber(spec.modes[0].damping, 'f', 3),
                                localeNumber(setShaper.poleZeroA, 'f', 3), localeNumber(setShaper.poleZeroB, 'f', 4));
        updateInUse();
        return;
    }
    std::vector<QPointF> impulses;
    for (const control::Impulse& i : setShaper.impulses.impulses())
        impulses.emplace_back(i.time, i.amplitude);
    const control::Mode& design = spec.modes[0];
    double highest = design.naturalFrequency;
    std::vector<double> modeFrequencies;
    QStringList modeTexts;
    for (std::size_t i = 0; i < spec.modeCount; ++i) {
        highest = std::max(highest, spec.modes[i].naturalFrequency);
        modeFrequencies.push_back(spec.modes[i].naturalFrequency);
        modeTexts << localeNumber(spec.modes[i].naturalFrequency, 'f', 1);
    }
    // The shaper in use, then two other impulse methods on the same modes for comparison.
    std::vector<SensitivityCurve> curves{{methodTitle(spec.method), sensitivityPoints(setShaper.impulses, design, highest)}};
    for (control::ShaperMethod other : {control::ShaperMethod::Zv, control::ShaperMethod::Zvd, control::ShaperMethod::Ei}) {
        if (other == spec.method || curves.size() > 2)
            continue;
        engine::ShaperSpec alternative = spec;
        alternative.method = other;
        try {
            curves.push_back({methodTitle(other), sensitivityPoints(Command::setShaper(alternative).impulses, design, highest)});
        } catch (const std::exception&) {
            // A method that cannot be designed for these modes is left out of the comparison.
        }
    }
    m_displayedDesignFrequency = design.naturalFrequency;
    m_displayedDesignDamping = design.damping;
    const double estimate = m_workbench->framesReceived() > 0
                                ? channelValue(m_workbench->lastFrame(), m_workbench->engine()->layout(),
                                               engine::channel::kNaturalFrequency)
                                : 0.0;
    m_shapingDock->showShaper(impulses, curves, modeFrequencies, spec.eiTolerance, estimate);
    const double duration = impulses.empty() ? 0.0 : impulses.back().x();
    m_designText = tr("%1 on %n mode(s) (ωn = %2 rad/s): %3 impulses over %4 s.", nullptr, static_cast<int>(spec.modeCount))
                       .arg(methodTitle(spec.method), modeTexts.join(QStringLiteral(", ")))
                       .arg(impulses.size())
                       .arg(localeNumber(duration, 'f', 3));
    updateInUse();
}

void MainWindow::updateInUse()
{
    // What runs, from the last frame's flags: the design shown, and why it is (or is not) the estimate's.
    const bool running = m_workbench->isRunning() && m_workbench->framesReceived() > 0;
    const std::uint32_t flags = running ? m_workbench->lastFrame().flags : 0u;
    QString text = m_designText;
    bool warning = false;
    if (!m_shapingDock->shaperOn())
        text = tr("Shaper OFF: the raw r drives the loop. Ready: %1").arg(text);
    else if (running)
        text = tr("In use: %1").arg(text);
    if (running && m_shapingDock->adaptiveOn()) {
        const engine::Frame& last = m_workbench->lastFrame();
        const engine::AdaptiveSettings& guards = m_workbench->engine()->pipeline().experiment().adaptive;
        if (flags & engine::kShaperRefused) {
            text += QLatin1Char(' ') + tr("Refused: the estimate (ωn = %1 rad/s, ζ = %2) cannot be designed for; the last good design stays.")
                                           .arg(localeNumber(last.values[engine::kChanNaturalFrequency], 'f', 2),
                                                localeNumber(last.values[engine::kChanDamping], 'f', 3));
            warning = true;
        } else if (flags & engine::kShaperHeld) {
            const bool dampingGuard = std::abs(last.values[engine::kChanDamping]) >= guards.maximumDamping - 1e-9;
            text += QLatin1Char(' ')
                    + (dampingGuard ? tr("Held: the estimate sits at the guard ζ = ζmax = %1 (an almost do-nothing shaper); the last good design stays.")
                                          .arg(localeNumber(guards.maximumDamping, 'f', 2))
                                    : tr("Held: the estimate sits at the guard A = A_min = %1; the last good design stays.")
                                          .arg(localeNumber(guards.minimumA, 'g', 3)));
            warning = true;
        } else if (flags & engine::kEstimatesFrozen) {
            text += QLatin1Char(' ') + tr("Frozen: estimates and tuning held (clear Freeze to adapt again).");
        } else if (m_shownDesign.shaper.method != control::ShaperMethod::Off) {
            text += QLatin1Char(' ') + tr("Mode 1 follows the estimate (adaptive).");
        }
    } else if (running && !m_shapingDock->adaptiveOn()) {
        text += QLatin1Char(' ') + tr("Fixed design (adaptive off).");
    }
    m_shapingDock->showInUse(text, warning);
}

void MainWindow::updateAdaptiveDisplay()
{
    // The worker retunes the shaper from the estimate; redraw its sequence when the estimate has moved.
    const engine::FrameLayout& layout = m_workbench->engine()->layout();
    const engine::Frame& last = m_workbench->lastFrame();
    if (m_shapingDock->method() == control::ShaperMethod::PoleZero)
        return;
    const double wn = channelValue(last, layout, engine::channel::kNaturalFrequency);
    const double zeta = channelValue(last, layout, engine::channel::kDamping);
    // While the worker holds or refuses a redesign, the sequence shown is still the one in use.
    if (!(last.flags & engine::kAdaptiveOn) || (last.flags & engine::kEstimatesFrozen)
        || (last.flags & (engine::kShaperHeld | engine::kShaperRefused))
        || m_displayedDesignFrequency <= 0.0 || !control::isDesignable({wn, zeta}))
        return;
    if (std::abs(wn - m_displayedDesignFrequency) < 0.01 * m_displayedDesignFrequency
        && std::abs(zeta - m_displayedDesignDamping) < 0.005)
        return;
    // Redesigning and redrawing the two shaper charts is the window's dearest update after the plots: while
    // the estimate moves it is done at most every kRetunedDesignRedrawMs (docs/gui.md "CPU use").
    if (m_retunedDesignShown.isValid() && m_retunedDesignShown.elapsed() < kRetunedDesignRedrawMs)
        return;
    m_retunedDesignShown.start();
    // The worker retunes the first mode to the estimate and keeps the others (control/adaptive_tuner.hpp).
    engine::ShaperSpec spec = shaperSpecFromDock();
    spec.modeCount = std::max<std::uint32_t>(spec.modeCount, 1);
    spec.modes[0] = {wn, zeta};
    try {
        showShaperDesign(Command::setShaper(spec));
    } catch (const std::exception&) {
        // An estimate outside what the method can design for: keep showing the last sequence.
    }
}

void MainWindow::showFrames(const std::vector<engine::Frame>& frames)
{
    for (const engine::Frame& frame : frames)
        m_plots->append(frame);
    // Frames are drained at 40 Hz (the worker's queue stays short); the plots repaint at 20 Hz and the
    // readouts at 10 Hz: smooth enough to watch and read, within the GUI thread's budget (docs/gui.md
    // "CPU use": painting the plots is most of it).
    ++m_batchesShown;
    if (m_batchesShown % kPlotEveryBatches == 0)
        m_plots->refresh();
    if (m_batchesShown % kReadoutsEveryBatches != 0)
        return;
    const engine::Frame& last = frames.back();
    m_referenceDock->showCommandedReference(last.values[engine::kChanReference]);
    const engine::FrameLayout& layout = m_workbench->engine()->layout();
    m_referenceDock->showRunTime(double(last.tick + 1) / layout.sampleRateHz);
    namespace ch = engine::channel;
    ShapingDock::Estimates e;
    e.a = channelValue(last, layout, ch::kEstimateA);
    e.b = channelValue(last, layout, ch::kEstimateB);
    e.naturalFrequencyRadS = channelValue(last, layout, ch::kNaturalFrequency);
    e.damping = channelValue(last, layout, ch::kDamping);
    e.delayS = channelValue(last, layout, ch::kDelay);
    e.gainK1 = channelValue(last, layout, ch::kGainK1);
    m_shapingDock->showEstimates(e);
    updateAdaptiveDisplay();
    updateInUse();
}

void MainWindow::showError(const QString& text)
{
    m_banner->showMessage(MessageBanner::Kind::Error, text);
    statusBar()->showMessage(text, 8000);
}

void MainWindow::showAbout()
{
    AboutDialog dialog(this);
    dialog.exec();
}

} // namespace posicast::ui
