// The serial codec of docs/protocol.md against numbers from outside the code: the CRC catalogue's check
// value, the COBS examples of Cheshire & Baker / Wikipedia, and frames built by an independent Python
// implementation (data/make_protocol_vectors.py -> data/protocol_vectors.txt).
#include "core/rig/protocol/cobs.hpp"
#include "core/rig/protocol/crc16.hpp"
#include "core/rig/protocol/decoder.hpp"
#include "core/rig/protocol/latest.hpp"
#include "core/rig/protocol/messages.hpp"
#include "core/rig/protocol/telemetry_sequence.hpp"

#include <QFile>
#include <QTest>

#include <atomic>
#include <thread>
#include <vector>

using namespace posicast::rig::protocol;
using Bytes = std::vector<std::uint8_t>;

namespace {

Bytes hex(const QByteArray& text)
{
    const QByteArray raw = QByteArray::fromHex(text);
    return Bytes(raw.begin(), raw.end());
}

Bytes range(unsigned first, unsigned last) // first .. last inclusive
{
    Bytes b;
    for (unsigned v = first; v <= last; ++v)
        b.push_back(static_cast<std::uint8_t>(v));
    return b;
}

Bytes cat(Bytes a, const Bytes& b)
{
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

Bytes encoded(const Bytes& in)
{
    Bytes out(cobsMaxEncodedSize(in.size()));
    out.resize(cobsEncode(in, out));
    return out;
}

Bytes toBytes(std::span<const std::uint8_t> s) { return Bytes(s.begin(), s.end()); }

struct Vector {
    QByteArray name;
    Bytes decoded;
    Bytes wire;
};

std::vector<Vector> readVectors()
{
    QFile f(QStringLiteral(POSICAST_TEST_DATA_DIR "/protocol_vectors.txt"));
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot read protocol_vectors.txt");
    std::vector<Vector> v;
    for (const QByteArray& line : f.readAll().split('\n')) {
        const QList<QByteArray> parts = line.trimmed().split('|');
        if (parts.size() == 3)
            v.push_back({parts[0], hex(parts[1]), hex(parts[2])});
    }
    return v;
}

Vector vectorNamed(const char* name)
{
    for (const Vector& v : readVectors())
        if (v.name == name)
            return v;
    qFatal("no vector %s", name);
}

// Every frame a decoder hands out, copied.
struct Received {
    std::uint8_t type;
    std::uint16_t seq;
    Bytes payload;
};

std::vector<Received> decodeAll(Decoder& d, const Bytes& stream, std::size_t chunk)
{
    std::vector<Received> got;
    for (std::size_t i = 0; i < stream.size(); i += chunk) {
        const std::size_t n = std::min(chunk, stream.size() - i);
        d.feed(std::span<const std::uint8_t>(stream.data() + i, n),
               [&](const FrameView& f) { got.push_back({f.type, f.seq, toBytes(f.payload)}); });
    }
    return got;
}

} // namespace

class TestProtocol : public QObject {
    Q_OBJECT
private slots:
    void crcCheckValueFromTheCatalogue()
    {
        const char* check = "123456789";
        const auto* p = reinterpret_cast<const std::uint8_t*>(check);
        QCOMPARE(crc16(std::span<const std::uint8_t>(p, 9)), std::uint16_t{0x29B1}); // CRC-16/CCITT-FALSE
        QCOMPARE(crc16({}), std::uint16_t{0xFFFF});                                  // init, no final XOR
        // Bytewise update gives the same as the whole-buffer call.
        std::uint16_t crc = kCrc16Init;
        for (int i = 0; i < 9; ++i)
            crc = crc16Update(crc, p[i]);
        QCOMPARE(crc, std::uint16_t{0x29B1});
    }

