#pragma once
// A rig on a serial line — UART, USB-CDC or posicast-rigd's pseudo-terminal — speaking docs/protocol.md.
//
// The serial I/O runs on its own thread (a QThread owning the QSerialPort); the worker's exchange() never
// touches the port: it writes the command into a non-blocking pipe that wakes the I/O thread, and takes
// the newest telemetry from a lock-free mailbox. It sleeps on a futex (woken by the I/O thread) for this
// tick's reply (from a rig whose answers lag, the answer due this tick) at most replyWaitS, then uses the
// newest telemetry it has and counts the tick as late; each measurement says which command it answers
// (Measurement::age, from the TELEMETRY's command seq). A
// rig-clocked rig paces the loop (pacesTheLoop()): exchange() waits for the rig's next tick.
//
// Faults latch (rig.hpp): a line silent for longer than the timeout, no TELEMETRY for the timeout while
// commands go out (heartbeats alone do not count), a closed port, a FAULT from the rig, or trip() (from
// any thread). The host then sends STOP - again every 20 ms until the rig acknowledges it (it then applies
// its own safe value), for at most the rig's timeout, after which the rig's own watchdog has made it safe -
// and no further commands; exchange() returns false at once with the last measurement (the engine paces
// itself from then on). The I/O thread keeps trying to reach the rig (reopening the port, HELLO requests)
// and reports when it is back; reset() asks for a new host session, whose HELLO clears the fault in the
// I/O thread, so that a fault latched after that HELLO is never lost.

#include "core/rig/protocol/messages.hpp"
#include "core/rig/realtime.hpp"
#include "core/rig/rig.hpp"

#include <QString>

#include <array>
#include <atomic>
#include <memory>

class QThread;

namespace posicast::rig {

struct SerialRigOptions {
    QString portName;                 // "/dev/ttyACM0", a posicast-rigd path such as "/dev/pts/3", "COM3"
    qint32 baudRate = 921600;         // ignored by USB-CDC and pseudo-terminals
    double connectTimeoutS = 5.0;     // how long to wait for the HELLO [s]
    double silenceTimeoutS = 0.0;     // a line silent this long is a fault [s]; 0: the rig's timeout_ms
    double replyWaitS = -1.0;         // exchange()'s wait for this tick's telemetry [s]; < 0: one period
                                      // (stepped), 1.5 periods (rig-clocked)
    // The I/O thread's scheduling: at or above the worker's (realtime.hpp servingSettings).
    RealTimeSettings ioThread = servingSettings(RealTimeSettings{});
    // Set from another thread, it ends the constructor's wait for the HELLO at once (the constructor
    // throws, saying the connect was cancelled). Null: the wait runs to connectTimeoutS.
    std::shared_ptr<const std::atomic<bool>> cancel;
};

// What went over the line (a snapshot, readable from any thread).
struct SerialLinkStatistics {
    std::uint64_t telemetryReceived = 0;    // fresh TELEMETRY frames
    std::uint64_t telemetryMissing = 0;     // gaps in the rig's tick counter
    std::uint64_t telemetryOutOfOrder = 0;  // older than the newest one (dropped)
    std::uint64_t telemetryDuplicates = 0;
    std::uint64_t late = 0;                 // ticks whose telemetry had not arrived within replyWaitS
    std::uint64_t badFrames = 0;            // dropped by the decoder: COBS, length or CRC errors
    std::uint64_t malformed = 0;            // passed the CRC with a payload wrong for its type
    std::uint64_t commandsSent = 0;
    std::uint64_t commandsLost = 0;         // could not be handed to the I/O thread (it was stuck)
    std::uint64_t rigBadFrames = 0;         // frames the rig dropped, from its heartbeats
    std::uint64_t reconnects = 0;           // times the rig came back after the line was lost
    double silenceAtFaultS = 0.0;           // how long the line (or the telemetry) had been silent at the fault [s]
    std::uint64_t stopsSent = 0;
    std::uint64_t stopsAcknowledged = 0;    // STOPs the rig answered: it applied its safe value (§5.6)
    bool linkUp = false;
    std::string ioThreadPolicy;             // e.g. "SCHED_FIFO 81"
};

struct SerialShared;      // the state both threads see (serial_rig.cpp)
class SerialLink;         // the I/O thread's object (serial_rig.cpp)

class SerialRig final : public Rig {
public:
    // Opens the port and waits for the rig's HELLO. Throws std::runtime_error with a message for people
    // when the port cannot be opened, no HELLO arrives in time, the wait is cancelled (options.cancel), or
    // the HELLO describes a rig Posicast cannot drive. It blocks: a GUI calls it off its own thread.
    explicit SerialRig(const SerialRigOptions& options);
    ~SerialRig() override;
    SerialRig(const SerialRig&) = delete;
    SerialRig& operator=(const SerialRig&) = delete;

    const RigInfo& info() const noexcept override { return m_info; }
    // Starts a new host session (HELLO request, §6.4), waits (up to connectTimeoutS) for its HELLO, with
    // which the I/O thread clears the fault; one latched after that HELLO stays. The rig's state is its
    // own: a serial rig cannot be re-seeded. Throws std::runtime_error if the rig does not answer.
    void reset(std::uint64_t seed) override;
    bool exchange(double command, Measurement& out) noexcept override;
    bool faulted() const noexcept override;
    std::string faultMessage() const override;
    double safeCommand() const noexcept override;
    void trip(const char* reason) noexcept override;   // any thread: latches, sends STOP
    bool pacesTheLoop() const noexcept override;        // rig-clocked (HELLO flag STEPPED = 0)
    std::int64_t lastWaitNs() const noexcept override { return m_lastWaitNs; }

    const protocol::Hello& hello() const { return m_hello; }
    SerialLinkStatistics statistics() const;
    // Waits until the rig has acknowledged a STOP sent for every trip() so far, or for the first one if
    // none came yet (the I/O thread retries it); false on timeout, at once when the port is closed (no
    // STOP can go out).
    // Any thread; the CLI and the workbench wait stopWaitS() after a run.
    bool waitForStopAcknowledged(double timeoutS) const;
    // How long to wait for that acknowledgement: the rig's declared timeout (its watchdog) [s].
    double stopWaitS() const noexcept;
    // In words for people, what made the rig safe after waitForStopAcknowledged() returned acknowledged:
    // "the rig acknowledged STOP", "no acknowledgement in N ms: the rig's watchdog makes it safe within
    // M ms", or, with the port closed, "the rig's watchdog makes it safe within M ms".
    std::string safeStateText(bool acknowledged) const;

private:
    SerialRigOptions m_options;
    std::unique_ptr<SerialShared> m_shared;
    std::unique_ptr<QThread> m_thread;
    SerialLink* m_link = nullptr;              // lives in m_thread, deleted there
    protocol::Hello m_hello;
    RigInfo m_info;
    std::int64_t m_replyWaitNs = 0;
    // The worker's own state (only exchange() touches it).
    std::uint64_t m_commandId = 0;
    std::uint64_t m_usedSequence = 0;
    // The ages (Measurement::age) of the last answers: the smallest is how many ticks the rig's answers
    // lag its commands, which a stepped exchange() waits for.
    std::array<std::uint32_t, 32> m_recentAges{};
    std::size_t m_recentAgeCursor = 0;
    std::uint32_t answerLag() const noexcept;
    double m_lastCommand = 0.0;
    std::int64_t m_lastWaitNs = 0;
};

} // namespace posicast::rig
