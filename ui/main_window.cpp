#include "ui/main_window.hpp"

#include "core/control/impulse_shapers.hpp"
#include "core/engine/modal.hpp"
#include "core/engine/pipeline.hpp"
#include "core/qft/controller.hpp"
#include "core/rig/serial_rig.hpp"
#include "core/storage/engine_recording.hpp"
#include "core/storage/session_store.hpp"
#include "ui/about_dialog.hpp"
#include "ui/docks/reference_dock.hpp"
#include "ui/docks/shaping_dock.hpp"
#include "ui/docks/stats_dock.hpp"
#include "ui/message_banner.hpp"
#include "ui/plots/live_plots.hpp"
#include "ui/plots/plot_timeline.hpp"
#include "ui/qft/qft_designer_window.hpp"
#include "ui/sessions/session_browser.hpp"

#include <QApplication>
#include <QCloseEvent>
#include <QMenuBar>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

#include <algorithm>
#include <array>
#include <cmath>

namespace posicast::ui {

namespace {

using engine::Command;
using Kind = engine::Command::Kind;

constexpr double kRunLengthS = 24.0 * 3600.0;   // a live run lasts until Stop
constexpr int kStatisticsEvery = 10;            // refreshes between statistics updates (4 Hz)
constexpr double kStepProgramS = 3600.0;        // the step program repeats for an hour, then holds
constexpr std::size_t kMaxStepLevels = 20000;

// The knob's span for each rig, in its position unit: the arm's shaft [rad], the pendulum's payload [m].
constexpr double kArmKnobRangeRad = 1.5;
constexpr double kPendulumKnobRangeM = 0.5;

engine::ShaperMethod engineMethod(ShapingDock::Method m)
{
    switch (m) {
    case ShapingDock::Method::Off: return engine::ShaperMethod::Off;
    case ShapingDock::Method::ZV: return engine::ShaperMethod::ZV;
    case ShapingDock::Method::ZVD: return engine::ShaperMethod::ZVD;
    case ShapingDock::Method::ZVDD: return engine::ShaperMethod::ZVDD;
    case ShapingDock::Method::EI: return engine::ShaperMethod::EI;
    case ShapingDock::Method::MultiMode: return engine::ShaperMethod::ZVD;   // seed 001: ZVD per mode, convolved
    case ShapingDock::Method::PoleZero: return engine::ShaperMethod::PoleZero;
    }
    return engine::ShaperMethod::Off;
}

double channelValue(const engine::Frame& f, const engine::FrameLayout& layout, const char* name)
{
    const int i = layout.indexOf(name);
    return i >= 0 && static_cast<std::uint32_t>(i) < f.channelCount ? f.values[static_cast<std::size_t>(i)]
                                                                    : std::nan("");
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

    createDocks();
    createActions();
    createMenus();

    m_refreshTimer = new QTimer(this);
    m_refreshTimer->setInterval(kRefreshIntervalMs);
    m_refreshTimer->setTimerType(Qt::PreciseTimer);
    connect(m_refreshTimer, &QTimer::timeout, this, &MainWindow::refresh);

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
    if (m_engine)
        m_engine->stop();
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

    connect(m_shapingDock, &ShapingDock::shaperToggled, this, &MainWindow::toggleShaper);
    connect(m_shapingDock, &ShapingDock::shaperDesignRequested, this, &MainWindow::sendShaperDesign);
    connect(m_shapingDock, &ShapingDock::adaptiveToggled, this, [this](bool on) {
        m_resumeAdaptationAtTick.reset();
        post(Command::of(on ? Kind::AdaptiveOn : Kind::AdaptiveOff));
    });
    connect(m_shapingDock, &ShapingDock::freezeToggled, this,
            [this](bool frozen) { post(Command::of(frozen ? Kind::Freeze : Kind::Unfreeze)); });
    connect(m_shapingDock, &ShapingDock::resetRequested, this, [this] {
        if (post(Command::of(Kind::ResetEstimates)))
            statusBar()->showMessage(tr("Estimates reset to their initial values"), 4000);
    });
    connect(m_shapingDock, &ShapingDock::postponeRequested, this, [this](double seconds) {
        if (!m_engine || !m_engine->isRunning()) {
            statusBar()->showMessage(tr("Adaptation will wait %1 s after the start of the next run").arg(seconds), 5000);
            return;
        }
        if (post(Command::of(Kind::AdaptiveOff))) {
            m_resumeAdaptationAtTick = m_lastFrame.tick + static_cast<std::uint64_t>(
                                                              std::llround(seconds * m_engine->layout().sampleRateHz));
            statusBar()->showMessage(tr("Adaptation postponed for %1 s").arg(seconds), 5000);
        }
    });

    connect(m_referenceDock, &ReferenceDock::referenceSet, this,
            [this](double value) { post(Command::of(Kind::SetReference, value)); });
    connect(m_referenceDock, &ReferenceDock::programResumed, this,
            [this] { post(Command::of(Kind::ResumeProgram)); });
}

void MainWindow::createActions()
{
    m_actConnect = new QAction(tr("&Connect"), this);
    m_actConnect->setObjectName(QStringLiteral("actionConnect"));
    m_actConnect->setShortcut(QKeySequence(tr("Ctrl+K")));
    connect(m_actConnect, &QAction::triggered, this, [this] { connectRig(m_rigDock->rigChoice()); });

    m_actStart = new QAction(tr("&Start"), this);
    m_actStart->setObjectName(QStringLiteral("actionStart"));
    m_actStart->setShortcut(QKeySequence(Qt::Key_F5));
    m_actStart->setToolTip(tr("Start a run on the rig (F5)"));
    connect(m_actStart, &QAction::triggered, this, &MainWindow::startRun);

    m_actStop = new QAction(tr("St&op"), this);
    m_actStop->setObjectName(QStringLiteral("actionStop"));
    m_actStop->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F5));
    m_actStop->setToolTip(tr("Stop the run (Shift+F5)"));
    connect(m_actStop, &QAction::triggered, this, &MainWindow::stopRun);

