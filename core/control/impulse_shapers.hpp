#pragma once
// Impulse shaper designers (ZV, ZVD, ZVDD, ZV-D^n, EI, multi-mode), the delayed-input shaper of seed 000
// and the residual vibration of any sequence on any mode. Design-time code: validates and throws
// std::invalid_argument naming the bad value; the try* forms return std::nullopt instead and never
// allocate, for a tuner that redesigns on the real-time path.

#include "core/control/impulse_sequence.hpp"
#include "core/control/mode.hpp"
#include "core/control/shaper_registry.hpp"

#include <complex>
#include <optional>
#include <span>
#include <vector>

namespace posicast::control {

// The methods, their names and ranges are in the shaper registry (shaper_registry.hpp). The EI designer
// uses Singhose's curve fit (A1 and t2; A3 then meets V(omega_n) = V exactly), valid for zeta in [0, 0.3]
// and V in [0, 0.15] (the registry's limits). Against the exact EI solution over the range
// (tests/control/data/make_ei_reference.py) amplitudes agree within 0.01, t2 within 0.0015 T_d, and the
// residual vibration at the exact zero frequencies stays below 0.008 (below 0.001 for V <= 0.05).

// ZV-D^n: the binomial coefficients of (1 + K z)^(n+1) at multiples of T = pi/omega_d, unit sum.
// derivatives = 0 is ZV, 1 ZVD, 2 ZVDD; at most kMaxDerivatives.
inline constexpr int kMaxDerivatives = 8;
ImpulseSequence designZvDn(const Mode& mode, int derivatives);
ImpulseSequence designZv(const Mode& mode);
ImpulseSequence designZvd(const Mode& mode);
ImpulseSequence designZvdd(const Mode& mode);
// EI with tolerable vibration V at the mode (Singhose's fit; zeta and V in the ranges above), unit sum.
ImpulseSequence designEi(const Mode& mode, double tolerableVibration = kTolerableVibration.defaultValue);

// One sequence for all modes: the convolution of each mode's sequence (the registry's design function),
// coincident impulses merged. spec.method must be an impulse shaper.
ImpulseSequence designShaper(const ShaperSpec& spec, std::span<const Mode> modes);
ImpulseSequence designShaper(const ShaperSpec& spec, const Mode& mode);
// The same, noexcept: std::nullopt where designShaper would throw. Allocation-free but for a design that
// solves a program (SI, design time only).
std::optional<ImpulseSequence> tryDesignShaper(const ShaperSpec& spec, std::span<const Mode> modes) noexcept;

// The delayed-input (posicast) shaper C(s) = K1 + K2 e^{-sT} of seed 000 Eq. 3.
struct DelayedInputShaper {
    double k1 = 1.0;   // K1 [-]
    double k2 = 0.0;   // K2 [-]
    double delay = 0.0; // T [s]

    // Eq. 7: K1 + K2 = 1, K1 = K2 e^{aT}, bT = pi, i.e. K1 = 1/(1+K), K2 = K/(1+K), T = pi/omega_d (= ZV).
    static DelayedInputShaper design(const Mode& mode);
    // The zeros of C(s) (Eq. 8): s = -(1/T) ln(K1/K2) + j n pi/T for n = +-1, +-3, ...; the first `pairs`
    // conjugate pairs, n = 1 first. For the design of Eq. 7 the n = 1 pair is the plant poles (Eq. 9).
    std::vector<std::complex<double>> zeros(int pairs) const;
    ImpulseSequence sequence() const; // {(0, K1), (T, K2)}
};

// Residual vibration of a sequence on a mode (omega, zeta), as a fraction of the unshaped one:
// V = e^{-zeta omega t_n} |sum A_i e^{zeta omega t_i} e^{j omega_d t_i}| / sum A_i (DESIGN.md), i.e. relative to
// an unshaped step applied at the last impulse t_n. Meaningful for omega > 0 and zeta in [0, 1).
double residualVibration(const ImpulseSequence& sequence, const Mode& mode) noexcept;

struct SensitivityPoint {
    double frequencyRatio;     // omega / omega_n of the design mode [-]
    double residualVibration;  // V [-]
};
// V of the sequence on (ratio * omega_n, zeta) for `points` ratios evenly spaced over [from, to].
// Throws std::invalid_argument for from <= 0, to < from, points < 2 (or from != to with points = 1).
std::vector<SensitivityPoint> sensitivityCurve(const ImpulseSequence& sequence, const Mode& design, double from,
                                               double to, int points);

} // namespace posicast::control
