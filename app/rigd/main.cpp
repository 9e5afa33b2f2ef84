// posicast-rigd: serves a simulated rig (the flexible arm or the pendulum) over a pseudo-terminal with the
// serial protocol of docs/protocol.md, so that the whole serial path — port, framing, timing, faults — is
// exercised for real. It prints the device path; --link makes a stable symlink to it. Fault injection
// (garbage bytes, dropped telemetry, a silent pause) is for tests and demonstrations.
//
// The simulated rig is stepped by default (§6.2): one tick per COMMAND, so its results do not depend on the
// line's latency and match the same simulation run in-process to the float32 rounding of §7. With --clock
// rig it is rig-clocked instead, as a microcontroller rig with a timer: it ticks on its own absolute
// deadlines (the simulation runs in IDLE too, holding the safe value), sends one TELEMETRY per tick while
// RUNNING and applies the newest COMMAND at each tick boundary (LATE when none came). Each host session
// (a HELLO request) starts the simulation afresh unless --keep-state; every state change is printed with
// a UTC timestamp: host connected, new session, running, STOP received, safe value applied, fault, host gone.

#include "app/common/i18n.hpp"
#include "core/engine/experiment.hpp"
#include "core/rig/protocol/decoder.hpp"
#include "core/rig/protocol/messages.hpp"
#include "core/rig/realtime.hpp"
#include "core/rig/stall.hpp"
#include "posicast/version.hpp"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <QTextStream>

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <random>

namespace posicast::rigd {

// A bad command line: main prints "posicast-rigd: message" and exits 2.
struct Usage {
    QString message;
};

int serve(const QStringList& args);

namespace {

using namespace posicast::rig::protocol;
using Clock = std::chrono::steady_clock;

// Translates in the "posicast::rigd" context, the one lupdate gives tr() calls in this namespace.
QString tr(const char* text) { return QCoreApplication::translate("posicast::rigd", text); }

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

struct Faults {
    double garbage = 0.0;        // probability of a burst of random bytes before a frame
    double drop = 0.0;           // probability that a TELEMETRY is not sent
    double pauseAtS = -1.0;      // rig time [s] at which the rig goes silent, < 0: never
    double pauseForS = 0.0;      // [s]
    int delayTicks = 0;          // TELEMETRY sent this many COMMANDs late (a delayed measurement chain)
};

// Up to this many ticks of --delay-ticks.
constexpr int kMaxDelayTicks = 50;


double probability(const QCommandLineParser& p, const QCommandLineOption& o, const QString& name)
{
    if (!p.isSet(o))
        return 0.0;
    bool ok = false;
    const double v = p.value(o).toDouble(&ok);
    if (!ok || !(v >= 0.0 && v <= 1.0))
        throw Usage{tr("%1: '%2' is not a probability between 0 and 1").arg(name, p.value(o))};
    return v;
}

double seconds(const QCommandLineParser& p, const QCommandLineOption& o, const QString& name)
{
    bool ok = false;
    const double v = p.value(o).toDouble(&ok);
    if (!ok || !(v >= 0.0) || !std::isfinite(v))
        throw Usage{tr("%1: '%2' is not a time in seconds >= 0").arg(name, p.value(o))};
    return v;
}

// The HELLO that describes a simulated rig.
Hello helloFor(const rig::Rig& r, std::uint16_t timeoutMs, bool stepped)
{
    const rig::RigInfo& info = r.info();
    Hello h;
    h.flags = static_cast<std::uint8_t>((stepped ? kStepped : 0) | (info.closesInnerLoop ? kInnerLoop : 0));
    h.rateMilliHz = static_cast<std::uint32_t>(std::llround(info.sampleRateHz * 1000.0));
    h.heartbeatMs = 100;
    h.timeoutMs = timeoutMs;
    h.name = info.name.substr(0, kMaxRigNameBytes);
    for (std::size_t i = 0; i < info.channels.size(); ++i) {
        std::uint8_t roles = 0;
        const int k = static_cast<int>(i);
        roles |= k == info.positionChannel ? kRolePosition : 0;
        roles |= k == info.accelerationChannel ? kRoleAcceleration : 0;
        roles |= k == info.outputChannel && k != info.positionChannel ? kRoleOutput : 0;
        h.telemetry.push_back({info.channels[i].name.substr(0, kMaxChannelNameBytes),
                               info.channels[i].unit.substr(0, kMaxUnitBytes), roles});
    }
    h.commands.push_back({info.command.name.substr(0, kMaxChannelNameBytes), info.command.unit.substr(0, kMaxUnitBytes),
                          static_cast<float>(r.safeCommand()), static_cast<float>(info.commandMin),
                          static_cast<float>(info.commandMax)});
    return h;
}

// What rigd does with its own thread (--policy, --priority) and whether a new host session keeps the
// simulation's state (--keep-state).
struct ServerOptions {
    std::uint16_t timeoutMs = 300;
    bool keepState = false;
    bool rigClocked = false;           // --clock rig: ticks on its own timer (§6.2)
    std::uint64_t seed = 1;
};

class Server {
public:
    Server(int master, std::unique_ptr<rig::Rig> rig, const ServerOptions& options, const Faults& faults)
        : m_fd(master), m_rig(std::move(rig)), m_options(options),
          m_hello(helloFor(*m_rig, options.timeoutMs, !options.rigClocked)), m_faults(faults), m_random(options.seed),
          m_period(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / m_rig->info().sampleRateHz)))
    {
    }