    m_actShaper = new QAction(tr("S&haper on"), this);
    m_actShaper->setObjectName(QStringLiteral("actionShaper"));
    m_actShaper->setCheckable(true);
    m_actShaper->setShortcut(QKeySequence(Qt::Key_F2));
    m_actShaper->setShortcutContext(Qt::ApplicationShortcut);
    m_actShaper->setToolTip(tr("Shaped or raw reference into the loop (F2)"));
    connect(m_actShaper, &QAction::triggered, this, &MainWindow::toggleShaper);

    m_actEmergency = new QAction(tr("&EMERGENCY STOP"), this);
    m_actEmergency->setObjectName(QStringLiteral("actionEmergencyStop"));
    m_actEmergency->setShortcut(QKeySequence(Qt::Key_Escape));
    m_actEmergency->setShortcutContext(Qt::ApplicationShortcut);
    m_actEmergency->setToolTip(tr("Put the rig in its safe state at once (Esc)"));
    connect(m_actEmergency, &QAction::triggered, this, &MainWindow::emergencyStop);

    m_actRecord = new QAction(tr("&Record"), this);
    m_actRecord->setObjectName(QStringLiteral("actionRecord"));
    m_actRecord->setCheckable(true);
    m_actRecord->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    m_actRecord->setToolTip(tr("Record the next run as a session in the library (Ctrl+R)"));

    m_actLive = new QAction(tr("&Live plots"), this);
    m_actLive->setObjectName(QStringLiteral("actionLive"));
    m_actLive->setCheckable(true);
    m_actLive->setChecked(true);
    m_actLive->setShortcut(QKeySequence(Qt::Key_F9));
    m_actLive->setToolTip(tr("Follow the newest data, or pause the plots to inspect them (F9)"));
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
    setRunning(false);
}

