#include "core/qft/frequency_grid.hpp"

#include "core/control/number_text.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace posicast::qft {

namespace {
void checkRange(double from, double to)
{
    if (!std::isfinite(from) || !std::isfinite(to) || from <= 0.0 || to <= from)
        throw std::invalid_argument("frequency range must satisfy 0 < from < to, got from = " + control::numberText(from)
                                    + " rad/s, to = " + control::numberText(to) + " rad/s");
}
} // namespace

std::vector<double> logGrid(double fromRadPerSec, double toRadPerSec, int n)
{
    checkRange(fromRadPerSec, toRadPerSec);
    if (n < 2)
        throw std::invalid_argument("a frequency grid needs at least 2 points, got " + control::numberText(n));
    const double a = std::log10(fromRadPerSec);
    const double step = (std::log10(toRadPerSec) - a) / (n - 1);
    std::vector<double> w(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
        w[static_cast<std::size_t>(i)] = std::pow(10.0, a + step * i);
    w.front() = fromRadPerSec; // exact ends, whatever pow rounds to
    w.back() = toRadPerSec;
    return w;
}

std::vector<double> logGridPerDecade(double fromRadPerSec, double toRadPerSec, int pointsPerDecade)
{
    checkRange(fromRadPerSec, toRadPerSec);
    if (pointsPerDecade < 1)
        throw std::invalid_argument("points per decade must be at least 1, got " + control::numberText(pointsPerDecade));
    const double decades = std::log10(toRadPerSec / fromRadPerSec);
    const int n = std::max(2, static_cast<int>(std::ceil(decades * pointsPerDecade)) + 1);
    return logGrid(fromRadPerSec, toRadPerSec, n);
}

} // namespace posicast::qft
