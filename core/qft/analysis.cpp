#include "core/qft/analysis.hpp"

#include "core/control/number_text.hpp"

#include "core/qft/frequency_grid.hpp"

#include "core/control/lti.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace posicast::qft {

std::vector<LoopPoint> nominalLoop(const Design& design, const std::vector<double>& omegasRadPerSec)
{
    const Rational p0 = design.plant.nominal();
    std::vector<LoopPoint> out;
    out.reserve(omegasRadPerSec.size());
    double previous = 0.0;
    for (std::size_t i = 0; i < omegasRadPerSec.size(); ++i) {
        const double w = omegasRadPerSec[i];
        const std::complex<double> l = p0.frequencyResponse(w) * design.controller.atFrequency(w);
        double phase = nicholsPhaseDeg(l);
        if (i > 0)  // unwrap: the step between neighbours stays within +-180 deg
            phase += 360.0 * std::round((previous - phase) / 360.0);
        previous = phase;
        out.push_back({w, phase, toDb(std::abs(l))});
    }
    // shift the whole curve by whole turns so that it starts inside -360..0
    if (!out.empty()) {
        const double shift = -360.0 * std::floor((out.front().phaseDeg + 360.0) / 360.0);
        for (LoopPoint& p : out)
            p.phaseDeg += shift;
    }
    return out;
}

std::vector<BoundMargin> boundMargins(const Design& design)
{
    design.validate().orThrow();
    std::vector<BoundMargin> out;
    for (const FrequencyTemplate& t : designTemplates(design)) {
        const std::complex<double> l0 = t.nominal * design.controller.atFrequency(t.omegaRadPerSec);
        for (std::size_t s = 0; s < design.specs.size(); ++s) {
            if (!design.specs[s].appliesAt(t.omegaRadPerSec))
                continue;
            const GainSet allowed = allowedGains(design.specs[s], t, nicholsPhaseDeg(l0));
            out.push_back({t.omegaRadPerSec, static_cast<int>(s), marginDb(allowed, toDb(std::abs(l0)))});
        }
    }
    return out;
}

const char* checkQuantityName(CheckQuantity q)
{
    switch (q) {
    case CheckQuantity::RobustStability: return "robustStability";
    case CheckQuantity::OutputDisturbance: return "outputDisturbance";
    case CheckQuantity::InputDisturbance: return "inputDisturbance";
    case CheckQuantity::TrackingSpread: return "trackingSpread";
    case CheckQuantity::PrefilterBand: return "prefilterBand";
    case CheckQuantity::ControlEffort: return "controlEffort";
    case CheckQuantity::InputDisturbanceEffort: return "inputDisturbanceEffort";
    case CheckQuantity::SensorNoise: return "sensorNoise";
    case CheckQuantity::WeightedSensitivity: return "weightedSensitivity";
    }
    return "?";
}

std::vector<CheckRow> familyCheck(const Design& design, const std::vector<double>& omegasRadPerSec)
{
    design.validate().orThrow();
    const std::vector<Rational> plants = design.plant.sample(design.sampling);
    std::vector<CheckRow> rows;
    std::vector<double> tDb;
    for (double w : omegasRadPerSec) {
        const std::complex<double> g = design.controller.atFrequency(w);
        const std::vector<std::complex<double>> responses = familyResponses(design, plants, w);
        tDb.resize(responses.size());
        double maxT = 0, maxS = 0, maxPS = 0, maxGS = 0;
        for (std::size_t i = 0; i < responses.size(); ++i) {
            const std::complex<double> p = responses[i];
            const std::complex<double> s = 1.0 / (1.0 + p * g);
            maxT = std::max(maxT, std::abs(p * g * s));
            maxS = std::max(maxS, std::abs(s));
            maxPS = std::max(maxPS, std::abs(p * s));
            maxGS = std::max(maxGS, std::abs(g * s));
            tDb[i] = toDb(std::abs(p * g * s));
        }
        const auto [minIt, maxIt] = std::minmax_element(tDb.begin(), tDb.end());
        for (std::size_t k = 0; k < design.specs.size(); ++k) {
            const Specification& spec = design.specs[k];
            if (!spec.appliesAt(w))
                continue;
            const int idx = static_cast<int>(k);
            const double limitDb = toDb(spec.limitAt(w));
            auto row = [&](CheckQuantity q, double worstDb) { rows.push_back({w, idx, q, worstDb, limitDb, limitDb - worstDb}); };
            switch (spec.kind) {
            case SpecKind::RobustStability: row(CheckQuantity::RobustStability, toDb(maxT)); break;
            case SpecKind::OutputDisturbance: row(CheckQuantity::OutputDisturbance, toDb(maxS)); break;
            case SpecKind::InputDisturbance: row(CheckQuantity::InputDisturbance, toDb(maxPS)); break;
            case SpecKind::ControlEffort: row(CheckQuantity::ControlEffort, toDb(maxGS)); break;
            case SpecKind::InputDisturbanceEffort: row(CheckQuantity::InputDisturbanceEffort, toDb(maxT)); break;
            case SpecKind::SensorNoise: row(CheckQuantity::SensorNoise, toDb(maxGS)); break;
            case SpecKind::WeightedSensitivity: {  // |W S| against 1 (0 dB)
                const double weightDb = -limitDb;  // limitAt is 1/|W|
                rows.push_back({w, idx, CheckQuantity::WeightedSensitivity, toDb(maxS) + weightDb, 0.0,
                                -(toDb(maxS) + weightDb)});
                break;
            }
            case SpecKind::Tracking: {
                row(CheckQuantity::TrackingSpread, *maxIt - *minIt);
                const double fDb = toDb(std::abs(design.prefilter.atFrequency(w)));
                const double aDb = toDb(std::abs(spec.alpha.frequencyResponse(w)));
                const double bDb = toDb(std::abs(spec.beta.frequencyResponse(w)));
                const double lo = *minIt + fDb, hi = *maxIt + fDb;
                const bool lowerNearer = lo - aDb < bDb - hi;
                CheckRow band{w, idx, CheckQuantity::PrefilterBand, lowerNearer ? lo : hi, lowerNearer ? aDb : bDb,
                              std::min(lo - aDb, bDb - hi)};
                band.familyMinDb = lo;
                band.familyMaxDb = hi;
                band.alphaDb = aDb;
                band.betaDb = bDb;
                rows.push_back(band);
                break;
            }
            }
        }
    }
    return rows;
}

