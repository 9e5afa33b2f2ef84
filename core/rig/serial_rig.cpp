#include "core/rig/serial_rig.hpp"

#include "core/rig/protocol/decoder.hpp"
#include "core/rig/protocol/latest.hpp"
#include "core/rig/protocol/telemetry_sequence.hpp"
#include "core/rig/realtime.hpp"
#include "core/rig/stall.hpp"

#include <QCoreApplication>
#include <QSerialPort>
#include <QSocketNotifier>
#include <QThread>
#include <QTimer>

#include <fcntl.h>
#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace posicast::rig {
namespace {

using Clock = std::chrono::steady_clock;

QString tr(const char* text) { return QCoreApplication::translate("posicast::rig", text); }

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// One record through the command pipe. id 0 only wakes the I/O thread (to look at a new fault).
struct OutgoingCommand {
    std::uint64_t id = 0;            // the worker's count of exchange() calls
    float value = 0.0f;
};
static_assert(sizeof(OutgoingCommand) <= PIPE_BUF);   // so each write() is atomic

struct IncomingTelemetry {
    std::uint64_t sequence = 0;      // 1, 2, 3, ... per fresh TELEMETRY
    std::uint64_t commandId = 0;     // the OutgoingCommand::id the rig applied, 0 if unknown
    std::uint32_t tick = 0;
    std::uint8_t status = 0;
    std::array<float, protocol::kMaxTelemetryChannels> values{};
};

enum class FaultKind : int { None, Tripped, Silent, NoTelemetry, Closed, RigFault };

// One record through the command pipe with this id asks the I/O thread for a new host session (HELLO).
constexpr std::uint64_t kNewSession = ~std::uint64_t{0};

// A STOP not acknowledged is sent again this often [s] (twice the I/O thread's timer), up to the rig's
// timeout.
constexpr double kStopRetryS = 0.02;

// Futex on a 32-bit counter: the worker sleeps until the I/O thread bumps it or an absolute
// CLOCK_MONOTONIC deadline passes (FUTEX_WAIT_BITSET takes an absolute time).
void futexWaitUntil(std::atomic<std::uint32_t>& word, std::uint32_t seen, std::int64_t deadlineNs) noexcept
{
    timespec t{};
    t.tv_sec = static_cast<time_t>(deadlineNs / 1'000'000'000);
    t.tv_nsec = static_cast<long>(deadlineNs % 1'000'000'000);
    ::syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAIT_BITSET | FUTEX_PRIVATE_FLAG, seen, &t,
              nullptr, FUTEX_BITSET_MATCH_ANY);
}

void futexWakeAll(std::atomic<std::uint32_t>& word) noexcept
{
    ::syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAKE | FUTEX_PRIVATE_FLAG, INT32_MAX, nullptr,
              nullptr, 0);
}

// Whether two HELLOs describe the same rig layout (a rig that comes back must not have changed).
bool sameLayout(const protocol::Hello& a, const protocol::Hello& b)
{
    if (a.flags != b.flags || a.rateMilliHz != b.rateMilliHz || a.telemetry.size() != b.telemetry.size() ||
        a.commands.size() != b.commands.size())
        return false;
    for (std::size_t i = 0; i < a.telemetry.size(); ++i)
        if (a.telemetry[i].name != b.telemetry[i].name || a.telemetry[i].roles != b.telemetry[i].roles)
            return false;
    return true;
}

} // namespace

struct SerialShared {
    // Commands: the worker writes records into a non-blocking pipe, the I/O thread reads them. The kernel's
    // FIFO keeps every command in order (a stepped rig makes one tick per command) and wakes the reader;
    // the writer never blocks or allocates. Telemetry: only the newest matters, a lock-free mailbox.
    int commandPipe[2] = {-1, -1};
    protocol::Latest<IncomingTelemetry> telemetry;
    std::atomic<int> fault{0};                        // FaultKind, latched by the first to set it
    std::atomic<const char*> tripReason{nullptr};
    std::atomic<bool> linkUp{false};
    std::atomic<bool> helloSeen{false};
    std::atomic<std::uint64_t> received{0}, missing{0}, outOfOrder{0}, duplicates{0}, late{0}, badFrames{0},
        malformed{0}, commandsSent{0}, commandsLost{0}, rigBadFrames{0}, reconnects{0}, stopsSent{0},
        stopsAcknowledged{0};
    std::atomic<std::uint64_t> sessions{0};              // HELLOs received in answer to a new-session request
    // STOP (§5.6), retried until acknowledged: trip() counts its request in stopAsked before it wakes the
    // I/O thread; the I/O thread stores in stopAnswered the requests it had seen when an acknowledgement
    // came, and in stopUnsendable those it found the port closed for (no STOP can go out).
    std::atomic<std::uint64_t> stopAsked{0}, stopAnswered{0}, stopUnsendable{0};
    // The request a wait for the acknowledgement is about: the last trip() so far, or - when none came yet
    // (an emergency stop posted to the worker, not yet applied) - the first one.
    std::uint64_t stopAwaited() const noexcept { return std::max<std::uint64_t>(1, stopAsked.load(std::memory_order_acquire)); }
    // Bumped (and futex-woken) on every fresh telemetry and every fault, so that exchange() can sleep.
    std::atomic<std::uint32_t> wakeups{0};
    std::atomic<double> silenceAtFault{0.0};
    double timeoutS = 0.3;                            // [s], fixed once the first HELLO is in
    double rigTimeoutS = 0.3;                         // the rig's own watchdog (HELLO timeout_ms) [s]
    double heartbeatS = 0.1;                          // [s]