    int run()
    {
        send(m_encoder.hello(m_hello));     // once after "boot" (§5.1)
        std::array<std::uint8_t, 4096> buffer;
        m_nextTick = Clock::now();
        while (!g_stop) {
            // Sleep until a byte arrives or the next heartbeat / watchdog / tick is due (absolute deadlines).
            const auto now0 = Clock::now();
            auto due = m_lastTx + heartbeat();
            if (m_running)
                due = std::min(due, m_lastCommandRx + timeout());
            if (m_hostPresent)
                due = std::min(due, m_lastRx + timeout());
            if (m_options.rigClocked)
                due = std::min(due, m_nextTick);
            const auto waitNs = std::clamp<std::int64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(due - now0).count(),
                                                         0, 10'000'000);
            pollfd p{m_fd, POLLIN, 0};
            const timespec wait{0, static_cast<long>(waitNs)};
            ::ppoll(&p, 1, &wait, nullptr);
            const auto now = Clock::now();
            // A poll on a pseudo-terminal also waits for the kernel worker that moves the host's bytes to
            // this side (SCHED_OTHER, whatever rigd's own policy): on a machine busy with other work it can
            // wait on the run queue for hundreds of ms, and no COMMAND reaches rigd meanwhile.
            if (now - now0 > std::chrono::milliseconds(100))
                log(tr("the wait for the line took %1 s (at most %2 s asked): the pseudo-terminal's kernel "
                       "worker (or rigd itself) did not get the CPU")
                        .arg(seconds(now - now0), 0, 'f', 3)
                        .arg(1e-9 * static_cast<double>(waitNs), 0, 'f', 3));
            if (now < m_pausedUntil) {       // silent: whatever arrives is lost, nothing is sent
                while (::read(m_fd, buffer.data(), buffer.size()) > 0) {
                }
                m_nextTick = std::max(m_nextTick, now);   // the timer stands still too
                continue;
            }
            for (;;) {
                const ssize_t n = ::read(m_fd, buffer.data(), buffer.size());
                if (n <= 0)
                    break;
                m_decoder.feed(std::span<const std::uint8_t>(buffer.data(), static_cast<std::size_t>(n)),
                               [this](const FrameView& f) { handle(f); });
            }
            if (m_options.rigClocked)
                tickOnTime();
            const auto after = Clock::now();
            // rigd itself stalled: the time it could not look at the line is not the host's silence.
            rig::excuseOwnStall(after, m_lastLoop, {&m_lastCommandRx, &m_lastRx});
            // §6.3: while RUNNING only COMMANDs feed the watchdog; heartbeats never keep a stalled host alive.
            if (m_running && after - m_lastCommandRx > timeout()) {
                // rigd's own stalls are not counted (above): its loop was watching the line all this time.
                log(tr("fault HOST_SILENT: no COMMAND for %1 s while rigd watched the line").arg(seconds(after - m_lastCommandRx), 0, 'f', 3));
                send(m_encoder.fault(FaultCode::HostSilent, "host silent"));
                goIdle();
            }
            if (m_hostPresent && after - m_lastRx > timeout()) {
                m_hostPresent = false;
                log(tr("host gone (no valid frame for %1 s)").arg(seconds(after - m_lastRx), 0, 'f', 3));
            }
            if (after - m_lastTx > heartbeat())
                send(m_encoder.heartbeat(static_cast<std::uint32_t>(m_decoder.counts().bad() + m_malformed)));
        }
        return 0;
    }

