#include "ui/calibrate/calibrate_window.hpp"

#include "core/control/impulse_shapers.hpp"
#include "core/control/shaper_registry.hpp"
#include "core/engine/modal.hpp"
#include "core/io/identification_json.hpp"
#include "core/storage/atomic_file.hpp"
#include "core/storage/calibration_session.hpp"
#include "ui/calibrate/frf_plot.hpp"
#include "ui/form_fields.hpp"
#include "ui/workbench/locale_number.hpp"
#include "ui/workbench/workbench.hpp"

#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonDocument>
#include <QLabel>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QShowEvent>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace posicast::ui {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr int kFittedPoints = 400;   // the fitted model's log-spaced grid over the band

// The defaults a bench user starts from: the band that holds the rig's modes, long enough for the lowest
// (four periods of `from` at least, seven Welch segments), an amplitude well inside the knob's range.
struct RigDefaults {
    double fromHz, toHz, durationS, amplitude, maxAmplitude;
};

RigDefaults defaultsFor(const engine::RigConfig* config)
{
    const double limit = config ? config->peakExcitation() : engine::RigConfig{}.peakExcitation();   // the rig's bound
    if (config && config->kind == engine::RigKind::Pendulum)
        return {0.2, 10.0, 120.0, 0.1, limit};   // [m]; its payload's acceleration is in the noise above 10 Hz
    return {0.2, 50.0, 60.0, 0.1, limit};        // [rad]
}

QString methodTitle(control::ShaperMethod method)
{
    return QCoreApplication::translate("posicast::control", control::shaperMethodInfo(method).label.data());
}

QString plusMinus(double value, double sigma, int decimals)
{
    return QStringLiteral("%1 ± %2").arg(localeNumber(value, 'f', decimals), localeNumber(sigma, 'f', decimals));
}

QString signedPercent(double relative)
{
    return (relative >= 0 ? QStringLiteral("+") : QString()) + localeNumber(100.0 * relative, 'f', 1) + QStringLiteral(" %");
}

QTableWidgetItem* cell(const QString& text, Qt::Alignment alignment = Qt::AlignRight | Qt::AlignVCenter)
{
    auto* item = new QTableWidgetItem(text);
    item->setTextAlignment(alignment);
    item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
    return item;
}

QString unitOf(const rig::RigInfo& info, int channel)
{
    if (channel < 0 || std::size_t(channel) >= info.channels.size())
        return {};
    return QString::fromStdString(info.channels[std::size_t(channel)].unit);
}

} // namespace

// One identification on its own thread: the records (or the session to read them from) go in, the result
// or the error come out.
struct CalibrateWindow::Job {
    std::string libraryPath;            // a recorded session: read on the thread
    std::int64_t sessionId = 0;
    std::optional<storage::RecordedResponse> recorded;   // what was read of it
    std::vector<double> input, output;
    double sampleRateHz = 0.0;
    ident::IdentificationOptions options;
    std::optional<ident::Identification> result;
    QString error;
};