std::vector<CheckRow> denseFamilyCheck(const Design& design, int pointsPerDecade)
{
    if (design.specs.empty())
        return {};
    double from = std::numeric_limits<double>::infinity(), to = 0.0;
    for (const Specification& s : design.specs) {
        from = std::min(from, s.fromRadPerSec);
        to = std::max(to, s.toRadPerSec);
    }
    if (to <= from)
        return familyCheck(design, {from});
    return familyCheck(design, logGridPerDecade(from, to, pointsPerDecade));
}

std::vector<StabilityResult> closedLoopStability(const Design& design)
{
    design.validate().orThrow();
    const Rational g = design.controller.rational();
    std::vector<StabilityResult> out;
    for (const Rational& p : design.plant.sample(design.sampling)) {
        const control::Polynomial characteristic = p.denominator() * g.denominator() + p.numerator() * g.numerator();
        StabilityResult r{characteristic.roots(), -std::numeric_limits<double>::infinity(), true};
        for (const auto& z : r.poles)
            r.maxRealPart = std::max(r.maxRealPart, z.real());
        r.stable = r.maxRealPart < 0.0;
        out.push_back(std::move(r));
    }
    return out;
}

Rational closedLoop(const Rational& plant, const Rational& controller, const Rational& prefilter)
{
    // F P G / (1 + P G) = (nF nP nG) / (dF (dP dG + nP nG))
    return {prefilter.numerator() * plant.numerator() * controller.numerator(),
            prefilter.denominator() * (plant.denominator() * controller.denominator() + plant.numerator() * controller.numerator())};
}

std::vector<double> stepResponse(const Rational& system, double dtS, int samples)
{
    if (!(dtS > 0.0) || samples < 1)
        throw std::invalid_argument("step response needs dt > 0 s and at least one sample");
    if (system.numerator().degree() > system.denominator().degree())
        throw std::invalid_argument("step response of an improper transfer function (numerator degree "
                                    + control::numberText(system.numerator().degree()) + " > denominator degree "
                                    + control::numberText(system.denominator().degree()) + ")");
    // controllable canonical form and its exact ZOH equivalent (core/control's LTI)
    const control::DiscreteStateSpace d =
        control::discretiseZoh(control::toStateSpace(system), dtS);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(d.A.rows());
    std::vector<double> y(static_cast<std::size_t>(samples));
    for (int k = 0; k < samples; ++k) {
        y[static_cast<std::size_t>(k)] = (d.C * x)(0) + d.D(0, 0);  // u = 1
        x = d.A * x + d.B.col(0);
    }
    return y;
}

FamilyStepResponses familyStepResponses(const Design& design, double durationS, int samples)
{
    design.validate().orThrow();
    if (!(durationS > 0.0) || samples < 2)
        throw std::invalid_argument("step responses need a positive duration and at least 2 samples");
    const double dt = durationS / (samples - 1);
    FamilyStepResponses r;
    for (int k = 0; k < samples; ++k)
        r.timeS.push_back(k * dt);
    const Rational g = design.controller.rational();
    const Rational f = design.prefilter.rational();
    for (const Rational& p : design.plant.sample(design.sampling))
        r.outputs.push_back(stepResponse(closedLoop(p, g, f), dt, samples));
    for (const Specification& s : design.specs)
        if (s.kind == SpecKind::Tracking) {
            r.alpha = stepResponse(s.alpha, dt, samples);
            r.beta = stepResponse(s.beta, dt, samples);
            break;
        }
    return r;
}

