#pragma once
// The live workbench without a screen: which rig is connected, the run on it (engine worker, pipeline,
// recorder) and how every run ends. Windows are views of it: they turn their controls into calls here
// and draw what its signals carry. It includes no window, dock or widget (the layer check holds it to
// that), so tests drive a whole lab session headless.
//
// Lifecycle:  Disconnected -> (connect) -> Connected -> (start) -> Running -> (stop) -> Connected
//                  a serial connect goes through Connecting, off the GUI thread, and can be cancelled;
//                  Running -> EmergencyStopped (the rig holds its safe state until Stop);
//                  Running -> Faulted / LinkLost when a rig fault ended the run;
//                  a rig fault the workbench did not cause ends the run at once (the reference program
//                  stops, the frames after the fault carry kRigFault and are not measurements); after a
//                  run whose serial link died the state is LinkLost, not Connected.
// A run starts from where the rig is (bumpless): the reference starts at the rig's output, not at the
// knob, so the first tick commands no step.
// Whatever ends a run (Stop, the emergency stop's queue-full fallback, the worker ending, shutDown, the
// destructor) trips the rig (rig.hpp) so that a serial rig is sent STOP and goes safe; the emergency stop
// trips a serial rig at once from the calling thread, before the worker even sees the command.
// After every such ending on a serial rig (the emergency stop and a fault among them) the workbench waits
// for the rig to acknowledge every STOP sent, up to the rig's timeout_ms (docs/protocol.md §5.6), polling
// from a timer on its own thread (never blocking it), and says which happened (stopAcknowledgementChanged,
// a plot event and, while recording, a session event). A serial run's recording is closed once that is
// known. Only the destructor, when nothing waited before, waits out the rest of the bound itself.

#include "core/engine/engine.hpp"
#include "core/engine/experiment.hpp"
#include "core/rig/serial_rig.hpp"
#include "core/storage/recorder.hpp"

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QStringList>

#include <memory>
#include <optional>
#include <thread>
#include <vector>

class QTimer;

namespace posicast::ui {

class Workbench : public QObject {
    Q_OBJECT
public:
    enum class RigSource { SimulatedArm, SimulatedPendulum, Serial };
    enum class State { Disconnected, Connecting, Connected, Running, EmergencyStopped, Faulted, LinkLost };
    Q_ENUM(State)

    static constexpr int kRefreshIntervalMs = 25;   // frames are drained at 40 Hz, never per sample
    // Why the rig was tripped (rig.hpp: string literals), as rigTripped() reports it.
    static constexpr const char* kTripStopped = "run stopped by the operator";
    static constexpr const char* kTripEmergencyStop = "emergency stop";
    static constexpr const char* kTripRunEnded = "run ended";
    static constexpr const char* kTripShutDown = "workbench closed";
    static constexpr const char* kTripFault = "rig fault";
    static constexpr const char* kTripSignal = "workbench ended by a signal";

    // Whether the rig has answered the STOP that ended (or emergency-stopped) the run (§5.6).
    enum class StopAcknowledgement { None, Waiting, Acknowledged, Missing };
    Q_ENUM(StopAcknowledgement)
    static constexpr int kStopAcknowledgementPollMs = 5;
    // The session event that records it: {"acknowledged": true, "waitedMs": 4, "timeoutMs": 300}.
    static constexpr const char* kStopAcknowledgementEvent = "stop_acknowledgement";

    // What the live plots mark (eventMarked).
    enum class RunEvent { EmergencyStop, RigFault, ShaperChanged, OuterLoopChanged, ProgramChanged, StopAcknowledgement };
    Q_ENUM(RunEvent)

    explicit Workbench(QObject* parent = nullptr);
    ~Workbench() override;   // as shutDown()
    Workbench(const Workbench&) = delete;
    Workbench& operator=(const Workbench&) = delete;

    // A live run lasts until Stop: the experiment a program from the Reference dock runs in.
    static engine::ExperimentConfig liveExperiment(const engine::ReferenceProgram& reference,
                                                   const engine::ShaperSettings& shaper,
                                                   const engine::AdaptiveSettings& adaptive);

    // ---- connecting
    // A simulation: built at once. false (and problem()) if it cannot be built or a run is on.
    bool connectSimulated(RigSource source);
    // A serial rig: returns at once in Connecting; connected() or connectFailed() follow from the event loop.
    // startAfter: the run to start once the rig answers (Start pressed before Connect).
    bool connectSerial(const rig::SerialRigOptions& options,
                       std::optional<engine::ExperimentConfig> startAfter = std::nullopt);
    void cancelConnect();    // ends a connect in progress; the state goes back to Disconnected at once
    bool isConnecting() const;

