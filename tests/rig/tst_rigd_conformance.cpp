// posicast-rigd against docs/protocol.md, case by case, from the host side: a minimal host written here
// opens rigd's pseudo-terminal, sends frames built byte by byte (any type, seq and payload) and checks
// the one answer the document gives for each case: HELLO for a request, TELEMETRY carrying the COMMAND's
// seq, duplicate and older COMMANDs dropped, a HELLO request restarting the seq check and the simulation,
// FAULT BAD_COMMAND for a malformed COMMAND, STOP acknowledged (and a STOP with a payload not acted on),
// malformed frames counted in the heartbeats and never answered, heartbeats alone tripping the watchdog,
// a --link path that is not rigd's own left alone; and rigd --clock rig ticking on its own clock (§6.2).
#include "core/rig/protocol/cobs.hpp"
#include "core/rig/protocol/crc16.hpp"
#include "core/rig/protocol/decoder.hpp"
#include "core/rig/protocol/frame.hpp"
#include "core/rig/protocol/messages.hpp"

#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include "tests/common/processes.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <deque>
#include <limits>
#include <optional>
#include <vector>

namespace {

using namespace posicast::rig::protocol;
using posicast::test::startRigd;
const auto stopRigd = posicast::test::stopProcess;

struct Received {
    MessageType type;
    std::uint16_t seq;
    std::vector<std::uint8_t> payload;
};

std::vector<std::uint8_t> f32(float v)
{
    std::uint8_t b[4];
    std::memcpy(b, &v, 4);   // little-endian host, as the wire (§3)
    return {b[0], b[1], b[2], b[3]};
}

std::vector<std::uint8_t> commandPayload(std::initializer_list<float> values)
{
    std::vector<std::uint8_t> p{static_cast<std::uint8_t>(values.size())};
    for (float v : values)
        for (std::uint8_t b : f32(v))
            p.push_back(b);
    return p;
}

// The host side of the line: raw frames out, decoded frames in.
class Host {
public:
    explicit Host(const QString& path)
    {
        m_fd = ::open(path.toLocal8Bit().constData(), O_RDWR | O_NOCTTY | O_NONBLOCK);
        if (m_fd < 0)
            return;
        termios raw{};
        ::tcgetattr(m_fd, &raw);
        ::cfmakeraw(&raw);
        ::tcsetattr(m_fd, TCSANOW, &raw);
        ::tcflush(m_fd, TCIOFLUSH);   // rigd's boot HELLO and heartbeats so far (§6.4)
        const std::uint8_t zero = 0;
        write({&zero, 1});
    }
    ~Host()
    {
        if (m_fd >= 0)
            ::close(m_fd);
    }
    bool ok() const { return m_fd >= 0; }

    void send(std::uint8_t type, std::uint16_t seq, const std::vector<std::uint8_t>& payload)
    {
        std::array<std::uint8_t, kMaxWireBytes> wire{};
        const std::size_t n = encodeFrame(type, seq, payload, wire);
        write({wire.data(), n});
    }
    void send(MessageType type, std::uint16_t seq, const std::vector<std::uint8_t>& payload = {})
    {
        send(static_cast<std::uint8_t>(type), seq, payload);
    }