    mutable std::mutex textMutex;                     // guards the strings and the HELLO below
    protocol::Hello hello;
    QString openError;
    QString helloError;
    QString rigFaultText;
    QString ioPolicy;                                 // what the I/O thread's scheduling got

    // The fault reset() recovers from, cleared by the I/O thread when the new session's HELLO is in: a
    // fault latched after that (by the I/O thread, which handles frames in order, or by a trip() from any
    // thread) is never cleared by it.
    void clearFault() noexcept
    {
        tripReason.store(nullptr, std::memory_order_relaxed);
        silenceAtFault.store(0.0, std::memory_order_relaxed);
        fault.store(0, std::memory_order_release);
    }
    bool latch(FaultKind kind) noexcept
    {
        int none = 0;
        const bool first = fault.compare_exchange_strong(none, static_cast<int>(kind), std::memory_order_acq_rel);
        wake();
        return first;
    }
    void wake() noexcept
    {
        wakeups.fetch_add(1, std::memory_order_release);
        futexWakeAll(wakeups);
    }
    void post(const OutgoingCommand& c) noexcept
    {
        if (::write(commandPipe[1], &c, sizeof c) != static_cast<ssize_t>(sizeof c))
            commandsLost.fetch_add(1, std::memory_order_relaxed);    // the pipe is full: the I/O thread is stuck
    }
};

// Lives in the I/O thread: owns the port, the decoder and the encoder.
class SerialLink : public QObject {
    Q_OBJECT
public:
    SerialLink(SerialShared& shared, const SerialRigOptions& options) : m_s(shared), m_options(options) {}

public slots:
    void begin()
    {
        const ThreadReport report = makeCurrentThreadRealTime(m_options.ioThread);
        {
            std::lock_guard lock(m_s.textMutex);
            m_s.ioPolicy = QString::fromStdString(report.describe());
        }
        m_port = new QSerialPort(this);
        connect(m_port, &QSerialPort::readyRead, this, &SerialLink::onReadyRead);
        connect(m_port, &QSerialPort::errorOccurred, this, [this](QSerialPort::SerialPortError e) {
            if (e == QSerialPort::ResourceError || e == QSerialPort::PermissionError)
                lineLost(FaultKind::Closed);
        });
        m_notifier = new QSocketNotifier(m_s.commandPipe[0], QSocketNotifier::Read, this);
        connect(m_notifier, &QSocketNotifier::activated, this, &SerialLink::onWake);
        m_timer = new QTimer(this);
        m_timer->setTimerType(Qt::PreciseTimer);
        connect(m_timer, &QTimer::timeout, this, &SerialLink::onTimer);
        m_timer->start(10);
        tryOpen();
    }

    void end()
    {
        if (m_port->isOpen()) {
            if (!m_stopSent || m_running)
                sendStop();
            m_port->flush();
            m_port->waitForBytesWritten(100);
            m_port->close();
        }
        m_timer->stop();
    }

private:
    void tryOpen()
    {
        m_lastOpenAttempt = Clock::now();
        m_port->setPortName(m_options.portName);
        if (!m_port->open(QIODevice::ReadWrite)) {
            std::lock_guard lock(m_s.textMutex);
            m_s.openError = m_port->errorString();
            return;
        }
        m_port->setBaudRate(m_options.baudRate);
        m_port->setDataBits(QSerialPort::Data8);
        m_port->setParity(QSerialPort::NoParity);
        m_port->setStopBits(QSerialPort::OneStop);
        m_port->setFlowControl(QSerialPort::NoFlowControl);
        m_port->clear();                    // what the device queued before we opened it is stale (§6.4)
        m_decoder.reset();
        m_helloOutstanding = 0;
        m_lastRx = Clock::now();
        requestHello();
    }

