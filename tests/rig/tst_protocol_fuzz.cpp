// Fuzzing the decoder of docs/protocol.md with a seeded random stream, bounded in time: random bytes in
// random chunks, and streams of valid frames with random damage. Whatever comes in, the decoder must not
// crash or hang, must account for every delimited run of bytes exactly once, and must decode every frame
// that was left intact. Set POSICAST_FUZZ_SEED to replay a run, POSICAST_FUZZ_SECONDS to run longer.
#include "core/rig/protocol/decoder.hpp"
#include "core/rig/protocol/messages.hpp"
#include "tests/common/delimited_runs.hpp"

#include <QElapsedTimer>
#include <QTest>

#include <random>
#include <vector>

using namespace posicast::rig::protocol;
using Bytes = std::vector<std::uint8_t>;
using posicast::test::delimitedRuns;

namespace {

std::uint64_t seedFromEnvironment()
{
    bool ok = false;
    const std::uint64_t s = qEnvironmentVariable("POSICAST_FUZZ_SEED").toULongLong(&ok);
    return ok ? s : 20261214;
}

double secondsFromEnvironment()
{
    bool ok = false;
    const double s = qEnvironmentVariable("POSICAST_FUZZ_SECONDS").toDouble(&ok);
    return ok && s > 0 ? s : 1.5;
}

struct Decoded {
    std::uint8_t type;
    std::uint16_t seq;
    Bytes payload;
    bool operator==(const Decoded&) const = default;
};

// Feeds stream in random chunks; returns the frames handed out.
std::vector<Decoded> feedInChunks(Decoder& d, const Bytes& stream, std::mt19937_64& rng)
{
    std::vector<Decoded> frames;
    std::uniform_int_distribution<std::size_t> chunk(1, 300);
    for (std::size_t i = 0; i < stream.size();) {
        const std::size_t n = std::min(chunk(rng), stream.size() - i);
        d.feed(std::span<const std::uint8_t>(stream.data() + i, n), [&](const FrameView& f) {
            // A frame handed out is whole: its payload lies inside the decoder's buffer.
            QVERIFY(f.payload.size() <= kMaxPayloadBytes);
            frames.push_back({f.type, f.seq, Bytes(f.payload.begin(), f.payload.end())});
        });
        i += n;
    }
    return frames;
}

Bytes validFrame(Encoder& enc, std::mt19937_64& rng)
{
    std::uniform_int_distribution<int> kind(0, 3);
    std::uniform_real_distribution<float> value(-1e3f, 1e3f);
    std::span<const std::uint8_t> w;
    switch (kind(rng)) {
    case 0: {
        Telemetry t;
        t.tick = static_cast<std::uint32_t>(rng());
        t.count = static_cast<std::uint8_t>(1 + rng() % kMaxTelemetryChannels);
        for (std::size_t i = 0; i < t.count; ++i)
            t.values[i] = value(rng);
        w = enc.telemetry(t);
        break;
    }
    case 1: {
        Command c;
        c.count = 1;
        c.values[0] = value(rng);
        w = enc.command(c);
        break;
    }
    case 2:
        w = enc.heartbeat(static_cast<std::uint32_t>(rng()));
        break;
    default:
        w = enc.fault(FaultCode::Sensor, "encoder cable");
        break;
    }
    return Bytes(w.begin(), w.end());
}

// Damage inside a frame's own bytes (never its closing delimiter), so its neighbours stay intact.
void damage(Bytes& frame, std::mt19937_64& rng)
{
    const int times = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < times; ++k) {
        const std::size_t at = rng() % (frame.size() - 1);   // the last byte, the delimiter, stays
        switch (rng() % 5) {
        case 0: frame[at] ^= static_cast<std::uint8_t>(1u << (rng() % 8)); break;              // bit flip
        case 1: frame[at] = static_cast<std::uint8_t>(rng()); break;                          // byte replaced
        case 2: frame.insert(frame.begin() + static_cast<std::ptrdiff_t>(at), static_cast<std::uint8_t>(rng())); break;
        case 3: if (frame.size() > 2) frame.erase(frame.begin() + static_cast<std::ptrdiff_t>(at)); break;
        default: frame[at] = 0x00; break;                                                       // a spurious delimiter
        }
    }
}

} // namespace