CalibrateWindow::CalibrateWindow(Workbench* workbench, QWidget* parent) : QWidget(parent), m_workbench(workbench)
{
    setWindowTitle(tr("Calibrate the rig"));
    setObjectName(QStringLiteral("calibrateWindow"));

    m_rig = new QLabel(this);
    m_rig->setWordWrap(true);
    m_rig->setObjectName(QStringLiteral("calibrateRig"));

    m_kind = new QComboBox(this);
    m_kind->setObjectName(QStringLiteral("excitationKind"));
    m_kind->addItem(tr("Logarithmic sine sweep"), int(ident::ExcitationKind::Sweep));
    m_kind->addItem(tr("Multisine (Schroeder phases)"), int(ident::ExcitationKind::Multisine));
    m_kind->addItem(tr("Pulse train"), int(ident::ExcitationKind::Pulses));
    m_kind->setToolTip(tr("Sweep: equal time per octave, the most energy per band. Multisine: periodic, low crest "
                          "factor. Pulses: free decays between alternating pulses."));
    m_from = quantitySpinBox(this, 0.01, 200.0, 2, tr(" Hz"));
    m_from->setObjectName(QStringLiteral("excitationFrom"));
    m_to = quantitySpinBox(this, 0.1, 500.0, 1, tr(" Hz"));
    m_to->setObjectName(QStringLiteral("excitationTo"));
    m_duration = quantitySpinBox(this, 5.0, 1200.0, 0, tr(" s"));
    m_duration->setObjectName(QStringLiteral("excitationDuration"));
    m_amplitude = quantitySpinBox(this, 0.001, 0.5, 3);   // its suffix is the rig's unit
    m_amplitude->setObjectName(QStringLiteral("excitationAmplitude"));
    m_amplitude->setToolTip(tr("The largest deviation of the reference from where the rig stands"));
    m_maxModes = new QSpinBox(this);
    m_maxModes->setObjectName(QStringLiteral("maxModes"));
    m_maxModes->setRange(1, 12);
    m_maxModes->setValue(6);
    m_maxModes->setToolTip(tr("The most mode pairs the fit tries; the information criterion picks the order"));
    m_record = new QCheckBox(tr("Record the run as a session"), this);
    m_record->setObjectName(QStringLiteral("recordCalibration"));
    m_record->setToolTip(tr("Keep the excitation in the session library, to re-analyse it with "
                            "posicast-cli identify --session"));

    auto* form = new QFormLayout;
    form->addRow(tr("&Excitation:"), m_kind);
    form->addRow(tr("&From:"), m_from);
    form->addRow(tr("&To:"), m_to);
    form->addRow(tr("&Duration:"), m_duration);
    form->addRow(tr("&Amplitude:"), m_amplitude);
    form->addRow(tr("Most &modes:"), m_maxModes);
    form->addRow(m_record);
    auto* excitationBox = new QGroupBox(tr("Excitation (shaper off)"), this);
    excitationBox->setLayout(form);

    m_calibrations = new QComboBox(this);
    m_calibrations->setObjectName(QStringLiteral("recordedCalibrations"));
    m_calibrations->setPlaceholderText(tr("no calibration recorded yet"));
    m_calibrations->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_calibrations->setMinimumContentsLength(16);
    m_openCalibration = new QPushButton(tr("&Open"), this);
    m_openCalibration->setObjectName(QStringLiteral("openCalibration"));
    m_openCalibration->setToolTip(tr("Identify the chosen calibration again, over the band and the samples of its own "
                                     "excitation"));
    auto* calibrationRow = new QHBoxLayout;
    calibrationRow->addWidget(m_calibrations, 1);
    calibrationRow->addWidget(m_openCalibration);
    m_session = new QSpinBox(this);
    m_session->setObjectName(QStringLiteral("calibrationSession"));
    m_session->setRange(1, std::numeric_limits<int>::max());
    m_session->setPrefix(tr("session "));
    m_identifySession = new QPushButton(tr("&Identify"), this);
    m_identifySession->setObjectName(QStringLiteral("identifySession"));
    m_identifySession->setToolTip(tr("Identify any recorded run of the session library (r_shaped to acc): a "
                                     "calibration over its own band, another run over the band above"));
    auto* sessionRow = new QHBoxLayout;
    sessionRow->addWidget(m_session, 1);
    sessionRow->addWidget(m_identifySession);
    auto* sessionLayout = new QVBoxLayout;
    sessionLayout->addLayout(calibrationRow);
    sessionLayout->addWidget(new QLabel(tr("Any recorded run:"), this));
    sessionLayout->addLayout(sessionRow);
    auto* sessionBox = new QGroupBox(tr("Recorded calibrations"), this);
    sessionBox->setLayout(sessionLayout);

    m_run = new QPushButton(tr("&Run calibration"), this);
    m_run->setObjectName(QStringLiteral("runCalibration"));
    m_run->setDefault(true);
    m_cancel = new QPushButton(tr("&Cancel"), this);
    m_cancel->setObjectName(QStringLiteral("cancelCalibration"));
    m_cancel->setToolTip(tr("Stop the excitation (the rig is tripped to its safe state, as by Stop)"));
    m_progress = new QProgressBar(this);
    m_progress->setObjectName(QStringLiteral("calibrationProgress"));
    m_progress->setRange(0, 1000);
    m_progress->setValue(0);
    m_progress->setTextVisible(true);
    m_progress->setFormat(QString());
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("calibrationStatus"));
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_summary = new QLabel(this);
    m_summary->setWordWrap(true);
    m_summary->setObjectName(QStringLiteral("calibrationSummary"));

    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_run);
    buttons->addWidget(m_cancel);
    auto* left = new QVBoxLayout;
    left->addWidget(m_rig);
    left->addWidget(excitationBox);
    left->addLayout(buttons);
    left->addWidget(m_progress);
    left->addWidget(m_status);
    left->addWidget(m_summary);
    left->addWidget(sessionBox);
    left->addStretch(1);
    auto* leftPanel = new QWidget(this);
    leftPanel->setLayout(left);
    leftPanel->setMinimumWidth(300);
    leftPanel->setMaximumWidth(380);

    m_plot = new FrfPlot(this);

    m_modes = new QTableWidget(0, 8, this);
    m_modes->setObjectName(QStringLiteral("identifiedModes"));
    m_modes->setHorizontalHeaderLabels({tr("f [Hz]"), tr("ωn [rad/s]"), tr("ζ [-]"), tr("half-power ζ [-]"),
                                        tr("model ωn [rad/s]"), tr("error ωn"), tr("model ζ [-]"), tr("error ζ")});
    m_modes->setToolTip(tr("Identified modes, ± one standard deviation; the model's closed-loop modes beside them "
                           "on a simulated rig"));
    m_ranking = new QTableWidget(0, 6, this);
    m_ranking->setObjectName(QStringLiteral("shaperRanking"));
    m_ranking->setHorizontalHeaderLabels({tr("shaper"), tr("designed for [Hz]"), tr("predicted vibration [%]"),
                                          tr("duration [s]"), tr("smoothing [s]"), tr("why")});
    m_ranking->setToolTip(tr("Every shaper of the registry on the dominant mode and on all identified modes, "
                             "best first: the vibration it is predicted to leave in the measured response "
                             "(worst over 0.5–1.5 times the identified damping)"));
    for (QTableWidget* table : {m_modes, m_ranking}) {
        table->verticalHeader()->setDefaultSectionSize(table->fontMetrics().height() + 6);
        table->setSelectionBehavior(QAbstractItemView::SelectRows);
        table->setSelectionMode(QAbstractItemView::SingleSelection);
        table->setEditTriggers(QAbstractItemView::NoEditTriggers);
        table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
        table->horizontalHeader()->setStretchLastSection(true);
    }
    m_modes->horizontalHeader()->setStretchLastSection(false);
    connect(m_ranking, &QTableWidget::itemSelectionChanged, this, &CalibrateWindow::showSelectedShaper);

    m_useShaper = new QPushButton(tr("&Use recommended shaper"), this);
    m_useShaper->setObjectName(QStringLiteral("useRecommendedShaper"));
    m_useShaper->setToolTip(tr("Put the chosen shaper and its modes into the Shaping dock and design it (adaptive "
                               "tuning off: the measured modes replace the estimate)"));
    m_export = new QPushButton(tr("Export &JSON..."), this);
    m_export->setObjectName(QStringLiteral("exportCalibration"));
    m_saveGraph = new QPushButton(tr("Save &graph..."), this);
    m_saveGraph->setObjectName(QStringLiteral("saveCalibrationGraph"));
    m_graphMagnitude = new QComboBox(this);
    m_graphMagnitude->setObjectName(QStringLiteral("graphMagnitude"));
    m_graphMagnitude->addItem(tr("Frequency response |H|"), int(FrfPlot::Magnitude::Response));
    m_graphMagnitude->addItem(tr("Acceleration PSD"), int(FrfPlot::Magnitude::OutputPsd));
    m_graphMagnitude->setToolTip(tr("The graph's first panel: the measured response with what each shaper leaves of "
                                    "it, |H| V; or the acceleration's power spectral density with S V²"));
    m_allShapers = new QCheckBox(tr("Every &shaper"), this);
    m_allShapers->setObjectName(QStringLiteral("showAllShapers"));
    m_allShapers->setChecked(true);
    m_allShapers->setToolTip(tr("Draw what every ranked shaper leaves, or only the selected one"));
    auto* resultButtons = new QHBoxLayout;
    resultButtons->addWidget(m_useShaper);
    resultButtons->addStretch(1);
    resultButtons->addWidget(m_graphMagnitude);
    resultButtons->addWidget(m_allShapers);
    resultButtons->addWidget(m_saveGraph);
    resultButtons->addWidget(m_export);

    auto* tables = new QWidget(this);
    auto* tablesLayout = new QVBoxLayout(tables);
    tablesLayout->setContentsMargins(0, 0, 0, 0);
    tablesLayout->addWidget(new QLabel(tr("Identified modes"), tables));
    tablesLayout->addWidget(m_modes, 2);
    tablesLayout->addWidget(new QLabel(tr("Shapers, best first"), tables));
    tablesLayout->addWidget(m_ranking, 3);
    tablesLayout->addLayout(resultButtons);
    auto* splitter = new QSplitter(Qt::Vertical, this);
    splitter->addWidget(m_plot);
    splitter->addWidget(tables);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);

    auto* layout = new QHBoxLayout(this);
    layout->addWidget(leftPanel);
    layout->addWidget(splitter, 1);

    connect(m_run, &QPushButton::clicked, this, &CalibrateWindow::runCalibration);
    connect(m_cancel, &QPushButton::clicked, this, &CalibrateWindow::cancel);
    connect(m_identifySession, &QPushButton::clicked, this, [this] { identifySession(m_session->value()); });
    connect(m_openCalibration, &QPushButton::clicked, this, [this] {
        if (m_calibrations->currentIndex() >= 0)
            identifySession(m_calibrations->currentData().toLongLong());
    });
    connect(m_allShapers, &QCheckBox::toggled, m_plot, &FrfPlot::setShowAllShapers);
    connect(m_graphMagnitude, &QComboBox::currentIndexChanged, this, [this] {
        m_plot->setMagnitude(FrfPlot::Magnitude(m_graphMagnitude->currentData().toInt()));
    });
    connect(m_useShaper, &QPushButton::clicked, this, [this] {
        const int row = m_ranking->currentRow();
        if (m_result && row >= 0 && std::size_t(row) < m_result->ranking.size())
            emit shaperChosen(m_result->ranking[std::size_t(row)]);
    });
    connect(m_export, &QPushButton::clicked, this, &CalibrateWindow::exportJsonAs);
    connect(m_saveGraph, &QPushButton::clicked, this, &CalibrateWindow::saveGraphAs);

    if (m_workbench) {
        connect(m_workbench, &Workbench::connected, this, [this] {
            showRig();
            applyRigDefaults();
        });
        connect(m_workbench, &Workbench::stateChanged, this, [this](Workbench::State state, const QString&) {
            if (m_phase != Phase::Exciting)
                return showRig();
            if (state == Workbench::State::EmergencyStopped)
                abandon(tr("Emergency stop: the calibration was abandoned. The rig holds its safe state until "
                           "Stop (Shift+F5)."),
                        RunEnd::LeaveIt);
            else if (state == Workbench::State::Faulted || state == Workbench::State::LinkLost)
                abandon(tr("The rig stopped the run (%1): the calibration was abandoned.").arg(m_workbench->stateDetail()),
                        RunEnd::LeaveIt);
            else if (state == Workbench::State::Disconnected)   // a serial rig that did not answer the start's connect
                abandon(tr("The rig is not connected: the calibration was abandoned."), RunEnd::LeaveIt);
        });
        connect(m_workbench, &Workbench::framesArrived, this, &CalibrateWindow::collect);
        connect(m_workbench, &Workbench::recordingChanged, this, [this](bool recording) {
            if (recording && m_phase == Phase::Exciting)   // this calibration is recorded: it keeps its excitation
                m_workbench->addRecordingEvent(storage::excitationEvent(m_running));
            else if (!recording)
                refreshCalibrations();
        });
        connect(m_workbench, &Workbench::runEnded, this, [this] {
            if (m_phase == Phase::Exciting)
                abandon(tr("The run ended before the excitation did: the calibration was abandoned."), RunEnd::LeaveIt);
        });
    }
    showRig();
    applyRigDefaults();
    refreshCalibrations();
    setPhase(Phase::Idle);
    m_status->setText(tr("Choose the excitation and press Run calibration. It runs on the connected rig with the "
                         "shaper off; F12 stops it at once."));
    resize(1500, 940);
}

