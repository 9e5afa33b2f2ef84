#pragma once
// What `run`, `calibrate` and `modes` share: choosing the rig and experiment files from the command line,
// connecting a serial rig, recording a run.

#include "core/engine/engine.hpp"
#include "core/engine/experiment.hpp"
#include "core/rig/serial_rig.hpp"
#include "core/storage/recorder.hpp"

#include <QCommandLineParser>
#include <QJsonObject>
#include <QString>

namespace posicast::cli {

// --rig arm|pendulum|FILE: a built-in name or a file. Throws UsageError with the file's message.
engine::RigConfig loadRig(const QString& rigOption);

// --mode WN,ZETA (repeatable) into modes; UsageError naming the bad text.
std::vector<control::Mode> parseModes(const QStringList& texts);

// --policy fifo|other, --priority N, --cpu N, --spin-tail-us US, --no-mlock: the real-time worker's
// scheduling (rig/realtime.hpp), shared by `run` and `latency`.
struct RealTimeOptions {
    RealTimeOptions();
    QList<QCommandLineOption> all() const;
    // settings with what was given on the command line applied over it; UsageError naming a bad value.
    rig::RealTimeSettings apply(const QCommandLineParser& parser, rig::RealTimeSettings settings) const;

    QCommandLineOption policy, priority, cpu, spinTail, noLock, noLatencyHold;
};

// --baud N, --timeout S, --model RIG: the options of --rig serial:PATH (serialOptions() makes them).
struct SerialOptions {
    QCommandLineOption baud, timeout, model;

    QList<QCommandLineOption> all() const { return {baud, timeout, model}; }
};
SerialOptions serialOptions();

// A serial rig, connected (it has answered HELLO), when rigOption is serial:PATH; null otherwise (then
// --baud, --timeout and --model are a UsageError). modelName: the rig file or built-in name to design
// from, --model or what the rig announces. A rig that does not answer is a RunError. Under --check the
// command ends before connecting (checkpoint()).
std::unique_ptr<rig::SerialRig> connectSerialRig(const QString& rigOption, const QCommandLineParser& parser,
                                                 const SerialOptions& serial, const RealTimeOptions& realTime,
                                                 QString& modelName);

// The worker's options for a headless run: paced in real time or as fast as it goes, with a UI queue (and,
// when recording, a recorder queue) deep enough for the command's reader; it ends at the first fault tick.
engine::EngineOptions headlessEngineOptions(bool realTimePacing, const rig::RealTimeSettings& realTime, bool recording);

// --record [--db FILE]: the recorder on the run's recorder queue (worker built with recorderQueueCapacity);
// a library that cannot be opened is a RunError.
std::unique_ptr<storage::Recorder> startRecording(const QString& databasePath, const QString& rigName,
                                                  const engine::RigConfig& rig, const engine::ExperimentConfig& experiment,
                                                  engine::Engine& worker, bool serialDrive);

// How a headless run ended: as planned, at a rig fault, or interrupted by SIGTERM / SIGINT; and for a serial
// rig, what made it safe.
struct RunEnd {
    engine::EngineStatistics statistics;
    int signal = 0;                 // the signal that interrupted the run (TerminationSignals), 0 if none
    QString fault;                  // the rig's fault in the host's words, empty if none
    double atS = 0.0;               // run time of the fault tick, or of the end [s]
    bool serial = false;
    bool stopAcknowledged = false;  // serial: the rig acknowledged the STOP of the run's end
    QString safeState;              // serial: what made the rig safe (SerialRig::safeStateText)
};
// "the serial line X closed at 2.250 s; the rig's watchdog makes it safe within 300 ms"
QString faultText(const RunEnd& end);
// "interrupted by SIGTERM at 5.120 s; the rig acknowledged STOP"
QString interruptionText(const RunEnd& end);

// After runToTheEnd: waits (serial, at most the rig's timeout) for the acknowledgement of the STOP the
// worker's end sent, and, when recording, keeps the fault as an event at its tick and the end's reason
// (fault or signal), adds the timing and stops the recorder (a write error is a RunError saying what it
// cost; the session is reported on stderr).
RunEnd endRun(engine::Engine& worker, rig::SerialRig* serial, storage::Recorder* recorder);
// An interrupted run's one line on stderr ("posicast-cli COMMAND: interrupted by ..."); returns the exit
// status a shell gives a process that signal ended (128 + signal).
int reportInterruption(const QString& command, const RunEnd& end);

// What went over a serial rig's line (SerialLinkStatistics), whether the rig acknowledged STOP and what made
// it safe: as JSON ("serial" of run and calibrate --json), and as the text line run and calibrate print.
QJsonObject serialJson(const rig::SerialRig& r, bool stopAcknowledged);
void printSerialLine(const rig::SerialRig& r);

} // namespace posicast::cli
