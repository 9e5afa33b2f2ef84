// posicast-rigd: serves a simulated rig (the flexible arm or the pendulum) over a pseudo-terminal with the
// serial protocol of docs/protocol.md, so that the whole serial path — port, framing, timing, faults — is
// exercised for real. It prints the device path; --link makes a stable symlink to it. Fault injection
// (garbage bytes, dropped telemetry, a silent pause) is for tests and demonstrations.
//
// The simulated rig is stepped (§6.2): one tick per COMMAND, so its results do not depend on the line's
// latency and match the same simulation run in-process to the float32 rounding of §7.

#include "app/common/i18n.hpp"
#include "core/engine/experiment.hpp"
#include "core/rig/protocol/decoder.hpp"
#include "core/rig/protocol/messages.hpp"
#include "posicast/version.hpp"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFile>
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
};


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
Hello helloFor(const rig::Rig& r, std::uint16_t timeoutMs)
{
    const rig::RigInfo& info = r.info();
    Hello h;
    h.flags = kStepped | (info.closesInnerLoop ? kInnerLoop : 0);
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

class Server {
public:
    Server(int master, std::unique_ptr<rig::Rig> rig, std::uint16_t timeoutMs, const Faults& faults, std::uint64_t seed)
        : m_fd(master), m_rig(std::move(rig)), m_hello(helloFor(*m_rig, timeoutMs)), m_faults(faults), m_random(seed)
    {
    }

    int run()
    {
        send(m_encoder.hello(m_hello));     // once after "boot" (§5.1)
        std::array<std::uint8_t, 4096> buffer;
        while (!g_stop) {
            pollfd p{m_fd, POLLIN, 0};
            ::poll(&p, 1, 10);
            const auto now = Clock::now();
            if (now < m_pausedUntil) {       // silent: whatever arrives is lost, nothing is sent
                while (::read(m_fd, buffer.data(), buffer.size()) > 0) {
                }
                continue;
            }
            for (;;) {
                const ssize_t n = ::read(m_fd, buffer.data(), buffer.size());
                if (n <= 0)
                    break;
                m_decoder.feed(std::span<const std::uint8_t>(buffer.data(), static_cast<std::size_t>(n)),
                               [this](const FrameView& f) { handle(f); });
            }
            if (m_running && seconds(now - m_lastRx) > 1e-3 * m_hello.timeoutMs) {
                send(m_encoder.fault(FaultCode::HostSilent, "host silent"));
                m_running = false;
            }
            if (seconds(now - m_lastTx) > 1e-3 * m_hello.heartbeatMs)
                send(m_encoder.heartbeat(static_cast<std::uint32_t>(m_decoder.counts().bad() + m_malformed)));
        }
        return 0;
    }

private:
    static double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

    void handle(const FrameView& f)
    {
        m_lastRx = Clock::now();
        switch (static_cast<MessageType>(f.type)) {
        case MessageType::Hello: {
            std::uint8_t version = 0;
            if (decodeHelloRequest(f.payload, version))
                send(m_encoder.hello(m_hello));
            else
                ++m_malformed;
            return;
        }
        case MessageType::Command: {
            Command c;
            if (!decodeCommand(f.payload, c) || c.count != 1) {
                ++m_malformed;
                send(m_encoder.fault(FaultCode::BadCommand, "a COMMAND carries one finite value"));
                m_running = false;
                return;
            }
            step(f.seq, c.values[0]);
            return;
        }
        case MessageType::Stop:
            m_running = false;
            return;
        case MessageType::Heartbeat:
            return;
        default:
            ++m_malformed;
            return;
        }
    }

    // One stepped tick (§6.2): the command over one period, then the measurement.
    void step(std::uint16_t commandSeq, float value)
    {
        if (!m_running) {
            m_running = true;
            m_tick = 0;
        }
        const CommandDescription& d = m_hello.commands.front();
        const float applied = std::clamp(value, d.min, d.max);
        rig::Measurement m;
        m_rig->exchange(static_cast<double>(applied), m);
        Telemetry t;
        t.tick = m_tick++;
        t.commandSeq = commandSeq;
        t.status = static_cast<std::uint8_t>((applied != value || m.saturated) ? kStatusSaturated : 0);
        t.count = static_cast<std::uint8_t>(m_hello.telemetry.size());
        for (std::size_t i = 0; i < t.count; ++i)
            t.values[i] = static_cast<float>(m.values[i]);   // round to nearest (§7)
        if (m_faults.garbage > 0.0 && m_unit(m_random) < m_faults.garbage) {
            std::array<std::uint8_t, 32> junk;
            const std::size_t n = 1 + m_random() % junk.size();
            for (std::size_t i = 0; i < n; ++i)
                junk[i] = static_cast<std::uint8_t>(m_random());
            send(std::span<const std::uint8_t>(junk.data(), n));
        }
        const auto wire = m_encoder.telemetry(t);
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
    Hello m_hello;
    Faults m_faults;
    std::mt19937_64 m_random;
    std::uniform_real_distribution<double> m_unit{0.0, 1.0};
    Decoder m_decoder;
    Encoder m_encoder;
    std::uint64_t m_malformed = 0;
    std::uint32_t m_tick = 0;
    bool m_running = false;
    bool m_paused = false;
    Clock::time_point m_pausedUntil{};
    Clock::time_point m_lastRx = Clock::now(), m_lastTx = Clock::now();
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
    const QCommandLineOption timeout(QStringLiteral("timeout"), tr("Silence timeout the rig declares and applies itself [s] (default 0.3)."), tr("S"), QStringLiteral("0.3"));
    parser.addOptions({rigOption, link, seed, timeout, garbage, drop, pauseAt, pauseFor});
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
    const double timeoutS = seconds(parser, timeout, QStringLiteral("--timeout"));
    if (!(timeoutS >= 0.3 && timeoutS <= 60.0))
        throw Usage{tr("--timeout: %1 s is outside 0.3 to 60 s").arg(timeoutS)};
    bool ok = false;
    const std::uint64_t seedValue = parser.value(seed).toULongLong(&ok);
    if (!ok)
        throw Usage{tr("--seed: '%1' is not a whole number >= 0").arg(parser.value(seed))};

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

    const QString linkPath = parser.value(link);
    if (!linkPath.isEmpty()) {
        QFile::remove(linkPath);
        if (!QFile::link(device, linkPath)) {
            QTextStream(stderr) << tr("posicast-rigd: cannot make the link %1").arg(linkPath) << '\n';
            return 1;
        }
    }
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    QTextStream(stdout) << tr("posicast-rigd: %1 at %2 Hz on %3").arg(QString::fromStdString(rig->info().name))
                               .arg(rig->info().sampleRateHz).arg(device)
                        << (linkPath.isEmpty() ? QString() : tr(" (link %1)").arg(linkPath)) << Qt::endl;

    Server server(master, std::move(rig), static_cast<std::uint16_t>(std::lround(timeoutS * 1000.0)), faults, seedValue);
    const int status = server.run();
    if (!linkPath.isEmpty())
        QFile::remove(linkPath);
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