CalibrateWindow::~CalibrateWindow()
{
    if (m_workbench) {
        m_workbench->disconnect(this);
        if (m_phase == Phase::Exciting && m_workbench->isRunning())
            m_workbench->stop();   // the excitation ends with the window, and the rig is tripped
    }
    if (m_thread.joinable())
        m_thread.join();   // an identification takes well under a second (bench_ident_identify)
}

ident::ExcitationSettings CalibrateWindow::excitation() const
{
    ident::ExcitationSettings s;
    s.kind = static_cast<ident::ExcitationKind>(m_kind->currentData().toInt());
    s.fromHz = m_from->value();
    s.toHz = m_to->value();
    s.durationS = m_duration->value();
    s.amplitude = m_amplitude->value();
    return s;
}

void CalibrateWindow::setExcitation(const ident::ExcitationSettings& settings)
{
    m_kind->setCurrentIndex(std::max(0, m_kind->findData(int(settings.kind))));
    m_from->setValue(settings.fromHz);
    m_to->setValue(settings.toHz);
    m_duration->setValue(settings.durationS);
    m_amplitude->setValue(settings.amplitude);
}

void CalibrateWindow::setMaxModes(int modes) { m_maxModes->setValue(modes); }

void CalibrateWindow::showRig()
{
    if (!m_workbench || !m_workbench->isConnected()) {
        m_rig->setText(tr("<b>No rig connected.</b> Connect one (Rig ▸ Connect, Ctrl+K), then calibrate it."));
        return;
    }
    const rig::RigInfo& info = m_workbench->rigInfo();
    m_rig->setText(tr("<b>Rig:</b> %1, %2 Hz%3")
                       .arg(QString::fromStdString(info.description).toHtmlEscaped(), localeNumber(info.sampleRateHz, 'f', 0),
                            m_workbench->isSerial() ? tr(" (serial)") : tr(" (simulated)")));
}

