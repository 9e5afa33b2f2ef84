// Recording throughput and replay overview cost.
//
// BM_RecorderBatched: frames of all 13 pipeline channels pushed through the SpscQueue into the recorder
// thread, committed in batches; reports frames/s. Baseline BM_OneTransactionPerFrame: the same rows
// (one chunk of one sample per signal) with a transaction per frame.
// BM_OpenAndOverviewOneHour: a 1-hour 1 kHz session (3.6 M frames, chunks of 200 samples as a real-time
// recording at 200 ms batches writes them): open a SessionReader and compute the 1920-pixel overview of
// every signal. Baseline BM_OverviewFromAllSamples: the same overview of one signal from decoding every sample.
#include "bench/storage/synthetic_session.hpp"
#include "core/storage/recorder.hpp"
#include "core/storage/sample_codec.hpp"
#include "core/storage/session_reader.hpp"

#include <benchmark/benchmark.h>

#include <QDir>
#include <QTemporaryDir>

#include <cmath>
#include <thread>

using namespace posicast;
using namespace posicast::storage;

namespace {
SessionInfo info()
{
    SessionInfo i;
    i.rig = "bench";
    return i;
}

void record(const std::string& path, std::uint64_t frames, RecorderOptions options)
{
    bench::recordSyntheticSession(path, info(), frames, options);
}

void BM_RecorderBatched(benchmark::State& state)
{
    const auto frames = static_cast<std::uint64_t>(state.range(0));
    for (auto _ : state) {
        QTemporaryDir dir;
        record(dir.filePath("bench.posicast").toStdString(), frames, {});
    }
    state.counters["frames/s"] = benchmark::Counter(static_cast<double>(frames * state.iterations()),
                                                    benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RecorderBatched)->Arg(200000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_OneTransactionPerFrame(benchmark::State& state)
{
    const auto frames = static_cast<std::uint64_t>(state.range(0));
    for (auto _ : state) {
        QTemporaryDir dir;
        engine::SpscQueue<engine::Frame> unused(1);
        std::vector<std::int64_t> signalIds;
        const std::string path = dir.filePath("bench.posicast").toStdString();
        std::int64_t session = 0;
        {
            Recorder r(path, info(), bench::syntheticLayout(), unused); // only to create the session and its signals
            session = r.sessionId();
        }
        Database db(path);
        Statement ids(db, "SELECT id FROM signal WHERE session = ?1 ORDER BY position");
        ids.bind(1, session);
        while (ids.step())
            signalIds.push_back(ids.integer(0));
        Statement chunk(db, "INSERT INTO chunk(signal, t0, n, min, max) VALUES (?1, ?2, 1, ?3, ?3)");
        Statement samples(db, "INSERT INTO chunk_samples(signal, t0, samples) VALUES (?1, ?2, ?3)");
        std::string blob;
        for (std::uint64_t t = 0; t < frames; ++t) {
            const engine::Frame f = bench::syntheticFrame(t);
            Transaction tx(db);
            for (std::size_t s = 0; s < signalIds.size(); ++s) {
                const double v = s < 13 ? f.values[s] : 0.0;
                encodeSamples(&v, 1, blob);
                const auto tick = static_cast<std::int64_t>(t);
                chunk.bind(1, signalIds[s]).bind(2, tick).bind(3, v).run();
                samples.bind(1, signalIds[s]).bind(2, tick).bindBlob(3, blob.data(), blob.size()).run();
            }
            tx.commit();
        }
    }
    state.counters["frames/s"] = benchmark::Counter(static_cast<double>(frames * state.iterations()),
                                                    benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OneTransactionPerFrame)->Arg(5000)->Unit(benchmark::kMillisecond)->UseRealTime();

// The one-hour session, written once per process.
struct OneHour {
    QTemporaryDir dir;
    std::string path;
    OneHour() : path(dir.filePath("hour.posicast").toStdString())
    {
        RecorderOptions options;
        options.chunkSamples = 200;
        record(path, 3600ull * 1000ull, options);
    }
};
const OneHour& oneHour()
{
    static const OneHour hour;
    return hour;
}

void BM_OpenAndOverviewOneHour(benchmark::State& state)
{
    const std::string& path = oneHour().path;
    for (auto _ : state) {
        SessionReader reader(path, 1);
        for (std::size_t s = 0; s < reader.signalList().size(); ++s)
            benchmark::DoNotOptimize(reader.overview(static_cast<int>(s), reader.firstTick(), reader.endTick(), 1920));
    }
    state.counters["signals"] = 14;
}
BENCHMARK(BM_OpenAndOverviewOneHour)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_OverviewOneSignalOneHour(benchmark::State& state)
{
    const SessionReader reader(oneHour().path, 1);
    for (auto _ : state)
        benchmark::DoNotOptimize(reader.overview(4, reader.firstTick(), reader.endTick(), 1920));
}
BENCHMARK(BM_OverviewOneSignalOneHour)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_OverviewFromAllSamples(benchmark::State& state)
{
    const SessionReader reader(oneHour().path, 1);
    for (auto _ : state) {
        const Series all = reader.samples(4, reader.firstTick(), reader.endTick());
        std::vector<double> lo(1920, INFINITY), hi(1920, -INFINITY);
        const double perPixel = static_cast<double>(reader.endTick() - reader.firstTick()) / 1920.0;
        for (std::size_t i = 0; i < all.values.size(); ++i) {
            const auto px = std::min<std::size_t>(1919, static_cast<std::size_t>(static_cast<double>(all.ticks[i]) / perPixel));
            lo[px] = std::min(lo[px], all.values[i]);
            hi[px] = std::max(hi[px], all.values[i]);
        }
        benchmark::DoNotOptimize(lo.data());
    }
}
BENCHMARK(BM_OverviewFromAllSamples)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