    void requestHello()
    {
        m_lastHelloRequest = Clock::now();
        ++m_helloOutstanding;
        static constexpr std::uint8_t flush[] = {0x00};   // ends whatever half frame the rig holds (§2)
        send(flush);
        send(m_encoder.helloRequest());
    }

    void send(std::span<const std::uint8_t> bytes)
    {
        if (!m_port->isOpen())
            return;
        m_port->write(reinterpret_cast<const char*>(bytes.data()), static_cast<qint64>(bytes.size()));
        m_lastTx = Clock::now();
    }

    void onWake()
    {
        OutgoingCommand c;
        while (::read(m_s.commandPipe[0], &c, sizeof c) == static_cast<ssize_t>(sizeof c)) {
            if (c.id == kNewSession) {          // reset(): a new host session, the rig starts afresh (§6.4)
                m_running = false;
                m_stopSent = false;
                m_stopPending = false;
                m_sessionRequested = true;
                requestHello();
                continue;
            }
            if (m_s.fault.load(std::memory_order_acquire) != 0) {
                // A trip() asks for a STOP of its own (fresh proof that the rig is safe), unless one is
                // being retried already: that one answers it too.
                const std::uint64_t asked = m_s.stopAsked.load(std::memory_order_acquire);
                if (asked != m_stopAskedSeen && !m_stopPending)
                    m_stopSent = false;
                m_stopAskedSeen = asked;
                requestStop();
                continue;
            }
            if (c.id == 0 || !m_s.linkUp.load(std::memory_order_acquire))
                continue;
            if (!m_running) {
                m_sequence.restart();       // the rig restarts its ticks at 0 when it enters RUNNING (§6.1)
                m_running = true;
                m_telemetryThisRun = false;
                m_lastTelemetry = Clock::now();   // telemetry is due from now on (§6.3)
            }
            protocol::Command command;
            command.count = 1;
            command.values[0] = c.value;
            const std::uint16_t seq = m_encoder.nextSeq();
            m_sentIds[seq % m_sentIds.size()] = {seq, c.id};
            send(m_encoder.command(command));
            m_s.commandsSent.fetch_add(1, std::memory_order_relaxed);
        }
    }

    // STOP for a latched fault (§5.6): sent once and retried every kStopRetryS until the rig acknowledges
    // it, for at most the rig's timeout (its own watchdog has made it safe by then). With the port closed
    // nothing can go out: the rig's watchdog is all there is.
    void requestStop()
    {
        m_running = false;
        if (m_stopSent)
            return;
        m_stopSent = true;
        if (!m_port->isOpen()) {
            m_s.stopUnsendable.store(m_stopAskedSeen, std::memory_order_release);
            return;
        }
        m_stopPending = true;
        m_stopStarted = Clock::now();
        sendStop();
    }

    void sendStop()
    {
        send(m_encoder.stop());
        m_lastStop = Clock::now();
        m_s.stopsSent.fetch_add(1, std::memory_order_release);
    }

    void retryStop()
    {
        if (!m_stopPending)
            return;
        if (!m_port->isOpen() || secondsSince(m_stopStarted) > m_s.rigTimeoutS) {
            m_stopPending = false;          // given up: the rig's watchdog makes it safe
            return;
        }
        if (secondsSince(m_lastStop) >= kStopRetryS)
            sendStop();
    }