void CalibrateWindow::applyRigDefaults()
{
    if (!m_workbench || !m_workbench->isConnected() || m_phase != Phase::Idle)
        return;
    const QString rigName = QString::fromStdString(m_workbench->rigInfo().name);
    const rig::RigInfo& info = m_workbench->rigInfo();
    const QString unit = unitOf(info, info.outputChannel);
    m_amplitude->setSuffix(unit.isEmpty() ? QString() : QLatin1Char(' ') + unit);
    m_to->setMaximum(0.45 * info.sampleRateHz);
    if (rigName == m_defaultsFor)
        return;   // the user's values for this rig stay
    m_defaultsFor = rigName;
    const RigDefaults d = defaultsFor(m_workbench->rigConfig());
    m_amplitude->setMaximum(d.maxAmplitude);
    m_from->setValue(d.fromHz);
    m_to->setValue(std::min(d.toHz, m_to->maximum()));
    m_duration->setValue(d.durationS);
    m_amplitude->setValue(d.amplitude);
}

void CalibrateWindow::setPhase(Phase phase)
{
    m_phase = phase;
    const bool idle = phase == Phase::Idle;
    m_run->setEnabled(idle);
    m_cancel->setEnabled(!idle);
    for (QWidget* w : std::initializer_list<QWidget*>{m_kind, m_from, m_to, m_duration, m_amplitude, m_maxModes, m_record,
                                                      m_calibrations, m_session, m_identifySession})
        w->setEnabled(idle);
    m_openCalibration->setEnabled(idle && m_calibrations->count() > 0);
    const bool haveResult = idle && m_result && !m_result->ranking.empty();
    m_useShaper->setEnabled(haveResult && m_ranking->currentRow() >= 0);
    m_export->setEnabled(idle && m_result.has_value());
    m_saveGraph->setEnabled(idle && m_result.has_value());
    if (idle && m_progress->maximum() == 0)
        m_progress->setRange(0, 1000);   // out of the busy indicator
}