    void cobsExamples_data()
    {
        QTest::addColumn<QByteArray>("data");
        QTest::addColumn<QByteArray>("encoding");
        auto row = [](const char* name, const Bytes& d, const Bytes& e) {
            QTest::newRow(name) << QByteArray(reinterpret_cast<const char*>(d.data()), qsizetype(d.size()))
                                << QByteArray(reinterpret_cast<const char*>(e.data()), qsizetype(e.size()));
        };
        // The examples of the COBS article on Wikipedia (Cheshire & Baker's scheme), without the delimiter.
        row("empty", {}, {0x01});
        row("00", {0x00}, {0x01, 0x01});
        row("00 00", {0x00, 0x00}, {0x01, 0x01, 0x01});
        row("00 11 00", {0x00, 0x11, 0x00}, {0x01, 0x02, 0x11, 0x01});
        row("11 22 00 33", {0x11, 0x22, 0x00, 0x33}, {0x03, 0x11, 0x22, 0x02, 0x33});
        row("11 22 33 44", {0x11, 0x22, 0x33, 0x44}, {0x05, 0x11, 0x22, 0x33, 0x44});
        row("11 00 00 00", {0x11, 0x00, 0x00, 0x00}, {0x02, 0x11, 0x01, 0x01, 0x01});
        row("01..FE", range(0x01, 0xFE), cat({0xFF}, range(0x01, 0xFE)));
        row("00..FE", range(0x00, 0xFE), cat({0x01, 0xFF}, range(0x01, 0xFE)));
        row("01..FF", range(0x01, 0xFF), cat(cat({0xFF}, range(0x01, 0xFE)), {0x02, 0xFF}));
        row("02..FF 00", cat(range(0x02, 0xFF), {0x00}), cat(cat({0xFF}, range(0x02, 0xFF)), {0x01, 0x01}));
        row("03..FF 00 01", cat(range(0x03, 0xFF), {0x00, 0x01}), cat(cat({0xFE}, range(0x03, 0xFF)), {0x02, 0x01}));
    }
    void cobsExamples()
    {
        QFETCH(QByteArray, data);
        QFETCH(QByteArray, encoding);
        const Bytes d(data.begin(), data.end());
        const Bytes e(encoding.begin(), encoding.end());
        QCOMPARE(encoded(d), e);
        QVERIFY(e.size() <= cobsMaxEncodedSize(d.size()));
        Bytes back(d.size() + 8);
        const auto n = cobsDecode(e, back);
        QVERIFY(n.has_value());
        back.resize(*n);
        QCOMPARE(back, d);
    }

    // After a final run of 254 non-zero bytes the encoder sends no further piece (docs/protocol.md §2); a
    // sender that appends the empty piece 01 there means the same data, and the decoder reads it so.
    void cobsTrailingPieceAfterA254RunMeansNothing()
    {
        const Bytes data = range(0x01, 0xFE);
        const Bytes withPiece = cat(cat({0xFF}, data), {0x01});
        Bytes back(data.size() + 8);
        const auto n = cobsDecode(withPiece, back);
        QVERIFY(n.has_value());
        back.resize(*n);
        QCOMPARE(back, data);
    }

    void cobsRejectsBrokenEncodings()
    {
        Bytes out(16);
        QVERIFY(!cobsDecode(Bytes{0x03, 0x11}, out));          // the block promised two data bytes
        QVERIFY(!cobsDecode(Bytes{0x02, 0x00}, out));          // a zero inside an encoding
        Bytes small(2);
        QVERIFY(!cobsDecode(Bytes{0x05, 1, 2, 3, 4}, small));  // does not fit
        QCOMPARE(cobsEncode(Bytes{1, 2, 3}, small), std::size_t{0});
    }

    // Every frame the Python implementation built: the encoder produces it byte for byte.
    void encoderMatchesTheIndependentFrames()
    {
        const auto vectors = readVectors();
        QCOMPARE(vectors.size(), std::size_t{8});
        for (const Vector& v : vectors) {
            // The wire bytes are the COBS of the decoded frame and a delimiter.
            Bytes wire = encoded(v.decoded);
            wire.push_back(0);
            QCOMPARE(wire, v.wire);
            const std::uint16_t seq = static_cast<std::uint16_t>(v.decoded[1] | (v.decoded[2] << 8));
            const std::span<const std::uint8_t> payload(v.decoded.data() + 3, v.decoded.size() - 5);
            Bytes out(kMaxWireBytes);
            out.resize(encodeFrame(v.decoded[0], seq, payload, out));
            QCOMPARE(out, v.wire);
        }
    }

    void docExampleTelemetryByteForByte()
    {
        Encoder enc;
        for (int i = 0; i < 9; ++i)
            enc.heartbeat(0);                 // the rig's frames 0..8
        Telemetry t;
        t.tick = 7;
        t.commandSeq = 42;
        t.count = 1;
        t.values[0] = 0.5f;
        QCOMPARE(toBytes(enc.telemetry(t)), vectorNamed("telemetry_doc_example").wire);
        QCOMPARE(enc.nextSeq(), std::uint16_t{10});
    }

