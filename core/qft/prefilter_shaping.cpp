#include "core/qft/prefilter_shaping.hpp"

#include "core/qft/frequency_grid.hpp"
#include "core/control/number_text.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace posicast::qft {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// |element(j w)| [dB] of the unit-DC corner forms (controller.hpp)
double cornerDb(double w, double corner) { return 10.0 * std::log10(1.0 + (w / corner) * (w / corner)); }
double pairDb(double w, double wn, double zeta)
{
    const double x = w / wn;
    return 10.0 * std::log10((1.0 - x * x) * (1.0 - x * x) + 4.0 * zeta * zeta * x * x);
}

struct Fit {
    const std::vector<PrefilterBandPoint>* band;
    ControllerStructure structure;
    mutable std::vector<double> shapeDb;
};

// |F| of the shape x (x[0], the gain, ignored) on the grid
void shape(const Fit& fit, const double* x)
{
    const auto& band = *fit.band;
    fit.shapeDb.assign(band.size(), 0.0);
    const ControllerStructure& s = fit.structure;
    int p = 1;
    auto real = [&](int n, double sign) {
        for (int k = 0; k < n; ++k, ++p)
            for (std::size_t i = 0; i < band.size(); ++i)
                fit.shapeDb[i] += sign * cornerDb(band[i].omegaRadPerSec, std::pow(10.0, x[p]));
    };
    auto pairs = [&](int n, double sign) {
        for (int k = 0; k < n; ++k, p += 2)
            for (std::size_t i = 0; i < band.size(); ++i)
                fit.shapeDb[i] += sign * pairDb(band[i].omegaRadPerSec, std::pow(10.0, x[p]), x[p + 1]);
    };
    real(s.realZeros, 1.0);
    real(s.realPoles, -1.0);
    pairs(s.complexZeros, 1.0);
    pairs(s.complexPoles, -1.0);
}

// The band margin of the shape with its best gain; gainDb receives that gain.
double bestMargin(const Fit& fit, const double* x, double* gainDb)
{
    shape(fit, x);
    double above = -kInf, below = -kInf;  // max(lo - f), max(f - hi)
    for (std::size_t i = 0; i < fit.band->size(); ++i) {
        above = std::max(above, (*fit.band)[i].loDb - fit.shapeDb[i]);
        below = std::max(below, fit.shapeDb[i] - (*fit.band)[i].hiDb);
    }
    // F + k dB: margin = min(f + k - lo, hi - f - k), largest at k = (above - below)/2
    if (gainDb)
        *gainDb = 0.5 * (above - below);
    return -0.5 * (above + below);
}

double objective(unsigned, const double* x, double*, void* data)
{
    return -bestMargin(*static_cast<const Fit*>(data), x, nullptr);
}

// Halton sequence in [0, 1): deterministic, evenly spread starts
double halton(int index, int base)
{
    double f = 1.0, r = 0.0;
    for (int i = index; i > 0; i /= base) {
        f /= base;
        r += f * (i % base);
    }
    return r;
}

std::vector<ControllerStructure> structuresOfOrder(int order)
{
    std::vector<ControllerStructure> out;
    for (int cp = 0; 2 * cp <= order; ++cp)
        for (int zeros = 0; zeros <= order; ++zeros)
            for (int cz = 0; 2 * cz <= zeros; ++cz) {
                ControllerStructure s;
                s.realPoles = order - 2 * cp;
                s.complexPoles = cp;
                s.realZeros = zeros - 2 * cz;
                s.complexZeros = cz;
                out.push_back(s);
            }
    return out;
}

} // namespace

std::vector<PrefilterBandPoint> prefilterBand(const Design& design, int pointsPerDecade)
{
    design.validate().orThrow();
    double from = kInf, to = 0.0;
    for (const Specification& s : design.specs) {  // the dense check's range
        from = std::min(from, s.fromRadPerSec);
        to = std::max(to, s.toRadPerSec);
    }
    bool anyTracking = false;
    for (const Specification& s : design.specs)
        anyTracking = anyTracking || s.kind == SpecKind::Tracking;
    if (!anyTracking)
        throw std::invalid_argument("the design has no tracking spec: there is no band [alpha, beta] for F");
    std::vector<double> omegas = design.frequencies;
    if (to > from) {
        for (int perDecade : {pointsPerDecade, 50}) {
            const auto grid = logGridPerDecade(from, to, perDecade);
            omegas.insert(omegas.end(), grid.begin(), grid.end());
        }
    }
    std::sort(omegas.begin(), omegas.end());
    omegas.erase(std::unique(omegas.begin(), omegas.end()), omegas.end());

    const std::vector<Rational> plants = design.plant.sample(design.sampling);
    std::vector<PrefilterBandPoint> band;
    for (double w : omegas) {
        const std::complex<double> g = design.controller.atFrequency(w);
        double minT = kInf, maxT = 0.0;
        for (const std::complex<double>& p : familyResponses(design, plants, w)) {
            const std::complex<double> l = p * g;
            const double t = std::abs(l / (1.0 + l));
            minT = std::min(minT, t);
            maxT = std::max(maxT, t);
        }
        PrefilterBandPoint point{w, -kInf, kInf};
        for (const Specification& s : design.specs)
            if (s.kind == SpecKind::Tracking && s.appliesAt(w)) {
                point.loDb = std::max(point.loDb, toDb(std::abs(s.alpha.frequencyResponse(w))) - toDb(minT));
                point.hiDb = std::min(point.hiDb, toDb(std::abs(s.beta.frequencyResponse(w))) - toDb(maxT));
            }
        if (std::isfinite(point.loDb))
            band.push_back(point);
    }
    return band;
}