bool CalibrateWindow::runCalibration()
{
    if (m_phase != Phase::Idle)
        return false;
    if (!m_workbench || !m_workbench->isConnected()) {
        m_status->setText(tr("Connect a rig first (Rig ▸ Connect, Ctrl+K)."));
        return false;
    }
    if (m_workbench->isRunning()) {
        m_status->setText(tr("Stop the run first (Shift+F5): the calibration runs the rig itself, with the shaper off."));
        return false;
    }
    const rig::RigInfo& info = m_workbench->rigInfo();
    ident::ExcitationSettings settings = excitation();
    settings.offset = m_workbench->restingOutput();
    // The engine's excitation program: evaluated in the tick, back at the offset after it.
    const engine::ReferenceProgram reference = engine::excitationProgram(settings);
    const engine::ExcitationBounds bounds =
        m_workbench->rigConfig() ? engine::excitationBounds(*m_workbench->rigConfig(), info.sampleRateHz) : engine::ExcitationBounds{};
    if (const control::Status s = reference.validateOn(bounds); !s) {
        m_status->setText(tr("Cannot run this excitation: %1").arg(QString::fromStdString(s.error().text())));
        return false;
    }
    engine::ShaperSettings shaper;   // off: the rig sees the excitation itself
    engine::ExperimentConfig experiment = Workbench::liveExperiment(reference, shaper, engine::AdaptiveSettings{});
    experiment.source = QStringLiteral("calibrate");

    m_running = settings;
    m_rigName = QString::fromStdString(info.name);
    m_sampleRateHz = info.sampleRateHz;
    m_samples = ident::excitationSamples(settings, info.sampleRateHz);
    m_input.clear();
    m_output.clear();
    m_input.reserve(m_samples);
    m_output.reserve(m_samples);
    m_inputIndex = m_outputIndex = -1;
    m_modelModes = m_workbench->isSerial() ? std::vector<control::Mode>{} : m_workbench->closedLoopModes();
    m_responseUnit = tr("%1/%2").arg(unitOf(info, info.accelerationChannel), unitOf(info, info.outputChannel));
    resetResult();
    m_progress->setRange(0, 1000);
    m_progress->setValue(0);
    setPhase(Phase::Exciting);
    m_status->setText(tr("Exciting the rig: %1 s of %2 to %3 Hz ...")
                          .arg(localeNumber(settings.durationS, 'f', 0), localeNumber(settings.fromHz, 'g', 3),
                               localeNumber(settings.toHz, 'g', 3)));
    if (m_record->isChecked())
        m_workbench->setRecordNextRun(true);
    if (!m_workbench->start(experiment)) {
        setPhase(Phase::Idle);
        m_status->setText(tr("The calibration did not start (see the main window's message)."));
        return false;
    }
    return true;
}

void CalibrateWindow::resetResult()
{
    m_result.reset();
    m_modes->setRowCount(0);
    m_ranking->setRowCount(0);
    m_plot->clear();
    m_summary->clear();
}

bool CalibrateWindow::identifySession(std::int64_t sessionId, const QString& libraryPath)
{
    if (m_phase != Phase::Idle)
        return false;
    m_running = excitation();   // unless the session kept its own
    auto job = std::make_shared<Job>();
    job->libraryPath = (!libraryPath.isEmpty() ? libraryPath : m_workbench ? m_workbench->sessionLibrary() : QString()).toStdString();
    job->sessionId = sessionId;
    m_rigName = tr("session %1").arg(sessionId);
    m_modelModes.clear();
    resetResult();
    startIdentification(std::move(job));
    return true;
}

void CalibrateWindow::collect(const std::vector<engine::Frame>& frames)
{
    if (m_phase != Phase::Exciting || !m_workbench || !m_workbench->engine())
        return;
    if (m_inputIndex < 0) {
        const engine::FrameLayout& layout = m_workbench->engine()->layout();
        m_inputIndex = layout.indexOf(engine::channel::kShapedReference);
        m_outputIndex = layout.indexOf(engine::channel::kAcceleration);
        if (m_inputIndex < 0 || m_outputIndex < 0)
            return abandon(tr("This rig's frames carry no reference or no acceleration: it cannot be calibrated."),
                           RunEnd::StopSoon);
    }
    for (const engine::Frame& frame : frames) {
        if (frame.flags & (engine::kEmergencyStop | engine::kRigFault))
            return abandon(tr("The rig went to its safe state: the calibration was abandoned."), RunEnd::LeaveIt);
        if (m_input.empty())
            m_firstTick = frame.tick;
        if (frame.tick != m_firstTick + m_input.size())
            return abandon(tr("%n sample(s) of the excitation were lost (the display could not keep up); an "
                              "identification needs every sample. Run it again.",
                              nullptr, int(frame.tick - m_firstTick - m_input.size())),
                           RunEnd::StopSoon);
        m_input.push_back(frame.values[std::size_t(m_inputIndex)]);
        m_output.push_back(frame.values[std::size_t(m_outputIndex)]);
        if (m_input.size() >= m_samples)
            break;
    }
    const double doneS = double(m_input.size()) / m_sampleRateHz;
    m_progress->setValue(int(1000.0 * double(m_input.size()) / double(m_samples)));
    m_progress->setFormat(tr("%1 s of %2 s").arg(localeNumber(doneS, 'f', 1), localeNumber(m_running.durationS, 'f', 0)));
    if (m_input.size() < m_samples)
        return;
    // The whole excitation is in: identify, and end the run as Stop does (the rig tripped).
    auto job = std::make_shared<Job>();
    job->input = std::move(m_input);
    job->output = std::move(m_output);
    job->sampleRateHz = m_sampleRateHz;
    m_input.clear();
    m_output.clear();
    startIdentification(std::move(job));
    stopRunSoon();
}

