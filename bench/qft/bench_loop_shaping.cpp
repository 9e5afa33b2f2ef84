// Automatic loop shaping of seed 001's pendulum problem from scratch with the seed's structure (a gain,
// one real zero, two real poles): the time to the first feasible G and to the final one, against the
// baseline of one computation of the design's bounds (12 frequencies, 3 specs, 16 plants) in the same
// process. Prints both ratios (of wall time: the optimiser's clock) after the table.
#include "core/qft/loop_shaping.hpp"
#include "tests/common/qft_pendulum.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>

using namespace posicast::qft;

namespace {

double g_boundsSeconds = 0.0;
double g_firstFeasibleSeconds = 0.0;
double g_finalSeconds = 0.0;

void boundsBaseline(benchmark::State& state)
{
    const Design d = posicast::test::seedPendulum();
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        benchmark::DoNotOptimize(computeBounds(d));
        g_boundsSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
}
BENCHMARK(boundsBaseline)->Unit(benchmark::kMillisecond);

void shapeFromScratch(benchmark::State& state)
{
    const Design d = posicast::test::seedPendulum();
    LoopShapingOptions o;
    o.structure = ControllerStructure::of(d.controller);
    LoopShapingResult r;
    for (auto _ : state) {
        r = shapeLoop(d, o);
        benchmark::DoNotOptimize(r);
    }
    g_firstFeasibleSeconds = r.secondsToFirstFeasible;
    g_finalSeconds = r.seconds;
    state.counters["firstFeasible_s"] = r.secondsToFirstFeasible;
    state.counters["final_s"] = r.seconds;
    state.counters["evaluations"] = r.evaluations;
    state.counters["hfGain"] = r.highFrequencyGain;
    state.counters["seedHfGain"] = highFrequencyGain(d.controller);
}
BENCHMARK(shapeFromScratch)->Unit(benchmark::kSecond)->Iterations(1);

} // namespace

int main(int argc, char** argv)
{
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    if (g_boundsSeconds > 0.0 && g_finalSeconds > 0.0) {
        std::printf("first feasible G / one bounds computation = %.1f\n", g_firstFeasibleSeconds / g_boundsSeconds);
        std::printf("final G / one bounds computation = %.1f\n", g_finalSeconds / g_boundsSeconds);
    }
    benchmark::Shutdown();
    return 0;
}
