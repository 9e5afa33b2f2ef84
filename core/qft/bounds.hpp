#pragma once
// QFT bounds on the Nichols chart: for each design frequency and spec, the set of nominal loop gains
// |L0| [dB] that meet the spec for every plant of the template, per open-loop phase on -360..0 deg.
// Each spec is a quadratic inequality a g^2 + b g + c >= 0 in g = |L0| per template point and phase
// (DESIGN.md "QFT", the table of a, b, c); solved exactly, intersected over points, pairs and specs.

#include "core/control/parameter_range.hpp"
#include "core/qft/specification.hpp"

#include <complex>
#include <memory>
#include <vector>

namespace posicast::qft {

// The template at one frequency: P0(j omega) and P_i(j omega); q_i = P_i/P0 = r_i e^{j theta_i}.
struct FrequencyTemplate {
    double omegaRadPerSec = 0.0;
    std::complex<double> nominal{1.0, 0.0};
    std::vector<std::complex<double>> plants;
};

// An allowed range of |L0|: loDb may be -inf (g = 0), hiDb +inf.
struct GainInterval {
    double loDb;
    double hiDb;
};
using GainSet = std::vector<GainInterval>;  // sorted, disjoint; empty: no gain meets the spec here

enum class BoundShape {
    Unconstrained,  // every |L0| is allowed at every phase
    Lower,          // single-valued: |L0| >= b(phi) where constrained
    Upper,          // single-valued: |L0| <= b(phi)
    Closed,         // a closed forbidden region (typically around -180 deg, 0 dB): |L0| outside [b1, b2]
    Empty,          // no |L0| at any phase: no LTI controller meets this at this frequency
    Mixed,          // anything else (e.g. intersections that are empty at some phases only)
};
const char* boundShapeName(BoundShape shape);

struct Bound {
    double omegaRadPerSec = 0.0;
    int spec = -1;                   // index of the spec in the design; -1 for the intersection of all
    std::vector<double> phasesDeg;   // -360 .. 0
    std::vector<GainSet> allowed;    // one per phase
    BoundShape shape = BoundShape::Unconstrained;
};

// Allowed |L0| at one phase [deg], solved exactly (no phase grid): the margin of a loop is measured here.
GainSet allowedGains(const Specification& spec, const FrequencyTemplate& tmpl, double phaseDeg);

// The same for many phases of one spec and template: the phase-independent part is prepared once (for
// an optimiser that asks at every step). Keeps copies of spec and template; not for concurrent use.
class BoundSolver {
public:
    BoundSolver(const Specification& spec, const FrequencyTemplate& tmpl);
    BoundSolver(BoundSolver&&) noexcept;
    BoundSolver& operator=(BoundSolver&&) noexcept;
    ~BoundSolver();
    GainSet allowedAt(double phaseDeg) const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

// The bounds' phase step [deg]: finer than 0.1 deg only multiplies the work (3600 phases per bound).
inline constexpr control::Range kPhaseStepDeg{0.1, 10.0, "deg"};

// The phase grid -360, -360 + step, ..., 0 [deg]; throws unless the step is in kPhaseStepDeg.
std::vector<double> phaseGridDeg(double phaseStepDeg);

// The bound on the phase grid -360, -360 + step, ..., 0 [deg].
Bound computeBound(const Specification& spec, const FrequencyTemplate& tmpl, double phaseStepDeg, int specIndex);

GainSet intersect(const GainSet& a, const GainSet& b);
// The intersection of bounds at one frequency (all on the same phase grid); spec = -1.
Bound intersectBounds(const std::vector<Bound>& bounds);
BoundShape classifyBound(const std::vector<GainSet>& allowed);

// Signed distance [dB] of gainDb from the edge of the allowed set: > 0 inside (room to the nearest edge),
// < 0 outside (how far to the nearest allowed gain), -inf when the set is empty, +inf when unconstrained.
double marginDb(const GainSet& allowed, double gainDb);

// Phase of z in degrees on -360..0 (the Nichols chart's window).
double nicholsPhaseDeg(std::complex<double> z);

} // namespace posicast::qft