    // Reads for ms milliseconds, or until a frame of type `until` arrived; returns what came.
    std::vector<Received> read(int ms, std::optional<MessageType> until = std::nullopt)
    {
        std::vector<Received> got;
        QElapsedTimer clock;
        clock.start();
        while (clock.elapsed() < ms) {
            pollfd p{m_fd, POLLIN, 0};
            ::poll(&p, 1, 5);
            std::uint8_t buffer[4096];
            const ssize_t n = ::read(m_fd, buffer, sizeof buffer);
            if (n > 0)
                m_decoder.feed(std::span<const std::uint8_t>(buffer, static_cast<std::size_t>(n)), [&](const FrameView& f) {
                    got.push_back({static_cast<MessageType>(f.type), f.seq, {f.payload.begin(), f.payload.end()}});
                });
            if (until)
                for (const Received& r : got)
                    if (r.type == *until)
                        return got;
        }
        return got;
    }
    std::optional<Received> waitFor(MessageType type, int ms)
    {
        for (const Received& r : read(ms, type))
            if (r.type == type)
                return r;
        return std::nullopt;
    }
    // §6.4: a HELLO request (seq) starts a session; the HELLO that answers it, within 1 s.
    std::optional<Received> startSession(std::uint16_t seq = 0)
    {
        send(MessageType::Hello, seq, {kProtocolVersion});
        return waitFor(MessageType::Hello, 1000);
    }
    // The bad_frames of the next HEARTBEAT (rigd heartbeats every 100 ms while idle).
    std::optional<std::uint32_t> nextHeartbeatCount()
    {
        const auto hb = waitFor(MessageType::Heartbeat, 500);
        std::uint32_t bad = 0;
        if (!hb || !decodeHeartbeat(hb->payload, bad))
            return std::nullopt;
        return bad;
    }
    std::optional<Telemetry> command(std::uint16_t seq, float value)
    {
        send(MessageType::Command, seq, commandPayload({value}));
        const auto t = waitFor(MessageType::Telemetry, 500);
        Telemetry out;
        if (!t || !decodeTelemetry(t->payload, out))
            return std::nullopt;
        return out;
    }

    void sendRaw(std::span<const std::uint8_t> bytes) { write(bytes); }

private:
    void write(std::span<const std::uint8_t> bytes) { [[maybe_unused]] const ssize_t n = ::write(m_fd, bytes.data(), bytes.size()); }

    int m_fd = -1;
    Decoder m_decoder;
};

} // namespace

