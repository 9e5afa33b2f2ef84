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

} // namespace posicast::qft