void MainWindow::createMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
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
    for (QDockWidget* dock : {static_cast<QDockWidget*>(m_rigDock), static_cast<QDockWidget*>(m_shapingDock),
                              static_cast<QDockWidget*>(m_referenceDock), static_cast<QDockWidget*>(m_statsDock)})
        m_viewMenu->addAction(dock->toggleViewAction());
    m_viewMenu->addSeparator();
    m_viewMenu->addAction(tr("Reset &layout"), this, &MainWindow::resetLayout);

    QMenu* tools = menuBar()->addMenu(tr("&Tools"));
    QAction* qft = tools->addAction(tr("&QFT designer..."), this, &MainWindow::openQftDesigner);
    qft->setObjectName(QStringLiteral("actionQftDesigner"));
    qft->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));

    QMenu* sessions = menuBar()->addMenu(tr("Sess&ions"));
    sessions->addAction(m_actRecord);
    QAction* browse = sessions->addAction(tr("&Browse sessions..."), this, &MainWindow::openSessionBrowser);
    browse->setObjectName(QStringLiteral("actionBrowseSessions"));
    browse->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_B));

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* about = help->addAction(tr("&About Posicast"), this, &MainWindow::showAbout);
    about->setObjectName(QStringLiteral("actionAbout"));
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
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
    m_shapingDock->setMethod(static_cast<ShapingDock::Method>(
        s.value(QStringLiteral("run/method"), static_cast<int>(ShapingDock::Method::ZV)).toInt()));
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
    s.setValue(QStringLiteral("run/method"), static_cast<int>(m_shapingDock->method()));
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

void MainWindow::startRecording(const engine::ExperimentConfig& experiment)
{
    if (m_sessionLibrary.isEmpty())
        m_sessionLibrary = QString::fromStdString(storage::defaultDatabasePath());
    try {
        // A write error arrives on the recorder's thread; the message is shown from the GUI thread.
        QPointer<MainWindow> self(this);
        m_recorder = storage::startEngineRecording(
            m_sessionLibrary.toStdString(),
            m_rigConfig->kind == engine::RigKind::Arm ? QStringLiteral("arm") : QStringLiteral("pendulum"), *m_rigConfig,
            experiment, false, *m_engine, {"gui"}, [self](const std::string& message) {
                QMetaObject::invokeMethod(qApp, [self, text = QString::fromStdString(message)] {
                    if (self)
                        self->showError(tr("Recording stopped: %1. What was written is kept.").arg(text));
                }, Qt::QueuedConnection);
            });
        m_actRecord->setEnabled(false);
    } catch (const std::exception& e) {
        showError(tr("Cannot record: %1. The run goes on unrecorded.").arg(QString::fromUtf8(e.what())));
    }
}

void MainWindow::finishRecording()
{
    if (!m_recorder)
        return;
    if (m_engine)
        storage::recordTiming(*m_recorder, m_engine->statistics());   // the run's timing, kept with the session
    m_recorder->stop();
    if (!m_recorder->failed())
        statusBar()->showMessage(tr("Recorded session %1 (%2 frames) in %3")
                                     .arg(m_recorder->sessionId())
                                     .arg(m_recorder->framesCommitted())
                                     .arg(m_sessionLibrary), 10000);
    m_recorder.reset();
    m_actRecord->setEnabled(true);
}

qft::QftDesignerWindow* MainWindow::qftDesigner() const
{
    return m_qftDesigner.data();
}

void MainWindow::openQftDesigner()
{
    if (!m_qftDesigner) {
        m_qftDesigner = new qft::QftDesignerWindow();
        m_qftDesigner->setAttribute(Qt::WA_DeleteOnClose);
        connect(m_qftDesigner, &qft::QftDesignerWindow::designApplied, this, &MainWindow::applyLoopDesign);
    }
    m_qftDesigner->show();
    m_qftDesigner->raise();
    m_qftDesigner->activateWindow();
}

