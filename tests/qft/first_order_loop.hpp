#pragma once
// The smallest loop worked by hand in the QFT tests: P = 1/(s - 1) (unstable), G = k, one design
// frequency at 1 rad/s. The characteristic polynomial is s - 1 + k: one pole at 1 - k, stable iff k > 1.

#include "core/qft/design.hpp"

namespace posicast::qft::test {

inline Design firstOrderLoop(double k)
{
    Design d;
    d.plant = PlantFamily::fromCases({Rational::fromDescending({1}, {1, -1})});
    d.frequencies = {1.0};
    Element g;
    g.gain = k;
    d.controller = Controller({g});
    return d;
}

} // namespace posicast::qft::test