class TestProtocolFuzz : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { qInfo("fuzz seed %llu, %.1f s per case", static_cast<unsigned long long>(seedFromEnvironment()), secondsFromEnvironment()); }

    // Random bytes: every delimited run is counted once; a valid frame after the garbage still decodes.
    void randomStreams()
    {
        std::mt19937_64 rng(seedFromEnvironment());
        QElapsedTimer clock;
        clock.start();
        std::uint64_t iterations = 0, bytes = 0;
        while (clock.elapsed() < secondsFromEnvironment() * 1000 || iterations < 100) {
            Decoder d;
            Bytes stream(rng() % 4096);
            // Bias: mostly zeros sometimes, mostly non-zero other times, to reach long and short runs.
            const unsigned zeroOneIn = 1 + static_cast<unsigned>(rng() % 600);
            for (auto& b : stream)
                b = rng() % zeroOneIn == 0 ? 0 : static_cast<std::uint8_t>(1 + rng() % 255);
            feedInChunks(d, stream, rng);
            const std::uint64_t runs = delimitedRuns(stream);
            QCOMPARE(d.counts().frames + d.counts().bad(), runs);
            QCOMPARE(d.counts().bytes, std::uint64_t(stream.size()));
            // Garbage may end mid-frame: one 0x00 closes it, then a real frame must come through.
            Encoder enc;
            enc.heartbeat(0);
            const auto w = enc.heartbeat(4242);
            Bytes tail = {0x00};
            tail.insert(tail.end(), w.begin(), w.end());
            const std::uint64_t before = d.counts().frames;
            std::uint32_t badFrames = 0;
            d.feed(tail, [&](const FrameView& f) {
                if (f.seq == 1 && f.type == std::uint8_t(MessageType::Heartbeat))
                    QVERIFY(decodeHeartbeat(f.payload, badFrames));
            });
            QCOMPARE(d.counts().frames, before + 1);
            QCOMPARE(badFrames, 4242u);
            ++iterations;
            bytes += stream.size();
        }
        qInfo("random streams: %llu streams, %llu bytes", static_cast<unsigned long long>(iterations),
              static_cast<unsigned long long>(bytes));
    }

    // Valid frames, a third of them damaged: every undamaged frame decodes, in order; the counts add up.
    void mutatedFrames()
    {
        std::mt19937_64 rng(seedFromEnvironment() + 1);
        QElapsedTimer clock;
        clock.start();
        std::uint64_t iterations = 0, intactTotal = 0, damagedTotal = 0, luckyTotal = 0;
        while (clock.elapsed() < secondsFromEnvironment() * 1000 || iterations < 100) {
            Encoder enc;
            Decoder d;
            Bytes stream;
            std::vector<Decoded> sent;       // every frame as sent, indexed by seq
            std::vector<Decoded> intact;     // what the undamaged frames must decode to, in order
            std::size_t damagedCount = 0;
            const int frames = 1 + static_cast<int>(rng() % 200);
            for (int i = 0; i < frames; ++i) {
                Bytes f = validFrame(enc, rng);
                Decoder one;                  // the frame as sent, decoded on its own
                one.feed(f, [&](const FrameView& v) {
                    sent.push_back({v.type, v.seq, Bytes(v.payload.begin(), v.payload.end())});
                });
                if (rng() % 3 == 0) {
                    damage(f, rng);
                    ++damagedCount;
                } else {
                    intact.push_back(sent.back());
                }
                stream.insert(stream.end(), f.begin(), f.end());
            }
            const auto got = feedInChunks(d, stream, rng);
            QCOMPARE(d.counts().frames + d.counts().bad(), delimitedRuns(stream));
            // Undamaged frames all decode, in order, unchanged. Anything else decoded is a damaged frame:
            // either the damage undid itself (a byte replaced by its own value) or the CRC missed it
            // (probability about 2^-16 per damaged frame).
            std::size_t next = 0;
            for (const Decoded& g : got) {
                if (next < intact.size() && g == intact[next])
                    ++next;
                else if (!(g.seq < sent.size() && g == sent[g.seq]))
                    ++luckyTotal;
            }
            QCOMPARE(next, intact.size());
            ++iterations;
            intactTotal += intact.size();
            damagedTotal += damagedCount;
        }
        qInfo("mutated frames: %llu streams, %llu intact frames all decoded, %llu damaged (%llu altered ones passed the CRC)",
              static_cast<unsigned long long>(iterations), static_cast<unsigned long long>(intactTotal),
              static_cast<unsigned long long>(damagedTotal), static_cast<unsigned long long>(luckyTotal));
        // The CRC misses about 1 in 65536 altered frames: allow 4 in 65536, with margin for small samples.
        QVERIFY(luckyTotal <= 10 + damagedTotal / 16384);
    }
};

QTEST_APPLESS_MAIN(TestProtocolFuzz)
#include "tst_protocol_fuzz.moc"
