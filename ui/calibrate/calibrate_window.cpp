#include "ui/calibrate/calibrate_window.hpp"

#include "core/control/impulse_shapers.hpp"
#include "core/control/shaper_registry.hpp"
#include "core/engine/modal.hpp"
#include "core/io/identification_json.hpp"
#include "core/storage/atomic_file.hpp"
#include "core/storage/session_reader.hpp"
#include "ui/calibrate/frf_plot.hpp"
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
    QString rigName;                    // the session's rig, and the units of its r_shaped and acc
    QString inputUnit, outputUnit;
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
    const auto spin = [this](const char* name, double low, double high, int decimals, const QString& suffix) {
        auto* box = new QDoubleSpinBox(this);
        box->setObjectName(QString::fromLatin1(name));
        box->setRange(low, high);
        box->setDecimals(decimals);
        box->setSuffix(suffix);
        return box;
    };
    m_from = spin("excitationFrom", 0.01, 200.0, 2, tr(" Hz"));
    m_to = spin("excitationTo", 0.1, 500.0, 1, tr(" Hz"));
    m_duration = spin("excitationDuration", 5.0, 1200.0, 0, tr(" s"));
    m_amplitude = spin("excitationAmplitude", 0.001, 0.5, 3, QString());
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

    m_session = new QSpinBox(this);
    m_session->setObjectName(QStringLiteral("calibrationSession"));
    m_session->setRange(1, std::numeric_limits<int>::max());
    m_session->setPrefix(tr("session "));
    m_identifySession = new QPushButton(tr("&Identify"), this);
    m_identifySession->setObjectName(QStringLiteral("identifySession"));
    m_identifySession->setToolTip(tr("Identify a recorded run of the session library (r_shaped to acc) over the band "
                                     "above, e.g. a calibration recorded earlier"));
    auto* sessionRow = new QHBoxLayout;
    sessionRow->addWidget(m_session, 1);
    sessionRow->addWidget(m_identifySession);
    auto* sessionBox = new QGroupBox(tr("Recorded run"), this);
    sessionBox->setLayout(sessionRow);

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
    auto* resultButtons = new QHBoxLayout;
    resultButtons->addWidget(m_useShaper);
    resultButtons->addStretch(1);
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
        connect(m_workbench, &Workbench::runEnded, this, [this] {
            if (m_phase == Phase::Exciting)
                abandon(tr("The run ended before the excitation did: the calibration was abandoned."), RunEnd::LeaveIt);
        });
    }
    showRig();
    applyRigDefaults();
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
                                                      m_session, m_identifySession})
        w->setEnabled(idle);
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

bool CalibrateWindow::identifySession(std::int64_t sessionId)
{
    if (m_phase != Phase::Idle)
        return false;
    m_running = excitation();
    auto job = std::make_shared<Job>();
    job->libraryPath = (m_workbench ? m_workbench->sessionLibrary() : QString()).toStdString();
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

void CalibrateWindow::startIdentification(std::shared_ptr<Job> job)
{
    setPhase(Phase::Identifying);
    m_progress->setRange(0, 0);   // busy: the fit gives no fraction done
    m_progress->setFormat(QString());
    m_status->setText(tr("Identifying: Welch spectra, modal fit, shaper ranking ..."));
    job->options.fit.fromHz = m_running.fromHz;
    job->options.fit.toHz = m_running.toHz;
    job->options.fit.maxModes = m_maxModes->value();
    m_job = job;
    if (m_thread.joinable())
        m_thread.join();
    QPointer<CalibrateWindow> self(this);
    m_thread = std::thread([job, self] {
        try {
            if (job->sessionId > 0) {
                const storage::SessionReader reader(job->libraryPath, job->sessionId);
                const auto series = [&](const char* name, QString& unit) {
                    const int index = reader.signalIndex(name);
                    if (index < 0)
                        throw std::invalid_argument(std::string("the session has no signal ") + name);
                    unit = QString::fromStdString(reader.signalList()[std::size_t(index)].unit);
                    return reader.samples(index, reader.firstTick(), reader.endTick()).values;
                };
                job->input = series(engine::channel::kShapedReference, job->inputUnit);
                job->output = series(engine::channel::kAcceleration, job->outputUnit);
                job->sampleRateHz = reader.summary().sampleRateHz;
                job->rigName = QString::fromStdString(reader.summary().rig);
            }
            job->result = ident::identify(job->input, job->output, job->sampleRateHz, job->options);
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
    if (job->sessionId > 0) {
        m_rigName = job->rigName;
        m_responseUnit = tr("%1/%2").arg(job->outputUnit, job->inputUnit);
        try {   // the model the session's rig names, when it names a built-in one
            m_modelModes = engine::closedLoopModes(engine::loadRigConfig(QStringLiteral("builtin:") + job->rigName));
        } catch (const std::exception&) {
            m_modelModes.clear();
        }
    }
    showResult();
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
    }
    const double logLow = std::log10(m_running.fromHz), logHigh = std::log10(m_running.toHz);
    for (int i = 0; i < kFittedPoints; ++i) {
        const double f = std::pow(10.0, logLow + (logHigh - logLow) * i / (kFittedPoints - 1));
        curves.fittedHz.push_back(f);
        curves.fitted.push_back(id.fit.response(f));
    }
    for (const ident::IdentifiedMode& m : id.fit.modes)
        curves.modeHz.push_back(m.frequencyHz());
    curves.responseUnit = m_responseUnit;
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
    if (!m_result || row < 0 || std::size_t(row) >= m_result->ranking.size())
        return;
    // What the chosen shaper leaves of the measured response: |H(f)| V(f), V at the identified damping.
    const ident::ShaperCandidate& c = m_result->ranking[std::size_t(row)];
    std::vector<double> shaped;
    const FrfCurves& curves = m_plot->curves();
    shaped.reserve(curves.frequencyHz.size());
    for (std::size_t i = 0; i < curves.frequencyHz.size(); ++i)
        shaped.push_back(std::abs(curves.measured[i])
                         * ident::residualVibrationAt(c.sequence, curves.frequencyHz[i], m_result->fit.modes, 1.0));
    m_plot->setShaped(std::move(shaped), methodTitle(c.spec.method));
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