void MainWindow::applyLoopDesign(const posicast::qft::Controller& controller, const posicast::qft::Controller& prefilter)
{
    if (!m_engine || !m_engine->isRunning()) {
        showError(tr("Start a rig first: the design goes to the running rig's outer loop."));
        return;
    }
    if (m_engine->pipeline().rigInfo().closesInnerLoop) {
        showError(tr("This rig closes its own loop: there is no outer loop to send G and F to."));
        return;
    }
    using posicast::qft::descending;
    const posicast::qft::Rational g = controller.rational();
    const posicast::qft::Rational f = prefilter.rational();
    engine::RigConfig withNewLoop = *m_rigConfig;
    withNewLoop.prefilter = {descending(f.num), descending(f.den)};
    withNewLoop.controller = {descending(g.num), descending(g.den)};
    try {
        if (!post(engine::Command::setOuterLoop(withNewLoop.prefilter, withNewLoop.controller,
                                                m_engine->layout().sampleRateHz)))
            return;
    } catch (const std::invalid_argument& e) {
        showError(tr("Cannot use this design on the rig: %1").arg(QString::fromUtf8(e.what())));
        return;
    }
    m_rigConfig = withNewLoop;   // later runs start with the new loop too
    // Offer the shaper redesign: the new closed loop's modes go into Shaping > Modes to shape, where
    // Apply modes designs the shaper for them.
    std::vector<ModeEntry> entries;
    for (const control::Mode& m : engine::closedLoopModes(withNewLoop))
        if (entries.size() < 4)
            entries.push_back({m.naturalFrequency, m.damping});
    m_shapingDock->setModes(entries);
    statusBar()->showMessage(tr("New G and F sent to the rig (from the next tick). The new closed loop's %n mode(s) "
                                "are in Shaping > Modes to shape: Apply modes redesigns the shaper for them.",
                                nullptr, static_cast<int>(entries.size())),
                             15000);
}

void MainWindow::openSessionBrowser()
{
    if (m_sessionLibrary.isEmpty())
        m_sessionLibrary = QString::fromStdString(storage::defaultDatabasePath());
    auto* browser = new SessionBrowser(m_sessionLibrary);   // opens replay and comparison windows itself
    browser->setAttribute(Qt::WA_DeleteOnClose);
    browser->show();
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    stopRun();
    saveSettings();
    event->accept();
}

// ---- running -----------------------------------------------------------------------------------------

