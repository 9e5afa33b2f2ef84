#include "core/rig/encoder.hpp"

#include "core/control/number_text.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace posicast::rig {

Encoder::Encoder(int countsPerRev)
    : m_countsPerRev(countsPerRev), m_radPerCount(2.0 * std::numbers::pi / countsPerRev)
{
    if (countsPerRev <= 0)
        throw std::invalid_argument("encoder counts per revolution must be positive, got "
                                    + control::numberText(countsPerRev));
}

long long Encoder::counts(double angleRad) const
{
    // A quadrature decoder changes count when an edge is crossed: the count is the floor, not the nearest.
    return static_cast<long long>(std::floor(angleRad / m_radPerCount));
}

double Encoder::quantise(double angleRad) const
{
    return static_cast<double>(counts(angleRad)) * m_radPerCount;
}

} // namespace posicast::rig
