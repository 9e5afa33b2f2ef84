#include "app/cli/run_support.hpp"

#include "app/cli/cli_support.hpp"
#include "app/common/termination_signals.hpp"
#include "core/io/json_reader.hpp"
#include "core/storage/database.hpp"
#include "core/storage/engine_recording.hpp"

#include <stdexcept>

namespace posicast::cli {

engine::RigConfig loadRig(const QString& rigOption)
{
    try {
        return engine::loadRigConfig(rigOption);
    } catch (const engine::ConfigError& e) {
        throw UsageError(QString::fromUtf8(e.what()));
    }
}

std::vector<control::Mode> parseModes(const QStringList& texts)
{
    std::vector<control::Mode> modes;
    for (const QString& text : texts) {
        const QStringList parts = text.split(QLatin1Char(','));
        if (parts.size() != 2)
            throw UsageError(tr("--mode: '%1' is not WN,ZETA (rad/s, damping)").arg(text));
        const control::Mode m{parseNumber(QStringLiteral("--mode"), parts[0]), parseNumber(QStringLiteral("--mode"), parts[1])};
        if (const control::Status s = control::checkMode(m); !s)
            throw UsageError(QStringLiteral("--mode: '%1': %2").arg(text, QString::fromStdString(s.error().text())));
        modes.push_back(m);
    }
    return modes;
}

RealTimeOptions::RealTimeOptions()
    : policy(QStringLiteral("policy"), tr("Real-time scheduling: fifo (SCHED_FIFO when permitted, else the best nice value) or other (default fifo)."), tr("POLICY")),
      priority(QStringLiteral("priority"), tr("SCHED_FIFO priority of the worker, 1 to 99 (default 80; the serial I/O thread runs one above)."), tr("N")),
      cpu(QStringLiteral("cpu"), tr("Pin the worker to this CPU (default: any)."), tr("N")),
      spinTail(QStringLiteral("spin-tail-us"), tr("Busy-wait this long before each deadline instead of sleeping [us] (default 0: off)."), tr("US")),
      noLock(QStringLiteral("no-mlock"), tr("Do not lock the process's memory (mlockall).")),
      noLatencyHold(QStringLiteral("no-latency-hold"), tr("Do not ask the kernel for 0 us CPU wake-up latency (/dev/cpu_dma_latency) while the loop runs."))
{
}

QList<QCommandLineOption> RealTimeOptions::all() const
{
    return {policy, priority, cpu, spinTail, noLock, noLatencyHold};
}

rig::RealTimeSettings RealTimeOptions::apply(const QCommandLineParser& parser, rig::RealTimeSettings s) const
{
    if (parser.isSet(policy)) {
        const QString p = parser.value(policy);
        if (p != QLatin1String("fifo") && p != QLatin1String("other"))
            throw UsageError(tr("--policy: '%1' is not fifo or other").arg(p));
        s.fifo = p == QLatin1String("fifo");
    }
    if (parser.isSet(priority))
        s.priority = parseInteger(QStringLiteral("--priority"), parser.value(priority), rig::RealTimeSettings::kPriority);
    if (parser.isSet(cpu))
        s.cpu = parseInteger(QStringLiteral("--cpu"), parser.value(cpu), rig::RealTimeSettings::kCpu);
    if (parser.isSet(spinTail))
        s.spinTailS = 1e-6 * parseNumber(QStringLiteral("--spin-tail-us"), parser.value(spinTail));
    if (parser.isSet(noLock))
        s.lockMemory = false;
    if (parser.isSet(noLatencyHold))
        s.holdCpuLatency = false;
    try {
        rig::validate(s);
    } catch (const std::invalid_argument& e) {
        throw UsageError(QString::fromUtf8(e.what()));
    }
    return s;
}

namespace {
// --baud: the rates a UART is set to (50 to 4 Mbaud); --timeout: up to an hour of silence.
constexpr control::Range kBaudRate{50, 4e6, "baud"};
constexpr control::Range kSilenceTimeoutS{0.0, 3600.0, "s", true};
} // namespace

// A free function, so that lupdate files the strings under posicast::cli, where tr() looks them up.
SerialOptions serialOptions()
{
    return {QCommandLineOption(QStringLiteral("baud"), tr("Baud rate of a serial rig (default 921600)."), tr("N")),
            QCommandLineOption(QStringLiteral("timeout"), tr("A serial line silent this long is a fault [s] (default: the rig's)."),
                               tr("S")),
            QCommandLineOption(QStringLiteral("model"),
                               tr("The model a serial rig is designed from: arm, pendulum or a rig file (default: the name "
                                  "the rig announces)."),
                               tr("RIG"))};
}

std::unique_ptr<rig::SerialRig> connectSerialRig(const QString& rigOption, const QCommandLineParser& parser,
                                                 const SerialOptions& serial, const RealTimeOptions& realTime,
                                                 QString& modelName)
{
    if (!rigOption.startsWith(QLatin1String("serial:"))) {
        if (parser.isSet(serial.model) || parser.isSet(serial.baud) || parser.isSet(serial.timeout))
            throw UsageError(tr("--model, --baud and --timeout are for --rig serial:PATH"));
        return nullptr;
    }
    rig::SerialRigOptions so;
    so.portName = rigOption.mid(7);
    if (so.portName.isEmpty())
        throw UsageError(tr("--rig serial:PATH needs the path of the serial port"));
    if (parser.isSet(serial.baud))
        so.baudRate = parseInteger(QStringLiteral("--baud"), parser.value(serial.baud), kBaudRate);
    if (parser.isSet(serial.timeout))
        so.silenceTimeoutS = parseNumber(QStringLiteral("--timeout"), parser.value(serial.timeout), kSilenceTimeoutS);
    so.ioThread = rig::servingSettings(realTime.apply(parser, rig::RealTimeSettings{}));
    so.cancel = app::TerminationSignals::cancelFlag();   // SIGTERM / SIGINT abandon the wait for the HELLO
    checkpoint();   // what follows needs the rig: its HELLO names the model
    std::unique_ptr<rig::SerialRig> rig;
    try {
        rig = std::make_unique<rig::SerialRig>(so);
    } catch (const std::runtime_error& e) {
        throw RunError(QString::fromUtf8(e.what()));
    }
    modelName = parser.isSet(serial.model) ? parser.value(serial.model) : QString::fromStdString(rig->info().name);
    return rig;
}

engine::EngineOptions headlessEngineOptions(bool realTimePacing, const rig::RealTimeSettings& realTime, bool recording)
{
    engine::EngineOptions options;
    options.pacing = realTimePacing ? engine::Pacing::RealTime : engine::Pacing::AsFastAsPossible;
    options.endAtFault = true;          // a fault ends a headless run when it happens, not at its planned end
    options.uiQueueCapacity = 1 << 14;
    options.realTime = realTime;
    if (recording)
        options.recorderQueueCapacity = 1 << 14;
    return options;
}

std::unique_ptr<storage::Recorder> startRecording(const QString& databasePath, const QString& rigName,
                                                  const engine::RigConfig& rig, const engine::ExperimentConfig& experiment,
                                                  engine::Engine& worker, bool serialDrive)
{
    try {
        return storage::startEngineRecording(databasePath.toStdString(), rigName, rig, experiment, serialDrive, worker,
                                             {"cli"}, nullptr);
    } catch (const storage::DatabaseError& e) {
        throw RunError(QString::fromUtf8(e.what()));
    }
}

// Free functions, so that lupdate files the strings under posicast::cli, where tr() looks them up.
QString faultText(const RunEnd& end)
{
    const QString at = tr("%1 at %2 s").arg(end.fault).arg(end.atS, 0, 'f', 3);
    return end.serial ? tr("%1; %2").arg(at, end.safeState) : at;
}

QString interruptionText(const RunEnd& end)
{
    const QString at = tr("interrupted by %1 at %2 s").arg(app::TerminationSignals::name(end.signal)).arg(end.atS, 0, 'f', 3);
    return end.serial ? tr("%1; %2").arg(at, end.safeState) : at;
}

RunEnd endRun(engine::Engine& worker, rig::SerialRig* serial, storage::Recorder* recorder)
{
    RunEnd end;
    end.statistics = worker.statistics();
    const engine::EngineStatistics& stats = end.statistics;
    const double rateHz = worker.pipeline().sampleRateHz();
    end.signal = app::TerminationSignals::received();
    if (stats.rigFaulted) {
        end.fault = QString::fromStdString(worker.pipeline().rig().faultMessage());
        end.atS = double(stats.firstFaultTick) / rateHz;
    } else {
        end.atS = double(stats.ticks) / rateHz;
    }
    // The worker tripped the rig when it ended: a serial rig got STOP (retried by its I/O thread); wait for
    // the acknowledgement, up to the rig's timeout (docs/protocol.md §5.6).
    if (serial) {
        end.serial = true;
        end.stopAcknowledged = serial->waitForStopAcknowledged(serial->stopWaitS());
        end.safeState = QString::fromStdString(serial->safeStateText(end.stopAcknowledged));
    }
    if (!recorder)
        return end;
    // What the session says of its end: the fault at its tick (the frames before it are all it holds),
    // or the signal; a run that ended as planned has no end reason.
    if (stats.rigFaulted) {
        recorder->addEvent({static_cast<std::int64_t>(stats.firstFaultTick), storage::event_kind::kFault,
                            io::compactJson({{QStringLiteral("message"), end.fault}})});
        recorder->setEndReason(tr("the rig faulted at %1 s: %2").arg(end.atS, 0, 'f', 3).arg(end.fault).toStdString());
    } else if (end.signal != 0) {
        recorder->setEndReason(tr("interrupted by %1 at %2 s")
                                   .arg(app::TerminationSignals::name(end.signal))
                                   .arg(end.atS, 0, 'f', 3)
                                   .toStdString());
    }
    storage::recordTiming(*recorder, stats);
    recorder->stop();
    if (recorder->failed())
        throw RunError(QString::fromStdString(recorder->errorMessage()) + QLatin1Char(' ')
                       + tr("%1 frames after them were not recorded.").arg(recorder->framesLost()));
    err() << tr("Recorded session %1 (%2 frames)").arg(recorder->sessionId()).arg(recorder->framesCommitted()) << '\n';
    return end;
}

int reportInterruption(const QString& command, const RunEnd& end)
{
    err() << "posicast-cli " << command << ": " << interruptionText(end) << '\n';
    return app::TerminationSignals::exitCode(end.signal);
}

QJsonObject serialJson(const rig::SerialRig& r, bool stopAcknowledged)
{
    const rig::SerialLinkStatistics l = r.statistics();
    return {{QStringLiteral("stopAcknowledged"), stopAcknowledged},
            {QStringLiteral("safeState"), QString::fromStdString(r.safeStateText(stopAcknowledged))},
            {QStringLiteral("telemetryReceived"), double(l.telemetryReceived)},
            {QStringLiteral("telemetryMissing"), double(l.telemetryMissing)},
            {QStringLiteral("telemetryOutOfOrder"), double(l.telemetryOutOfOrder)},
            {QStringLiteral("telemetryDuplicates"), double(l.telemetryDuplicates)},
            {QStringLiteral("late"), double(l.late)},
            {QStringLiteral("badFrames"), double(l.badFrames)},
            {QStringLiteral("malformed"), double(l.malformed)},
            {QStringLiteral("commandsSent"), double(l.commandsSent)},
            {QStringLiteral("commandsLost"), double(l.commandsLost)},
            {QStringLiteral("rigBadFrames"), double(l.rigBadFrames)},
            {QStringLiteral("reconnects"), double(l.reconnects)},
            {QStringLiteral("silenceAtFaultS"), l.silenceAtFaultS},
            {QStringLiteral("stopsSent"), double(l.stopsSent)},
            {QStringLiteral("stopsAcknowledged"), double(l.stopsAcknowledged)},
            {QStringLiteral("ioThreadPolicy"), QString::fromStdString(l.ioThreadPolicy)},
            {QStringLiteral("linkUp"), l.linkUp},
            {QStringLiteral("rateHz"), r.info().sampleRateHz},
            {QStringLiteral("rigName"), QString::fromStdString(r.info().name)}};
}

void printSerialLine(const rig::SerialRig& r)
{
    const rig::SerialLinkStatistics l = r.statistics();
    out() << tr("Serial line: %1 telemetry frames, %2 missing, %3 out of order, %4 late; %5 bad frames, %6 malformed; %7 commands sent; the rig dropped %8; %9 reconnects")
                 .arg(l.telemetryReceived).arg(l.telemetryMissing).arg(l.telemetryOutOfOrder).arg(l.late)
                 .arg(l.badFrames).arg(l.malformed).arg(l.commandsSent).arg(l.rigBadFrames).arg(l.reconnects)
          << '\n';
}

} // namespace posicast::cli
