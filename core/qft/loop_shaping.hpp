#pragma once
// Automatic loop shaping: the controller G of a given structure (controller_structure.hpp) that meets every
// bound of the design at every constraint frequency (the design frequencies and a grid between them),
// keeps every sampled plant closed-loop stable, and has the lowest high-frequency gain lim |s^r G(s)|
// (the cost of feedback). NLopt: a global stage (ISRES, constrained evolution strategy) over the
// parameter box, then a local refinement (COBYLA) of the best point, from the current G or from scratch.
// A G that then fails the dense family check between constraint frequencies adds the failing frequency
// to the constraints and is refined again.

#include "core/qft/controller_structure.hpp"
#include "core/qft/design.hpp"

#include <functional>

namespace posicast::qft {

struct LoopShapingProgress {
    const char* stage;                 // "global", "local"
    int evaluations;
    bool feasible;                     // a feasible G has been found
    double bestHighFrequencyGain;      // of the best feasible G so far (inf before)
};

struct LoopShapingOptions {
    ControllerStructure structure;     // of G
    bool fromCurrent = false;          // start from design.controller (it must have this structure)
    int globalEvaluations = 30000;
    int localEvaluations = 6000;
    int pointsPerDecade = 10;          // the constraint grid between design frequencies
    double requiredMarginDb = 0.05;    // every bound met with this much room
    double stabilityMarginPerS = 0.01; // every closed-loop pole's real part <= -this [1/s]
    unsigned seed = 1;                 // of the global stage: the same seed, the same G
    // Called every few hundred evaluations; return false to cancel (the best G so far is returned).
    std::function<bool(const LoopShapingProgress&)> progress;
};

struct LoopShapingResult {
    Controller controller;
    bool feasible = false;             // every constraint met (bounds with the margin, stability)
    bool cancelled = false;
    double highFrequencyGain = 0.0;    // lim |s^r G(s)|
    double worstBoundMarginDb = 0.0;   // min over constraint frequencies of L0's margin against the bound
    double maxRealPart = 0.0;          // of the closed-loop poles of every plant [1/s]
    int evaluations = 0;
    int evaluationsToFirstFeasible = -1;
    double secondsToFirstFeasible = -1.0;
    double seconds = 0.0;
    std::vector<double> constraintFrequencies;  // [rad/s], the dense-check additions included
};

LoopShapingResult shapeLoop(const Design& design, const LoopShapingOptions& options);

} // namespace posicast::qft
