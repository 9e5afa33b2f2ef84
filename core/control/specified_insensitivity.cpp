#include "core/control/specified_insensitivity.hpp"

#include "core/control/impulse_shapers.hpp"
#include "core/control/number_text.hpp"
#include "core/control/status.hpp"

#include <glpk.h>

#include <algorithm>
#include <limits>
#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

namespace posicast::control {

namespace {

constexpr int kPhases = 32;              // M: polygon sides of the |S| <= s constraint
constexpr int kInitialPointsPerBand = 24; // constraint frequencies per band before any exchange
constexpr int kCheckPointsPerBand = 400; // dense check frequencies per band
constexpr int kExchangeRounds = 12;
constexpr int kPointsAddedPerRound = 8;
constexpr std::size_t kMaxGridSteps = 4000;
constexpr double kNegligibleAmplitude = 1e-9;
constexpr double kRoundOff = 1e-10; // V met when it is at most V_tol + this (V_tol = 0 is met only to rounding)

struct ConstraintPoint {
    double omega; // [rad/s]
    double zeta;  // [-]
};

std::vector<double> bandDampings(const InsensitivityBand& band)
{
    if (band.highDamping == band.lowDamping)
        return {band.lowDamping};
    return {band.lowDamping, 0.5 * (band.lowDamping + band.highDamping), band.highDamping};
}

std::vector<ConstraintPoint> bandPoints(const InsensitivityBand& band, int frequencies)
{
    std::vector<ConstraintPoint> points;
    const int n = band.highFrequency == band.lowFrequency ? 1 : frequencies;
    for (double zeta : bandDampings(band))
        for (int i = 0; i < n; ++i) {
            const double omega = n == 1 ? band.lowFrequency
                                        : band.lowFrequency + (band.highFrequency - band.lowFrequency) * i / (n - 1);
            points.push_back({omega, zeta});
        }
    return points;
}

// GLPK keeps one environment per thread; a lock keeps concurrent designers out of each other's way.
std::mutex& glpkMutex()
{
    static std::mutex mutex;
    return mutex;
}

struct LpSolution {
    double bound = 0.0;              // s [-]
    std::vector<double> amplitudes;  // A_0..A_N
};

// min s subject to the polygon rows at every point, sum A = 1, A >= 0, on t_k = k h, k = 0..steps.
std::optional<LpSolution> solveGrid(const std::vector<ConstraintPoint>& points, std::size_t steps, double h)
{
    const int columns = static_cast<int>(steps) + 2; // A_0..A_N, s
    const int rows = 1 + static_cast<int>(points.size()) * kPhases;
    const double end = static_cast<double>(steps) * h;
    const double apothem = std::cos(std::numbers::pi / kPhases);

    std::vector<int> ia{0};
    std::vector<int> ja{0};
    std::vector<double> ar{0.0};
    const std::size_t nonZeros = static_cast<std::size_t>(rows) * static_cast<std::size_t>(columns);
    ia.reserve(nonZeros + 1);
    ja.reserve(nonZeros + 1);
    ar.reserve(nonZeros + 1);
    for (int k = 1; k < columns; ++k) { // row 1: sum A = 1
        ia.push_back(1);
        ja.push_back(k);
        ar.push_back(1.0);
    }
    int row = 2;
    std::vector<double> decay(steps + 1);
    std::vector<double> phase(steps + 1);
    for (const ConstraintPoint& p : points) {
        const double omegaD = p.omega * std::sqrt(1.0 - p.zeta * p.zeta);
        for (std::size_t k = 0; k <= steps; ++k) {
            const double t = static_cast<double>(k) * h;
            decay[k] = std::exp(p.zeta * p.omega * (t - end));
            phase[k] = omegaD * t;
        }
        for (int m = 0; m < kPhases; ++m, ++row) {
            const double theta = 2.0 * std::numbers::pi * m / kPhases;
            for (std::size_t k = 0; k <= steps; ++k) {
                ia.push_back(row);
                ja.push_back(static_cast<int>(k) + 1);
                ar.push_back(decay[k] * std::cos(phase[k] - theta));
            }
            ia.push_back(row);
            ja.push_back(columns);
            ar.push_back(-apothem);
        }
    }

    const std::lock_guard lock(glpkMutex());
    const std::unique_ptr<glp_prob, void (*)(glp_prob*)> lp(glp_create_prob(), glp_delete_prob);
    glp_set_obj_dir(lp.get(), GLP_MIN);
    glp_add_rows(lp.get(), rows);
    glp_set_row_bnds(lp.get(), 1, GLP_FX, 1.0, 1.0);
    for (int r = 2; r <= rows; ++r)
        glp_set_row_bnds(lp.get(), r, GLP_UP, 0.0, 0.0);
    glp_add_cols(lp.get(), columns);
    for (int c = 1; c <= columns; ++c)
        glp_set_col_bnds(lp.get(), c, GLP_LO, 0.0, 0.0);
    glp_set_obj_coef(lp.get(), columns, 1.0);
    glp_load_matrix(lp.get(), static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
    glp_smcp parameters;
    glp_init_smcp(&parameters);
    parameters.msg_lev = GLP_MSG_OFF;
    if (glp_simplex(lp.get(), &parameters) != 0 || glp_get_status(lp.get()) != GLP_OPT)
        return std::nullopt;
    LpSolution solution;
    solution.bound = glp_get_obj_val(lp.get());
    solution.amplitudes.resize(steps + 1);
    for (std::size_t k = 0; k <= steps; ++k)
        solution.amplitudes[k] = glp_get_col_prim(lp.get(), static_cast<int>(k) + 1);
    return solution;
}

// The grid amplitudes as a sequence: negligible ones dropped, the rest scaled to sum 1.
std::optional<ImpulseSequence> toSequence(const std::vector<double>& amplitudes, double h)
{
    std::vector<Impulse> impulses;
    double sum = 0.0;
    for (std::size_t k = 0; k < amplitudes.size(); ++k)
        if (amplitudes[k] > kNegligibleAmplitude) {
            impulses.push_back({static_cast<double>(k) * h, amplitudes[k]});
            sum += amplitudes[k];
        }
    if (impulses.empty() || impulses.size() > ImpulseSequence::kCapacity)
        return std::nullopt;
    for (Impulse& p : impulses)
        p.amplitude /= sum;
    ImpulseSequence sequence;
    if (!ImpulseSequence::tryMake(impulses, sequence))
        return std::nullopt;
    return sequence;
}

struct Violation {
    double vibration;
    ConstraintPoint point;
};

// The dense check: V at every check point of every band, the worst first.
std::vector<Violation> denseCheck(const ImpulseSequence& sequence, std::span<const InsensitivityBand> bands)
{
    std::vector<Violation> all;
    for (const InsensitivityBand& band : bands)
        for (const ConstraintPoint& p : bandPoints(band, kCheckPointsPerBand))
            all.push_back({residualVibration(sequence, {p.omega, p.zeta}), p});
    std::sort(all.begin(), all.end(), [](const Violation& a, const Violation& b) { return a.vibration > b.vibration; });
    return all;
}

struct Attempt {
    ImpulseSequence sequence;
    double worst = 0.0;
};

// The LP at this grid length, exchanging points until the dense check holds; nullopt if it cannot meet V.
std::optional<Attempt> tryLength(std::vector<ConstraintPoint>& points, std::span<const InsensitivityBand> bands,
                                 std::size_t steps, double h, double tolerableVibration, int& programs)
{
    for (int round = 0; round < kExchangeRounds; ++round) {
        ++programs;
        const std::optional<LpSolution> lp = solveGrid(points, steps, h);
        if (!lp || lp->bound > tolerableVibration + kRoundOff)
            return std::nullopt;
        const std::optional<ImpulseSequence> sequence = toSequence(lp->amplitudes, h);
        if (!sequence)
            return std::nullopt;
        const std::vector<Violation> check = denseCheck(*sequence, bands);
        if (check.front().vibration <= tolerableVibration + kRoundOff)
            return Attempt{*sequence, check.front().vibration};
        for (std::size_t i = 0; i < check.size() && i < kPointsAddedPerRound; ++i)
            if (check[i].vibration > tolerableVibration + kRoundOff)
                points.push_back(check[i].point);
    }
    return std::nullopt;
}

std::string bandText(std::size_t index) { return message("band ", index + 1); }

} // namespace

void SpecifiedInsensitivitySpec::validate() const
{
    if (bands.empty() || bands.size() > 8)
        throw std::invalid_argument(message("bands: ", bands.size(), " given, the SI shaper takes 1 to 8"));
    for (std::size_t i = 0; i < bands.size(); ++i) {
        const InsensitivityBand& b = bands[i];
        if (!(std::isfinite(b.lowFrequency) && b.lowFrequency > 0.0))
            throw std::invalid_argument(bandText(i) + ": omega_lo = " + numberText(b.lowFrequency)
                                        + " rad/s: must be a finite number > 0");
        if (!(std::isfinite(b.highFrequency) && b.highFrequency >= b.lowFrequency
              && b.highFrequency <= kMaxBandRatio * b.lowFrequency))
            throw std::invalid_argument(bandText(i) + ": omega_hi = " + numberText(b.highFrequency)
                                        + " rad/s: must be in [omega_lo, " + numberText(kMaxBandRatio)
                                        + " omega_lo] = [" + numberText(b.lowFrequency) + ", "
                                        + numberText(kMaxBandRatio * b.lowFrequency) + "]");
        if (!(b.lowDamping >= 0.0 && b.lowDamping <= kMaxSiDamping))
            throw std::invalid_argument(bandText(i) + ": zeta_lo = " + numberText(b.lowDamping) + ": must be in [0, "
                                        + numberText(kMaxSiDamping) + "]");
        if (!(b.highDamping >= b.lowDamping && b.highDamping <= kMaxSiDamping))
            throw std::invalid_argument(bandText(i) + ": zeta_hi = " + numberText(b.highDamping) + ": must be in [zeta_lo, "
                                        + numberText(kMaxSiDamping) + "] = [" + numberText(b.lowDamping) + ", "
                                        + numberText(kMaxSiDamping) + "]");
    }
    if (!(tolerableVibration >= 0.0 && tolerableVibration <= kMaxSiVibration))
        throw std::invalid_argument("V = " + numberText(tolerableVibration) + ": the tolerable vibration must be in [0, "
                                    + numberText(kMaxSiVibration) + "]");
    if (tolerableVibration == 0.0)
        for (std::size_t i = 0; i < bands.size(); ++i)
            if (bands[i].highFrequency > bands[i].lowFrequency || bands[i].highDamping > bands[i].lowDamping)
                throw std::invalid_argument(bandText(i) + ": V = 0 over a band of finite width cannot be met by any "
                                            "finite sequence; give V > 0 or a band of one frequency and damping");
    if (!(std::isfinite(timeStep) && timeStep >= 0.0))
        throw std::invalid_argument("time step h = " + numberText(timeStep) + " s: must be 0 (automatic) or > 0");
    if (!(std::isfinite(maxDuration) && maxDuration >= 0.0))
        throw std::invalid_argument("maximum duration = " + numberText(maxDuration) + " s: must be 0 (automatic) or > 0");
}

double worstVibrationOverBand(const ImpulseSequence& sequence, const InsensitivityBand& band, int pointsPerBand)
{
    double worst = 0.0;
    for (const ConstraintPoint& p : bandPoints(band, std::max(2, pointsPerBand)))
        worst = std::max(worst, residualVibration(sequence, {p.omega, p.zeta}));
    return worst;
}

SpecifiedInsensitivityResult designSpecifiedInsensitivity(const SpecifiedInsensitivitySpec& spec)
{
    spec.validate();
    double fastest = 0.0;                                  // omega_d at the top of the fastest band [rad/s]
    double slowest = std::numeric_limits<double>::infinity(); // omega_d at the bottom of the slowest band
    for (const InsensitivityBand& b : spec.bands) {
        fastest = std::max(fastest, b.highFrequency * std::sqrt(1.0 - b.lowDamping * b.lowDamping));
        slowest = std::min(slowest, b.lowFrequency * std::sqrt(1.0 - b.highDamping * b.highDamping));
    }
    const double h = spec.timeStep > 0.0 ? spec.timeStep : 2.0 * std::numbers::pi / fastest / kSiGridPerPeriod;
    const double longest = spec.maxDuration > 0.0 ? spec.maxDuration : 40.0 * 2.0 * std::numbers::pi / slowest;
    const std::size_t maxSteps = std::min(kMaxGridSteps, static_cast<std::size_t>(std::ceil(longest / h)));
    if (maxSteps < 1)
        throw std::invalid_argument("maximum duration = " + numberText(longest) + " s: shorter than one grid step h = "
                                    + numberText(h) + " s");

    std::vector<ConstraintPoint> points;
    for (const InsensitivityBand& b : spec.bands)
        for (const ConstraintPoint& p : bandPoints(b, kInitialPointsPerBand))
            points.push_back(p);

    SpecifiedInsensitivityResult result;
    result.timeStep = h;
    // Grow N until feasible, then bisect between the last infeasible and the first feasible length.
    std::size_t infeasible = 0;
    std::size_t feasible = 0;
    std::optional<Attempt> best;
    for (std::size_t n = std::max<std::size_t>(1, kSiGridPerPeriod / 8); ; n *= 2) {
        n = std::min(n, maxSteps);
        if (auto attempt = tryLength(points, spec.bands, n, h, spec.tolerableVibration, result.linearPrograms)) {
            feasible = n;
            best = std::move(attempt);
            break;
        }
        infeasible = n;
        if (n == maxSteps)
            throw std::invalid_argument("SI shaper: no sequence up to " + numberText(maxSteps * h) + " s (h = "
                                        + numberText(h) + " s) keeps V <= " + numberText(spec.tolerableVibration)
                                        + " over the bands; widen V, narrow the bands or raise the maximum duration");
    }
    while (feasible - infeasible > 1) {
        const std::size_t middle = infeasible + (feasible - infeasible) / 2;
        if (auto attempt = tryLength(points, spec.bands, middle, h, spec.tolerableVibration, result.linearPrograms)) {
            feasible = middle;
            best = std::move(attempt);
        } else {
            infeasible = middle;
        }
    }
    result.sequence = best->sequence;
    result.worstVibration = best->worst;
    return result;
}

} // namespace posicast::control