    void onReadyRead()
    {
        const QByteArray bytes = m_port->readAll();
        const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.constData());
        m_decoder.feed(std::span<const std::uint8_t>(data, static_cast<std::size_t>(bytes.size())),
                       [this](const protocol::FrameView& f) { handle(f); });
        m_s.badFrames.store(m_decoder.counts().bad(), std::memory_order_relaxed);
    }

    void handle(const protocol::FrameView& f)
    {
        // Only a valid frame keeps the line alive (§6.3): malformed ones and unknown types do not.
        using protocol::MessageType;
        switch (static_cast<MessageType>(f.type)) {
        case MessageType::Hello:
            onHello(f.payload);
            return;
        case MessageType::Telemetry:
            onTelemetry(f.payload);
            return;
        case MessageType::Heartbeat: {
            std::uint32_t bad = 0;
            if (protocol::decodeHeartbeat(f.payload, bad)) {
                m_s.rigBadFrames.store(bad, std::memory_order_relaxed);
                m_lastRx = Clock::now();
            } else {
                m_s.malformed.fetch_add(1, std::memory_order_relaxed);
            }
            return;
        }
        case MessageType::Stop:             // the rig's acknowledgement: it applies its safe value (§5.6)
            if (f.payload.empty()) {
                m_lastRx = Clock::now();
                m_s.stopsAcknowledged.fetch_add(1, std::memory_order_release);
                m_stopPending = false;
                // The rig is IDLE (no COMMAND goes out while a fault is latched): this answers every
                // request seen so far.
                m_s.stopAnswered.store(m_stopAskedSeen, std::memory_order_release);
            } else {
                m_s.malformed.fetch_add(1, std::memory_order_relaxed);
            }
            return;
        case MessageType::Fault: {
            protocol::Fault fault;
            if (!protocol::decodeFault(f.payload, fault)) {
                m_s.malformed.fetch_add(1, std::memory_order_relaxed);
                return;
            }
            m_lastRx = Clock::now();
            {
                std::lock_guard lock(m_s.textMutex);
                m_s.rigFaultText = tr("the rig reported fault %1: %2")
                                       .arg(static_cast<int>(fault.code))
                                       .arg(QString::fromUtf8(fault.text.data(), static_cast<qsizetype>(fault.text.size())));
            }
            m_s.latch(FaultKind::RigFault);
            m_running = false;              // the rig is IDLE now (§5.5)
            return;
        }
        default:                            // COMMAND comes from a host, never from a rig; unknown types
            m_s.malformed.fetch_add(1, std::memory_order_relaxed);
            return;
        }
    }

    void onHello(std::span<const std::uint8_t> payload)
    {
        if (payload.size() == 1) {          // a HELLO request, which a rig never sends
            m_s.malformed.fetch_add(1, std::memory_order_relaxed);
            return;
        }
        try {
            protocol::Hello hello = protocol::decodeHello(payload);
            m_lastRx = Clock::now();
            // A rig that comes back after a silence answers the request it heard; those sent while it could
            // not (a paused or rebooting rig) are never answered, so they are not waited for.
            if (m_s.helloSeen.load(std::memory_order_relaxed) && !m_s.linkUp.load(std::memory_order_relaxed))
                m_helloOutstanding = std::min(m_helloOutstanding, 1);
            // The rig answers requests in order: a HELLO while requests are outstanding answers one of ours.
            const bool solicited = m_helloOutstanding > 0;
            if (solicited)
                --m_helloOutstanding;
            // The rig sends in order: a HELLO before the run's first TELEMETRY was sent before the run's
            // commands reached it, the answer to a request of ours that an earlier HELLO was taken for (its
            // boot HELLO, delivered late by a loaded tty layer after the port was cleared).
            if (m_running && !solicited && m_telemetryThisRun) {
                // The rig restarted (or another host asked it to) during the run: it is IDLE now (§6.4).
                {
                    std::lock_guard lock(m_s.textMutex);
                    m_s.rigFaultText = tr("the rig on %1 restarted during the run (HELLO while running)").arg(m_options.portName);
                }
                m_s.latch(FaultKind::RigFault);
                m_running = false;
            }
            if (m_sessionRequested && m_helloOutstanding == 0) {
                m_sessionRequested = false;
                m_stopSent = false;
                m_s.clearFault();
                m_s.sessions.fetch_add(1, std::memory_order_release);
            }
            std::lock_guard lock(m_s.textMutex);
            if (!m_s.helloSeen.load(std::memory_order_relaxed)) {
                m_s.hello = std::move(hello);
                m_s.timeoutS = m_options.silenceTimeoutS > 0.0 ? m_options.silenceTimeoutS : 1e-3 * m_s.hello.timeoutMs;
                m_s.heartbeatS = 1e-3 * m_s.hello.heartbeatMs;
                m_s.rigTimeoutS = 1e-3 * m_s.hello.timeoutMs;
                m_s.helloSeen.store(true, std::memory_order_release);
                m_s.linkUp.store(true, std::memory_order_release);
            } else if (!sameLayout(hello, m_s.hello)) {
                m_s.helloError = tr("the rig on %1 came back as a different rig (%2)")
                                     .arg(m_options.portName, QString::fromStdString(hello.name));
            } else if (!m_s.linkUp.load(std::memory_order_relaxed)) {
                m_s.linkUp.store(true, std::memory_order_release);
                m_s.reconnects.fetch_add(1, std::memory_order_relaxed);
                m_running = false;
            }
        } catch (const std::invalid_argument& e) {
            std::lock_guard lock(m_s.textMutex);
            m_s.helloError = QString::fromUtf8(e.what());
        }
    }

    void onTelemetry(std::span<const std::uint8_t> payload)
    {
        protocol::Telemetry t;
        if (!protocol::decodeTelemetry(payload, t) || !m_s.helloSeen.load(std::memory_order_acquire) ||
            t.count != m_s.hello.telemetry.size()) {
            m_s.malformed.fetch_add(1, std::memory_order_relaxed);
            return;
        }
        m_lastRx = m_lastTelemetry = Clock::now();
        m_telemetryThisRun = m_telemetryThisRun || m_running;
        const auto verdict = m_sequence.accept(t.tick);
        m_s.missing.store(m_sequence.missing(), std::memory_order_relaxed);
        m_s.outOfOrder.store(m_sequence.outOfOrder(), std::memory_order_relaxed);
        m_s.duplicates.store(m_sequence.duplicates(), std::memory_order_relaxed);
        if (verdict != protocol::TelemetrySequence::Verdict::Fresh)
            return;
        IncomingTelemetry in;
        in.sequence = ++m_fresh;
        const auto& sent = m_sentIds[t.commandSeq % m_sentIds.size()];
        in.commandId = sent.first == t.commandSeq ? sent.second : 0;
        in.tick = t.tick;
        in.status = t.status;
        in.values = t.values;
        m_s.telemetry.publish(in);
        m_s.received.store(m_fresh, std::memory_order_relaxed);
        m_s.wake();
    }

    void onTimer()
    {
        // This thread itself stalled (the timer fires every 10 ms): not the rig's silence.
        const auto now = Clock::now();
        excuseOwnStall(now, m_lastTimer, {&m_lastRx, &m_lastTelemetry});
        const bool open = m_port->isOpen();
        if (!open) {
            if (secondsSince(m_lastOpenAttempt) > 0.5)
                tryOpen();
            return;
        }
        if (m_s.fault.load(std::memory_order_acquire) != 0) {
            requestStop();
            retryStop();
        } else {
            m_stopSent = false;
            m_stopPending = false;
        }
        const bool up = m_s.linkUp.load(std::memory_order_acquire);
        const double heartbeatS = m_s.helloSeen.load(std::memory_order_acquire) ? m_s.heartbeatS : 0.25;
        // HELLO requests every 250 ms until a HELLO arrives, at start-up and after a fault alike (§6.4).
        if ((!up || m_sessionRequested) && secondsSince(m_lastHelloRequest) > 0.25) {
            requestHello();
            return;
        }
        if (up && secondsSince(m_lastRx) > m_s.timeoutS) {
            lineLost(FaultKind::Silent);
            return;
        }
        // While commands go out, only TELEMETRY proves the rig runs: heartbeats alone are a fault (§6.3).
        if (up && m_running && secondsSince(m_lastTelemetry) > m_s.timeoutS) {
            if (m_s.fault.load(std::memory_order_acquire) == 0)
                m_s.silenceAtFault.store(secondsSince(m_lastTelemetry), std::memory_order_relaxed);
            m_s.latch(FaultKind::NoTelemetry);
            requestStop();
            return;
        }
        if (up && secondsSince(m_lastTx) > heartbeatS)
            send(m_encoder.heartbeat(static_cast<std::uint32_t>(m_decoder.counts().bad())));
    }

    void lineLost(FaultKind kind)
    {
        if (m_s.helloSeen.load(std::memory_order_acquire) && m_s.linkUp.exchange(false, std::memory_order_acq_rel)) {
            // The silence is stored before the fault is published (release in latch), so whoever sees the
            // fault - the worker's tick, a statistics snapshot - also sees how long the line was silent.
            if (m_s.fault.load(std::memory_order_acquire) == 0)
                m_s.silenceAtFault.store(secondsSince(m_lastRx), std::memory_order_relaxed);
            m_s.latch(kind);
        }
        m_running = false;
        if (kind == FaultKind::Closed && m_port->isOpen()) {
            m_port->close();                // reopened by the timer when the device is back
            m_lastOpenAttempt = Clock::now();
        }
    }

    SerialShared& m_s;
    SerialRigOptions m_options;
    QSerialPort* m_port = nullptr;
    QSocketNotifier* m_notifier = nullptr;
    QTimer* m_timer = nullptr;
    protocol::Decoder m_decoder;
    protocol::Encoder m_encoder;
    protocol::TelemetrySequence m_sequence;
    std::array<std::pair<std::uint16_t, std::uint64_t>, 1024> m_sentIds{};   // seq -> command id, recent ones
    Clock::time_point m_lastRx = Clock::now(), m_lastTx = Clock::now(), m_lastHelloRequest{}, m_lastOpenAttempt{};
    Clock::time_point m_lastTelemetry = Clock::now();
    Clock::time_point m_lastTimer = Clock::now();
    std::uint64_t m_fresh = 0;
    bool m_running = false;                 // commands have gone out since the last STOP: telemetry is due
    bool m_telemetryThisRun = false;        // a TELEMETRY has come since m_running was set
    bool m_stopSent = false;                // the STOP for the latched fault went out (or could not)
    bool m_stopPending = false;             // ... and is being retried: no acknowledgement yet
    Clock::time_point m_stopStarted{}, m_lastStop{};
    std::uint64_t m_stopAskedSeen = 0;      // SerialShared::stopAsked when the I/O thread last looked
    bool m_sessionRequested = false;        // a HELLO request of reset() awaits its HELLO
    int m_helloOutstanding = 0;             // HELLO requests sent and not yet answered
};