void CalibrateWindow::stopRunSoon()
{
    // Not from inside the workbench's delivery of these frames (Stop drains the queue into the same batch):
    // from the event loop, on the workbench, so that it happens even if this window goes first.
    QPointer<Workbench> workbench = m_workbench;
    QMetaObject::invokeMethod(m_workbench, [workbench] {
        if (workbench && workbench->isRunning())
            workbench->stop();
    }, Qt::QueuedConnection);
}

void CalibrateWindow::abandon(const QString& why, RunEnd end)
{
    const bool exciting = m_phase == Phase::Exciting;
    m_job.reset();   // an identification under way is let finish and dropped
    setPhase(Phase::Idle);
    m_progress->setValue(0);
    m_progress->setFormat(QString());
    m_status->setText(why);
    // The excitation ends and the rig is tripped, as by Stop; after an emergency stop the rig holds its
    // safe state until the operator's Stop, as in any run.
    if (exciting && m_workbench && m_workbench->isRunning() && m_workbench->state() != Workbench::State::EmergencyStopped) {
        if (end == RunEnd::StopNow)
            m_workbench->stop();
        else if (end == RunEnd::StopSoon)
            stopRunSoon();
    }
    emit calibrationFinished(false);
}

void CalibrateWindow::cancel()
{
    if (m_phase == Phase::Idle)
        return;
    abandon(m_phase == Phase::Exciting
                ? tr("Cancelled: the excitation was stopped and the rig tripped to its safe state; nothing was identified.")
                : tr("Cancelled: the identification was dropped."),
            RunEnd::StopNow);
}

void CalibrateWindow::closeEvent(QCloseEvent* event)
{
    cancel();   // closing ends the excitation as Stop does
    event->accept();
}

void CalibrateWindow::showEvent(QShowEvent* event)
{
    QWidget::showEvent(event);
    refreshCalibrations();
}

void CalibrateWindow::refreshCalibrations()
{
    const QVariant kept = m_calibrations->currentData();
    m_calibrations->clear();
    QString tip = tr("The calibrations of the session library, newest first (recorded here with \"Record the run\" or "
                     "by posicast-cli calibrate --record)");
    std::vector<storage::SessionSummary> sessions;
    if (m_workbench) {
        try {
            sessions = storage::calibrationSessions(m_workbench->sessionLibrary().toStdString());
        } catch (const std::exception& e) {
            tip = tr("Cannot read the session library: %1").arg(QString::fromUtf8(e.what()));
        }
    }
    m_calibrations->setToolTip(tip);
    for (const storage::SessionSummary& session : sessions)
        m_calibrations->addItem(tr("%1: %2").arg(session.id).arg(QString::fromStdString(session.name)), qint64(session.id));
    // The one chosen before, else the newest (with a placeholder text a combo box chooses none by itself).
    if (m_calibrations->count() > 0)
        m_calibrations->setCurrentIndex(std::max(0, kept.isValid() ? m_calibrations->findData(kept) : 0));
    m_openCalibration->setEnabled(m_phase == Phase::Idle && m_calibrations->count() > 0);
}

void CalibrateWindow::startIdentification(std::shared_ptr<Job> job)
{
    setPhase(Phase::Identifying);
    m_progress->setRange(0, 0);   // busy: the fit gives no fraction done
    m_progress->setFormat(QString());
    m_status->setText(tr("Identifying: Welch spectra, modal fit, shaper ranking ..."));
    job->options.fit.fromHz = m_running.fromHz;
    job->options.fit.toHz = m_running.toHz;
    job->options.fit.maxModes = m_maxModes->value();
    if (job->sessionId == 0 && m_workbench && m_workbench->isConnected()) {
        const rig::RigInfo& info = m_workbench->rigInfo();
        m_outputUnit = unitOf(info, info.accelerationChannel);
    }
    m_job = job;
    if (m_thread.joinable())
        m_thread.join();
    QPointer<CalibrateWindow> self(this);
    m_thread = std::thread([job, self] {
        try {
            if (job->sessionId > 0) {
                const storage::RecordedResponse& r = job->recorded.emplace(storage::readRecordedResponse(
                    job->libraryPath, job->sessionId, engine::channel::kShapedReference, engine::channel::kAcceleration));
                if (r.excitation) {   // the calibration's own band
                    job->options.fit.fromHz = r.excitation->fromHz;
                    job->options.fit.toHz = r.excitation->toHz;
                }
                job->result = ident::identify(r.input, r.output, r.session.sampleRateHz, job->options);
            } else {
                job->result = ident::identify(job->input, job->output, job->sampleRateHz, job->options);
            }
        } catch (const std::exception& e) {
            job->error = QString::fromUtf8(e.what());
        }
        QMetaObject::invokeMethod(qApp, [job, self] {
            if (self)
                self->finishIdentification(job);
        }, Qt::QueuedConnection);
    });
}