bool MainWindow::connectRig(RigDock::RigChoice choice)
{
    if (m_engine && m_engine->isRunning()) {
        statusBar()->showMessage(tr("Stop the run before connecting another rig"), 5000);
        return false;
    }
    m_rigDock->setRigChoice(choice);
    // A serial port is held by one rig at a time: let the last run's rig go first.
    if (m_drivenSerialRig) {
        m_engine.reset();
        m_drivenSerialRig = nullptr;
    }
    m_serialRig.reset();
    try {
        std::unique_ptr<rig::Rig> probe;
        if (choice == RigDock::RigChoice::SerialPort) {
            rig::SerialRigOptions options;
            options.portName = m_rigDock->serialPort();
            options.baudRate = m_rigDock->serialBaudRate();
            if (options.portName.isEmpty())
                throw std::runtime_error(tr("choose or type a serial port").toStdString());
            statusBar()->showMessage(tr("Connecting to %1 ...").arg(options.portName));
            QApplication::setOverrideCursor(Qt::WaitCursor);
            try {
                m_serialRig = std::make_unique<rig::SerialRig>(options);   // waits up to connectTimeoutS for HELLO
            } catch (...) {
                QApplication::restoreOverrideCursor();
                throw;
            }
            QApplication::restoreOverrideCursor();
            // The model to design from is the one the rig names in its HELLO (as posicast-cli run does).
            m_rigConfig = engine::loadRigConfig(QString::fromStdString(m_serialRig->info().name));
        } else {
            m_rigConfig = engine::loadRigConfig(choice == RigDock::RigChoice::SimulatedArm ? QStringLiteral("builtin:arm")
                                                                                          : QStringLiteral("builtin:pendulum"));
            probe = engine::makeRig(*m_rigConfig, 1);
        }
        const rig::RigInfo& info = m_serialRig ? m_serialRig->info() : probe->info();
        const bool arm = m_rigConfig->kind == engine::RigKind::Arm;
        // Start from the closed loop's own modes (the estimator takes over when adaptive is on).
        std::vector<ModeEntry> modes;
        for (const control::Mode& m : engine::closedLoopModes(*m_rigConfig))
            modes.push_back({m.naturalFrequency, m.damping});
        if (!modes.empty())
            m_shapingDock->setModes(modes);
        const QString unit = QString::fromStdString(
            info.channels[static_cast<std::size_t>(info.outputChannel)].unit);
        const double range = arm ? kArmKnobRangeRad : kPendulumKnobRangeM;
        m_referenceDock->setRange(-range, range, unit);
        m_rigDock->setState(RigDock::State::Connected,
                            tr("%1: %2 Hz, %n mode(s) below 100 rad/s", "", static_cast<int>(
                                std::count_if(modes.begin(), modes.end(),
                                              [](const ModeEntry& m) { return m.naturalFrequencyRadS < 100.0; })))
                                .arg(QString::fromStdString(info.description))
                                .arg(info.sampleRateHz, 0, 'f', 0));
    } catch (const std::exception& e) {
        m_rigConfig.reset();
        m_serialRig.reset();
        m_rigDock->setState(RigDock::State::Disconnected, QString());
        showError(tr("Cannot connect the rig: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
    m_banner->hide();
    statusBar()->showMessage(tr("Connected; press Start (F5) to run"), 5000);
    setRunning(false);
    return true;
}

engine::ExperimentConfig MainWindow::experimentFromControls(QString& error) const
{
    engine::ExperimentConfig ex;
    ex.source = QStringLiteral("gui");
    ex.durationS = kRunLengthS;
    ex.seed = 1;

    ReferenceProgramChoice program;
    if (!m_referenceDock->program(program, error))
        return ex;
    using P = engine::ReferenceProgram::Kind;
    auto& r = ex.reference;
    r.initial = m_referenceDock->knobValue();
    switch (program.kind) {
    case ReferenceProgramChoice::Kind::Knob: r.kind = P::Knob; break;
    case ReferenceProgramChoice::Kind::Steps:
        r.kind = P::Steps;
        r.startS = 1.0;
        r.intervalS = program.intervalS;
        // 0, +s, 0, -s, ... for as long as the run lasts (the program holds its last level).
        for (double t = 0.0; t < kStepProgramS && r.levels.size() < kMaxStepLevels; t += program.intervalS)
            r.levels.push_back(std::array{program.stepSize, 0.0, -program.stepSize, 0.0}[r.levels.size() % 4]);
        break;
    case ReferenceProgramChoice::Kind::SquareWave:
        r.kind = P::SquareWave;
        r.startS = 1.0;
        r.amplitude = program.amplitude;
        r.periodS = program.periodS;
        break;
    case ReferenceProgramChoice::Kind::SetPoints:
        r.kind = P::SetPoints;
        r.setPoints = program.setPoints;
        break;
    }

    ex.shaper.enabled = m_shapingDock->shaperOn();
    ex.shaper.method = engineMethod(m_shapingDock->method());
    ex.shaper.modes = engine::ModeSource::Custom;
    for (const ModeEntry& m : m_shapingDock->modes())
        ex.shaper.customModes.push_back({m.naturalFrequencyRadS, m.damping});
    ex.shaper.modeCount = static_cast<std::uint32_t>(ex.shaper.customModes.size());
    ex.shaper.eiTolerance = m_shapingDock->eiTolerance();

    ex.adaptive.enabled = m_shapingDock->adaptiveOn();
    ex.adaptive.startS = m_shapingDock->postponeS();
    return ex;
}

bool MainWindow::startRun()
{
    if (m_engine && m_engine->isRunning())
        return true;
    // A serial rig is used up by a run (and a fault clears only by reconnecting): connect it afresh.
    const bool serialUsed = m_rigDock->rigChoice() == RigDock::RigChoice::SerialPort && !m_serialRig;
    if ((!m_rigConfig || serialUsed) && !connectRig(m_rigDock->rigChoice()))
        return false;
    QString error;
    const engine::ExperimentConfig experiment = experimentFromControls(error);
    if (!error.isEmpty()) {
        showError(tr("Cannot start: %1").arg(error));
        return false;
    }
    try {
        rig::SerialRig* const serial = m_serialRig.get();
        auto pipeline = std::make_unique<engine::Pipeline>(*m_rigConfig, experiment, std::move(m_serialRig));
        engine::EngineOptions options;
        options.pacing = engine::Pacing::RealTime;
        options.stopAtDuration = false;
        options.realTime = m_statsDock->realTimeSettings();
        if (m_actRecord->isChecked())
            options.recorderQueueCapacity = 1 << 16;   // 65 s at 1 kHz before the real-time worker drops
        m_engine.reset();
        m_engine = std::make_unique<engine::Engine>(std::move(pipeline), options);
        m_drivenSerialRig = serial;
    } catch (const std::exception& e) {
        showError(tr("Cannot start: %1").arg(QString::fromLocal8Bit(e.what())));
        return false;
    }
    const rig::RigInfo& info = m_engine->pipeline().rigInfo();
    // Eq. 19's desired acceleration belongs to the arm's reference model (seed 000); the pendulum's outer
    // loop follows F and G instead, so it is not drawn there.
    m_plots->startRun(m_engine->layout(), {info.outputChannel != info.positionChannel, info.closesInnerLoop});
    m_framesReceived = 0;
    m_lastFrame = {};
    m_refreshCount = 0;
    m_emergencyStopped = false;
    m_faultReported = false;
    m_emergencyStopTick.reset();
    m_resumeAdaptationAtTick.reset();
    m_statsDock->clear();
    m_banner->hide();
    if (m_shapingDock->frozen())
        m_engine->post(Command::of(Kind::Freeze));
    showShaperDesign(m_engine->pipeline().initialShaper());
    m_engine->start();
    if (m_actRecord->isChecked())
        startRecording(experiment);
    m_refreshTimer->start();
    setRunning(true);
    statusBar()->showMessage(tr("Running"), 3000);
    return true;
}

void MainWindow::stopRun()
{
    if (!m_engine || !m_engine->isRunning())
        return;
    m_engine->stop();
    finishRecording();
    refresh();   // what the worker sent before it stopped
    m_refreshTimer->stop();
    updateStatistics();
    setRunning(false);
    statusBar()->showMessage(tr("Stopped"), 3000);
}

void MainWindow::setRunning(bool running)
{
    const bool connected = m_rigConfig.has_value();
    m_actConnect->setEnabled(!running);
    m_actStart->setEnabled(!running);
    m_actStop->setEnabled(running);
    if (running)
        m_rigDock->setState(m_emergencyStopped ? RigDock::State::EmergencyStopped
                            : m_faultReported  ? RigDock::State::Faulted
                                               : RigDock::State::Running,
                            QString::fromStdString(m_engine->pipeline().rigInfo().description));
    else
        m_rigDock->setState(connected ? RigDock::State::Connected : RigDock::State::Disconnected,
                            connected ? tr("Press Start (F5) to run.") : tr("Choose a rig and connect."));
}

bool MainWindow::post(const Command& command)
{
    if (!m_engine || !m_engine->isRunning())
        return false;   // nothing to tell; the controls' state is used at the next start
    if (m_engine->post(command))
        return true;
    showError(tr("The engine did not take the command (its queue is full); try again."));
    return false;
}

void MainWindow::emergencyStop()
{
    if (!m_engine || !m_engine->isRunning()) {
        statusBar()->showMessage(tr("Emergency stop: no rig is running"), 4000);
        return;
    }
    if (!m_engine->post(Command::of(Kind::EmergencyStop))) {
        // The command queue is full: stopping the worker is the next safest thing.
        m_engine->stop();
        showError(tr("EMERGENCY STOP: the command queue was full, so the worker was stopped."));
        setRunning(false);
        return;
    }
    m_emergencyStopped = true;
    m_banner->showMessage(MessageBanner::Kind::Warning,
                          tr("EMERGENCY STOP: the rig holds its safe state until this run ends. Stop (Shift+F5), check the rig, "
                             "then start a new run."));
    setRunning(true);
    statusBar()->showMessage(tr("Emergency stop"));
}

void MainWindow::toggleShaper(bool on)
{
    m_shapingDock->setShaperOn(on);
    m_actShaper->setChecked(on);
    post(Command::of(on ? Kind::ShaperOn : Kind::ShaperOff));
    if (on && m_shapingDock->method() == ShapingDock::Method::Off)
        statusBar()->showMessage(tr("Shaper on, but the method is Off: choose a method to shape r"), 5000);
    else
        statusBar()->showMessage(on ? tr("Shaper on") : tr("Shaper off"), 2000);
}

void MainWindow::sendShaperDesign()
{
    engine::ShaperSpec spec;
    spec.method = engineMethod(m_shapingDock->method());
    const std::vector<ModeEntry> modes = m_shapingDock->modes();
    spec.modeCount = static_cast<std::uint32_t>(std::min<std::size_t>(modes.size(), engine::kMaxShaperModes));
    for (std::size_t i = 0; i < spec.modeCount; ++i)
        spec.modes[i] = {modes[i].naturalFrequencyRadS, modes[i].damping};
    spec.eiTolerance = m_shapingDock->eiTolerance();
    Command command;
    try {
        command = Command::setShaper(spec);
    } catch (const std::exception& e) {
        showError(tr("Shaper not changed: %1").arg(QString::fromLocal8Bit(e.what())));
        return;
    }
    post(command);
    showShaperDesign(command);
}

void MainWindow::showShaperDesign(const Command& setShaper)
{
    const engine::ShaperSpec& spec = setShaper.shaper;
    if (spec.method == engine::ShaperMethod::Off) {
        m_shapingDock->showNoSequence(tr("Shaping off: r passes unchanged"));
        m_displayedDesignFrequency = 0.0;
        return;
    }
    if (spec.method == engine::ShaperMethod::PoleZero || spec.modeCount == 0) {
        m_shapingDock->showNoSequence(tr("Pole/zero cancellation: a filter, not an impulse sequence"));
        m_displayedDesignFrequency = 0.0;
        return;
    }
    std::vector<QPointF> impulses;
    for (const control::Impulse& i : setShaper.impulses.impulses())
        impulses.emplace_back(i.time, i.amplitude);
    const control::Mode& design = spec.modes[0];
    double highest = design.naturalFrequency;
    for (std::size_t i = 0; i < spec.modeCount; ++i)
        highest = std::max(highest, spec.modes[i].naturalFrequency);
    std::vector<QPointF> curve;
    const double toRatio = 1.5 * highest / design.naturalFrequency + 0.5;
    for (const control::SensitivityPoint& p : control::sensitivityCurve(setShaper.impulses, design, 0.02, toRatio, 300))
        curve.emplace_back(p.frequencyRatio * design.naturalFrequency, p.residualVibration);
    m_displayedDesignFrequency = design.naturalFrequency;
    m_displayedDesignDamping = design.damping;
    const double estimate = m_framesReceived > 0 && m_engine
                                ? channelValue(m_lastFrame, m_engine->layout(), engine::channel::kNaturalFrequency)
                                : 0.0;
    m_shapingDock->showShaper(impulses, curve, design.naturalFrequency, estimate);
}

void MainWindow::updateAdaptiveDisplay()
{
    // The worker retunes the shaper from the estimate; redraw its sequence when the estimate has moved.
    const engine::FrameLayout& layout = m_engine->layout();
    if (m_shapingDock->method() == ShapingDock::Method::PoleZero)
        return;
    const double wn = channelValue(m_lastFrame, layout, engine::channel::kNaturalFrequency);
    const double zeta = channelValue(m_lastFrame, layout, engine::channel::kDamping);
    if (!(m_lastFrame.flags & engine::kAdaptiveOn) || (m_lastFrame.flags & engine::kEstimatesFrozen)
        || m_displayedDesignFrequency <= 0.0 || !control::isDesignable({wn, zeta}))
        return;
    if (std::abs(wn - m_displayedDesignFrequency) < 0.01 * m_displayedDesignFrequency
        && std::abs(zeta - m_displayedDesignDamping) < 0.005)
        return;
    engine::ShaperSpec spec;
    spec.method = engineMethod(m_shapingDock->method());
    const std::vector<ModeEntry> modes = m_shapingDock->modes();
    // The worker retunes one mode, the estimated one (a multi-mode design becomes its per-mode method).
    spec.modeCount = 1;
    spec.modes[0] = {wn, zeta};
    spec.eiTolerance = m_shapingDock->eiTolerance();
    try {
        showShaperDesign(Command::setShaper(spec));
    } catch (const std::exception&) {
        // An estimate outside what the method can design for: keep showing the last sequence.
    }
}

void MainWindow::refresh()
{
    if (!m_engine)
        return;
    engine::SpscQueue<engine::Frame>& queue = m_engine->uiFrames();
    engine::Frame frame;
    std::uint64_t arrived = 0;
    while (queue.pop(frame)) {
        m_plots->append(frame);
        if ((frame.flags & engine::kEmergencyStop) && !m_emergencyStopTick)
            m_emergencyStopTick = frame.tick;
        m_lastFrame = frame;
        ++arrived;
    }
    m_framesReceived += arrived;
    ++m_refreshCount;
    if (arrived > 0) {
        m_plots->refresh();
        const engine::FrameLayout& layout = m_engine->layout();
        namespace ch = engine::channel;
        ShapingDock::Estimates e;
        e.a = channelValue(m_lastFrame, layout, ch::kEstimateA);
        e.b = channelValue(m_lastFrame, layout, ch::kEstimateB);
        e.naturalFrequencyRadS = channelValue(m_lastFrame, layout, ch::kNaturalFrequency);
        e.damping = channelValue(m_lastFrame, layout, ch::kDamping);
        e.delayS = channelValue(m_lastFrame, layout, ch::kDelay);
        e.gainK1 = channelValue(m_lastFrame, layout, ch::kGainK1);
        m_shapingDock->showEstimates(e);
        if (m_refreshCount % 4 == 0)
            updateAdaptiveDisplay();

        if (m_resumeAdaptationAtTick && m_lastFrame.tick >= *m_resumeAdaptationAtTick) {
            m_resumeAdaptationAtTick.reset();
            if (m_shapingDock->adaptiveOn() && post(Command::of(Kind::AdaptiveOn)))
                statusBar()->showMessage(tr("Adaptation resumed"), 3000);
        }
        if ((m_lastFrame.flags & engine::kRigFault) && !(m_lastFrame.flags & engine::kEmergencyStop)
            && !m_faultReported) {
            m_faultReported = true;
            if (m_drivenSerialRig && m_drivenSerialRig->faulted())
                showError(tr("Rig fault: %1. Stop the run and check the rig; Start connects to it again.")
                              .arg(QString::fromStdString(m_drivenSerialRig->faultMessage())));
            else
                showError(tr("The rig reported a fault and holds its safe command. Stop the run and check the rig."));
            setRunning(true);
        }
    }
    if (m_refreshCount % kStatisticsEvery == 0)
        updateStatistics();
    if (!m_engine->isRunning() && m_refreshTimer->isActive()) {
        // The worker ended by itself.
        m_refreshTimer->stop();
        setRunning(false);
        updateStatistics();
    }
}

void MainWindow::updateStatistics()
{
    if (!m_engine)
        return;
    const engine::EngineStatistics s = m_engine->statistics();
    RunStatistics r;
    r.nominalRateHz = s.nominalPeriodS > 0.0 ? 1.0 / s.nominalPeriodS : 0.0;
    r.meanPeriodS = s.meanPeriodS;
    r.jitterS = s.jitterS;
    r.maxDeviationS = s.maxDeviationS;
    r.overruns = s.overruns;
    r.ticks = s.ticks;
    r.droppedFrames = s.uiDropped;
    r.meanStepS = s.meanStepS;
    r.maxStepS = s.maxStepS;
    r.timing = s.timing;
    m_statsDock->showStatistics(r);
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
