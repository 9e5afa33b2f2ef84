#pragma once
// The specification the QFT tests and benchmarks write most: one kind with a constant limit over a band.
// Header-only, shared by tests/qft, tests/common/qft_pendulum.hpp and bench/qft.

#include "core/qft/specification.hpp"

namespace posicast::test {

// limit as a linear magnitude (fromDb() for a figure in dB), the band in rad/s.
inline qft::Specification bandSpec(qft::SpecKind kind, double fromRadPerSec, double toRadPerSec, double limit)
{
    qft::Specification s;
    s.kind = kind;
    s.fromRadPerSec = fromRadPerSec;
    s.toRadPerSec = toRadPerSec;
    s.limit = limit;
    return s;
}

} // namespace posicast::test
