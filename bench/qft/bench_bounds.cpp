// QFT bounds of seed 001's pendulum problem (12 design frequencies, the three specs, 1-degree phase grid,
// 16-plant template) solved exactly from the quadratic inequalities, against a naive baseline that scans
// |L0| and bisects on the spec evaluated directly. Also one L0 redraw (loop, margins, family check) against
// a redraw that recomputes the bounds too. Prints both ratios (of CPU time) after the table.
#include "core/qft/analysis.hpp"
#include "core/qft/frequency_grid.hpp"
#include "bench/cpu_time_reporter.hpp"
#include "tests/common/qft_pendulum.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>

using namespace posicast::qft;

namespace {

Design pendulum() { return posicast::test::seedPendulum(); }

// The spec evaluated directly at L0 = g e^{j phi}: true when every plant (every pair for tracking) meets it.
bool meets(const Specification& s, const FrequencyTemplate& t, double phaseRad, double gDb)
{
    const std::complex<double> g = std::polar(std::pow(10.0, gDb / 20.0), phaseRad) / t.nominal;
    const double w = s.limitAt(t.omegaRadPerSec);
    double tMin = INFINITY, tMax = 0.0;
    for (const auto& p : t.plants) {
        const std::complex<double> l = p * g;
        const double sens = 1.0 / std::abs(1.0 + l);
        switch (s.kind) {
        case SpecKind::OutputDisturbance: if (sens > w) return false; break;
        case SpecKind::InputDisturbance: if (std::abs(p) * sens > w) return false; break;
        case SpecKind::Tracking: {
            const double tm = std::abs(l) * sens;
            tMin = std::min(tMin, tm);
            tMax = std::max(tMax, tm);
            break;
        }
        default: break;
        }
    }
    return s.kind != SpecKind::Tracking || tMax <= w * tMin;
}

// Baseline: per phase, scan -100..140 dB in 1 dB steps and bisect each change of feasibility to 1e-6 dB.
std::size_t bisectionBounds(const Design& d)
{
    std::size_t edges = 0;
    for (const FrequencyTemplate& t : designTemplates(d))
        for (const Specification& s : d.specs)
            for (double phaseDeg : phaseGridDeg(d.phaseStepDeg)) {
                const double phi = phaseDeg * std::numbers::pi / 180.0;
                bool previous = meets(s, t, phi, -100.0);
                for (double g = -99.0; g <= 140.0; g += 1.0) {
                    const bool now = meets(s, t, phi, g);
                    if (now != previous) {
                        double lo = g - 1.0, hi = g;
                        while (hi - lo > 1e-6) {
                            const double mid = 0.5 * (lo + hi);
                            (meets(s, t, phi, mid) == previous ? lo : hi) = mid;
                        }
                        ++edges;
                    }
                    previous = now;
                }
            }
    return edges;
}

void boundsQuadratic(benchmark::State& state)
{
    const Design d = pendulum();
    for (auto _ : state)
        benchmark::DoNotOptimize(computeBounds(d));
}
BENCHMARK(boundsQuadratic)->Unit(benchmark::kMillisecond);

// the same problem sampled as a 10 x 10 parameter grid, interior included: a 100-plant template
void boundsQuadratic100Plants(benchmark::State& state)
{
    const Design d = posicast::test::seedPendulum(10, true);
    for (auto _ : state)
        benchmark::DoNotOptimize(computeBounds(d));
}
BENCHMARK(boundsQuadratic100Plants)->Unit(benchmark::kMillisecond);

void boundsBisectionBaseline(benchmark::State& state)
{
    const Design d = pendulum();
    for (auto _ : state)
        benchmark::DoNotOptimize(bisectionBounds(d));
}
BENCHMARK(boundsBisectionBaseline)->Unit(benchmark::kMillisecond)->Iterations(3);

std::size_t redrawLoop(const Design& d)
{
    const auto loop = nominalLoop(d, logGridPerDecade(0.01, 1000.0, 100));
    const auto margins = boundMargins(d);
    const auto rows = familyCheck(d, d.frequencies);
    const auto dense = denseFamilyCheck(d, 50);
    return loop.size() + margins.size() + rows.size() + dense.size();
}

void redrawL0(benchmark::State& state)
{
    Design d = pendulum();
    for (auto _ : state) {
        d.controller.scaleGain(1.0001);  // what a drag does
        benchmark::DoNotOptimize(redrawLoop(d));
    }
}
BENCHMARK(redrawL0)->Unit(benchmark::kMillisecond);

void redrawWithBoundsBaseline(benchmark::State& state)
{
    Design d = pendulum();
    for (auto _ : state) {
        d.controller.scaleGain(1.0001);
        benchmark::DoNotOptimize(computeBounds(d));
        benchmark::DoNotOptimize(redrawLoop(d));
    }
}
BENCHMARK(redrawWithBoundsBaseline)->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char** argv)
{
    benchmark::Initialize(&argc, argv);
    posicast::bench::CpuTimeReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    reporter.printRatio("boundsQuadratic", "boundsBisectionBaseline");
    reporter.printRatio("boundsQuadratic", "boundsQuadratic100Plants");
    reporter.printRatio("redrawL0", "redrawWithBoundsBaseline");
    benchmark::Shutdown();
    return 0;
}
