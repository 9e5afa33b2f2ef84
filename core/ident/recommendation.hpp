#pragma once
// Which shaper to use, from a measurement: every impulse shaper of the registry, designed for the dominant
// identified mode and for all of them (multi-mode convolution), scored by the vibration it is predicted to
// leave in the measured spectrum, its duration and its smoothing, and ranked with the reason.

#include "core/control/impulse_sequence.hpp"
#include "core/control/shaper_registry.hpp"
#include "core/ident/modal_fit.hpp"

#include <string>
#include <vector>

namespace posicast::ident {

struct RecommendationOptions {
    // The damping range the prediction must hold over: each mode's zeta times these factors (the worst counts).
    std::vector<double> dampingFactors{0.5, 1.0, 1.5};
    double tolerableVibration = control::kTolerableVibration.defaultValue; // V of the EI family
    double closeToBest = 0.1; // candidates within this fraction (or 0.5 % absolute) of the lowest vibration are
                              // ranked by duration, the shortest first
};

struct ShaperCandidate {
    control::ShaperSpec spec;
    std::vector<control::Mode> modes;   // designed for
    control::ImpulseSequence sequence;
    double predictedVibration = 1.0;    // sqrt(sum |H|^2 V^2 / sum |H|^2), worst over the damping range [-]
    double durationS = 0.0;             // last impulse [s]
    double smoothingS = 0.0;            // RMS spread of the impulse times about their mean, sqrt(sum A (t - tbar)^2) [s]
    double acceptableVibration = 0.0;   // the ranking's bound: candidates at or under it are ranked by duration [-]
    std::string reason;                 // why it is where it is in the ranking (English)
};

// The sequence's residual vibration on a mode at frequencyHz with the damping of the nearest identified mode
// (in log frequency) times dampingFactor [-]: what the shaper leaves of the response there.
double residualVibrationAt(const control::ImpulseSequence& sequence, double frequencyHz,
                           const std::vector<IdentifiedMode>& modes, double dampingFactor);

// Residual vibration predicted for a sequence from the measured response: the measured |H(f)|^2 weights the
// sequence's residual vibration on a mode at f with the damping of the nearest identified mode times factor.
double predictedVibration(const control::ImpulseSequence& sequence, const std::vector<FrfPoint>& measured,
                          const std::vector<IdentifiedMode>& modes, double dampingFactor);

// Ranked best first; empty when no mode was identified.
std::vector<ShaperCandidate> recommendShapers(const std::vector<FrfPoint>& measured, const std::vector<IdentifiedMode>& modes,
                                              const RecommendationOptions& options = {});

} // namespace posicast::ident
