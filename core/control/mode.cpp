#include "core/control/mode.hpp"

namespace posicast::control {

Status checkMode(const Mode& m)
{
    return firstFailure({checkRange("omega_n", m.naturalFrequency, Mode::kNaturalFrequencyRadS),
                         checkRange("zeta", m.damping, Mode::kDampingRatio)});
}

void validateMode(const Mode& m)
{
    // The designers' own wording ("zeta = 1: ..."), with the same ranges as checkMode.
    if (!Mode::kNaturalFrequencyRadS.contains(m.naturalFrequency))
        throw std::invalid_argument(message("omega_n = ", m.naturalFrequency, " rad/s: the natural frequency must be in ",
                                            rangeText(Mode::kNaturalFrequencyRadS)));
    if (!Mode::kDampingRatio.contains(m.damping))
        throw std::invalid_argument(message("zeta = ", m.damping, ": the damping ratio must be in ",
                                            rangeText(Mode::kDampingRatio)));
}

} // namespace posicast::control