SerialRig::SerialRig(const SerialRigOptions& options) : m_options(options), m_shared(std::make_unique<SerialShared>())
{
    if (::pipe2(m_shared->commandPipe, O_NONBLOCK | O_CLOEXEC) != 0)
        throw std::runtime_error(tr("cannot create the serial rig's command pipe").toStdString());
    m_thread = std::make_unique<QThread>();
    m_thread->setObjectName(QStringLiteral("serial-io"));
    m_link = new SerialLink(*m_shared, m_options);
    m_link->moveToThread(m_thread.get());
    QObject::connect(m_thread.get(), &QThread::started, m_link, &SerialLink::begin);
    QObject::connect(m_thread.get(), &QThread::finished, m_link, &QObject::deleteLater);
    m_thread->start(QThread::HighPriority);

    const auto started = Clock::now();
    const auto cancelled = [this] { return m_options.cancel && m_options.cancel->load(std::memory_order_acquire); };
    while (!m_shared->helloSeen.load(std::memory_order_acquire) && secondsSince(started) < m_options.connectTimeoutS
           && !cancelled())
        std::this_thread::sleep_for(std::chrono::milliseconds(5));

    QString problem;
    {
        std::lock_guard lock(m_shared->textMutex);
        if (cancelled()) {
            problem = tr("connecting to %1 was cancelled").arg(m_options.portName);
        } else if (!m_shared->helloSeen.load(std::memory_order_acquire)) {
            if (!m_shared->helloError.isEmpty())
                problem = tr("%1: %2").arg(m_options.portName, m_shared->helloError);
            else if (!m_shared->openError.isEmpty())
                problem = tr("cannot open serial port %1: %2").arg(m_options.portName, m_shared->openError);
            else
                problem = tr("no rig answered on %1 within %2 s (no HELLO)").arg(m_options.portName).arg(m_options.connectTimeoutS);
        } else {
            m_hello = m_shared->hello;
        }
    }
    if (problem.isEmpty() && m_hello.channelWithRole(protocol::kRoleAcceleration) < 0)
        problem = tr("the rig on %1 has no acceleration channel, which Posicast needs").arg(m_options.portName);
    if (!problem.isEmpty()) {
        QMetaObject::invokeMethod(m_link, &SerialLink::end, Qt::BlockingQueuedConnection);
        m_thread->quit();
        m_thread->wait();
        ::close(m_shared->commandPipe[0]);
        ::close(m_shared->commandPipe[1]);
        throw std::runtime_error(problem.toStdString());
    }

    m_info.name = m_hello.name;
    m_info.description = tr("%1 on the serial line %2").arg(QString::fromStdString(m_hello.name), m_options.portName).toStdString();
    m_info.sampleRateHz = m_hello.rateHz();
    m_info.closesInnerLoop = (m_hello.flags & protocol::kInnerLoop) != 0;
    const protocol::CommandDescription& c = m_hello.commands.front();
    m_info.command = {c.name, c.unit, c.name};
    m_info.commandMin = c.min;
    m_info.commandMax = c.max;
    for (const auto& ch : m_hello.telemetry)
        m_info.channels.push_back({ch.name, ch.unit, ch.name});
    m_info.positionChannel = m_hello.channelWithRole(protocol::kRolePosition);
    m_info.accelerationChannel = m_hello.channelWithRole(protocol::kRoleAcceleration);
    const int output = m_hello.channelWithRole(protocol::kRoleOutput);
    m_info.outputChannel = output >= 0 ? output : m_info.positionChannel;
    // Stepped: the reply is due within the tick. Rig-clocked: the rig's next tick paces the loop, so allow
    // half a period of the rig's and the line's jitter before the tick counts as late.
    const double periodS = 1.0 / m_info.sampleRateHz;
    const double replyWaitS = m_options.replyWaitS >= 0.0 ? m_options.replyWaitS : (pacesTheLoop() ? 1.5 * periodS : periodS);
    m_replyWaitNs = static_cast<std::int64_t>(std::llround(replyWaitS * 1e9));
    m_lastCommand = c.safe;
}