    void messagesDecodeFromTheIndependentFrames()
    {
        Decoder d;
        Bytes stream;
        for (const Vector& v : readVectors())
            stream = cat(stream, v.wire);
        const auto got = decodeAll(d, stream, 1);
        QCOMPARE(got.size(), std::size_t{8});
        QCOMPARE(d.counts().bad(), std::uint64_t{0});

        Telemetry t;
        QVERIFY(decodeTelemetry(got[1].payload, t));
        QCOMPARE(got[1].seq, std::uint16_t{65535});
        QCOMPARE(t.tick, 0xFFFFFFFFu);
        QCOMPARE(t.commandSeq, std::uint16_t{65535});
        QCOMPARE(t.status, std::uint8_t{kStatusSafe | kStatusSaturated});
        QCOMPARE(t.count, std::uint8_t{3});
        QCOMPARE(t.values[0], -1.25f);
        QCOMPARE(t.values[1], 3.0e-3f);
        QCOMPARE(t.values[2], 1.0e6f);

        Command c;
        QVERIFY(decodeCommand(got[2].payload, c));
        QCOMPARE(c.count, std::uint8_t{1});
        QCOMPARE(c.values[0], 0.1f);

        std::uint32_t bad = 0;
        QVERIFY(decodeHeartbeat(got[3].payload, bad));
        QCOMPARE(bad, 12345u);
        QCOMPARE(got[4].type, std::uint8_t(MessageType::Stop));
        QVERIFY(got[4].payload.empty());
        std::uint8_t version = 0;
        QVERIFY(decodeHelloRequest(got[5].payload, version));
        QCOMPARE(version, std::uint8_t{1});
        Fault f;
        QVERIFY(decodeFault(got[6].payload, f));
        QCOMPARE(f.code, FaultCode::HostSilent);
        QCOMPARE(f.text, std::string("host silent"));

        const Hello h = decodeHello(got[7].payload);
        QCOMPARE(h.flags, std::uint8_t{kStepped | kInnerLoop});
        QCOMPARE(h.rateHz(), 500.0);
        QCOMPARE(h.heartbeatMs, std::uint16_t{100});
        QCOMPARE(h.timeoutMs, std::uint16_t{300});
        QCOMPARE(h.name, std::string("flexible arm"));
        QCOMPARE(h.telemetry.size(), std::size_t{2});
        QCOMPARE(h.telemetry[0].name, std::string("theta"));
        QCOMPARE(h.telemetry[1].name, std::string("acc"));
        QCOMPARE(h.telemetry[1].unit, std::string("g"));
        QCOMPARE(h.channelWithRole(kRolePosition), 0);
        QCOMPARE(h.channelWithRole(kRoleOutput), 0);
        QCOMPARE(h.channelWithRole(kRoleAcceleration), 1);
        QCOMPARE(h.commands.size(), std::size_t{1});
        QCOMPARE(h.commands[0].name, std::string("theta_ref"));
        QCOMPARE(h.commands[0].min, -3.5f);
        QCOMPARE(h.commands[0].max, 3.5f);
        // And the encoder writes the same HELLO back.
        Encoder enc;
        QCOMPARE(toBytes(enc.hello(h)), vectorNamed("hello_arm").wire);
    }

    void chunkingDoesNotMatter()
    {
        Bytes stream;
        for (const Vector& v : readVectors())
            stream = cat(stream, v.wire);
        for (std::size_t chunk : {std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{7}, stream.size()}) {
            Decoder d;
            const auto got = decodeAll(d, stream, chunk);
            QCOMPARE(got.size(), std::size_t{8});
            QCOMPARE(d.counts().frames, std::uint64_t{8});
            QCOMPARE(d.counts().bytes, std::uint64_t(stream.size()));
        }
    }

