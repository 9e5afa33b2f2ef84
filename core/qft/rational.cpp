#include "core/qft/rational.hpp"

#include <cmath>

namespace posicast::qft {

std::vector<double> descending(const control::Polynomial& p)
{
    const auto& a = p.ascending();
    return a.empty() ? std::vector<double>{0.0} : std::vector<double>(a.rbegin(), a.rend());
}

double toDb(double magnitude) { return 20.0 * std::log10(magnitude); }
double fromDb(double decibels) { return std::pow(10.0, decibels / 20.0); }

} // namespace posicast::qft