SerialRig::~SerialRig()
{
    QMetaObject::invokeMethod(m_link, &SerialLink::end, Qt::BlockingQueuedConnection);
    m_thread->quit();
    m_thread->wait();
    ::close(m_shared->commandPipe[0]);
    ::close(m_shared->commandPipe[1]);
}

void SerialRig::reset(std::uint64_t)
{
    // A new host session: HELLO request and its HELLO (§6.4); posicast-rigd starts its simulation afresh.
    const std::uint64_t sessions = m_shared->sessions.load(std::memory_order_acquire);
    m_shared->post({kNewSession, 0.0f});
    const auto answered = [&] {
        return m_shared->linkUp.load(std::memory_order_acquire) && m_shared->sessions.load(std::memory_order_acquire) != sessions;
    };
    const auto started = Clock::now();
    while (!answered() && secondsSince(started) < m_options.connectTimeoutS)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (!answered())
        throw std::runtime_error(tr("the rig on %1 does not answer").arg(m_options.portName).toStdString());
    // The fault was cleared by the I/O thread with the session's HELLO (SerialShared::clearFault): what
    // latched since - a FAULT right behind that HELLO, a trip() - stays.
    m_usedSequence = 0;
    m_recentAges.fill(0);
    IncomingTelemetry stale;
    m_shared->telemetry.take(stale);
}

