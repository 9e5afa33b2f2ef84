#pragma once
// One lightly damped vibration mode of a plant, omega_n^2 / (s^2 + 2 zeta omega_n s + omega_n^2):
// what every shaper is designed for and what residual vibration is measured on.

#include "core/control/parameter_range.hpp"

#include <cmath>
#include <numbers>

namespace posicast::control {

struct Mode {
    double naturalFrequency = 0.0; // omega_n [rad/s], in kNaturalFrequencyRadS
    double damping = 0.0;          // zeta [-], in kDampingRatio

    // What a lab rig can mean: a period of ten minutes to 16 kHz (beyond, a shaper's impulse times
    // overflow or fall below any sample period); damping from none to just below critical.
    static constexpr Range kNaturalFrequencyRadS{1e-2, 1e5, "rad/s"};
    static constexpr Range kDampingRatio{0.0, 1.0, "", false, true};
};

// omega_d = omega_n sqrt(1 - zeta^2) [rad/s] (seed 000 Eq. 6: b)
inline double dampedFrequency(const Mode& m) noexcept
{
    return m.naturalFrequency * std::sqrt(1.0 - m.damping * m.damping);
}

// T = pi / omega_d [s]: half a damped period, the spacing of ZV-type impulses (seed 001 Eq. 1: t2)
inline double halfPeriod(const Mode& m) noexcept { return std::numbers::pi / dampedFrequency(m); }

// K = exp(-zeta pi / sqrt(1 - zeta^2)): the decay over half a period (seed 001 Eq. 1: F2)
inline double halfPeriodDecay(const Mode& m) noexcept
{
    return std::exp(-m.damping * std::numbers::pi / std::sqrt(1.0 - m.damping * m.damping));
}

// True for omega_n and zeta within their ranges: the modes a shaper can be designed for.
inline bool isDesignable(const Mode& m) noexcept
{
    return Mode::kNaturalFrequencyRadS.contains(m.naturalFrequency) && Mode::kDampingRatio.contains(m.damping);
}

// Ok when isDesignable(m); else names "omega_n" or "zeta", its value and its range.
Status checkMode(const Mode& m);
// Throws std::invalid_argument naming omega_n or zeta, its value and its range when !isDesignable(m).
void validateMode(const Mode& m);

} // namespace posicast::control