private:
    static double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
    Clock::duration timeout() const { return std::chrono::milliseconds(m_hello.timeoutMs); }
    Clock::duration heartbeat() const { return std::chrono::milliseconds(m_hello.heartbeatMs); }

    // Every state change, with a timestamp, on stdout (flushed: tests and people follow it live).
    static void log(const QString& what)
    {
        QTextStream(stdout) << "posicast-rigd: " << QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs) << ' ' << what
                            << Qt::endl;
    }

    // Counted (reported in the heartbeats), never acted on (§3).
    void malformed() { ++m_malformed; }

    void handle(const FrameView& f)
    {
        switch (static_cast<MessageType>(f.type)) {
        case MessageType::Hello: {
            std::uint8_t version = 0;
            if (!decodeHelloRequest(f.payload, version))
                return malformed();
            seen();
            newSession();
            send(m_encoder.hello(m_hello));
            return;
        }
        case MessageType::Command: {
            Command c;
            if (!decodeCommand(f.payload, c) || c.count != m_hello.commands.size()) {
                // §5.2: malformed and never applied; a host that commands expects a reply, so it gets a FAULT.
                malformed();
                seen();
                log(tr("fault BAD_COMMAND"));
                send(m_encoder.fault(FaultCode::BadCommand, "a COMMAND carries one finite value"));
                goIdle();
                return;
            }
            seen();
            // §6.3: a COMMAND not newer than the last one applied in this session is dropped.
            if (m_commandSeqKnown) {
                const int d = seqDistance(m_lastCommandSeq, f.seq);
                if (d < 1 || d >= 32768) {
                    ++m_commandsDropped;
                    return;
                }
            }
            m_commandSeqKnown = true;
            m_lastCommandSeq = f.seq;
            m_lastCommandRx = Clock::now();
            if (m_options.rigClocked)
                take(f.seq, c.values[0]);
            else
                step(f.seq, c.values[0]);
            return;
        }
        case MessageType::Stop:
            if (!f.payload.empty())
                return malformed();
            seen();
            log(m_commandsDropped ? tr("STOP received (%1 stale COMMANDs dropped in this session)").arg(m_commandsDropped)
                                  : tr("STOP received"));
            goIdle(true);
            send(m_encoder.stop());          // the acknowledgement (§5.6), after the safe value is applied
            return;
        case MessageType::Heartbeat: {
            std::uint32_t bad = 0;
            if (!decodeHeartbeat(f.payload, bad))
                return malformed();
            seen();
            return;
        }
        default:                             // TELEMETRY and FAULT go rig -> host; unknown types
            return malformed();
        }
    }

    // A valid frame from the host.
    void seen()
    {
        m_lastRx = Clock::now();
        if (!m_hostPresent) {
            m_hostPresent = true;
            log(tr("host connected"));
        }
    }

    // A HELLO request starts a host session (§6.4): IDLE, the seq of COMMANDs forgotten, the simulation
    // back to its initial state (unless --keep-state), so that every session is the same run.
    void newSession()
    {
        if (m_running)
            goIdle();
        m_commandSeqKnown = false;
        m_commandsDropped = 0;
        m_appliedSeq = 0;
        if (!m_options.keepState) {
            m_rig->reset(m_options.seed);
            m_random.seed(m_options.seed);
            m_paused = false;
            log(tr("new host session: simulation reset (seed %1)").arg(m_options.seed));
        } else {
            log(tr("new host session: simulation state kept (--keep-state)"));
        }
    }

    // IDLE: the safe value applies. A stepped simulation's time stands still until the next COMMAND, so
    // its state is what the safe value holds from here on.
    // always: say so also when IDLE already (the answer to every STOP, §5.6).
    void goIdle(bool always = false)
    {
        if (!m_running && !always)
            return;
        m_running = false;
        m_commandPending = false;
        m_status = kStatusSafe;
        log(tr("safe value applied (%1 = %2 %3)")
                .arg(QString::fromStdString(m_hello.commands.front().name))
                .arg(m_rig->safeCommand())
                .arg(QString::fromStdString(m_hello.commands.front().unit)));
    }

    // IDLE -> RUNNING on the first valid COMMAND: the ticks count from 0 again (§6.1).
    void startRunning()
    {
        if (m_running)
            return;
        m_running = true;
        m_tick = 0;
        m_delayedCount = 0;
        log(tr("running"));
    }

    // One stepped tick (§6.2): the command over one period, then the measurement.
    void step(std::uint16_t commandSeq, float value)
    {
        startRunning();
        const CommandDescription& d = m_hello.commands.front();
        const float applied = std::clamp(value, d.min, d.max);
        rig::Measurement m;
        m_rig->exchange(static_cast<double>(applied), m);
        sendTelemetry(telemetryOf(m, commandSeq, static_cast<std::uint8_t>((applied != value || m.saturated) ? kStatusSaturated : 0)));
    }

    // Rig-clocked: a COMMAND waits for the next tick boundary; the newest one wins (§6.2).
    void take(std::uint16_t commandSeq, float value)
    {
        startRunning();
        m_commandPending = true;
        m_pendingSeq = commandSeq;
        m_pendingValue = value;
    }

    // Rig-clocked: every tick boundary that is due, on absolute deadlines (a late loop catches up, as a
    // timer interrupt would; after a stall of more than kMaxCatchUp ticks the grid starts again from now).
    void tickOnTime()
    {
        static constexpr int kMaxCatchUp = 50;
        const auto now = Clock::now();
        int done = 0;
        while (m_nextTick <= now && done < kMaxCatchUp) {
            tick();
            m_nextTick += m_period;
            ++done;
        }
        if (m_nextTick <= now)
            m_nextTick = now + m_period;
    }

    // One rig-clocked tick boundary k (§6.2): the measurement of k (made over [k-1, k)) goes out as
    // TELEMETRY while RUNNING, then the newest COMMAND is applied over [k, k+1) - or the previous one is
    // held, and the next TELEMETRY says LATE. While IDLE the safe value holds the simulation.
    void tick()
    {
        if (m_running)
            sendTelemetry(telemetryOf(m_measurement, m_appliedSeq, m_status));
        const CommandDescription& d = m_hello.commands.front();
        if (m_commandPending) {
            m_commandPending = false;
            m_setPoint = std::clamp(m_pendingValue, d.min, d.max);
            m_appliedSeq = m_pendingSeq;
            m_status = m_setPoint != m_pendingValue ? kStatusSaturated : 0;
        } else if (m_running) {
            m_status = static_cast<std::uint8_t>((m_status & ~kStatusSafe) | kStatusLate);
        }
        m_rig->exchange(m_running ? static_cast<double>(m_setPoint) : m_rig->safeCommand(), m_measurement);
        if (m_measurement.saturated)
            m_status |= kStatusSaturated;
    }

    Telemetry telemetryOf(const rig::Measurement& m, std::uint16_t commandSeq, std::uint8_t status)
    {
        Telemetry t;
        t.tick = m_tick++;
        t.commandSeq = commandSeq;
        t.status = status;
        t.count = static_cast<std::uint8_t>(m_hello.telemetry.size());
        for (std::size_t i = 0; i < t.count; ++i)
            t.values[i] = static_cast<float>(m.values[i]);   // round to nearest (§7)
        return t;
    }

    // A TELEMETRY out, through the fault injection: garbage before it, a delay of K ticks, a drop, the
    // pause it may start.
    void sendTelemetry(const Telemetry& t)
    {
        if (m_faults.garbage > 0.0 && m_unit(m_random) < m_faults.garbage) {
            std::array<std::uint8_t, 32> junk;
            const std::size_t n = 1 + m_random() % junk.size();
            for (std::size_t i = 0; i < n; ++i)
                junk[i] = static_cast<std::uint8_t>(m_random());
            send(std::span<const std::uint8_t>(junk.data(), n));
        }
        // --delay-ticks: this tick's TELEMETRY waits in a queue and the one of delayTicks COMMANDs ago goes
        // out instead, with its own tick and the seq of the COMMAND it answers.
        const auto delay = static_cast<std::size_t>(m_faults.delayTicks);
        m_delayed[m_delayedCount++ % m_delayed.size()] = t;
        if (m_delayedCount <= delay)
            return;
        const Telemetry& due = m_delayed[(m_delayedCount - 1 - delay) % m_delayed.size()];
        const auto wire = m_encoder.telemetry(due);
        if (!(m_faults.drop > 0.0 && m_unit(m_random) < m_faults.drop))
            send(wire);
        if (m_faults.pauseAtS >= 0.0 && !m_paused && t.tick / m_rig->info().sampleRateHz >= m_faults.pauseAtS) {
            m_paused = true;
            m_pausedUntil = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                               std::chrono::duration<double>(m_faults.pauseForS));
        }
    }

    void send(std::span<const std::uint8_t> bytes)
    {
        // Non-blocking: with nobody reading the line the pty buffer fills and frames are lost, like a UART's.
        [[maybe_unused]] const ssize_t n = ::write(m_fd, bytes.data(), bytes.size());
        m_lastTx = Clock::now();
    }

    int m_fd;
    std::unique_ptr<rig::Rig> m_rig;
    ServerOptions m_options;
    Hello m_hello;
    Faults m_faults;
    std::mt19937_64 m_random;
    std::uniform_real_distribution<double> m_unit{0.0, 1.0};
    Decoder m_decoder;
    Encoder m_encoder;
    std::uint64_t m_malformed = 0;
    std::uint64_t m_commandsDropped = 0;     // duplicate or older COMMAND seq
    std::uint32_t m_tick = 0;
    // Rig-clocked (--clock rig): the timer's grid, the command applied over the present tick and the
    // newest one received for the next, and the measurement of the coming boundary.
    Clock::duration m_period;
    Clock::time_point m_nextTick{};
    float m_setPoint = 0.0f;
    std::uint16_t m_appliedSeq = 0;
    std::uint8_t m_status = kStatusSafe;
    bool m_commandPending = false;
    std::uint16_t m_pendingSeq = 0;
    float m_pendingValue = 0.0f;
    rig::Measurement m_measurement;
    std::array<Telemetry, kMaxDelayTicks + 1> m_delayed{};   // --delay-ticks: the TELEMETRY not yet sent
    std::size_t m_delayedCount = 0;                           // TELEMETRY made since RUNNING
    std::uint16_t m_lastCommandSeq = 0;
    bool m_commandSeqKnown = false;
    bool m_running = false;
    bool m_hostPresent = false;
    bool m_paused = false;
    Clock::time_point m_pausedUntil{};
    Clock::time_point m_lastRx = Clock::now(), m_lastTx = Clock::now(), m_lastCommandRx = Clock::now();
    Clock::time_point m_lastLoop = Clock::now();
};

} // namespace