    void badFramesAreCountedAndSkipped()
    {
        const Bytes good = vectorNamed("command_one").wire;
        Bytes corrupt = good;
        corrupt[5] ^= 0x01;                                  // a bit error inside the payload: CRC
        Bytes truncated = {0x05, 0x11, 0x22, 0x00};          // code 5 promises 4 bytes, 2 came: COBS
        Bytes runt = {0x03, 0x01, 0x02, 0x00};               // decodes to 3 bytes: too short
        Bytes huge(2000, 0x42);                              // 2000 non-zero bytes: too long
        huge.push_back(0x00);
        Bytes stream = cat(cat(cat(cat(cat(cat({0x00, 0x00}, corrupt), good), truncated), runt), huge), good);
        Decoder d;
        const auto got = decodeAll(d, stream, 5);
        QCOMPARE(got.size(), std::size_t{2});                // both intact frames, after every kind of damage
        QCOMPARE(d.counts().crcErrors, std::uint64_t{1});
        QCOMPARE(d.counts().cobsErrors, std::uint64_t{1});
        QCOMPARE(d.counts().tooShort, std::uint64_t{1});
        QCOMPARE(d.counts().tooLong, std::uint64_t{1});
        QCOMPARE(d.counts().bad(), std::uint64_t{4});
    }

    void aLostDelimiterCostsTwoFramesAtMost()
    {
        const Bytes a = vectorNamed("heartbeat").wire;
        const Bytes b = vectorNamed("stop").wire;
        Bytes stream = a;
        stream.pop_back();                                   // a's delimiter lost: a and b merge
        stream = cat(cat(stream, b), a);
        Decoder d;
        const auto got = decodeAll(d, stream, 4);
        QCOMPARE(got.size(), std::size_t{1});                // the third frame decodes
        QCOMPARE(got[0].type, std::uint8_t(MessageType::Heartbeat));
        QCOMPARE(d.counts().bad(), std::uint64_t{1});
    }

    void largestFrameFitsAndOneMoreByteDoesNot()
    {
        Bytes payload(kMaxPayloadBytes, 0x5A);
        Bytes wire(kMaxWireBytes);
        wire.resize(encodeFrame(0x80, 1, payload, wire));
        QVERIFY(!wire.empty());
        Decoder d;
        QCOMPARE(decodeAll(d, wire, 64).size(), std::size_t{1});
        Bytes tooBig(kMaxPayloadBytes + 1, 0x5A);
        Bytes out(kMaxWireBytes + 8);
        QCOMPARE(encodeFrame(0x80, 1, tooBig, out), std::size_t{0});
    }

    void malformedPayloadsAreRefused()
    {
        Telemetry t;
        const Bytes goodTelemetry = {7, 0, 0, 0, 42, 0, 0, 1, 0, 0, 0, 0x3F};
        QVERIFY(decodeTelemetry(goodTelemetry, t));
        Bytes wrongCount = goodTelemetry;
        wrongCount[7] = 2;                                   // says two values, carries one
        QVERIFY(!decodeTelemetry(wrongCount, t));
        Bytes zeroCount = {7, 0, 0, 0, 42, 0, 0, 0};
        QVERIFY(!decodeTelemetry(zeroCount, t));
        Bytes nan = goodTelemetry;
        nan[8] = 0x00; nan[9] = 0x00; nan[10] = 0xC0; nan[11] = 0x7F;   // 0x7FC00000, a quiet NaN
        QVERIFY(!decodeTelemetry(nan, t));
        Bytes inf = {1, 0x00, 0x00, 0x80, 0x7F};             // COMMAND of +inf (0x7F800000)
        Command c;
        QVERIFY(!decodeCommand(inf, c));
        QVERIFY(!decodeCommand(Bytes{5, 0, 0, 0, 0}, c));    // five values: more than four
        std::uint32_t hb = 0;
        QVERIFY(!decodeHeartbeat(Bytes{1, 2, 3}, hb));
    }

    void helloValidationNamesTheProblem()
    {
        Hello h;
        h.rateMilliHz = 1000000;
        h.name = "pendulum";
        h.telemetry = {{"x", "m", kRolePosition}, {"p", "m", kRoleOutput}};
        h.commands = {{"force", "N", 0.0f, -10.0f, 10.0f}};
        validateHello(h);
        auto expectMessage = [](const Hello& bad, const char* part) {
            try {
                validateHello(bad);
                QFAIL("no exception");
            } catch (const std::invalid_argument& e) {
                QVERIFY2(std::string(e.what()).find(part) != std::string::npos, e.what());
            }
        };
        Hello b = h;
        b.commands[0].safe = 20.0f;
        expectMessage(b, "min <= safe <= max");
        b = h;
        b.timeoutMs = 200;
        expectMessage(b, "timeout_ms 200");
        b = h;
        b.name = std::string(40, 'x');
        expectMessage(b, "40 bytes");
        b = h;
        b.telemetry.clear();
        expectMessage(b, "0 telemetry channels");
        b = h;
        b.telemetry[1].roles = kRolePosition;
        expectMessage(b, "2 POSITION");
        Bytes version2 = {2, 0};
        try {
            decodeHello(version2);
            QFAIL("no exception");
        } catch (const std::invalid_argument& e) {
            QVERIFY(std::string(e.what()).find("protocol version 2") != std::string::npos);
        }
    }

