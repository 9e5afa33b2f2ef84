#pragma once
// Checking a QFT design: margins of L0 against each bound at the design frequencies, the closed-loop
// functions of every plant of the family evaluated directly (also on a dense grid between the design
// frequencies), closed-loop stability by the roots of each characteristic polynomial, the prefilter band
// alpha <= |F T_i| <= beta, and step responses of the family.

#include "core/qft/design.hpp"

#include <complex>
#include <functional>
#include <limits>
#include <vector>

namespace posicast::qft {

struct LoopPoint {
    double omegaRadPerSec;
    double phaseDeg;  // on -360..0
    double gainDb;
};
// L0 = P0 G at each frequency; the phase is unwrapped along the grid, then shifted into -360..0 where
// it can be (a loop whose phase leaves that window keeps its unwrapped value).
std::vector<LoopPoint> nominalLoop(const Design& design, const std::vector<double>& omegasRadPerSec);

struct BoundMargin {
    double omegaRadPerSec;
    int spec;         // index into design.specs
    double marginDb;  // marginDb() of L0(j omega) against the exact bound at L0's phase
};
std::vector<BoundMargin> boundMargins(const Design& design);

enum class CheckQuantity {
    RobustStability,    // max_i |T_i|
    OutputDisturbance,  // max_i |1/(1+L_i)|
    InputDisturbance,   // max_i |P_i/(1+L_i)|
    TrackingSpread,     // max_i |T_i| / min_i |T_i| against |beta|/|alpha|
    PrefilterBand,      // alpha <= |F T_i| <= beta
    ControlEffort,      // max_i |G/(1+L_i)|
    InputDisturbanceEffort,  // max_i |G P_i/(1+L_i)|: u from d_I
    SensorNoise,        // max_i |G/(1+L_i)|: u from n
    WeightedSensitivity,  // max_i |W/(1+L_i)| against 0 dB
};
const char* checkQuantityName(CheckQuantity q);

struct CheckRow {
    double omegaRadPerSec;
    int spec;
    CheckQuantity quantity;
    double worstDb;   // the family's worst value (for the band: the end nearest to leaving it)
    double limitDb;   // the limit it is held against (for the band: alpha or beta, whichever is nearer)
    double marginDb;  // limit - worst (band: distance inside the band), > = 0 passes
    double familyMinDb = 0.0;  // band only: min_i and max_i |F T_i|, |alpha|, |beta| [dB]
    double familyMaxDb = 0.0;
    double alphaDb = 0.0;
    double betaDb = 0.0;
    bool pass() const { return marginDb >= 0.0; }
};
// Every spec that applies at each frequency, evaluated over the sampled family with the design's G and F.
std::vector<CheckRow> familyCheck(const Design& design, const std::vector<double>& omegasRadPerSec);
// The dense re-check: familyCheck on pointsPerDecade points per decade over the specs' whole range.
std::vector<CheckRow> denseFamilyCheck(const Design& design, int pointsPerDecade = 50);

struct StabilityResult {
    std::vector<std::complex<double>> poles;  // roots of den_P den_G + num_P num_G
    double maxRealPart;
    bool stable;  // every pole strictly in the left half plane
};
std::vector<StabilityResult> closedLoopStability(const Design& design);

// r -> y of one plant: F P G / (1 + P G), as polynomials.
Rational closedLoop(const Rational& plant, const Rational& controller, const Rational& prefilter);

// Unit-step response at t = 0, dt, ..., (samples-1) dt [s]: core/control's controllable canonical form
// and its exact zero-order-hold discretisation. Throws for an improper transfer function.
std::vector<double> stepResponse(const Rational& system, double dtS, int samples);

struct FamilyStepResponses {
    std::vector<double> timeS;
    std::vector<std::vector<double>> outputs;  // one per sampled plant
    std::vector<double> alpha, beta;           // step responses of the tracking bounds (empty if none)
};
FamilyStepResponses familyStepResponses(const Design& design, double durationS, int samples);

// The classical margins of one loop L(j omega): the gain margin -|L| [dB] at the phase crossover
// (arg L = -180 deg mod 360) whose |L| is nearest 0 dB, and the phase margin 180 deg + arg L (wrapped into
// (-180, 180]) at the gain crossover (|L| = 1) whose margin is smallest in size. Found on a log grid over
// [fromRadPerSec, toRadPerSec] with the phase unwrapped along it, each crossing refined by bisection.
// No crossing: the margin is +inf and its frequency NaN.
struct StabilityMargins {
    double gainMarginDb = std::numeric_limits<double>::infinity();
    double phaseCrossoverRadPerSec = std::numeric_limits<double>::quiet_NaN();
    double phaseMarginDeg = std::numeric_limits<double>::infinity();
    double gainCrossoverRadPerSec = std::numeric_limits<double>::quiet_NaN();
};
StabilityMargins stabilityMargins(const std::function<std::complex<double>(double)>& loop, double fromRadPerSec,
                                  double toRadPerSec, int pointsPerDecade = 100);

// The margins of L0 = P0 G and the worst over the sampled family (the smallest gain margin and the
// smallest phase margin, each of its own plant), over two decades beyond the design frequencies.
struct FamilyMargins {
    StabilityMargins nominal;
    StabilityMargins worstGain;    // of the plant with the smallest gain margin
    StabilityMargins worstPhase;   // of the plant with the smallest phase margin
    int worstGainPlant = -1;       // index into design.plant.sample(design.sampling)
    int worstPhasePlant = -1;
};
FamilyMargins familyMargins(const Design& design);

} // namespace posicast::qft
