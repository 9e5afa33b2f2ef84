#include "core/qft/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace posicast::qft {

Evaluation evaluate(const Design& design, int densePointsPerDecade)
{
    Evaluation e;
    e.atDesignFrequencies = familyCheck(design, design.frequencies);
    e.boundMargins = boundMargins(design);
    e.densePointsPerDecade = densePointsPerDecade;
    e.dense = denseFamilyCheck(design, densePointsPerDecade);
    for (const CheckRow& r : e.dense) {
        auto it = std::find_if(e.denseWorst.begin(), e.denseWorst.end(),
                               [&](const CheckRow& w) { return w.spec == r.spec && w.quantity == r.quantity; });
        if (it == e.denseWorst.end())
            e.denseWorst.push_back(r);
        else if (r.marginDb < it->marginDb)
            *it = r;
    }
    e.stability = closedLoopStability(design);
    e.maxRealPart = -std::numeric_limits<double>::infinity();
    for (const StabilityResult& s : e.stability) {
        e.stablePlants += s.stable ? 1 : 0;
        e.maxRealPart = std::max(e.maxRealPart, s.maxRealPart);
    }
    for (const std::vector<CheckRow>* rows : {&e.atDesignFrequencies, &e.dense})
        for (const CheckRow& r : *rows)
            if (!r.pass())
                e.failing.push_back(r);
    std::stable_sort(e.failing.begin(), e.failing.end(),
                     [](const CheckRow& a, const CheckRow& b) { return a.marginDb < b.marginDb; });
    return e;
}

const BoundMargin* Evaluation::boundMarginOf(const CheckRow& row) const
{
    if (row.quantity == CheckQuantity::PrefilterBand)
        return nullptr;
    for (const BoundMargin& m : boundMargins)
        if (m.spec == row.spec && m.omegaRadPerSec == row.omegaRadPerSec)
            return &m;
    return nullptr;
}

double Evaluation::settlingHorizonS() const
{
    double slowest = std::numeric_limits<double>::infinity();   // |Re p| of the slowest pole [1/s]
    for (const StabilityResult& s : stability)
        for (const auto& pole : s.poles)
            if (std::abs(pole.real()) > 1e-9)
                slowest = std::min(slowest, std::abs(pole.real()));
    return std::isfinite(slowest) ? std::clamp(8.0 / slowest, 0.01, 1000.0) : 10.0;
}

} // namespace posicast::qft