PrefilterShapingResult shapePrefilter(const Design& design, const PrefilterShapingOptions& options)
{
    if (options.order < -1 || options.order > 8 || options.maxOrder < 0 || options.maxOrder > 8)
        throw std::invalid_argument("prefilter order must be 0..8, got " + control::numberText(options.order));
    const std::vector<PrefilterBandPoint> band = prefilterBand(design, options.pointsPerDecade);
    const double lgFrom = std::log10(band.front().omegaRadPerSec), lgTo = std::log10(band.back().omegaRadPerSec);

    PrefilterShapingResult result;
    result.marginDb = -kInf;
    std::vector<double> bestX;
    int startsDone = 0;
    const int firstOrder = options.order >= 0 ? options.order : 0;
    const int lastOrder = options.order >= 0 ? options.order : options.maxOrder;
    for (int order = firstOrder; order <= lastOrder; ++order) {
        for (const ControllerStructure& structure : structuresOfOrder(order)) {
            Fit fit{&band, structure, {}};
            const int n = structure.parameterCount();
            std::vector<double> lower(n), upper(n);
            for (int p = 0; p < n; ++p) {
                const bool damping = structure.isComplexDamping(p);
                lower[p] = damping ? 0.05 : lgFrom - 1.0;  // corners up to a decade outside the range
                upper[p] = damping ? 1.0 : lgTo + 1.0;
            }
            lower[0] = upper[0] = 0.0;  // the gain is solved exactly, not searched
            std::vector<double> x(n), best;
            double bestValue = kInf;
            const int starts = n == 1 ? 1 : options.startsPerStructure;
            for (int start = 1; start <= starts; ++start) {
                static constexpr int kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};
                for (int p = 0; p < n; ++p)
                    x[p] = lower[p] + (upper[p] - lower[p]) * halton(start, kPrimes[p % 16]);
                double value = objective(0, x.data(), nullptr, &fit);
                if (n > 1) {
                    nlopt_opt opt = nlopt_create(NLOPT_LN_SBPLX, static_cast<unsigned>(n));
                    nlopt_set_min_objective(opt, objective, &fit);
                    nlopt_set_lower_bounds(opt, lower.data());
                    nlopt_set_upper_bounds(opt, upper.data());
                    nlopt_set_xtol_abs1(opt, 1e-6);
                    nlopt_set_maxeval(opt, 3000);
                    nlopt_optimize(opt, x.data(), &value);  // a failed run keeps its best point in x
                    nlopt_destroy(opt);
                }
                if (value < bestValue) {
                    bestValue = value;
                    best = x;
                }
                ++startsDone;
                if (options.progress && !options.progress({order, startsDone, std::max(result.marginDb, -bestValue)})) {
                    result.cancelled = true;
                    break;
                }
            }
            const double margin = -bestValue;
            result.tried.push_back({structure, margin});
            if (margin > result.marginDb + 1e-9) {  // strictly better only: fewer zeros win a tie
                result.marginDb = margin;
                result.structure = structure;
                bestX = best;
            }
            if (result.cancelled)
                break;
        }
        if (result.cancelled || (options.order < 0 && result.marginDb >= options.requiredMarginDb))
            break;  // cancelled, or the lowest sufficient order
    }
    if (bestX.empty()) {   // cancelled before a structure was done
        result.prefilter = design.prefilter;
        return result;
    }
    Fit fit{&band, result.structure, {}};
    double gainDb = 0.0;
    bestMargin(fit, bestX.data(), &gainDb);
    bestX[0] = gainDb / 20.0;
    result.prefilter = result.structure.controller(bestX.data());
    result.feasible = result.marginDb >= options.requiredMarginDb;
    return result;
}

} // namespace posicast::qft