    // ---- running
    // Starts a run of experiment on the connected rig, its reference starting at the rig's output
    // (restingOutput(); the program's own initial value is not applied as a step). A serial rig is used up by a run (a run's end trips
    // it): Start connects to it afresh first and returns true while that is under way (state Connecting).
    bool start(const engine::ExperimentConfig& experiment);
    void stop();             // ends the run and trips the rig (kTripStopped); calls off a start waiting for a connect
    void emergencyStop();    // the rig goes to its safe state within one tick and stays there until Stop
    // Ends everything: a connect in progress, the run (tripped with `reason`), the recording (at once, or on
    // a serial rig once its STOP acknowledgement is known: isAwaitingStopAcknowledgement()).
    void shutDown(const char* reason = kTripShutDown);
    // A run's end on a serial rig, as far as it is known: what the rig answered to STOP and its words
    // ("rig acknowledged STOP", "no acknowledgement in 300 ms: ..."); None on a simulation or before an end.
    StopAcknowledgement stopAcknowledgement() const { return m_stopAck; }
    bool isAwaitingStopAcknowledgement() const { return m_stopAck == StopAcknowledgement::Waiting; }
    QString stopAcknowledgementText() const;
    // Posts a command to the running worker. false if nothing runs (the next start uses the controls'
    // state) or its queue is full (then problem() says so).
    bool post(const engine::Command& command);
    void setAdaptive(bool on);
    void postponeAdaptation(double seconds);   // adaptation off now, back on after seconds of run time
    // New outer loop (prefilter F, controller G, continuous time) for the running rig and later runs.
    // Returns the new closed loop's modes, or nothing (and problem()) when it cannot be used.
    std::optional<std::vector<control::Mode>> setOuterLoop(const control::TransferFunction& prefilter,
                                                           const control::TransferFunction& controller);

    // The worker's scheduling for the next run (policy, priority, affinity, spin tail; rig/realtime.hpp).
    void setRealTimeSettings(const rig::RealTimeSettings& settings) { m_realTime = settings; }

    // ---- recording
    // Record the next run only: the choice goes off once that run starts recording (recordNextRunChanged).
    void setRecordNextRun(bool on);
    bool recordNextRun() const { return m_recordNextRun; }
    // Record every run until this is turned off.
    void setRecordEveryRun(bool on) { m_recordEveryRun = on; }
    bool recordEveryRun() const { return m_recordEveryRun; }
    // The name, notes and tags of a recorded session. An empty name stands for the default one
    // (defaultSessionName(): rig, method, date and time).
    struct RecordingDetails {
        QString name;
        QString notes;
        QStringList tags;
    };
    // While a run is recorded: its session's details, written at once (with the recorder's next batch).
    // Otherwise: those the next recording starts with. When a recording ends, its name and notes are
    // cleared for the next one and its tags kept (they usually describe a series of runs).
    void setRecordingDetails(const RecordingDetails& details);
    RecordingDetails recordingDetails() const { return m_details; }
    // What a session recorded from experiment now is called unless named: "arm, ZVD adaptive, 2026-12-15 20:31".
    QString defaultSessionName(const engine::ExperimentConfig& experiment) const;
    // The session library runs are recorded into (empty: the application-data default).
    void setSessionLibrary(const QString& path) { m_sessionLibrary = path; }
    QString sessionLibrary() const;
    const storage::Recorder* recorder() const { return m_recorder.get(); }
    // While a run is recorded: adds the event to its session (written with the next batch); false otherwise.
    bool addRecordingEvent(const storage::Event& event);

    // ---- what is going on
    State state() const { return m_state; }
    QString stateDetail() const { return m_stateDetail; }
    bool isRunning() const { return m_engine && m_engine->isRunning(); }
    bool isConnected() const { return m_rigConfig.has_value(); }
    bool isSerial() const { return m_source == RigSource::Serial; }
    const engine::RigConfig* rigConfig() const { return m_rigConfig ? &*m_rigConfig : nullptr; }
    const rig::RigInfo& rigInfo() const { return m_rigInfo; }   // the connected rig's channels and rate
    std::vector<control::Mode> closedLoopModes() const;        // of the connected rig's model
    engine::Engine* engine() const { return m_engine.get(); } // the running (or last) run's worker
    // The serial rig the running (or last) run drives, null for a simulation.
    const rig::SerialRig* drivenSerialRig() const { return m_drivenSerial; }
    std::uint64_t framesReceived() const { return m_framesReceived; }
    const engine::Frame& lastFrame() const { return m_lastFrame; }
    // The tick of the first frame that carried the emergency stop flag, once one has arrived.
    std::optional<std::uint64_t> emergencyStopTick() const { return m_emergencyStopTick; }
    QString lastTripReason() const { return m_lastTripReason; }
    // Where the rig's output stands when the next run starts: 0 for a simulation (built at rest), the
    // last run's final output for a serial rig (0 for one not run yet).
    double restingOutput() const;
    // The tick of this run's first fault frame, once one has arrived.
    std::optional<std::uint64_t> faultTick() const { return m_faultTick; }

public slots:
    void refresh();   // drains the worker's frames (the refresh timer's slot; tests may call it)

signals:
    void stateChanged(posicast::ui::Workbench::State state, const QString& detail);
    void connected();                 // rigConfig() and rigInfo() describe the new rig
    void connectFailed(const QString& why);
    void runStarted();                // engine() is the new run's worker
    void runEnded();
    // A batch of frames in tick order, drained on the refresh timer (at most one batch per refresh).
    void framesArrived(const std::vector<posicast::engine::Frame>& frames);
    void statisticsUpdated(const posicast::engine::EngineStatistics& statistics);
    void rigTripped(const QString& reason);
    // The wait for a serial rig's STOP acknowledgement began (Waiting) or ended (Acknowledged, Missing).
    void stopAcknowledgementChanged(posicast::ui::Workbench::StopAcknowledgement state, const QString& text);
    // A moment to mark on the plots: at the frame's tick (emergency stop, fault) or, for a command, at the
    // newest frame's tick when it was posted (within one refresh of when the worker applied it).
    void eventMarked(std::uint64_t tick, posicast::ui::Workbench::RunEvent kind, const QString& text);
    void recordNextRunChanged(bool on);
    void recordingChanged(bool recording);            // a run's recording began or ended
    void recordingDetailsChanged();                   // recordingDetails() changed (a recording began or ended)
    void problem(const QString& text);                // something went wrong: for a banner
    void notice(const QString& text, int timeoutMs);  // for a status bar

private:
    struct ConnectAttempt;