    void sequenceArithmeticWraps()
    {
        QCOMPARE(seqDistance(65535, 0), 1);
        QCOMPARE(seqDistance(0, 65535), -1);
        QCOMPARE(seqDistance(100, 100 + 32767), 32767);
        QCOMPARE(seqDistance(100, static_cast<std::uint16_t>(100 + 32768)), -32768);
        QCOMPARE(tickDistance(0xFFFFFFFFu, 2u), std::int64_t{3});
        QCOMPARE(tickDistance(5u, 3u), std::int64_t{-2});
        Encoder enc;
        for (int i = 0; i < 65536; ++i)
            enc.stop();
        QCOMPARE(enc.nextSeq(), std::uint16_t{0});           // 65536 frames later: wrapped to 0
    }

    void telemetrySequenceCountsGapsAndDisorder()
    {
        TelemetrySequence s;
        using V = TelemetrySequence::Verdict;
        QCOMPARE(s.accept(0xFFFFFFFEu), V::Fresh);
        QCOMPARE(s.accept(0xFFFFFFFFu), V::Fresh);
        QCOMPARE(s.accept(2u), V::Fresh);                     // wrapped; ticks 0 and 1 are missing
        QCOMPARE(s.missing(), std::uint64_t{2});
        QCOMPARE(s.accept(1u), V::OutOfOrder);                // arrived late, after 2
        QCOMPARE(s.accept(2u), V::Duplicate);
        QCOMPARE(s.accept(3u), V::Fresh);
        QCOMPARE(s.fresh(), std::uint64_t{4});
        QCOMPARE(s.outOfOrder(), std::uint64_t{1});
        QCOMPARE(s.duplicates(), std::uint64_t{1});
        s.restart();
        QCOMPARE(s.accept(0u), V::Fresh);                     // the rig restarted its ticks
        QCOMPARE(s.missing(), std::uint64_t{2});
    }

    void latestKeepsOnlyTheNewest()
    {
        Latest<int> box;
        int v = -1;
        QVERIFY(!box.take(v));                                // nothing published yet
        box.publish(1);
        box.publish(2);
        box.publish(3);
        QVERIFY(box.take(v));
        QCOMPARE(v, 3);                                       // older values are overwritten, not queued
        QVERIFY(!box.take(v));                                // taken once
        box.publish(4);
        QVERIFY(box.take(v));
        QCOMPARE(v, 4);
    }

    // One writer thread, one reader thread: every value the reader takes is whole (never torn between two
    // publishes) and newer than the one before.
    void latestAcrossThreadsIsNeverTorn()
    {
        struct Sample {
            std::uint64_t n;
            std::array<std::uint64_t, 8> copies;              // all equal to n when whole
        };
        Latest<Sample> box;
        constexpr std::uint64_t kCount = 200000;
        std::atomic<bool> done{false};
        std::thread writer([&] {
            for (std::uint64_t n = 1; n <= kCount; ++n) {
                Sample s{n, {}};
                s.copies.fill(n);
                box.publish(s);
            }
            done = true;
        });
        std::uint64_t last = 0, taken = 0;
        bool torn = false, backwards = false;
        Sample s{};
        for (;;) {
            const bool finished = done.load();   // read before take(): a last value published is then seen
            if (!box.take(s)) {
                if (finished)
                    break;
                continue;
            }
            ++taken;
            for (const std::uint64_t c : s.copies)
                torn = torn || c != s.n;
            backwards = backwards || s.n <= last;
            last = s.n;
        }
        writer.join();
        QVERIFY(!torn);
        QVERIFY(!backwards);
        QVERIFY(taken > 0);
        QCOMPARE(last, kCount);                               // the newest value always arrives
    }
};

QTEST_APPLESS_MAIN(TestProtocol)
#include "tst_protocol.moc"