int serve(const QStringList& args)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(tr("Serves a simulated rig over a pseudo-terminal (docs/protocol.md)."));
    parser.addHelpOption();
    const QCommandLineOption rigOption(QStringLiteral("rig"), tr("arm, pendulum or a rig file."), tr("RIG"));
    const QCommandLineOption link(QStringLiteral("link"), tr("Also make PATH a symbolic link to the device."), tr("PATH"));
    const QCommandLineOption seed(QStringLiteral("seed"), tr("Random seed of the rig's noise and of the fault injection."), tr("N"), QStringLiteral("1"));
    const QCommandLineOption garbage(QStringLiteral("garbage"), tr("Send a burst of random bytes before a frame with this probability."), tr("P"));
    const QCommandLineOption drop(QStringLiteral("drop"), tr("Drop a telemetry frame with this probability."), tr("P"));
    const QCommandLineOption pauseAt(QStringLiteral("pause-at"), tr("Go silent at this rig time [s]."), tr("S"));
    const QCommandLineOption pauseFor(QStringLiteral("pause-for"), tr("Stay silent this long [s]."), tr("S"));
    const QCommandLineOption delayTicks(QStringLiteral("delay-ticks"), tr("Send each TELEMETRY this many COMMANDs late, 0 to %1 (a delayed measurement; default 0).").arg(kMaxDelayTicks), tr("K"), QStringLiteral("0"));
    const QCommandLineOption timeout(QStringLiteral("timeout"), tr("Silence timeout the rig declares and applies itself [s] (default 0.3)."), tr("S"), QStringLiteral("0.3"));
    const QCommandLineOption keepState(QStringLiteral("keep-state"), tr("Keep the simulation's state when a new host session starts (default: reset it)."));
    const QCommandLineOption policy(QStringLiteral("policy"), tr("Scheduling of rigd's loop: fifo (SCHED_FIFO when permitted) or other (default fifo)."), tr("POLICY"), QStringLiteral("fifo"));
    const QCommandLineOption priority(QStringLiteral("priority"), tr("SCHED_FIFO priority of rigd's loop, 1 to 99 (default 80)."), tr("N"), QStringLiteral("80"));
    const QCommandLineOption clock(QStringLiteral("clock"), tr("Who clocks the ticks: stepped (one per COMMAND, the host's clock) or rig (rigd's own timer, as a microcontroller's; default stepped)."), tr("CLOCK"), QStringLiteral("stepped"));
    parser.addOptions({rigOption, link, seed, timeout, garbage, drop, pauseAt, pauseFor, delayTicks, keepState, policy, priority, clock});
    if (!parser.parse(args))
        throw Usage{parser.errorText()};
    if (parser.isSet(QStringLiteral("help"))) {
        QTextStream(stdout) << parser.helpText();
        return 0;
    }
    if (!parser.positionalArguments().isEmpty())
        throw Usage{tr("unexpected argument '%1'").arg(parser.positionalArguments().first())};
    if (!parser.isSet(rigOption))
        throw Usage{tr("--rig is required (arm, pendulum or a rig file)")};
    Faults faults;
    faults.garbage = probability(parser, garbage, QStringLiteral("--garbage"));
    faults.drop = probability(parser, drop, QStringLiteral("--drop"));
    if (parser.isSet(pauseAt) != parser.isSet(pauseFor))
        throw Usage{tr("--pause-at and --pause-for go together")};
    if (parser.isSet(pauseAt)) {
        faults.pauseAtS = seconds(parser, pauseAt, QStringLiteral("--pause-at"));
        faults.pauseForS = seconds(parser, pauseFor, QStringLiteral("--pause-for"));
    }
    bool delayOk = false;
    faults.delayTicks = parser.value(delayTicks).toInt(&delayOk);
    if (!delayOk || faults.delayTicks < 0 || faults.delayTicks > kMaxDelayTicks)
        throw Usage{tr("--delay-ticks: '%1' is not a whole number from 0 to %2").arg(parser.value(delayTicks)).arg(kMaxDelayTicks)};
    const double timeoutS = seconds(parser, timeout, QStringLiteral("--timeout"));
    if (!(timeoutS >= 0.3 && timeoutS <= 60.0))
        throw Usage{tr("--timeout: %1 s is outside 0.3 to 60 s").arg(timeoutS)};
    bool ok = false;
    const std::uint64_t seedValue = parser.value(seed).toULongLong(&ok);
    if (!ok)
        throw Usage{tr("--seed: '%1' is not a whole number >= 0").arg(parser.value(seed))};

    if (parser.value(clock) != QLatin1String("stepped") && parser.value(clock) != QLatin1String("rig"))
        throw Usage{tr("--clock: '%1' is not stepped or rig").arg(parser.value(clock))};
    const bool rigClocked = parser.value(clock) == QLatin1String("rig");

    rig::RealTimeSettings realTime;
    if (parser.value(policy) != QLatin1String("fifo") && parser.value(policy) != QLatin1String("other"))
        throw Usage{tr("--policy: '%1' is not fifo or other").arg(parser.value(policy))};
    realTime.fifo = parser.value(policy) == QLatin1String("fifo");
    realTime.priority = parser.value(priority).toInt(&ok);
    if (!ok || realTime.priority < 1 || realTime.priority > 99)
        throw Usage{tr("--priority: '%1' is not a whole number from 1 to 99").arg(parser.value(priority))};

    // --link replaces only a link an earlier rigd left (a symbolic link to a pseudo-terminal), never a file.
    const QString linkPath = parser.value(link);
    if (!linkPath.isEmpty()) {
        const QFileInfo existing(linkPath);
        if (existing.exists() || existing.isSymLink()) {
            if (!existing.isSymLink() || !existing.symLinkTarget().startsWith(QLatin1String("/dev/pts/")))
                throw Usage{tr("--link: %1 exists and is not a posicast-rigd link (a symbolic link to /dev/pts/N); "
                               "choose another path or remove it yourself").arg(linkPath)};
        }
    }

    std::unique_ptr<rig::Rig> rig;
    try {
        rig = engine::makeRig(engine::loadRigConfig(parser.value(rigOption)), seedValue);
    } catch (const std::invalid_argument& e) {
        throw Usage{QString::fromUtf8(e.what())};
    }

    // The pseudo-terminal: raw bytes, non-blocking. rigd keeps the slave open itself, so the device stays
    // while hosts come and go.
    const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) {
        QTextStream(stderr) << tr("posicast-rigd: cannot create a pseudo-terminal: %1").arg(QString::fromLocal8Bit(std::strerror(errno))) << '\n';
        return 1;
    }
    const QString device = QString::fromLocal8Bit(::ptsname(master));
    termios raw{};
    ::tcgetattr(master, &raw);
    ::cfmakeraw(&raw);
    ::tcsetattr(master, TCSANOW, &raw);
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
    const int slave = ::open(device.toLocal8Bit().constData(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (slave >= 0) {
        ::tcgetattr(slave, &raw);
        ::cfmakeraw(&raw);
        ::tcsetattr(slave, TCSANOW, &raw);
    }

    if (!linkPath.isEmpty()) {
        QFile::remove(linkPath);            // a stale rigd link, checked above
        if (!QFile::link(device, linkPath)) {
            QTextStream(stderr) << tr("posicast-rigd: cannot make the link %1").arg(linkPath) << '\n';
            return 1;
        }
    }
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    QTextStream(stdout) << tr("posicast-rigd: %1 at %2 Hz, %3, on %4").arg(QString::fromStdString(rig->info().name))
                               .arg(rig->info().sampleRateHz)
                               .arg(rigClocked ? tr("rig-clocked") : tr("stepped"), device)
                        << (linkPath.isEmpty() ? QString() : tr(" (link %1)").arg(linkPath)) << Qt::endl;

    const rig::ThreadReport report = rig::makeCurrentThreadRealTime(realTime);
    QTextStream(stdout) << tr("posicast-rigd: loop scheduling %1").arg(QString::fromStdString(report.describe()))
                        << (report.problems.empty() ? QString() : QStringLiteral(" (%1)").arg(QString::fromStdString(report.problems)))
                        << Qt::endl;

    ServerOptions options;
    options.rigClocked = rigClocked;
    options.timeoutMs = static_cast<std::uint16_t>(std::lround(timeoutS * 1000.0));
    options.keepState = parser.isSet(keepState);
    options.seed = seedValue;
    Server server(master, std::move(rig), options, faults);
    const int status = server.run();
    if (!linkPath.isEmpty() && QFileInfo(linkPath).symLinkTarget() == device)
        QFile::remove(linkPath);            // ours; another rigd may have taken the path since
    if (slave >= 0)
        ::close(slave);
    ::close(master);
    return status;
}

} // namespace posicast::rigd

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    QStringList args = QCoreApplication::arguments();
    bool languageMissing = false;
    posicast::app::installTranslations(app, posicast::app::takeLanguageFlag(args, &languageMissing));
    if (languageMissing) {
        QTextStream(stderr) << posicast::app::missingLanguageMessage(QStringLiteral("posicast-rigd")) << '\n';
        return 2;
    }
    if (args.contains(QLatin1String("--version"))) {
        QTextStream(stdout) << "posicast-rigd " << posicast::kVersion << '\n';
        return 0;
    }
    try {
        return posicast::rigd::serve(args);
    } catch (const posicast::rigd::Usage& u) {
        QTextStream(stderr) << "posicast-rigd: " << u.message << '\n';
        return 2;
    }
}
