#pragma once
// QFT's rationals (plants, controller elements, weights W(s), tracking bounds alpha and beta) are control's
// transfer function: one continuous type in the whole product. QFT's may be improper (a lone zero).

#include "core/control/lti.hpp"
#include "core/control/polynomial.hpp"

#include <vector>

namespace posicast::qft {

using Rational = control::TransferFunction;

// Descending coefficients of p (the convention of TransferFunction::fromDescending), for display and JSON.
std::vector<double> descending(const control::Polynomial& p);

double toDb(double magnitude);     // 20 log10 |x|
double fromDb(double decibels);    // 10^(dB/20)

} // namespace posicast::qft