class TestRigdConformance : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QProcess m_rigd;
    QByteArray m_log;            // rigd's stdout so far
    QString m_link;

    // rigd's stdout so far, once it holds text (waiting up to 1 s for it).
    QByteArray log(const char* text = "")
    {
        for (int i = 0; i < 20; ++i) {
            m_log += m_rigd.readAllStandardOutput();
            if (m_log.contains(text))
                break;
            m_rigd.waitForReadyRead(50);
        }
        return m_log;
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_link = m_dir.filePath(QStringLiteral("arm"));
        QVERIFY(startRigd(m_rigd, {QStringLiteral("--rig"), QStringLiteral("arm"), QStringLiteral("--link"), m_link,
                                   QStringLiteral("--timeout"), QStringLiteral("0.3")}));
    }
    void cleanupTestCase() { stopRigd(m_rigd); }

    // §5.1, §5.3, §6.2: a HELLO request is answered with the HELLO; each COMMAND with one TELEMETRY
    // carrying its seq, ticks from 0.
    void helloThenCommandsGiveTelemetryWithTheirSeq()
    {
        Host host(m_link);
        QVERIFY(host.ok());
        const auto hello = host.startSession();
        QVERIFY(hello);
        const Hello h = decodeHello(hello->payload);
        QCOMPARE(QString::fromStdString(h.name), QStringLiteral("arm"));
        QCOMPARE(int(h.flags & kStepped), int(kStepped));
        const auto t0 = host.command(10, 0.1f);
        QVERIFY(t0);
        QCOMPARE(t0->tick, 0u);
        QCOMPARE(int(t0->commandSeq), 10);
        QCOMPARE(int(t0->status & kStatusSafe), 0);   // a stepped rig's TELEMETRY answers an applied COMMAND
        const auto t1 = host.command(11, 0.1f);
        QVERIFY(t1);
        QCOMPARE(t1->tick, 1u);
        QCOMPARE(int(t1->commandSeq), 11);

        // §6.3: a duplicate and an older COMMAND are dropped silently; the next newer one is tick 2.
        host.send(MessageType::Command, 11, commandPayload({0.1f}));
        host.send(MessageType::Command, 9, commandPayload({0.1f}));
        for (const Received& r : host.read(200))
            QVERIFY2(r.type != MessageType::Telemetry && r.type != MessageType::Fault, "a stale COMMAND was answered");
        const auto t2 = host.command(12, 0.1f);
        QVERIFY(t2);
        QCOMPARE(t2->tick, 2u);
        QVERIFY(log("running").contains("running"));

        // §5.6: STOP is acknowledged with a STOP, after the safe value is applied.
        host.send(MessageType::Stop, 13);
        QVERIFY(host.waitFor(MessageType::Stop, 500));
        const QByteArray l = log("safe value applied");
        QVERIFY(l.contains("STOP received"));
        QVERIFY(l.indexOf("safe value applied") > l.lastIndexOf("running"));
        // Acknowledged when IDLE already, too.
        host.send(MessageType::Stop, 14);
        QVERIFY(host.waitFor(MessageType::Stop, 500));
    }

    // §6.2 rig-clocked (rigd --clock rig): HELLO with STEPPED = 0; no TELEMETRY while IDLE; from the first
    // COMMAND on one TELEMETRY per tick on rigd's own clock, not per COMMAND: ticks from 0, the first SAFE
    // (its interval began before the COMMAND came), then the seq of the COMMAND applied, LATE while no new
    // one came (the old one held); of two COMMANDs in one tick the newer is applied; STOP acknowledged and
    // IDLE again.
    void rigClockedTicksOnItsOwnClock()
    {
        QTemporaryDir dir;
        QProcess rigd;
        const QString link = dir.filePath(QStringLiteral("clocked"));
        QVERIFY(startRigd(rigd, {QStringLiteral("--rig"), QStringLiteral("arm"), QStringLiteral("--link"), link,
                                 QStringLiteral("--timeout"), QStringLiteral("2"), QStringLiteral("--clock"), QStringLiteral("rig")}));
        Host host(link);
        QVERIFY(host.ok());
        const auto hello = host.startSession();
        QVERIFY(hello);
        QCOMPARE(int(decodeHello(hello->payload).flags & kStepped), 0);
        for (const Received& r : host.read(100))
            QVERIFY2(r.type != MessageType::Telemetry, "TELEMETRY while IDLE");

        const auto telemetryOf = [](const std::vector<Received>& got) {
            std::vector<Telemetry> t;
            for (const Received& r : got) {
                Telemetry one;
                if (r.type == MessageType::Telemetry && decodeTelemetry(r.payload, one))
                    t.push_back(one);
            }
            return t;
        };
        QElapsedTimer clock;
        clock.start();
        host.send(MessageType::Command, 20, commandPayload({0.1f}));
        const std::vector<Telemetry> first = telemetryOf(host.read(300));
        // About 300 ms at 500 Hz: one TELEMETRY every 2 ms for the one COMMAND (fewer on a loaded machine).
        const qint64 ms = clock.elapsed();
        QVERIFY2(first.size() >= 50 && first.size() <= std::size_t(ms / 2 + 1),
                 qPrintable(QStringLiteral("%1 in %2 ms").arg(first.size()).arg(ms)));
        for (std::size_t k = 0; k < first.size(); ++k)
            QCOMPARE(first[k].tick, std::uint32_t(k));
        QVERIFY(first[0].status & kStatusSafe);
        QCOMPARE(int(first[1].commandSeq), 20);
        QCOMPARE(int(first[1].status & (kStatusSafe | kStatusLate)), 0);
        for (std::size_t k = 2; k < first.size(); ++k) {
            QCOMPARE(int(first[k].commandSeq), 20);
            QVERIFY(first[k].status & kStatusLate);
        }

        // Two COMMANDs in one write: the newer one is applied at the next boundary, the older never.
        std::array<std::uint8_t, 2 * kMaxWireBytes> wire{};
        std::size_t n = encodeFrame(static_cast<std::uint8_t>(MessageType::Command), 21, commandPayload({0.2f}), wire);
        n += encodeFrame(static_cast<std::uint8_t>(MessageType::Command), 22, commandPayload({0.3f}),
                         std::span<std::uint8_t>(wire).subspan(n));
        host.sendRaw({wire.data(), n});
        const std::vector<Telemetry> next = telemetryOf(host.read(100));
        QVERIFY(!next.empty());
        bool applied = false;
        for (const Telemetry& t : next) {
            QVERIFY(t.commandSeq == 20 || t.commandSeq == 22);
            applied = applied || t.commandSeq == 22;
        }
        QVERIFY(applied);

        host.send(MessageType::Stop, 23);
        QVERIFY(host.waitFor(MessageType::Stop, 500));
        for (const Received& r : host.read(100))
            QVERIFY2(r.type != MessageType::Telemetry, "TELEMETRY after STOP");
        stopRigd(rigd);
    }

    // §6.3, §6.4: a HELLO request starts a new session: the seq check restarts (seq 0 is accepted after
    // seq 500) and the simulation starts afresh (the same commands give the same telemetry, bit for bit).
    void aNewSessionRestartsTheSeqCheckAndTheSimulation()
    {
        Host host(m_link);
        QVERIFY(host.ok());
        QVERIFY(host.startSession());
        std::vector<Telemetry> first;
        for (std::uint16_t k = 0; k < 20; ++k) {
            const auto t = host.command(static_cast<std::uint16_t>(500 + k), 0.3f);
            QVERIFY(t);
            first.push_back(*t);
        }
        QVERIFY(host.startSession(520));   // HELLO while RUNNING: IDLE, then HELLO
        for (std::uint16_t k = 0; k < 20; ++k) {
            const auto t = host.command(k, 0.3f);
            QVERIFY2(t, qPrintable(QStringLiteral("COMMAND seq %1 after the new session got no TELEMETRY").arg(k)));
            QCOMPARE(t->tick, std::uint32_t(k));
            for (std::size_t i = 0; i < t->count; ++i)
                QCOMPARE(t->values[i], first[k].values[i]);
        }
        QVERIFY(log("new host session: simulation reset").contains("new host session: simulation reset"));
    }

    // §5.2: a COMMAND with the wrong count, the wrong length or a non-finite value is never applied and
    // answered with FAULT BAD_COMMAND (no TELEMETRY); the rig is IDLE (the next COMMAND is tick 0).
    void aMalformedCommandIsAnsweredWithBadCommand()
    {
        const std::vector<std::vector<std::uint8_t>> bad = {
            commandPayload({0.1f, 0.2f}),                               // count 2, the rig has 1
            {1, 0x00, 0x00},                                            // too short for count 1
            commandPayload({std::numeric_limits<float>::quiet_NaN()}),  // not finite
            commandPayload({std::numeric_limits<float>::infinity()}),
        };
        Host host(m_link);
        QVERIFY(host.ok());
        QVERIFY(host.startSession());
        std::uint16_t seq = 1;
        for (const auto& payload : bad) {
            QVERIFY(host.command(seq++, 0.0f));                          // RUNNING
            host.send(MessageType::Command, seq++, payload);
            const std::vector<Received> got = host.read(300, MessageType::Fault);
            bool fault = false;
            for (const Received& r : got) {
                QVERIFY2(r.type != MessageType::Telemetry, "a malformed COMMAND was applied");
                Fault f;
                if (r.type == MessageType::Fault && decodeFault(r.payload, f))
                    fault = f.code == FaultCode::BadCommand;
            }
            QVERIFY(fault);
            const auto t = host.command(seq++, 0.0f);
            QVERIFY(t);
            QCOMPARE(t->tick, 0u);
        }
        host.send(MessageType::Stop, seq++);
        QVERIFY(host.waitFor(MessageType::Stop, 500));
    }

    // §3, §4, §5: malformed frames - a STOP or a HELLO request with the wrong payload, a HEARTBEAT of the
    // wrong length, types in the wrong direction, an unknown type - are counted and never acted on.
    void malformedFramesAreCountedAndNeverActedOn()
    {
        Host host(m_link);
        QVERIFY(host.ok());
        QVERIFY(host.startSession());
        QVERIFY(host.command(1, 0.0f));
        host.send(MessageType::Stop, 2);
        QVERIFY(host.waitFor(MessageType::Stop, 500));
        const auto before = host.nextHeartbeatCount();
        QVERIFY(before);
        host.send(MessageType::Stop, 3, {0x01});                    // STOP with a payload
        host.send(MessageType::Hello, 4, {kProtocolVersion, 0x00}); // HELLO request of 2 bytes
        host.send(MessageType::Heartbeat, 5, {0, 0, 0});            // HEARTBEAT of 3 bytes
        host.send(MessageType::Telemetry, 6, {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0});   // host -> rig: wrong way
        host.send(MessageType::Fault, 7, {1, 0});                   // wrong way
        host.send(0x80, 8, {});                                     // unknown (vendor) type
        const std::vector<Received> answers = host.read(300);
        for (const Received& r : answers)
            QVERIFY2(r.type == MessageType::Heartbeat, qPrintable(QStringLiteral("a malformed frame got type %1 as answer").arg(int(r.type))));
        const auto after = host.nextHeartbeatCount();
        QVERIFY(after);
        QCOMPARE(*after - *before, 6u);
        // A STOP with a wrong CRC is a bad frame (§2): not acknowledged, counted.
        std::vector<std::uint8_t> decoded{static_cast<std::uint8_t>(MessageType::Stop), 9, 0};
        const std::uint16_t crc = crc16(decoded) ^ 0x0101;
        decoded.push_back(static_cast<std::uint8_t>(crc & 0xFF));
        decoded.push_back(static_cast<std::uint8_t>(crc >> 8));
        std::array<std::uint8_t, 16> wire{};
        const std::size_t n = cobsEncode(decoded, wire);
        wire[n] = 0x00;
        host.sendRaw({wire.data(), n + 1});
        for (const Received& r : host.read(300))
            QVERIFY2(r.type == MessageType::Heartbeat, "a frame with a wrong CRC was answered");
        const auto last = host.nextHeartbeatCount();
        QVERIFY(last);
        QCOMPARE(*last - *after, 1u);
    }

    // §6.3: while RUNNING only COMMANDs feed the rig's watchdog: heartbeats alone trip it.
    void heartbeatsAloneTripTheWatchdog()
    {
        Host host(m_link);
        QVERIFY(host.ok());
        QVERIFY(host.startSession());
        QVERIFY(host.command(1, 0.0f));
        QElapsedTimer clock;
        clock.start();
        std::optional<Fault> fault;
        std::uint16_t seq = 2;
        while (!fault && clock.elapsed() < 2000) {
            host.send(MessageType::Heartbeat, seq++, {0, 0, 0, 0});
            for (const Received& r : host.read(50)) {
                Fault f;
                if (r.type == MessageType::Fault && decodeFault(r.payload, f))
                    fault = f;
            }
        }
        QVERIFY2(fault, "heartbeats kept the rig RUNNING without COMMANDs");
        QCOMPARE(int(fault->code), int(FaultCode::HostSilent));
        // timeout 0.3 s; rigd's loop wakes for the watchdog, the host reads every 50 ms: generous bounds for a loaded machine.
        QVERIFY2(clock.elapsed() >= 250 && clock.elapsed() <= 1000, qPrintable(QString::number(clock.elapsed())));
        QVERIFY(log("fault HOST_SILENT").contains("fault HOST_SILENT"));
    }

    // rigd never deletes a file that is not its own link; it replaces a stale link to a pseudo-terminal.
    void linkLeavesAnExistingFileAlone()
    {
        const QString path = m_dir.filePath(QStringLiteral("precious.txt"));
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("keep me");
        }
        QProcess other;
        other.start(QStringLiteral(POSICAST_RIGD_PATH), {QStringLiteral("--rig"), QStringLiteral("arm"), QStringLiteral("--link"), path});
        QVERIFY(other.waitForFinished(5000));
        QCOMPARE(other.exitCode(), 2);
        QVERIFY(QString::fromUtf8(other.readAllStandardError()).contains(path));
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), QByteArray("keep me"));

        const QString stale = m_dir.filePath(QStringLiteral("stale"));
        QVERIFY(QFile::link(QStringLiteral("/dev/pts/999999"), stale));
        QProcess replacing;
        QVERIFY(startRigd(replacing, {QStringLiteral("--rig"), QStringLiteral("arm"), QStringLiteral("--link"), stale}));
        QVERIFY(QFileInfo(stale).symLinkTarget() != QStringLiteral("/dev/pts/999999"));
        stopRigd(replacing);
        QVERIFY(!QFileInfo(stale).isSymLink());   // rigd removes its own link when it ends
    }
};

QTEST_GUILESS_MAIN(TestRigdConformance)
#include "tst_rigd_conformance.moc"
