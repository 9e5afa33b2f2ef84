#pragma once
// Specified-insensitivity (SI) shapers: the shortest positive impulse sequence whose residual vibration
// stays at or below V over one or several bands of (omega, zeta), found as linear programs on a time grid
// (Singhose, Seering, Singer, "Input shaping for vibration reduction with specified insensitivity to
// modeling errors", Japan-USA Symp. Flexible Automation 1996; the LP form of their time-grid method).
//
// For a grid t_k = k h, k = 0..N, the amplitudes A_k >= 0 with sum 1 and a bound s minimise s subject to
// Re(e^{-j theta_m} S(omega, zeta)) <= s cos(pi / M) for M phases theta_m at every constraint point, where
// S = sum A_k e^{zeta omega (t_k - t_N)} e^{j omega_d t_k}: that polygon lies inside the circle of radius s,
// so |S| <= s. N is the smallest grid length with s <= V (bisection: a feasible sequence delayed by h is
// feasible, so feasibility is monotone in N). Constraint points are exchanged: after each LP the residual
// vibration (closed form, impulse_shapers.hpp) is checked on a dense grid over every band and the worst
// violating points join the LP, until the dense check holds. The LP is solved by GLPK's simplex.
//
// Design-time code: it allocates and may take tens of milliseconds; it throws std::invalid_argument
// naming the bad value (ranges below) or saying why no sequence was found.

#include "core/control/impulse_sequence.hpp"
#include "core/control/mode.hpp"

#include <span>
#include <vector>

namespace posicast::control {

// A band of plant modes the shaper must be insensitive over: every omega in [low, high] with every
// zeta in [lowDamping, highDamping] (both edges and, for a damping range, its middle).
struct InsensitivityBand {
    double lowFrequency = 0.0;  // omega_lo [rad/s], > 0
    double highFrequency = 0.0; // omega_hi [rad/s], >= omega_lo, <= kMaxBandRatio omega_lo
    double lowDamping = 0.0;    // zeta_lo [-], in [0, kMaxSiDamping]
    double highDamping = 0.0;   // zeta_hi [-], in [zeta_lo, kMaxSiDamping]
};

inline constexpr double kMaxSiDamping = 0.3;  // [-], as the EI family
inline constexpr double kMaxBandRatio = 4.0;  // omega_hi / omega_lo of one band
inline constexpr double kMaxSiVibration = 0.5; // V [-]
inline constexpr int kSiGridPerPeriod = 64;   // grid steps per damped period of the fastest band's top

struct SpecifiedInsensitivitySpec {
    std::vector<InsensitivityBand> bands; // 1 .. 8
    double tolerableVibration = 0.05;     // V [-], in [0, kMaxSiVibration]; 0 only for bands of one point
    // Grid step h [s]; 0: a damped period of the fastest band's top frequency / kSiGridPerPeriod.
    double timeStep = 0.0;
    double maxDuration = 0.0;             // longest sequence searched [s]; 0: 40 periods of the slowest band

    void validate() const; // std::invalid_argument naming the field, its value and the allowed range
};

struct SpecifiedInsensitivityResult {
    ImpulseSequence sequence;   // unit sum, impulses on the grid, zero amplitudes dropped
    double timeStep = 0.0;      // h used [s]
    double worstVibration = 0.0; // max of V over the bands' dense check grid [-]
    int linearPrograms = 0;     // LPs solved (the search and the exchange rounds)
};

SpecifiedInsensitivityResult designSpecifiedInsensitivity(const SpecifiedInsensitivitySpec& spec);

// The largest residual vibration of sequence over a band, on pointsPerBand frequencies (and the band's
// damping edges and middle): the dense check the designer uses, for callers that report it.
double worstVibrationOverBand(const ImpulseSequence& sequence, const InsensitivityBand& band, int pointsPerBand = 400);

} // namespace posicast::control
