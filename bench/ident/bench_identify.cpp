// Identifying a 60 s, 1 kHz record (three modes, 20 dB output noise): Welch spectra + modal fit (orders 1-6,
// the Welch-taper refinement, pruning) + ranking of every registry shaper, against the Welch spectra alone
// (the FFT work any spectral tool does) as baseline. Same process, same record; read the ratio.
#include "core/ident/identification.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <vector>

namespace {
using namespace posicast::ident;

constexpr double kRate = 1000.0;

struct Record {
    std::vector<double> u, y;
};

// White input through three modes (discrete sections with poles e^{pT}), plus output noise at 20 dB SNR.
const Record& record()
{
    static const Record r = [] {
        Record rec;
        std::mt19937_64 rng(7);
        std::normal_distribution<double> g(0.0, 1.0);
        const std::size_t n = 60000;
        rec.u.resize(n);
        for (double& v : rec.u)
            v = g(rng);
        rec.y.assign(n, 0.0);
        for (const auto& [hz, zeta] : std::vector<std::pair<double, double>>{{2.0, 0.08}, {17.0, 0.13}, {38.0, 0.05}}) {
            const double wn = 2.0 * std::numbers::pi * hz;
            const std::complex<double> z = std::exp(std::complex<double>(-zeta * wn, wn * std::sqrt(1 - zeta * zeta)) / kRate);
            const double a1 = -2.0 * z.real(), a2 = std::norm(z), b = (1.0 + a1 + a2) / 2.0;
            double y1 = 0, y2 = 0, u1 = 0, u2 = 0;
            for (std::size_t k = 0; k < n; ++k) {
                const double v = b * (u1 + u2) - a1 * y1 - a2 * y2;
                y2 = y1, y1 = v, u2 = u1, u1 = rec.u[k];
                rec.y[k] += v;
            }
        }
        double power = 0.0;
        for (double v : rec.y)
            power += v * v;
        const double sigma = 0.1 * std::sqrt(power / double(n));
        for (double& v : rec.y)
            v += sigma * g(rng);
        return rec;
    }();
    return r;
}

void identifyWelchFitRanking(benchmark::State& state)
{
    IdentificationOptions options;
    options.fit.fromHz = 0.5;
    options.fit.toHz = 50.0;
    std::size_t modes = 0;
    for (auto _ : state) {
        const Identification id = identify(record().u, record().y, kRate, options);
        modes = id.fit.modes.size();
        benchmark::DoNotOptimize(id.ranking.data());
    }
    state.counters["modes"] = double(modes);
}
BENCHMARK(identifyWelchFitRanking)->Unit(benchmark::kMillisecond);

void welchSpectraBaseline(benchmark::State& state)
{
    for (auto _ : state) {
        const Spectra s = welch(record().u, record().y, kRate);
        benchmark::DoNotOptimize(s.crossPsd.data());
    }
}
BENCHMARK(welchSpectraBaseline)->Unit(benchmark::kMillisecond);
} // namespace

BENCHMARK_MAIN();
