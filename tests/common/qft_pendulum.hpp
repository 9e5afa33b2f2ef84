#pragma once
// Seed 001's pendulum problem as core/qft builds it, the same as resources/qft/pendulum.json (that file is
// read through Qt, which tests and benchmarks of core/qft do without): P = 1/(M s^2 + c s) with M and c
// each +-10 %, 12 design frequencies, delta_dI = -15 dB, delta_dO = 4 dB, tracking alpha and beta, the
// seed's G and F. Header-only, shared by tests/qft and bench/qft.

#include "core/qft/design.hpp"
#include "tests/common/qft_band_spec.hpp"

namespace posicast::test {

inline qft::Design seedPendulum(int pointsPerParameter = 5, bool interior = false)
{
    using namespace posicast::qft;
    Design d;
    d.name = "Two-staged pendulum (seed 001)";
    d.plant = PlantFamily({{"M", 0.54, 0.66, 0.6}, {"c", 0.9, 1.1, 1.0}}, {"1"}, {"M", "c", "0"});
    d.sampling = {pointsPerParameter, interior};
    d.frequencies = {0.1, 0.2, 0.5, 1, 2, 3, 5, 8, 10, 20, 50, 100};
    const auto spec = [](SpecKind kind, double limitDb) { return bandSpec(kind, 0.1, 100, fromDb(limitDb)); };
    Specification tracking = spec(SpecKind::Tracking, 0);
    tracking.alpha = Rational::fromDescending({24.75}, {1, 10, 25});
    tracking.beta = Rational::fromDescending({101}, {1, 14, 100});
    d.specs = {spec(SpecKind::InputDisturbance, -15), spec(SpecKind::OutputDisturbance, 4), tracking};
    Element k, z, p1, p2;
    k.gain = 6.2056462786187225;
    z.kind = ElementKind::RealZero, z.omega = 1.616;
    p1.kind = ElementKind::RealPole, p1.omega = 17.46;
    p2.kind = ElementKind::RealPole, p2.omega = 29.17;
    d.controller = Controller({k, z, p1, p2});
    Element f, fp;
    f.gain = 0.9999670456417862;
    fp.kind = ElementKind::RealPole, fp.omega = 6.069;
    d.prefilter = Controller({f, fp});
    return d;
}

} // namespace posicast::test