void CalibrateWindow::finishIdentification(const std::shared_ptr<Job>& job)
{
    if (m_thread.joinable())
        m_thread.join();   // its last act was to post this
    if (job != m_job)
        return;   // cancelled or superseded
    m_job.reset();
    if (!job->result) {
        setPhase(Phase::Idle);
        m_status->setText(tr("Cannot identify: %1").arg(job->error));
        emit calibrationFinished(false);
        return;
    }
    m_result = std::move(job->result);
    QString opened;   // what the status says of a session's band
    if (job->recorded) {
        const storage::RecordedResponse& r = *job->recorded;
        m_rigName = QString::fromStdString(r.session.rig);
        m_outputUnit = QString::fromStdString(r.outputUnit);
        m_responseUnit = tr("%1/%2").arg(m_outputUnit, QString::fromStdString(r.inputUnit));
        try {   // the model the session's rig names, when it names a built-in one
            m_modelModes = engine::closedLoopModes(engine::loadRigConfig(QStringLiteral("builtin:") + m_rigName));
        } catch (const std::exception&) {
            m_modelModes.clear();
        }
        if (r.excitation) {   // the controls show it, ready to run the same calibration again
            m_running = *r.excitation;
            setExcitation(*r.excitation);
            opened = tr("Session %1, a calibration: identified over its own excitation (%2 to %3 Hz, %4 s).")
                         .arg(job->sessionId)
                         .arg(localeNumber(m_running.fromHz, 'g', 3), localeNumber(m_running.toHz, 'g', 3),
                              localeNumber(m_running.durationS, 'f', 0));
        } else if (storage::isCalibration(r.session)) {
            opened = tr("Session %1 is a calibration recorded without its excitation (by an older version): identified "
                        "over the band set here.").arg(job->sessionId);
        } else {
            opened = tr("Session %1 is not a calibration: identified over the band set here.").arg(job->sessionId);
        }
    }
    showResult();
    if (!opened.isEmpty())
        m_status->setText(opened + QLatin1Char(' ') + m_status->text());
    setPhase(Phase::Idle);
    m_progress->setValue(1000);
    m_progress->setFormat(tr("done"));
    emit calibrationFinished(true);
}

void CalibrateWindow::showResult()
{
    const ident::Identification& id = *m_result;
    FrfCurves curves;
    for (std::size_t k = 1; k < id.spectra.frequencyHz.size(); ++k) {
        const double f = id.spectra.frequencyHz[k];
        if (f < m_running.fromHz || f > m_running.toHz)
            continue;
        curves.frequencyHz.push_back(f);
        curves.measured.push_back(id.spectra.frf(k));
        curves.coherence.push_back(id.spectra.coherence(k));
        curves.outputPsd.push_back(id.spectra.outputPsd[k]);
    }
    const double logLow = std::log10(m_running.fromHz), logHigh = std::log10(m_running.toHz);
    for (int i = 0; i < kFittedPoints; ++i) {
        const double f = std::pow(10.0, logLow + (logHigh - logLow) * i / (kFittedPoints - 1));
        curves.fittedHz.push_back(f);
        curves.fitted.push_back(id.fit.response(f));
    }
    for (const ident::IdentifiedMode& m : id.fit.modes)
        curves.modeHz.push_back(m.frequencyHz());
    // What each candidate leaves of the response: V(f) at the identified damping (the legend's numbers are
    // the ranking's, worst over the damping range).
    for (const ident::ShaperCandidate& c : id.ranking) {
        ShaperCurve shaper;
        const std::string_view title = control::shaperMethodInfo(c.spec.method).title;   // short: "MZV", as Klipper's
        const QString name = QString::fromUtf8(title.data(), qsizetype(title.size()));
        const QString vibration = localeNumber(100.0 * c.predictedVibration, 'f', 1);
        const QString duration = localeNumber(c.durationS, 'f', 3);
        shaper.allModes = c.modes.size() > 1;
        shaper.label = shaper.allModes
                           ? tr("%1 on %n modes: %2 %, %3 s", nullptr, int(c.modes.size()))
                                 .arg(name, vibration, duration)
                           : tr("%1 at %2 Hz: %3 %, %4 s")
                                 .arg(name, localeNumber(c.modes.front().naturalFrequency / kTwoPi, 'f', 2),
                                      vibration, duration);
        shaper.colour = FrfPlot::shaperColour(c.spec.method);
        shaper.vibration.reserve(curves.frequencyHz.size());
        for (double f : curves.frequencyHz)
            shaper.vibration.push_back(ident::residualVibrationAt(c.sequence, f, id.fit.modes, 1.0));
        curves.shapers.push_back(std::move(shaper));
    }
    curves.responseUnit = m_responseUnit;
    curves.outputUnit = m_outputUnit;
    m_plot->setCurves(std::move(curves));

    m_modes->setRowCount(int(id.fit.modes.size()));
    for (int row = 0; row < int(id.fit.modes.size()); ++row) {
        const ident::IdentifiedMode& m = id.fit.modes[std::size_t(row)];
        m_modes->setItem(row, 0, cell(plusMinus(m.frequencyHz(), m.naturalFrequencySigma / kTwoPi, 4)));
        m_modes->setItem(row, 1, cell(plusMinus(m.mode.naturalFrequency, m.naturalFrequencySigma, 3)));
        m_modes->setItem(row, 2, cell(plusMinus(m.mode.damping, m.dampingSigma, 4)));
        m_modes->setItem(row, 3, cell(m.halfPowerDamping ? localeNumber(*m.halfPowerDamping, 'f', 4) : tr("—")));
        // The model's mode nearest in log frequency, on a simulated rig.
        const control::Mode* model = nullptr;
        for (const control::Mode& candidate : m_modelModes)
            if (!model || std::abs(std::log(candidate.naturalFrequency / m.mode.naturalFrequency))
                              < std::abs(std::log(model->naturalFrequency / m.mode.naturalFrequency)))
                model = &candidate;
        if (model) {
            m_modes->setItem(row, 4, cell(localeNumber(model->naturalFrequency, 'f', 3)));
            m_modes->setItem(row, 5, cell(signedPercent(m.mode.naturalFrequency / model->naturalFrequency - 1.0)));
            m_modes->setItem(row, 6, cell(localeNumber(model->damping, 'f', 4)));
            m_modes->setItem(row, 7, cell(signedPercent(m.mode.damping / model->damping - 1.0)));
        } else {
            for (int column = 4; column < 8; ++column)
                m_modes->setItem(row, column, cell(tr("—")));
        }
    }
    m_modes->setVerticalHeaderLabels([&] {
        QStringList labels;
        for (std::size_t i = 0; i < id.fit.modes.size(); ++i)
            labels << tr("mode %1").arg(i + 1);
        return labels;
    }());

    m_ranking->setRowCount(int(id.ranking.size()));
    for (int row = 0; row < int(id.ranking.size()); ++row) {
        const ident::ShaperCandidate& c = id.ranking[std::size_t(row)];
        QStringList hz;
        for (const control::Mode& m : c.modes)
            hz << localeNumber(m.naturalFrequency / kTwoPi, 'f', 3);
        const QString acceptable = localeNumber(100.0 * c.acceptableVibration, 'f', 1);
        const QString why = c.predictedVibration > c.acceptableVibration
                                ? tr("leaves more than %1 %").arg(acceptable)
                            : row == 0 ? tr("recommended: the shortest within %1 %").arg(acceptable)
                                       : tr("within %1 %, but longer").arg(acceptable);
        m_ranking->setItem(row, 0, cell(methodTitle(c.spec.method), Qt::AlignLeft | Qt::AlignVCenter));
        m_ranking->item(row, 0)->setIcon(m_plot->shaperIcon(std::size_t(row)));   // its line in the graph
        m_ranking->setItem(row, 1, cell(hz.join(QStringLiteral(", ")), Qt::AlignLeft | Qt::AlignVCenter));
        m_ranking->setItem(row, 2, cell(localeNumber(100.0 * c.predictedVibration, 'f', 1)));
        m_ranking->setItem(row, 3, cell(localeNumber(c.durationS, 'f', 3)));
        m_ranking->setItem(row, 4, cell(localeNumber(c.smoothingS, 'f', 3)));
        m_ranking->setItem(row, 5, cell(why, Qt::AlignLeft | Qt::AlignVCenter));
    }
    if (!id.ranking.empty())
        m_ranking->selectRow(0);

    const double seconds = double(id.spectra.segmentLength) / id.spectra.sampleRateHz;
    m_summary->setText(tr("Welch: %1 segments of %2 s (resolution %3 Hz); fit: %4 pole pairs on %5 points, "
                          "normalised error %6.")
                           .arg(id.spectra.segments)
                           .arg(localeNumber(seconds, 'f', 1), localeNumber(1.0 / seconds, 'g', 3))
                           .arg(id.fit.polePairs)
                           .arg(id.fit.points)
                           .arg(localeNumber(id.fit.normalisedError, 'g', 3)));
    if (id.fit.modes.empty())
        m_status->setText(tr("No mode was identified in the band: try a longer excitation, a larger amplitude or "
                             "another band."));
    else
        m_status->setText(tr("Identified %n mode(s). Recommended: %1.", nullptr, int(id.fit.modes.size()))
                              .arg(id.ranking.empty() ? tr("none") : methodTitle(id.ranking.front().spec.method)));
}

