// The recorder and the reader together: frames pushed through the queue come back sample for sample,
// with their events, gaps where frames were missing, and a clear stop on a write error.
#include "core/storage/recorder.hpp"
#include "core/storage/session_reader.hpp"
#include "tests/storage/recording_fixture.hpp"

#include <QTemporaryDir>
#include <QTest>

#include <atomic>
#include <cmath>
#include <thread>

using namespace posicast;
using namespace posicast::storage;
namespace fx = posicast::storage::testing;

namespace {
SessionInfo info()
{
    SessionInfo i;
    i.name = "step test";
    i.rig = "flexible-arm";
    i.rigParamsJson = R"({"payload_kg":0.1})";
    i.experimentJson = R"({"shaper":"ZV"})";
    i.appVersion = "0.1.0";
    i.tags = {"arm", "zv"};
    return i;
}

// Pushes ticks [0, count) except [gapFrom, gapTo), from a producer thread, as the worker would.
// With paced, a millisecond's pause every 50 frames spreads the run over many batches.
void produce(engine::SpscQueue<engine::Frame>& queue, std::uint64_t count, std::uint64_t gapFrom, std::uint64_t gapTo,
             bool paced)
{
    for (std::uint64_t t = 0; t < count; ++t) {
        if (paced && t % 50 == 0)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        if (t >= gapFrom && t < gapTo)
            continue;
        while (!queue.push(fx::frame(t)))
            std::this_thread::yield(); // the test wants every frame; the real worker would drop
    }
}
} // namespace

class TestRecorder : public QObject {
    Q_OBJECT
private slots:
    void recordsAndReadsBackSampleForSample()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath("lib.posicast").toStdString();
        engine::SpscQueue<engine::Frame> queue(512);
        RecorderOptions options;
        options.commitInterval = std::chrono::milliseconds(20);
        options.chunkSamples = 700;
        Recorder recorder(path, info(), fx::layout(), queue, options);
        recorder.start();
        std::thread producer(produce, std::ref(queue), 5000, 2000, 2010, true);
        recorder.addEvent({100, event_kind::kShaperToggled, R"({"on":true})"});
        recorder.addEvent({2500, event_kind::kParameterChanged, R"({"name":"wn","value":12.5})"});
        producer.join();
        recorder.addEvent({4999, event_kind::kEstimatesFrozen, R"({"frozen":true})"});
        recorder.stop();
        QVERIFY(!recorder.failed());
        QCOMPARE(recorder.framesCommitted(), 4990u);
        QVERIFY2(recorder.batchesCommitted() >= 3, "the run must span several batches");

        SessionReader reader(path, recorder.sessionId());
        const SessionSummary& s = reader.summary();
        QVERIFY(!s.interrupted());
        QCOMPARE(s.name, std::string("step test"));
        QCOMPARE(s.rig, std::string("flexible-arm"));
        QCOMPARE(s.rigParamsJson, std::string(R"({"payload_kg":0.1})"));
        QCOMPARE(s.tags, (std::vector<std::string>{"arm", "zv"}));
        QCOMPARE(s.sampleRateHz, 1000.0);
        QCOMPARE(s.frameCount, 4990);
        QCOMPARE(*s.firstTick, 0);
        QCOMPARE(*s.lastTick, 4999);
        QCOMPARE(reader.signalList().size(), fx::kChannels + 1);
        QCOMPARE(reader.signalList()[4].name, std::string("acc"));
        QCOMPARE(reader.signalList()[4].unit, std::string("g"));
        QCOMPARE(reader.signalList().back().name, std::string(kFlagsSignal));

