#pragma once
// Closed-loop specifications of a QFT design (seed 001 Eq. 3-5 and the usual stability / effort specs),
// each over a frequency range. L = P G is the loop, T = L/(1+L).

#include "core/qft/rational.hpp"

#include <optional>
#include <string>

namespace posicast::qft {

enum class SpecKind {
    RobustStability,    // |L/(1+L)| <= W
    OutputDisturbance,  // |1/(1+L)| <= W            (seed Eq. 4, delta_dO)
    InputDisturbance,   // |P/(1+L)| <= W            (seed Eq. 3, delta_dI)
    Tracking,           // alpha <= |F L/(1+L)| <= beta (seed Eq. 5): G keeps the spread within |beta|/|alpha|
    ControlEffort,      // |G/(1+L)| <= W            (u from the reference without F)
    InputDisturbanceEffort,  // |G P/(1+L)| <= W     (u from an input disturbance d_I)
    SensorNoise,        // |G/(1+L)| <= W            (u from sensor noise n: the control input's noise)
    WeightedSensitivity,  // |W S| = |W/(1+L)| <= 1 (performance weight W(s), large where S must be small)
};

const char* specKindName(SpecKind kind);                 // "robustStability", ... (JSON and CLI)
std::optional<SpecKind> specKindFromName(const std::string& name);

// The step-response figures a tracking or disturbance spec was made from (step_specs.hpp turns them into
// alpha/beta or W(s)); kept beside the models so that the designer and the file show the figures.
struct StepRequirement {
    double overshoot = 0.0;      // tracking: Mp [fraction of the step]
    double riseTimeS = 0.0;      // tracking: 10-90 % rise time [s]
    double peak = 0.0;           // disturbances: peak of y after a unit disturbance step
    double settlingTimeS = 0.0;  // 2 % band [s]
};

struct Specification {
    SpecKind kind = SpecKind::OutputDisturbance;
    double fromRadPerSec = 0.0;
    double toRadPerSec = 0.0;
    double limit = 1.0;              // W as a linear magnitude (when weight is not set)
                                     // weighted sensitivity: the weight's magnitude; the limit of |S| is 1/|W|
    std::optional<Rational> weight;  // W(s): the limit is |W(j omega)| instead
    Rational alpha;                  // tracking only: lower and upper closed-loop bounds
    Rational beta;
    std::optional<StepRequirement> step;  // the figures alpha/beta or the weight were made from

    bool appliesAt(double omegaRadPerSec) const
    {
        return omegaRadPerSec >= fromRadPerSec * (1 - 1e-12) && omegaRadPerSec <= toRadPerSec * (1 + 1e-12);
    }
    // W at omega, linear; for tracking the allowed spread |beta|/|alpha|; for weighted sensitivity the
    // limit of |S|, 1/|W|.
    double limitAt(double omegaRadPerSec) const;
    // Throws std::invalid_argument naming what is wrong (range, non-positive limit, alpha above beta ...).
    void validate() const;
};

// Robust stability as |T| <= W from a gain margin [dB] and/or a phase margin [deg] (pass <= 0 to leave
// one out): |T| <= W guarantees GM >= 20 log10(1 + 1/W) and PM >= 2 asin(1/(2W)); the tighter W is kept.
Specification robustStabilityFromMargins(double gainMarginDb, double phaseMarginDeg, double fromRadPerSec,
                                         double toRadPerSec);

} // namespace posicast::qft