bool SerialRig::pacesTheLoop() const noexcept
{
    return (m_hello.flags & protocol::kStepped) == 0;
}

bool SerialRig::exchange(double command, Measurement& out) noexcept
{
    IncomingTelemetry newest;
    bool have = false;
    const std::int64_t beginNs = monotonicNowNs();
    if (!faulted()) {
        m_lastCommand = command;
        const OutgoingCommand c{++m_commandId, static_cast<float>(command)};
        m_shared->post(c);
        const bool stepped = (m_hello.flags & protocol::kStepped) != 0;
        const std::int64_t deadlineNs = beginNs + m_replyWaitNs;
        // Stepped: wait for the reply to this command. Rig-clocked: for the next tick's telemetry. The
        // wait sleeps on a futex the I/O thread wakes, so it leaves the CPU to that thread.
        for (;;) {
            const std::uint32_t seen = m_shared->wakeups.load(std::memory_order_acquire);
            IncomingTelemetry t;
            if (m_shared->telemetry.take(t)) {
                newest = t;
                have = true;
                // Stepped: the answer to this command, or to the one as many ticks back as the rig's
                // answers lag (a rig whose telemetry is delayed answers an older command each tick).
                if (stepped ? t.commandId != 0 && t.commandId + answerLag() >= c.id : t.sequence > m_usedSequence)
                    break;
            }
            if (faulted() || monotonicNowNs() >= deadlineNs) {
                m_shared->late.fetch_add(1, std::memory_order_relaxed);
                break;
            }
            futexWaitUntil(m_shared->wakeups, seen, deadlineNs);
        }
    }
    m_lastWaitNs = monotonicNowNs() - beginNs;
    if (have) {
        m_usedSequence = newest.sequence;
        for (std::size_t i = 0; i < m_info.channels.size(); ++i)
            out.values[i] = static_cast<double>(newest.values[i]);
        out.saturated = (newest.status & protocol::kStatusSaturated) != 0;
        // Which command it answers, from the COMMAND seq the rig echoes (docs/protocol.md §5.3).
        const std::uint64_t age = newest.commandId != 0 && newest.commandId <= m_commandId ? m_commandId - newest.commandId
                                                                                            : Measurement::kUnknownAge;
        out.age = age < Measurement::kUnknownAge ? static_cast<std::uint32_t>(age) : Measurement::kUnknownAge;
        if (out.age != Measurement::kUnknownAge)
            m_recentAges[m_recentAgeCursor++ % m_recentAges.size()] = out.age;
    } else if (out.age != Measurement::kUnknownAge) {
        ++out.age;                              // the last measurement again, one exchange older
    }
    return !faulted();
}