        for (std::size_t c = 0; c <= fx::kChannels; ++c) {
            const Series series = reader.samples(static_cast<int>(c), 0, 5000);
            QCOMPARE(series.values.size(), 4990u);
            std::size_t i = 0;
            for (std::uint64_t t = 0; t < 5000; ++t) {
                if (t >= 2000 && t < 2010)
                    continue;
                QCOMPARE(series.ticks[i], static_cast<std::int64_t>(t));
                const double expected = c < fx::kChannels ? fx::value(t, c) : static_cast<double>(fx::flags(t));
                QCOMPARE(series.values[i], expected); // bit for bit: a double goes in, the same comes out
                ++i;
            }
        }
        // A range that starts and ends inside chunks.
        const Series part = reader.samples(3, 1234, 1240);
        QCOMPARE(part.ticks, (std::vector<std::int64_t>{1234, 1235, 1236, 1237, 1238, 1239}));
        QCOMPARE(part.values[0], fx::value(1234, 3));

        const std::vector<Event> events = reader.events();
        QCOMPARE(events.size(), 3u);
        QCOMPARE(events[0].tick, 100);
        QCOMPARE(events[0].kind, std::string(event_kind::kShaperToggled));
        QCOMPARE(events[1].payloadJson, std::string(R"({"name":"wn","value":12.5})"));
        QCOMPARE(events[2].kind, std::string(event_kind::kEstimatesFrozen));
        QCOMPARE(reader.events(2000, 4999).size(), 1u);
    }

    void detailsAreReplacedWhileRecordingAndAtStop()
    {
        // Renamed, annotated and re-tagged while frames go in (written with a batch: readable before the end),
        // then once more just before stop() (written by stop()). Empty tags are left out, duplicates once.
        QTemporaryDir dir;
        const std::string path = dir.filePath("lib.posicast").toStdString();
        engine::SpscQueue<engine::Frame> queue(512);
        RecorderOptions options;
        options.commitInterval = std::chrono::milliseconds(20);
        Recorder recorder(path, info(), fx::layout(), queue, options);
        recorder.start();
        recorder.setDetails({"trial 3", "payload 200 g", {"arm", "", "payload", "payload"}});
        std::thread producer(produce, std::ref(queue), 500, 500, 500, true);
        producer.join();
        QTRY_COMPARE_WITH_TIMEOUT(SessionReader(path, recorder.sessionId(), Database::Mode::ReadOnlyLive).summary().name,
                                  std::string("trial 3"), 5000);
        QVERIFY(!SessionReader(path, recorder.sessionId(), Database::Mode::ReadOnlyLive).summary().endedUtc);
        recorder.setDetails({"trial 3b", "payload 200 g; encoder slipped", {"zv"}});
        recorder.stop();
        const SessionSummary s = SessionReader(path, recorder.sessionId()).summary();
        QCOMPARE(s.name, std::string("trial 3b"));
        QCOMPARE(s.notes, std::string("payload 200 g; encoder slipped"));
        QCOMPARE(s.tags, (std::vector<std::string>{"zv"}));
        QCOMPARE(s.frameCount, 500);
    }

    void overviewIsTheMinMaxOfEachPixel()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath("lib.posicast").toStdString();
        engine::SpscQueue<engine::Frame> queue(20000);
        RecorderOptions options;
        options.chunkSamples = 64;
        std::int64_t id = 0;
        {
            Recorder recorder(path, info(), fx::layout(), queue, options);
            produce(queue, 10000, 7000, 7100, false);
            recorder.stop(); // never started: stop() still writes what is queued
            id = recorder.sessionId();
        }
        SessionReader reader(path, id);
        // Expected from the samples themselves, pixel by pixel, with floor((t - from) / (span / px)).
        for (const auto& [from, to, pixels] : {std::tuple{0, 10000, 37}, std::tuple{0, 10000, 1000},
                                               std::tuple{1500, 2500, 10}, std::tuple{6950, 7150, 200}}) {
            const Envelope e = reader.overview(4, from, to, pixels);
            const Series all = reader.samples(4, from, to);
            const double span = static_cast<double>(to - from) / pixels;
            std::vector<double> lo(static_cast<std::size_t>(pixels), NAN), hi(static_cast<std::size_t>(pixels), NAN);
            for (std::size_t i = 0; i < all.ticks.size(); ++i) {
                const auto px = static_cast<std::size_t>(std::min<double>(pixels - 1, std::floor((all.ticks[i] - from) / span)));
                lo[px] = std::isnan(lo[px]) ? all.values[i] : std::min(lo[px], all.values[i]);
                hi[px] = std::isnan(hi[px]) ? all.values[i] : std::max(hi[px], all.values[i]);
            }
            for (std::size_t px = 0; px < lo.size(); ++px) {
                QCOMPARE(std::isnan(e.min[px]), std::isnan(lo[px]));
                if (!std::isnan(lo[px])) {
                    QCOMPARE(e.min[px], lo[px]);
                    QCOMPARE(e.max[px], hi[px]);
                }
            }
        }
    }

    void writeErrorStopsWithAMessageAndKeepsWhatWasWritten()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath("small.posicast").toStdString();
        engine::SpscQueue<engine::Frame> queue(1024);
        RecorderOptions options;
        options.commitInterval = std::chrono::milliseconds(10);
        options.maxFileBytes = 400 * 1024; // a quota the recording will hit: SQLite reports "disk is full"
        Recorder recorder(path, info(), fx::layout(), queue, options);
        std::atomic<int> calls{0};
        std::string message;
        recorder.setErrorCallback([&](const std::string& m) {
            message = m;
            calls.fetch_add(1);
        });
        recorder.start();
        // The producer runs on regardless: push never blocks, a full queue drops and counts.
        const auto begin = std::chrono::steady_clock::now();
        std::uint64_t tick = 0;
        while (calls.load() == 0 && std::chrono::steady_clock::now() - begin < std::chrono::seconds(20)) {
            const auto before = std::chrono::steady_clock::now();
            queue.push(fx::frame(tick++));
            QVERIFY(std::chrono::steady_clock::now() - before < std::chrono::milliseconds(50));
            if (tick % 64 == 0)
                std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
        // After the error the recorder keeps draining: a producer that waits for room is never held up.
        for (int i = 0; i < 5000; ++i)
            while (!queue.push(fx::frame(tick)))
                std::this_thread::yield();
        ++tick;
        recorder.stop();
        QVERIFY(recorder.framesLost() >= 5000);
        QCOMPARE(calls.load(), 1);
        QVERIFY(recorder.failed());
        QVERIFY2(QString::fromStdString(message).contains(QStringLiteral("full")), message.c_str());
        QVERIFY2(QString::fromStdString(message).contains(QStringLiteral("Recording stopped")), message.c_str());
        QVERIFY(queue.dropped() > 0 || tick > recorder.framesCommitted());

        // What was committed is there, sample for sample, and the file is sound.
        SessionReader reader(path, recorder.sessionId());
        QVERIFY(recorder.framesCommitted() > 0);
        QCOMPARE(static_cast<std::uint64_t>(reader.summary().frameCount), recorder.framesCommitted());
        const Series y = reader.samples(3, 0, reader.endTick());
        QCOMPARE(y.values.size(), recorder.framesCommitted());
        for (std::size_t i = 0; i < y.values.size(); ++i)
            QCOMPARE(y.values[i], fx::value(static_cast<std::uint64_t>(y.ticks[i]), 3));
        Statement check(reader.database(), "PRAGMA integrity_check");
        QVERIFY(check.step());
        QCOMPARE(check.text(0), std::string("ok"));
    }

    void refusesBadOptions()
    {
        QTemporaryDir dir;
        engine::SpscQueue<engine::Frame> queue(8);
        RecorderOptions slow;
        slow.commitInterval = std::chrono::milliseconds(500);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 Recorder(dir.filePath("a").toStdString(), info(), fx::layout(), queue, slow));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 Recorder(dir.filePath("b").toStdString(), info(), fx::layout(0.0), queue));
    }
};

QTEST_GUILESS_MAIN(TestRecorder)
#include "tst_recorder.moc"
