#pragma once
// The verdict on a QFT design, in one report: every spec at every design frequency and on the dense grid
// between them (pass/fail and margin), L0's margins against the exact bounds, closed-loop stability of
// every plant of the family, and whether the design passes. posicast-cli qft check prints it; the
// designer window shows it. Nothing else decides pass or fail.

#include "core/qft/analysis.hpp"

#include <cstddef>
#include <vector>

namespace posicast::qft {

struct Evaluation {
    std::vector<CheckRow> atDesignFrequencies;   // familyCheck on design.frequencies
    std::vector<BoundMargin> boundMargins;       // L0 against each spec's exact bound there
    int densePointsPerDecade = 0;
    std::vector<CheckRow> dense;                 // familyCheck on the dense grid over the specs' range
    std::vector<CheckRow> denseWorst;            // the dense grid's worst point of each (spec, quantity)
    std::vector<StabilityResult> stability;      // one per sampled plant
    std::size_t stablePlants = 0;
    double maxRealPart = 0.0;                    // largest closed-loop pole real part over the family [1/s]
    // Every failing row (design frequencies and dense grid), smallest margin first.
    std::vector<CheckRow> failing;

    bool stable() const { return stablePlants == stability.size(); }
    // The verdict: every spec met at the design frequencies and on the dense grid, every plant stable.
    bool pass() const { return failing.empty() && stable(); }
    // L0's bound margin for a design-frequency row; nullptr for the prefilter band (it has no bound).
    const BoundMargin* boundMarginOf(const CheckRow& row) const;
    // About eight time constants of the family's slowest closed-loop pole [s] (10 s if none is
    // found), clamped to [0.01, 1000] s: how long a step response must run to settle.
    double settlingHorizonS() const;
};

// Throws std::invalid_argument (Design::validate's message) for a design that cannot be evaluated.
Evaluation evaluate(const Design& design, int densePointsPerDecade = 50);

} // namespace posicast::qft
