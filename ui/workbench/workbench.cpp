#include "ui/workbench/workbench.hpp"

#include "core/control/shaper_registry.hpp"
#include "core/engine/modal.hpp"
#include "core/engine/pipeline.hpp"
#include "core/storage/calibration_session.hpp"
#include "core/storage/engine_recording.hpp"
#include "core/storage/session_store.hpp"
#include "ui/channel_labels.hpp"
#include "ui/workbench/locale_number.hpp"

#include <QCoreApplication>
#include <QDateTime>
#include <QPointer>
#include <QTimer>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>

namespace posicast::ui {

namespace {

using engine::Command;
using Kind = engine::Command::Kind;

constexpr double kRunLengthS = 24.0 * 3600.0;   // a live run lasts until Stop
constexpr int kStatisticsEvery = 10;            // refreshes between statistics updates (4 Hz)
constexpr std::size_t kBatchCapacity = 8192;    // frames per refresh, as the UI queue holds

} // namespace

// One serial connect, shared by the thread that waits for the rig's HELLO and the workbench.
struct Workbench::ConnectAttempt {
    rig::SerialRigOptions options;
    std::shared_ptr<std::atomic<bool>> cancel = std::make_shared<std::atomic<bool>>(false);
    std::optional<engine::ExperimentConfig> startAfter;
    std::unique_ptr<rig::SerialRig> rig;   // set by the thread when the rig answered
    QString error;                         // set by the thread when it did not
};

Workbench::Workbench(QObject* parent) : QObject(parent)
{
    m_batch.reserve(kBatchCapacity);
    m_refreshTimer = new QTimer(this);
    m_refreshTimer->setInterval(kRefreshIntervalMs);
    m_refreshTimer->setTimerType(Qt::PreciseTimer);
    connect(m_refreshTimer, &QTimer::timeout, this, &Workbench::refresh);
    m_stopAckTimer = new QTimer(this);
    m_stopAckTimer->setInterval(kStopAcknowledgementPollMs);
    connect(m_stopAckTimer, &QTimer::timeout, this, &Workbench::pollStopAcknowledgement);
    m_stateDetail = tr("Choose a rig and connect.");
}

Workbench::~Workbench()
{
    shutDown();
    if (isAwaitingStopAcknowledgement()) {
        // Nothing waited for the answer on the event loop (a window closed without its close event): the
        // rest of the bound is waited out here, the last thing this workbench does.
        while (!stopAnswered() && m_stopAckClock.elapsed() < m_stopAckTimeoutMs)
            std::this_thread::sleep_for(std::chrono::milliseconds(kStopAcknowledgementPollMs));
        concludeStopAcknowledgement(stopAnswered());
    }
}

QString referenceProgramText(engine::ReferenceProgram::Kind kind)
{
    using K = engine::ReferenceProgram::Kind;
    switch (kind) {
    case K::Knob: return Workbench::tr("knob");
    case K::Steps: return Workbench::tr("steps");
    case K::SquareWave: return Workbench::tr("square wave");
    case K::SetPoints: return Workbench::tr("set points");
    case K::Sweep: return Workbench::tr("sine sweep");
    case K::Multisine: return Workbench::tr("multisine");
    case K::Pulses: return Workbench::tr("pulse train");
    }
    return {};
}

engine::ExperimentConfig Workbench::liveExperiment(const engine::ReferenceProgram& reference,
                                                   const engine::ShaperSettings& shaper,
                                                   const engine::AdaptiveSettings& adaptive)
{
    engine::ExperimentConfig ex;
    ex.source = QStringLiteral("gui");
    ex.durationS = kRunLengthS;
    ex.seed = 1;
    ex.reference = reference;
    ex.shaper = shaper;
    ex.adaptive = adaptive;
    return ex;
}

void Workbench::setRecordNextRun(bool on)
{
    if (on == m_recordNextRun)
        return;
    m_recordNextRun = on;
    emit recordNextRunChanged(on);
}

QString Workbench::sessionLibrary() const
{
    return m_sessionLibrary.isEmpty() ? QString::fromStdString(storage::defaultDatabasePath()) : m_sessionLibrary;
}

std::vector<control::Mode> Workbench::closedLoopModes() const
{
    return m_rigConfig ? engine::closedLoopModes(*m_rigConfig) : std::vector<control::Mode>{};
}

void Workbench::setState(State state, const QString& detail)
{
    m_state = state;
    m_stateDetail = detail;
    emit stateChanged(state, detail);
}

// ---- connecting ----------------------------------------------------------------------------------------

void Workbench::releaseLastRun()
{
    // A serial port is held by one rig at a time: the last run's rig (in its pipeline) goes first, and with
    // it the wait for its STOP acknowledgement (what it answered until now is what is reported).
    if (isAwaitingStopAcknowledgement())
        concludeStopAcknowledgement(stopAnswered());
    m_engine.reset();
    m_drivenSerial = nullptr;
    m_drivenRig = nullptr;
    m_serialRig.reset();
}

bool Workbench::connectSimulated(RigSource source)
{
    if (isRunning()) {
        emit notice(tr("Stop the run before connecting another rig"), 5000);
        return false;
    }
    cancelConnect();
    releaseLastRun();
    m_source = source;
    m_serialOptions.reset();
    try {
        const engine::RigConfig config = engine::loadRigConfig(
            source == RigSource::SimulatedArm ? QStringLiteral("builtin:arm") : QStringLiteral("builtin:pendulum"));
        const std::unique_ptr<rig::Rig> probe = engine::makeRig(config, 1);
        adoptRig(config, probe->info());
    } catch (const std::exception& e) {
        m_rigConfig.reset();
        failConnect(QString::fromUtf8(e.what()));
        return false;
    }
    return true;
}

bool Workbench::connectSerial(const rig::SerialRigOptions& options, std::optional<engine::ExperimentConfig> startAfter)
{
    if (isRunning()) {
        emit notice(tr("Stop the run before connecting another rig"), 5000);
        return false;
    }
    if (m_connectThread.joinable()) {   // an attempt still under way (or cancelled and ending): end it first
        m_attempt->cancel->store(true);
        m_connectThread.join();
    }
    releaseLastRun();
    m_rigConfig.reset();
    if (m_source != RigSource::Serial || !m_serialOptions || m_serialOptions->portName != options.portName)
        m_lastSerialOutput.reset();   // another rig: where it stands is not known
    m_source = RigSource::Serial;
    m_serialOptions = options;
    if (options.portName.isEmpty()) {
        failConnect(tr("choose or type a serial port"));
        return false;
    }
    auto attempt = std::make_shared<ConnectAttempt>();
    attempt->options = options;
    attempt->options.cancel = attempt->cancel;
    attempt->startAfter = std::move(startAfter);
    m_attempt = attempt;
    setState(State::Connecting, tr("Connecting to %1 ...").arg(options.portName));
    emit notice(tr("Connecting to %1 ...").arg(options.portName), 0);
    // SerialRig's constructor waits up to connectTimeoutS for the HELLO: never on this (the GUI) thread.
    m_connectThread = std::thread([this, attempt] {
        try {
            attempt->rig = std::make_unique<rig::SerialRig>(attempt->options);
        } catch (const std::exception& e) {
            attempt->error = QString::fromUtf8(e.what());
        }
        QMetaObject::invokeMethod(this, [this, attempt] { finishConnect(attempt); }, Qt::QueuedConnection);
    });
    return true;
}

void Workbench::cancelConnect()
{
    if (!isConnecting())
        return;
    m_attempt->cancel->store(true);
    const QString port = m_attempt->options.portName;
    setState(State::Disconnected, tr("Connecting to %1 was cancelled.").arg(port));
    emit notice(tr("Connecting to %1 cancelled").arg(port), 5000);
}

bool Workbench::isConnecting() const { return m_attempt && !m_attempt->cancel->load(); }

void Workbench::finishConnect(const std::shared_ptr<ConnectAttempt>& attempt)
{
    if (attempt != m_attempt)
        return;   // superseded: its thread was joined when the newer attempt began
    if (m_connectThread.joinable())
        m_connectThread.join();   // the thread's last act was to post this
    m_attempt.reset();
    if (attempt->cancel->load())
        return;   // cancelled: the state said so already; a rig that answered meanwhile is let go here
    if (!attempt->rig) {
        failConnect(attempt->error);
        return;
    }
    try {
        // The model to design from is the one the rig names in its HELLO (as posicast-cli run does).
        const engine::RigConfig config = engine::loadRigConfig(QString::fromStdString(attempt->rig->info().name));
        m_serialRig = std::move(attempt->rig);
        adoptRig(config, m_serialRig->info());
    } catch (const std::exception& e) {
        m_serialRig.reset();
        failConnect(QString::fromUtf8(e.what()));
        return;
    }
    if (attempt->startAfter)
        start(*attempt->startAfter);
}

void Workbench::failConnect(const QString& why)
{
    const QString text = tr("Cannot connect the rig: %1").arg(why);
    setState(State::Disconnected, QString());
    emit problem(text);
    emit connectFailed(text);
}

void Workbench::adoptRig(const engine::RigConfig& config, const rig::RigInfo& info)
{
    m_rigConfig = config;
    m_rigInfo = info;
    forgetStopAcknowledgement();   // the last rig's answer is not this one's
    const std::vector<control::Mode> modes = engine::closedLoopModes(config);
    const auto low = std::count_if(modes.begin(), modes.end(),
                                   [](const control::Mode& m) { return m.naturalFrequency < 100.0; });
    setState(State::Connected, tr("%1: %2 Hz, %n mode(s) below 100 rad/s", "", static_cast<int>(low))
                                   .arg(rigDescriptionText(info))
                                   .arg(info.sampleRateHz, 0, 'f', 0));
    emit connected();
    emit notice(tr("Connected; press Start (F5) to run"), 5000);
}

// ---- running ---------------------------------------------------------------------------------------------

double Workbench::restingOutput() const
{
    return m_source == RigSource::Serial && m_lastSerialOutput ? *m_lastSerialOutput : 0.0;
}

bool Workbench::start(const engine::ExperimentConfig& requested)
{
    if (isRunning())
        return true;
    if (isConnecting()) {
        m_attempt->startAfter = requested;   // the run starts when the rig answers (unless cancelled)
        return true;
    }
    if (!m_rigConfig && m_source != RigSource::Serial) {
        emit problem(tr("Cannot start: %1").arg(tr("connect a rig first")));
        return false;
    }
    // A serial rig is used up by a run (its end tripped it): connect afresh, then start.
    if (m_source == RigSource::Serial && !m_serialRig) {
        if (!m_serialOptions) {
            emit problem(tr("Cannot start: %1").arg(tr("connect a rig first")));
            return false;
        }
        return connectSerial(*m_serialOptions, requested);
    }
    // Bumpless: r (and with it the shaper's history, the estimator and the reference model) starts where
    // the rig's output is, so tick 0 commands no step; the knob or the program moves it from there.
    engine::ExperimentConfig experiment = requested;
    experiment.reference.initial = restingOutput();
    try {
        std::unique_ptr<rig::Rig> drive;
        rig::SerialRig* serial = nullptr;
        if (m_serialRig) {
            serial = m_serialRig.get();
            drive = std::move(m_serialRig);
        } else {
            drive = engine::makeRig(*m_rigConfig, experiment.seed);
        }
        rig::Rig* const driven = drive.get();
        auto pipeline = std::make_unique<engine::Pipeline>(*m_rigConfig, experiment, std::move(drive));
        engine::EngineOptions options;
        options.pacing = engine::Pacing::RealTime;
        options.stopAtDuration = false;
        options.realTime = m_realTime;
        if (m_recordNextRun || m_recordEveryRun)
            options.recorderQueueCapacity = 1 << 16;   // 65 s at 1 kHz before the real-time worker drops
        m_engine.reset();
        m_engine = std::make_unique<engine::Engine>(std::move(pipeline), options);
        m_drivenSerial = serial;
        m_drivenRig = driven;
    } catch (const std::exception& e) {
        emit problem(tr("Cannot start: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
    m_framesReceived = 0;
    m_lastFrame = {};
    m_refreshCount = 0;
    m_emergencyStopped = false;
    m_faultReported = false;
    m_rigTripped = false;
    m_emergencyStopTick.reset();
    m_faultTick.reset();
    m_resumeAdaptationAtTick.reset();
    forgetStopAcknowledgement();   // the new run has sent no STOP
    emit runStarted();   // views set up for the layout before the first frame
    m_engine->start();
    if (m_recordNextRun || m_recordEveryRun) {
        startRecording(experiment);
        setRecordNextRun(false);   // that was the next run
    }
    m_refreshTimer->start();
    setState(State::Running, rigDescriptionText(m_engine->pipeline().rigInfo()));
    emit notice(tr("Running"), 3000);
    return true;
}

void Workbench::stop()
{
    if (isConnecting())
        m_attempt->startAfter.reset();   // a Start waiting for the rig is called off; the connect goes on
    if (!isRunning())
        return;
    endRun(kTripStopped);
    emit notice(tr("Stopped"), 3000);
}

void Workbench::shutDown(const char* reason)
{
    if (m_connectThread.joinable()) {
        m_attempt->cancel->store(true);
        m_connectThread.join();
    }
    m_attempt.reset();
    if (isRunning()) {
        endRun(reason);
        return;
    }
    if (tripRig(reason))   // a rig a run left behind is tripped already (and its STOP waited for)
        awaitStopAcknowledgement();
    finishRecordingUnlessWaiting();
}

bool Workbench::tripRig(const char* reason)
{
    if (!m_drivenRig || m_rigTripped)
        return false;
    // A simulation is not thread-safe: it is tripped only once its worker has stopped. A serial rig's trip
    // is safe from any thread (its I/O thread sends STOP).
    if (!m_drivenSerial && isRunning())
        return false;
    if (m_drivenSerial)   // the STOPs sent before this trip's (reset()'s, the I/O thread's at a fault)
        m_stopsSentBeforeTrip = m_drivenSerial->statistics().stopsSent;
    m_drivenRig->trip(reason);
    m_rigTripped = true;
    m_lastTripReason = QString::fromLatin1(reason);
    emit rigTripped(m_lastTripReason);
    return true;
}

// ---- the STOP acknowledgement (docs/protocol.md §5.6) -----------------------------------------------------

void Workbench::awaitStopAcknowledgement()
{
    // A simulation is safe once tripped; a STOP the rig has acknowledged keeps it so (a later one, such as
    // the worker's own at the end of an emergency-stopped run, finds it IDLE and is not waited for again).
    if (!m_drivenSerial || !m_rigTripped || m_stopAck == StopAcknowledgement::Acknowledged)
        return;
    m_stopAckTimeoutMs = m_drivenSerial->hello().timeoutMs;
    m_stopAckClock.start();   // from the newest STOP
    m_stopAck = StopAcknowledgement::Waiting;
    m_stopAckTimer->start();
    emit stopAcknowledgementChanged(m_stopAck, stopAcknowledgementText());
}

void Workbench::pollStopAcknowledgement()
{
    if (!isAwaitingStopAcknowledgement()) {
        m_stopAckTimer->stop();
        return;
    }
    if (stopAnswered())
        concludeStopAcknowledgement(true);
    else if (m_stopAckClock.elapsed() >= m_stopAckTimeoutMs)
        concludeStopAcknowledgement(false);
}

bool Workbench::stopAnswered() const
{
    // The trip's own STOP has gone out (the I/O thread sends it) and every STOP sent so far is answered;
    // without the first condition an earlier STOP's answer (reset()'s at the run's start) would be taken
    // for this one's while the I/O thread has not sent it yet.
    const rig::SerialLinkStatistics link = m_drivenSerial->statistics();
    return link.stopsSent > m_stopsSentBeforeTrip && link.stopsAcknowledged >= link.stopsSent;
}

void Workbench::concludeStopAcknowledgement(bool acknowledged)
{
    m_stopAckTimer->stop();
    m_stopAckWaitedMs = static_cast<int>(m_stopAckClock.elapsed());
    m_stopAck = acknowledged ? StopAcknowledgement::Acknowledged : StopAcknowledgement::Missing;
    const QString text = stopAcknowledgementText();
    const std::uint64_t tick = m_framesReceived > 0 ? m_lastFrame.tick : 0;
    emit eventMarked(tick, RunEvent::StopAcknowledgement, text);
    if (m_recorder)
        m_recorder->addEvent({static_cast<std::int64_t>(tick), kStopAcknowledgementEvent,
                              QStringLiteral("{\"acknowledged\":%1,\"waitedMs\":%2,\"timeoutMs\":%3}")
                                  .arg(acknowledged ? QStringLiteral("true") : QStringLiteral("false"))
                                  .arg(m_stopAckWaitedMs)
                                  .arg(m_stopAckTimeoutMs)
                                  .toStdString()});
    if (!isRunning())
        finishRecording();   // the run's end is known to the last word: the session is closed
    emit stopAcknowledgementChanged(m_stopAck, text);
    emit notice(text, acknowledged ? 8000 : 0);
}

QString Workbench::stopAcknowledgementText() const
{
    switch (m_stopAck) {
    case StopAcknowledgement::None: return {};
    case StopAcknowledgement::Waiting:
        return tr("STOP sent: waiting up to %1 ms for the rig's acknowledgement").arg(m_stopAckTimeoutMs);
    case StopAcknowledgement::Acknowledged: return tr("rig acknowledged STOP (in %1 ms)").arg(m_stopAckWaitedMs);
    case StopAcknowledgement::Missing:
        return tr("no acknowledgement in %1 ms: the rig's watchdog makes it safe within %2 ms")
            .arg(m_stopAckWaitedMs)
            .arg(m_stopAckTimeoutMs);
    }
    return {};
}

void Workbench::forgetStopAcknowledgement()
{
    if (m_stopAck == StopAcknowledgement::None)
        return;
    m_stopAck = StopAcknowledgement::None;
    emit stopAcknowledgementChanged(m_stopAck, QString());
}

void Workbench::finishRecordingUnlessWaiting()
{
    if (!isAwaitingStopAcknowledgement())
        finishRecording();
}

void Workbench::endRun(const char* tripReason)
{
    if (m_drivenSerial && m_framesReceived > 0 && !m_faultTick)
        m_lastSerialOutput = m_lastFrame.values[engine::kChanOutput];   // where the next run starts
    // A serial rig goes safe at once with the reason given here, before the worker's own end-of-run trip;
    // a simulation is tripped once its worker has stopped (tripRig says which).
    tripRig(tripReason);
    m_engine->stop();
    tripRig(tripReason);
    m_refreshTimer->stop();
    awaitStopAcknowledgement();   // of the STOPs this end (and the worker's) sent
    finishRecordingUnlessWaiting();
    refresh();   // what the worker sent before it stopped
    emit statisticsUpdated(m_engine->statistics());
    enterIdleState();
    emit runEnded();
}

void Workbench::enterIdleState()
{
    const QString rigFault = m_faultTick ? tr("The run was stopped by a rig fault at t = %1 s.")
                                               .arg(localeNumber(double(*m_faultTick) / m_engine->layout().sampleRateHz, 'f', 2))
                                         : QString();
    if (m_drivenSerial) {
        const QString port = m_serialOptions ? m_serialOptions->portName : QString();
        if (!m_drivenSerial->statistics().linkUp) {
            const QString why = QString::fromStdString(m_drivenSerial->faultMessage());
            setState(State::LinkLost, tr("The link to %1 is down (%2). Connect again when the rig is back.").arg(port, why)
                                          + (rigFault.isEmpty() ? QString() : QLatin1Char(' ') + rigFault));
            return;
        }
        // Whether the rig acknowledged the STOP follows (stopAcknowledgementChanged).
        if (!rigFault.isEmpty()) {
            setState(State::Faulted, rigFault + QLatin1Char(' ')
                                         + tr("%1 was sent STOP. Start connects to it again.").arg(port));
            return;
        }
        setState(State::Connected, tr("Stopped: %1 was sent STOP. Start connects to it again.").arg(port));
        return;
    }
    if (!rigFault.isEmpty() && m_rigConfig) {
        setState(State::Faulted, rigFault + QLatin1Char(' ') + tr("Press Start (F5) to run again."));
        return;
    }
    setState(m_rigConfig ? State::Connected : State::Disconnected,
             m_rigConfig ? tr("Press Start (F5) to run.") : tr("Choose a rig and connect."));
}

bool Workbench::post(const Command& command)
{
    if (!isRunning())
        return false;   // nothing to tell; the controls' state is used at the next start
    if (m_engine->post(command)) {
        markCommand(command);
        return true;
    }
    emit problem(tr("The engine did not take the command (its queue is full); try again."));
    return false;
}

void Workbench::markCommand(const Command& command)
{
    const std::uint64_t tick = m_framesReceived > 0 ? m_lastFrame.tick + 1 : 0;
    if (command.kind == Kind::SetShaper) {
        const auto title = control::shaperMethodInfo(command.shaper.method).title;
        emit eventMarked(tick, RunEvent::ShaperChanged, QString::fromUtf8(title.data(), static_cast<qsizetype>(title.size())));
    } else if (command.kind == Kind::SetOuterLoop) {
        emit eventMarked(tick, RunEvent::OuterLoopChanged, tr("new G, F"));
    } else if (command.kind == Kind::SetProgram) {
        const auto kind = static_cast<engine::ReferenceProgram::Kind>(command.program.kind);
        emit eventMarked(tick, RunEvent::ProgramChanged, referenceProgramText(kind));
        if (m_recorder)   // the session says when its reference changed program
            m_recorder->addEvent({static_cast<std::int64_t>(tick), storage::event_kind::kReferenceProgram,
                                  QStringLiteral("{\"program\":\"%1\"}").arg(QLatin1String(engine::referenceKindName(kind))).toStdString()});
    }
}

bool Workbench::isForeignFault(const engine::Frame& frame) const
{
    // Its own trip and the emergency stop are not faults.
    return (frame.flags & engine::kRigFault) && !(frame.flags & engine::kEmergencyStop) && !m_emergencyStopped
           && !m_rigTripped;
}

void Workbench::emergencyStop()
{
    if (!isRunning()) {
        emit notice(tr("Emergency stop: no rig is running"), 4000);
        return;
    }
    m_emergencyStopped = true;
    tripRig(kTripEmergencyStop);   // a serial rig goes safe now, from this thread
    awaitStopAcknowledgement();
    if (!m_engine->post(Command::of(Kind::EmergencyStop))) {
        // The command queue is full: stopping the worker is the next safest thing.
        endRun(kTripEmergencyStop);
        emit problem(tr("EMERGENCY STOP: the command queue was full, so the worker was stopped."));
        return;
    }
    setState(State::EmergencyStopped, rigDescriptionText(m_engine->pipeline().rigInfo()));
    emit notice(tr("Emergency stop"), 0);
}

void Workbench::setAdaptive(bool on)
{
    m_resumeAdaptationAtTick.reset();
    post(Command::of(on ? Kind::AdaptiveOn : Kind::AdaptiveOff));
}

void Workbench::postponeAdaptation(double seconds)
{
    if (!isRunning()) {
        emit notice(tr("Adaptation will wait %1 s after the start of the next run").arg(seconds), 5000);
        return;
    }
    if (post(Command::of(Kind::AdaptiveOff))) {
        m_resumeAdaptationAtTick = m_lastFrame.tick + static_cast<std::uint64_t>(
                                                          std::llround(seconds * m_engine->layout().sampleRateHz));
        emit notice(tr("Adaptation postponed for %1 s").arg(seconds), 5000);
    }
}

std::optional<std::vector<control::Mode>> Workbench::setOuterLoop(const control::TransferFunction& prefilter,
                                                                  const control::TransferFunction& controller)
{
    if (!isRunning()) {
        emit problem(tr("Start a rig first: the design goes to the running rig's outer loop."));
        return std::nullopt;
    }
    if (m_engine->pipeline().rigInfo().closesInnerLoop) {
        emit problem(tr("This rig closes its own loop: there is no outer loop to send G and F to."));
        return std::nullopt;
    }
    engine::RigConfig withNewLoop = *m_rigConfig;
    withNewLoop.prefilter = prefilter;
    withNewLoop.controller = controller;
    try {
        if (!post(Command::setOuterLoop(prefilter, controller, m_engine->layout().sampleRateHz)))
            return std::nullopt;
    } catch (const std::invalid_argument& e) {
        emit problem(tr("Cannot use this design on the rig: %1").arg(QString::fromUtf8(e.what())));
        return std::nullopt;
    }
    m_rigConfig = withNewLoop;   // later runs start with the new loop too
    return engine::closedLoopModes(withNewLoop);
}

// ---- frames ------------------------------------------------------------------------------------------------

void Workbench::refresh()
{
    if (!m_engine)
        return;
    engine::SpscQueue<engine::Frame>& queue = m_engine->uiFrames();
    m_batch.clear();
    engine::Frame frame;
    while (m_batch.size() < kBatchCapacity && queue.pop(frame)) {
        if ((frame.flags & engine::kEmergencyStop) && !m_emergencyStopTick) {
            m_emergencyStopTick = frame.tick;
            emit eventMarked(frame.tick, RunEvent::EmergencyStop, tr("EMERGENCY STOP"));
        }
        if (!m_faultTick && isForeignFault(frame)) {
            m_faultTick = frame.tick;
            emit eventMarked(frame.tick, RunEvent::RigFault, tr("rig fault"));
        }
        m_batch.push_back(frame);
    }
    ++m_refreshCount;
    if (!m_batch.empty()) {
        m_lastFrame = m_batch.back();
        m_framesReceived += m_batch.size();
        emit framesArrived(m_batch);

        if (m_resumeAdaptationAtTick && m_lastFrame.tick >= *m_resumeAdaptationAtTick) {
            m_resumeAdaptationAtTick.reset();
            if (post(Command::of(Kind::AdaptiveOn)))
                emit notice(tr("Adaptation resumed"), 3000);
        }
        // A fault the workbench did not cause itself ends the run: nothing after it is a measurement.
        if (m_faultTick && !m_faultReported) {
            m_faultReported = true;
            QString text;
            if (m_drivenSerial && m_drivenSerial->faulted())
                text = tr("Rig fault: %1. The run was stopped; Start connects to the rig again.")
                           .arg(QString::fromStdString(m_drivenSerial->faultMessage()));
            else
                text = tr("The rig reported a fault and holds its safe command. The run was stopped.");
            emit problem(text);
            endRun(kTripFault);
            return;
        }
    }
    if (m_refreshCount % kStatisticsEvery == 0)
        emit statisticsUpdated(m_engine->statistics());
    if (!m_engine->isRunning() && m_refreshTimer->isActive()) {
        // The worker ended by itself.
        m_refreshTimer->stop();
        tripRig(kTripRunEnded);
        awaitStopAcknowledgement();
        finishRecordingUnlessWaiting();
        emit statisticsUpdated(m_engine->statistics());
        enterIdleState();
        emit runEnded();
    }
}

// ---- recording ---------------------------------------------------------------------------------------------

namespace {

storage::SessionDetails toSessionDetails(const Workbench::RecordingDetails& d)
{
    storage::SessionDetails out{d.name.trimmed().toStdString(), d.notes.toStdString(), {}};
    for (const QString& tag : d.tags)
        if (!tag.trimmed().isEmpty())
            out.tags.push_back(tag.trimmed().toStdString());
    return out;
}

} // namespace

QString Workbench::defaultSessionName(const engine::ExperimentConfig& experiment) const
{
    QString rig = !m_rigConfig ? QString()
                  : m_source == RigSource::Serial ? tr("%1 (serial)").arg(QString::fromStdString(m_rigInfo.name))
                  : m_rigConfig->kind == engine::RigKind::Arm ? tr("arm") : tr("pendulum");
    const engine::ShaperSettings& shaper = experiment.shaper;
    QString method;
    if (experiment.source == QLatin1String(storage::kCalibrationSource)) {
        method = tr("calibration");   // the excitation, shaper off
    } else if (shaper.method == control::ShaperMethod::Off || !shaper.enabled) {
        method = tr("unshaped");
    } else {
        const auto title = control::shaperMethodInfo(shaper.method).title;
        method = QString::fromUtf8(title.data(), static_cast<qsizetype>(title.size()));
        if (experiment.adaptive.enabled)
            method = tr("%1 adaptive").arg(method);
    }
    return tr("%1, %2, %3").arg(rig, method, QDateTime::currentDateTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")));
}

bool Workbench::addRecordingEvent(const storage::Event& event)
{
    if (!m_recorder)
        return false;
    m_recorder->addEvent(event);
    return true;
}

void Workbench::setRecordingDetails(const RecordingDetails& details)
{
    m_details = details;
    if (m_recorder) {
        if (m_details.name.trimmed().isEmpty())   // a session always has a name: the one it was given at its start
            m_details.name = m_recordingDefaultName;
        m_recorder->setDetails(toSessionDetails(m_details));
    }
}

void Workbench::startRecording(const engine::ExperimentConfig& experiment)
{
    const QString rigName = m_drivenSerial ? QString::fromStdString(m_rigInfo.name)
                            : m_rigConfig->kind == engine::RigKind::Arm ? QStringLiteral("arm")
                                                                        : QStringLiteral("pendulum");
    m_recordingDefaultName = defaultSessionName(experiment);
    RecordingDetails details = m_details;
    if (details.name.trimmed().isEmpty())
        details.name = m_recordingDefaultName;
    if (!details.tags.contains(QStringLiteral("gui")))
        details.tags.prepend(QStringLiteral("gui"));   // recorded at the workbench
    try {
        // A write error arrives on the recorder's thread; the message is passed on from this one.
        QPointer<Workbench> self(this);
        m_recorder = storage::startEngineRecording(
            sessionLibrary().toStdString(), rigName, *m_rigConfig, experiment, m_drivenSerial != nullptr, *m_engine,
            {"gui"}, [self](const std::string& message) {
                QMetaObject::invokeMethod(qApp, [self, text = QString::fromStdString(message)] {
                    if (self)
                        emit self->problem(tr("Recording stopped: %1. What was written is kept.").arg(text));
                }, Qt::QueuedConnection);
            },
            storage::RunLength::UntilStopped);
    } catch (const std::exception& e) {
        emit problem(tr("Cannot record: %1. The run goes on unrecorded.").arg(QString::fromUtf8(e.what())));
    }
    if (m_recorder) {
        m_details = details;
        m_recorder->setDetails(toSessionDetails(m_details));   // written with the first batch
        emit recordingChanged(true);
    }
    emit recordingDetailsChanged();
}

void Workbench::finishRecording()
{
    if (!m_recorder)
        return;
    if (m_engine)
        storage::recordTiming(*m_recorder, m_engine->statistics());   // the run's timing, kept with the session
    m_recorder->stop();
    if (!m_recorder->failed())
        emit notice(tr("Recorded session %1 \"%2\" (%3 frames) in %4")
                        .arg(m_recorder->sessionId())
                        .arg(m_details.name)
                        .arg(m_recorder->framesCommitted())
                        .arg(sessionLibrary()),
                    10000);
    m_recorder.reset();
    m_details.name.clear();   // the next session gets its own name and notes; the tags stay
    m_details.notes.clear();
    emit recordingChanged(false);
    emit recordingDetailsChanged();
}

} // namespace posicast::ui
