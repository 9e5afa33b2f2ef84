#include "core/ident/recommendation.hpp"

#include "core/control/impulse_shapers.hpp"
#include "core/control/number_text.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace posicast::ident {

using control::numberText;

namespace {

double smoothing(const control::ImpulseSequence& s)
{
    double mean = 0.0, spread = 0.0, sum = s.amplitudeSum();
    for (const control::Impulse& p : s.impulses())
        mean += p.amplitude * p.time / sum;
    for (const control::Impulse& p : s.impulses())
        spread += p.amplitude * (p.time - mean) * (p.time - mean) / sum;
    return std::sqrt(std::max(0.0, spread));
}

std::string percent(double v) { return numberText(std::round(v * 1000.0) / 10.0) + " %"; }

std::string modesText(const std::vector<control::Mode>& modes)
{
    std::string text;
    for (const control::Mode& m : modes)
        text += (text.empty() ? "" : ", ") + numberText(std::round(m.naturalFrequency / (2.0 * std::numbers::pi) * 100.0) / 100.0) + " Hz";
    return text;
}

} // namespace

double residualVibrationAt(const control::ImpulseSequence& sequence, double frequencyHz,
                           const std::vector<IdentifiedMode>& modes, double dampingFactor)
{
    const double w = 2.0 * std::numbers::pi * frequencyHz;
    double zeta = 0.0, distance = 1e300;
    for (const IdentifiedMode& m : modes) {
        const double d = std::abs(std::log(w / m.mode.naturalFrequency));
        if (d < distance) {
            distance = d;
            zeta = m.mode.damping;
        }
    }
    return control::residualVibration(sequence, {w, std::min(0.99, zeta * dampingFactor)});
}

double predictedVibration(const control::ImpulseSequence& sequence, const std::vector<FrfPoint>& measured,
                          const std::vector<IdentifiedMode>& modes, double dampingFactor)
{
    double weighted = 0.0, total = 0.0;
    for (const FrfPoint& p : measured) {
        const double weight = std::norm(p.response);
        const double v = residualVibrationAt(sequence, p.frequencyHz, modes, dampingFactor);
        weighted += weight * v * v;
        total += weight;
    }
    return total > 0.0 ? std::sqrt(weighted / total) : 1.0;
}

std::vector<ShaperCandidate> recommendShapers(const std::vector<FrfPoint>& measured, const std::vector<IdentifiedMode>& modes,
                                              const RecommendationOptions& options)
{
    std::vector<ShaperCandidate> candidates;
    if (modes.empty())
        return candidates;
    // The dominant mode: the largest peak of its own in the fitted response.
    const IdentifiedMode& dominant =
        *std::max_element(modes.begin(), modes.end(), [](const IdentifiedMode& a, const IdentifiedMode& b) { return a.peakGain < b.peakGain; });
    std::vector<std::vector<control::Mode>> designs{{dominant.mode}};
    if (modes.size() > 1) {
        std::vector<control::Mode> all;
        for (const IdentifiedMode& m : modes)
            all.push_back(m.mode);
        designs.push_back(all);
    }
    for (const control::ShaperMethodInfo& info : control::shaperMethods()) {
        if (info.kind != control::ShaperKind::Impulse)
            continue;
        for (const std::vector<control::Mode>& design : designs) {
            const control::ShaperSpec spec{info.method, options.tolerableVibration};
            const std::optional<control::ImpulseSequence> sequence = control::tryDesignShaper(spec, design);
            if (!sequence)
                continue; // a mode outside the method's damping range, or too many impulses
            ShaperCandidate c{spec, design, *sequence, 0.0, sequence->duration(), smoothing(*sequence), 0.0, {}};
            for (double factor : options.dampingFactors)
                c.predictedVibration = std::max(c.predictedVibration, predictedVibration(*sequence, measured, modes, factor));
            candidates.push_back(std::move(c));
        }
    }
    if (candidates.empty())
        return candidates;
    const double best = std::min_element(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
                            return a.predictedVibration < b.predictedVibration;
                        })->predictedVibration;
    const double acceptable = std::max(best * (1.0 + options.closeToBest), best + 0.005);
    std::stable_sort(candidates.begin(), candidates.end(), [&](const ShaperCandidate& a, const ShaperCandidate& b) {
        const bool aOk = a.predictedVibration <= acceptable, bOk = b.predictedVibration <= acceptable;
        if (aOk != bOk)
            return aOk;
        return aOk ? a.durationS < b.durationS : a.predictedVibration < b.predictedVibration;
    });
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        ShaperCandidate& c = candidates[i];
        c.acceptableVibration = acceptable;
        const std::string what = std::string(control::shaperMethodInfo(c.spec.method).title) + " on " + modesText(c.modes)
                                 + ": predicted vibration " + percent(c.predictedVibration) + ", " + numberText(c.durationS) + " s";
        if (c.predictedVibration <= acceptable)
            c.reason = what + (i == 0 ? "; the shortest of the shapers within " + percent(acceptable) + " (lowest: " + percent(best) + ")"
                                      : "; within " + percent(acceptable) + " but longer");
        else
            c.reason = what + "; leaves more than " + percent(acceptable);
    }
    return candidates;
}

} // namespace posicast::ident
