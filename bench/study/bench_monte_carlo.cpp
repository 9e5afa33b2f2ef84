// The Monte-Carlo's nonlinear runs: 1000 full runs of the pendulum's 81 s square-wave experiment (seed
// 001 Fig. 10: 250 samples of the rig family, each with the raw reference, ZV, ZVD and the 3-mode ZVD),
// on every core, against the same runs on one thread as the baseline.
//   counters runs_per_s (wall), runs_per_cpu_s (the process's CPU time over all its threads, std::clock);
//   ratio = runs_per_s on all cores / runs_per_s on one thread. On a machine shared with other work the
//   scheduler may give the process a fixed share whatever its thread count: runs_per_cpu_s then shows what
//   the threads cost (about the same per run on one or many) when the wall-clock ratio cannot.
#include "core/study/robustness_study.hpp"

#include <benchmark/benchmark.h>

#include <ctime>
#include <thread>

using namespace posicast;

namespace {

study::StudyOptions thousandRuns(unsigned threads)
{
    study::StudyOptions o;
    o.samples = 250;
    o.seed = 1;
    o.threads = threads;
    o.shapers = {{{control::ShaperMethod::Off}, 1}, {{control::ShaperMethod::Zv}, 1}, {{control::ShaperMethod::Zvd}, 1},
                 {{control::ShaperMethod::Zvd}, 3}};
    o.experiment = engine::loadExperimentConfig(QStringLiteral("pendulum-square-zvd"));
    return o;
}

void nonlinearRuns(benchmark::State& state)
{
    const unsigned threads = static_cast<unsigned>(state.range(0));
    const engine::RigConfig rig = engine::loadRigConfig(QStringLiteral("pendulum"));
    const study::StudyOptions options = thousandRuns(threads);
    std::size_t runs = 0;
    const std::clock_t cpuStart = std::clock();
    for (auto _ : state) {
        const study::StudyResult r = study::runStudy(rig, options);
        benchmark::DoNotOptimize(r.shapers.front().settlingTime.data());
        runs += options.samples * options.shapers.size();
    }
    state.counters["runs_per_s"] = benchmark::Counter(static_cast<double>(runs), benchmark::Counter::kIsRate);
    const double cpuS = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
    state.counters["runs_per_cpu_s"] = static_cast<double>(runs) / cpuS;
    state.counters["threads"] = threads;
}

} // namespace

BENCHMARK(nonlinearRuns)->Arg(1)->Name("oneThread")->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(nonlinearRuns)
    ->Arg(std::max(1u, std::thread::hardware_concurrency()))
    ->Name("allCores")
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

BENCHMARK_MAIN();