std::uint32_t SerialRig::answerLag() const noexcept
{
    return *std::min_element(m_recentAges.begin(), m_recentAges.end());
}

bool SerialRig::faulted() const noexcept { return m_shared->fault.load(std::memory_order_acquire) != 0; }

std::string SerialRig::faultMessage() const
{
    const auto kind = static_cast<FaultKind>(m_shared->fault.load(std::memory_order_acquire));
    switch (kind) {
    case FaultKind::None:
        return {};
    case FaultKind::Tripped: {
        const char* reason = m_shared->tripReason.load(std::memory_order_acquire);
        return reason ? tr("stopped: %1").arg(QString::fromUtf8(reason)).toStdString() : tr("stopped").toStdString();
    }
    case FaultKind::Silent:
    case FaultKind::NoTelemetry: {
        const QString text = kind == FaultKind::Silent
            ? tr("the serial line %1 was silent for %2 s (timeout %3 s)")
            : tr("no telemetry from the rig on %1 for %2 s (timeout %3 s) although commands were sent");
        return text.arg(m_options.portName)
            .arg(m_shared->silenceAtFault.load(), 0, 'f', 3)
            .arg(m_shared->timeoutS, 0, 'f', 3)
            .toStdString();
    }
    case FaultKind::Closed:
        return tr("the serial line %1 closed").arg(m_options.portName).toStdString();
    case FaultKind::RigFault: {
        std::lock_guard lock(m_shared->textMutex);
        return m_shared->rigFaultText.toStdString();
    }
    }
    return {};
}

double SerialRig::safeCommand() const noexcept
{
    // A rig that closes its own loop holds where it was told to be; otherwise its declared safe value.
    return m_info.closesInnerLoop ? m_lastCommand : static_cast<double>(m_hello.commands.front().safe);
}

void SerialRig::trip(const char* reason) noexcept
{
    // Any thread. The pipe record wakes the I/O thread, which sends STOP (the rig acknowledges it and
    // applies its safe value, §5.6) - also when an earlier fault is latched already.
    const char* none = nullptr;
    m_shared->tripReason.compare_exchange_strong(none, reason, std::memory_order_acq_rel);
    m_shared->latch(FaultKind::Tripped);
    m_shared->stopAsked.fetch_add(1, std::memory_order_acq_rel);
    m_shared->post({});
}

bool SerialRig::waitForStopAcknowledged(double timeoutS) const
{
    const std::uint64_t asked = m_shared->stopAwaited();
    const auto started = Clock::now();
    while (m_shared->stopAnswered.load(std::memory_order_acquire) < asked) {
        if (m_shared->stopUnsendable.load(std::memory_order_acquire) >= asked || secondsSince(started) >= timeoutS)
            return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return true;
}

double SerialRig::stopWaitS() const noexcept
{
    return 1e-3 * m_hello.timeoutMs;
}

std::string SerialRig::safeStateText(bool acknowledged) const
{
    const int watchdogMs = m_hello.timeoutMs;
    if (acknowledged)
        return tr("the rig acknowledged STOP").toStdString();
    if (m_shared->stopUnsendable.load(std::memory_order_acquire) >= m_shared->stopAwaited())   // the port was closed
        return tr("the rig's watchdog makes it safe within %1 ms").arg(watchdogMs).toStdString();
    return tr("no acknowledgement in %1 ms: the rig's watchdog makes it safe within %2 ms")
        .arg(std::lround(1e3 * stopWaitS()))
        .arg(watchdogMs)
        .toStdString();
}

SerialLinkStatistics SerialRig::statistics() const
{
    const SerialShared& s = *m_shared;
    SerialLinkStatistics r;
    r.telemetryReceived = s.received.load();
    r.telemetryMissing = s.missing.load();
    r.telemetryOutOfOrder = s.outOfOrder.load();
    r.telemetryDuplicates = s.duplicates.load();
    r.late = s.late.load();
    r.badFrames = s.badFrames.load();
    r.malformed = s.malformed.load();
    r.commandsSent = s.commandsSent.load();
    r.commandsLost = s.commandsLost.load();
    r.rigBadFrames = s.rigBadFrames.load();
    r.reconnects = s.reconnects.load();
    r.silenceAtFaultS = s.silenceAtFault.load();
    r.linkUp = s.linkUp.load();
    r.stopsSent = s.stopsSent.load();
    r.stopsAcknowledged = s.stopsAcknowledged.load();
    {
        std::lock_guard lock(s.textMutex);
        r.ioThreadPolicy = s.ioPolicy.toStdString();
    }
    return r;
}

} // namespace posicast::rig

#include "serial_rig.moc"
