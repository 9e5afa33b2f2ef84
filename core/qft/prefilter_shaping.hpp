#pragma once
// Automatic prefilter shaping: F of a given (or the lowest sufficient) order such that
// |alpha| <= |F T_i| <= |beta| for every plant of the family over every tracking spec's range
// (seed 001 Eq. 5), with G fixed. Only |F| matters (F is minimum phase), so on a frequency grid the
// band turns into bounds on |F| [dB]: lo = |alpha| - min_i |T_i|, hi = |beta| - max_i |T_i|. F's shape
// (its poles and zeros) is searched by a multistart of NLopt's Sbplx; the best gain of a shape is exact
// (half-way between its worst excursions above lo and below hi).

#include "core/qft/controller_structure.hpp"
#include "core/qft/design.hpp"

#include <functional>
#include <vector>

namespace posicast::qft {

struct PrefilterShapingProgress {
    int order;               // of the structure being fitted
    int starts;              // multistart runs done so far, over every structure
    double bestMarginDb;     // of the best F so far (-inf before the first structure is done)
};

struct PrefilterShapingOptions {
    int order = -1;             // F's pole count; -1: the lowest of 0..maxOrder that keeps the band
    int maxOrder = 4;
    int pointsPerDecade = 100;  // the fit grid (with the design frequencies and the check's 50/decade grid)
    double requiredMarginDb = 0.02;  // the band margin an order must reach to count as sufficient
    int startsPerStructure = 12;
    // Called after every multistart run; return false to cancel (the best F so far is returned, or the
    // design's own F when no structure was finished).
    std::function<bool(const PrefilterShapingProgress&)> progress;
};

struct PrefilterStructureResult {
    ControllerStructure structure;
    double marginDb;  // min over the grid of the distance inside the band (< 0: the worst violation)
};

struct PrefilterShapingResult {
    Controller prefilter;
    ControllerStructure structure;
    double marginDb = 0.0;  // of the chosen F on the fit grid
    bool feasible = false;  // marginDb >= requiredMarginDb
    bool cancelled = false;
    std::vector<PrefilterStructureResult> tried;  // the best of every structure tried, in order
};

// The band on |F| over the grid: omega [rad/s], lo and hi [dB]. Throws std::invalid_argument when the
// design has no tracking spec.
struct PrefilterBandPoint {
    double omegaRadPerSec;
    double loDb;
    double hiDb;
};
std::vector<PrefilterBandPoint> prefilterBand(const Design& design, int pointsPerDecade);

PrefilterShapingResult shapePrefilter(const Design& design, const PrefilterShapingOptions& options = {});

} // namespace posicast::qft