// ---- classical margins ---------------------------------------------------------------------------------

namespace {

// The root of f on [a, b] (log10 omega) where f changes sign, by bisection to 1e-12 decades.
double bisect(const std::function<double(double)>& f, double a, double b)
{
    double fa = f(a);
    for (int i = 0; i < 60 && b - a > 1e-12; ++i) {
        const double m = 0.5 * (a + b), fm = f(m);
        if ((fm < 0.0) == (fa < 0.0)) {
            a = m;
            fa = fm;
        } else {
            b = m;
        }
    }
    return 0.5 * (a + b);
}

double wrapTo180(double deg) { return deg - 360.0 * std::floor((deg + 180.0) / 360.0); }   // [-180, 180)

} // namespace

StabilityMargins stabilityMargins(const std::function<std::complex<double>(double)>& loop, double fromRadPerSec,
                                  double toRadPerSec, int pointsPerDecade)
{
    StabilityMargins out;
    const std::vector<double> grid = logGridPerDecade(fromRadPerSec, toRadPerSec, pointsPerDecade);
    double previousPhase = 0.0, previousGain = 0.0;
    double bestGainDistance = std::numeric_limits<double>::infinity();
    double bestPhaseMargin = std::numeric_limits<double>::infinity();
    std::complex<double> previousL;
    for (std::size_t k = 0; k < grid.size(); ++k) {
        const std::complex<double> l = loop(grid[k]);
        const double gainDb = toDb(std::abs(l));
        // unwrapped: the step from the previous point is below 180 deg on a fine grid
        const double phase = k == 0 ? std::arg(l) * 180.0 / std::numbers::pi
                                    : previousPhase + std::arg(l / previousL) * 180.0 / std::numbers::pi;
        if (k > 0 && std::isfinite(gainDb) && std::isfinite(previousGain)) {
            const double a = std::log10(grid[k - 1]), b = std::log10(grid[k]);
            const std::complex<double> lA = previousL;
            const double phaseA = previousPhase;
            auto phaseAt = [&](double x) {
                return phaseA + std::arg(loop(std::pow(10.0, x)) / lA) * 180.0 / std::numbers::pi;
            };
            // phase crossovers: -180 + 360 n between the two points
            const double lo = std::min(previousPhase, phase), hi = std::max(previousPhase, phase);
            for (double target = -180.0 + 360.0 * std::ceil((lo + 180.0) / 360.0); target <= hi; target += 360.0) {
                if (target == lo && target == hi)
                    continue;
                const double x = bisect([&](double v) { return phaseAt(v) - target; }, a, b);
                const double w = std::pow(10.0, x);
                const double margin = -toDb(std::abs(loop(w)));
                if (std::abs(margin) < bestGainDistance) {
                    bestGainDistance = std::abs(margin);
                    out.gainMarginDb = margin;
                    out.phaseCrossoverRadPerSec = w;
                }
            }
            // gain crossovers
            if ((previousGain > 0.0) != (gainDb > 0.0)) {
                const double x = bisect([&](double v) { return toDb(std::abs(loop(std::pow(10.0, v)))); }, a, b);
                const double w = std::pow(10.0, x);
                const double margin = wrapTo180(phaseAt(x) + 180.0);
                if (std::abs(margin) < bestPhaseMargin) {
                    bestPhaseMargin = std::abs(margin);
                    out.phaseMarginDeg = margin;
                    out.gainCrossoverRadPerSec = w;
                }
            }
        }
        previousL = l;
        previousPhase = phase;
        previousGain = gainDb;
    }
    return out;
}

FamilyMargins familyMargins(const Design& design)
{
    const double from = design.frequencies.front() / 100.0, to = design.frequencies.back() * 100.0;
    const Controller& g = design.controller;
    auto marginsOf = [&](const Rational& plant) {
        return stabilityMargins([&](double w) { return plant.frequencyResponse(w) * g.atFrequency(w); }, from, to, 40);
    };
    FamilyMargins out;
    out.nominal = marginsOf(design.plant.nominal());
    const std::vector<Rational> plants = design.plant.sample(design.sampling);
    for (std::size_t i = 0; i < plants.size(); ++i) {
        const StabilityMargins m = marginsOf(plants[i]);
        if (out.worstGainPlant < 0 || m.gainMarginDb < out.worstGain.gainMarginDb) {
            out.worstGain = m;
            out.worstGainPlant = static_cast<int>(i);
        }
        if (out.worstPhasePlant < 0 || m.phaseMarginDeg < out.worstPhase.phaseMarginDeg) {
            out.worstPhase = m;
            out.worstPhasePlant = static_cast<int>(i);
        }
    }
    return out;
}

} // namespace posicast::qft