    void setState(State state, const QString& detail);
    void finishConnect(const std::shared_ptr<ConnectAttempt>& attempt);
    void adoptRig(const engine::RigConfig& config, const rig::RigInfo& info);
    void failConnect(const QString& why);
    void endRun(const char* tripReason);
    bool tripRig(const char* reason);   // true when it tripped the rig now
    void awaitStopAcknowledgement();
    void pollStopAcknowledgement();
    bool stopAnswered() const;
    void concludeStopAcknowledgement(bool acknowledged);
    void forgetStopAcknowledgement();
    void finishRecordingUnlessWaiting();
    void enterIdleState();
    void startRecording(const engine::ExperimentConfig& experiment);
    void finishRecording();
    void releaseLastRun();
    void markCommand(const engine::Command& command);
    bool isForeignFault(const engine::Frame& frame) const;

    RigSource m_source = RigSource::SimulatedArm;
    std::optional<engine::RigConfig> m_rigConfig;
    rig::RigInfo m_rigInfo;
    rig::RealTimeSettings m_realTime;
    // A serial rig connected and waiting for Start (which hands it to the Pipeline), the options it was
    // connected with (to connect again), and the one the running (or last) run drives.
    std::unique_ptr<rig::SerialRig> m_serialRig;
    std::optional<rig::SerialRigOptions> m_serialOptions;
    rig::SerialRig* m_drivenSerial = nullptr;
    rig::Rig* m_drivenRig = nullptr;           // owned by m_engine's pipeline
    std::unique_ptr<engine::Engine> m_engine;
    std::unique_ptr<storage::Recorder> m_recorder;
    std::shared_ptr<ConnectAttempt> m_attempt;
    std::thread m_connectThread;               // the latest attempt's
    QTimer* m_refreshTimer = nullptr;
    QTimer* m_stopAckTimer = nullptr;          // polls a serial rig's STOP acknowledgement
    QElapsedTimer m_stopAckClock;              // since the STOP being waited for
    StopAcknowledgement m_stopAck = StopAcknowledgement::None;
    int m_stopAckWaitedMs = 0;
    int m_stopAckTimeoutMs = 0;                // the rig's timeout_ms: the bound and its watchdog
    std::uint64_t m_stopsSentBeforeTrip = 0;   // the serial link's stopsSent just before the trip

    State m_state = State::Disconnected;
    QString m_stateDetail;
    QString m_sessionLibrary;
    QString m_lastTripReason;
    RecordingDetails m_details;
    QString m_recordingDefaultName;            // the recording's name unless the operator gives one
    bool m_recordNextRun = false;
    bool m_recordEveryRun = false;
    bool m_emergencyStopped = false;
    bool m_faultReported = false;
    bool m_rigTripped = false;                 // this run's rig has been tripped
    std::optional<std::uint64_t> m_emergencyStopTick;
    std::optional<std::uint64_t> m_faultTick;
    std::optional<double> m_lastSerialOutput;   // the last serial run's final output
    std::optional<std::uint64_t> m_resumeAdaptationAtTick;
    engine::Frame m_lastFrame{};
    std::uint64_t m_framesReceived = 0;
    int m_refreshCount = 0;
    std::vector<engine::Frame> m_batch;
};

// A reference program's kind for people ("square wave"), in the interface's language.
QString referenceProgramText(engine::ReferenceProgram::Kind kind);

} // namespace posicast::ui
