// Publishing to the lab library against recording locally.
//
// BM_RecordLocally (the baseline): a one-hour 1 kHz session (3.6 M frames of 13 channels) pushed through the
// SpscQueue into the recorder thread and committed to SQLite in batches, as a recording writes it;
// frames/s. BM_PublishToLabServer: that session published (one transaction, binary COPY through a
// temporary table) to a PostgreSQL cluster started by this program in a temporary folder (Unix socket,
// fsync on, as a real server); frames/s. The ratio of the two says how long publishing an hour takes per
// hour of recording. POSICAST_BENCH_LAB_SECONDS shortens the session (e.g. 600 for a quick look).
#include "core/storage/lab_library.hpp"
#include "core/storage/lab_publisher.hpp"
#include "bench/storage/synthetic_session.hpp"
#include "core/storage/recorder.hpp"
#include "tests/common/postgres_cluster.hpp"

#include <benchmark/benchmark.h>

#include <QCoreApplication>
#include <QTemporaryDir>
#include <QUuid>

#include <cmath>
#include <cstdio>
#include <thread>

using namespace posicast;
using namespace posicast::storage;

namespace {
struct Fixture {
    QTemporaryDir dir;
    test::PostgresCluster cluster;
    std::string library;
    std::int64_t session = 0;
    std::uint64_t frames = 0;
    std::string server;
};
Fixture* fixture = nullptr;

std::int64_t recordSession(const std::string& path, std::uint64_t frames)
{
    SessionInfo info;
    info.rig = "bench";
    info.experimentJson = R"({"shaper":"ZVD"})";
    return bench::recordSyntheticSession(path, info, frames);
}

void BM_RecordLocally(benchmark::State& state)
{
    int run = 0;
    for (auto _ : state) {
        const std::string path = fixture->dir.filePath(QStringLiteral("record-%1.posicast").arg(run++)).toStdString();
        const std::int64_t id = recordSession(path, fixture->frames);
        benchmark::DoNotOptimize(id);
        if (fixture->session == 0) {
            fixture->library = path;
            fixture->session = id;
        }
    }
    state.counters["frames/s"] = benchmark::Counter(static_cast<double>(fixture->frames) * static_cast<double>(state.iterations()),
                                                    benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RecordLocally)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

void BM_PublishToLabServer(benchmark::State& state)
{
    LabLibrary lab(fixture->server);
    const SessionReader reader(fixture->library, fixture->session);
    for (auto _ : state) {
        // A new uid each time: the server stores the session anew instead of finding it there.
        const std::string uid = QUuid::createUuid().toString(QUuid::WithoutBraces).toStdString();
        const PublishOutcome outcome = lab.publish(reader, uid, {"bench"});
        if (outcome.alreadyThere)
            state.SkipWithError("the session was already on the server");
    }
    state.counters["frames/s"] = benchmark::Counter(static_cast<double>(reader.summary().frameCount)
                                                        * static_cast<double>(state.iterations()),
                                                    benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PublishToLabServer)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    if (!test::PostgresCluster::available()) {
        std::fprintf(stderr, "%s\n", qPrintable(test::PostgresCluster::missingMessage()));
        return 1;
    }
    Fixture f;
    fixture = &f;
    const double seconds = qEnvironmentVariableIsSet("POSICAST_BENCH_LAB_SECONDS")
                               ? qEnvironmentVariable("POSICAST_BENCH_LAB_SECONDS").toDouble() : 3600.0;
    f.frames = static_cast<std::uint64_t>(std::max(1.0, seconds) * 1000.0);
    QString error;
    if (!f.cluster.start(&error, /*durable=*/true)) {
        std::fprintf(stderr, "%s\n", qPrintable(error));
        return 1;
    }
    LabLibrary(f.cluster.url(QStringLiteral("admin"))).initialise();
    if (!f.cluster.addBench(QStringLiteral("bench"), &error)) {
        std::fprintf(stderr, "%s\n", qPrintable(error));
        return 1;
    }
    f.server = f.cluster.url(QStringLiteral("bench"));

    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