void CalibrateWindow::showSelectedShaper()
{
    const int row = m_ranking->currentRow();
    m_useShaper->setText(row <= 0 ? tr("&Use recommended shaper") : tr("&Use selected shaper"));
    m_useShaper->setEnabled(m_phase == Phase::Idle && m_result && row >= 0);
    m_plot->setSelectedShaper(row);
}

bool CalibrateWindow::exportJson(const QString& path)
{
    if (!m_result)
        return false;
    const QByteArray text = QJsonDocument(io::calibrationJson(*m_result, m_rigName, m_running)).toJson(QJsonDocument::Indented);
    try {
        storage::AtomicFile file(path.toStdString());
        file.stream().write(text.constData(), text.size());
        file.commit();
    } catch (const std::exception& e) {
        m_status->setText(tr("Not exported: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
    m_status->setText(tr("Exported to %1").arg(path));
    return true;
}

bool CalibrateWindow::saveGraph(const QString& path)
{
    if (!m_plot->save(path)) {
        m_status->setText(tr("Cannot write %1").arg(path));
        return false;
    }
    m_status->setText(tr("Graph saved to %1").arg(path));
    return true;
}

void CalibrateWindow::exportJsonAs()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export the calibration"),
                                                      QStringLiteral("calibration-%1.json").arg(m_rigName),
                                                      tr("JSON (*.json)"));
    if (!path.isEmpty())
        exportJson(path);
}

void CalibrateWindow::saveGraphAs()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Save the graph"),
                                                      QStringLiteral("calibration-%1.png").arg(m_rigName),
                                                      tr("PNG image (*.png);;SVG drawing (*.svg)"));
    if (!path.isEmpty())
        saveGraph(path);
}

} // namespace posicast::ui
