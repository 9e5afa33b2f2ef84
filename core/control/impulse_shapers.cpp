#include "core/control/impulse_shapers.hpp"

#include "core/control/number_text.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace posicast::control {

namespace {

ImpulseSequence designUnchecked(const ShaperSpec& spec, const Mode& mode)
{
    return shaperMethodInfo(spec.method).designMode(mode, spec);
}

} // namespace

ImpulseSequence designZvDn(const Mode& mode, int derivatives)
{
    validateMode(mode);
    if (derivatives < 0 || derivatives > kMaxDerivatives)
        throw std::invalid_argument("derivatives = " + control::numberText(derivatives) + ": must be in [0, "
                                    + control::numberText(kMaxDerivatives) + "]");
    return zvDnImpulses(mode, derivatives);
}

ImpulseSequence designZv(const Mode& mode) { return designZvDn(mode, 0); }
ImpulseSequence designZvd(const Mode& mode) { return designZvDn(mode, 1); }
ImpulseSequence designZvdd(const Mode& mode) { return designZvDn(mode, 2); }

ImpulseSequence designEi(const Mode& mode, double tolerableVibration)
{
    const ShaperSpec spec{ShaperMethod::Ei, tolerableVibration};
    validateShaper(spec, mode);
    return designUnchecked(spec, mode);
}

std::optional<ImpulseSequence> tryDesignShaper(const ShaperSpec& spec, std::span<const Mode> modes) noexcept
{
    if (modes.empty())
        return std::nullopt;
    ImpulseSequence result;
    try {
        for (const Mode& mode : modes) {
            if (checkShaper(spec, mode) != ShaperProblem::None)
                return std::nullopt;
            if (!ImpulseSequence::tryConvolve(result, designUnchecked(spec, mode), result))
                return std::nullopt;
        }
    } catch (const std::invalid_argument&) {
        return std::nullopt;   // a design program that found no sequence (SI): designShaper() says why
    }
    return result;
}

ImpulseSequence designShaper(const ShaperSpec& spec, std::span<const Mode> modes)
{
    if (modes.empty())
        throw std::invalid_argument("shaper: no mode to design for");
    ImpulseSequence result;
    for (const Mode& mode : modes) {
        validateShaper(spec, mode);
        result = convolve(result, designUnchecked(spec, mode));
    }
    return result;
}

ImpulseSequence designShaper(const ShaperSpec& spec, const Mode& mode) { return designShaper(spec, {&mode, 1}); }

DelayedInputShaper DelayedInputShaper::design(const Mode& mode)
{
    validateMode(mode);
    const double k = halfPeriodDecay(mode);
    return {1.0 / (1.0 + k), k / (1.0 + k), halfPeriod(mode)};
}

std::vector<std::complex<double>> DelayedInputShaper::zeros(int pairs) const
{
    if (!(delay > 0.0 && std::isfinite(delay)))
        throw std::invalid_argument("T = " + numberText(delay) + " s: the delay must be a finite number > 0");
    if (!(k1 / k2 > 0.0 && std::isfinite(k1 / k2)))
        throw std::invalid_argument("K1/K2 = " + numberText(k1 / k2) + ": must be finite and > 0 for the zeros of Eq. 8");
    const double sigma = -std::log(k1 / k2) / delay; // Eq. 8
    std::vector<std::complex<double>> result;
    for (int p = 0; p < pairs; ++p) {
        const double omega = (2 * p + 1) * std::numbers::pi / delay;
        result.emplace_back(sigma, omega);
        result.emplace_back(sigma, -omega);
    }
    return result;
}

ImpulseSequence DelayedInputShaper::sequence() const
{
    if (delay == 0.0)
        return ImpulseSequence{{0.0, k1 + k2}};
    return ImpulseSequence{{0.0, k1}, {delay, k2}};
}

double residualVibration(const ImpulseSequence& sequence, const Mode& mode) noexcept
{
    const double decay = mode.damping * mode.naturalFrequency; // zeta omega [1/s]
    const double omegaD = dampedFrequency(mode);
    const double tn = sequence.duration();
    std::complex<double> sum = 0.0;
    for (const Impulse& p : sequence.impulses()) // e^{-zeta omega t_n} folded into each term against overflow
        sum += p.amplitude * std::exp(decay * (p.time - tn)) * std::polar(1.0, omegaD * p.time);
    return std::abs(sum) / std::abs(sequence.amplitudeSum());
}

std::vector<SensitivityPoint> sensitivityCurve(const ImpulseSequence& sequence, const Mode& design, double from,
                                               double to, int points)
{
    validateMode(design);
    if (!(std::isfinite(from) && from > 0.0))
        throw std::invalid_argument("from = " + numberText(from) + ": the first frequency ratio must be > 0");
    if (!(std::isfinite(to) && to >= from))
        throw std::invalid_argument("to = " + numberText(to) + ": the last frequency ratio must be >= from");
    if (points < 1 || (points == 1 && to != from) || points > 1000000)
        throw std::invalid_argument("points = " + control::numberText(points)
                                    + ": need 2 to 1000000 points (1 only when from = to)");
    std::vector<SensitivityPoint> curve;
    curve.reserve(static_cast<std::size_t>(points));
    for (int i = 0; i < points; ++i) {
        const double ratio = points == 1 ? from : from + (to - from) * i / (points - 1);
        curve.push_back({ratio, residualVibration(sequence, {ratio * design.naturalFrequency, design.damping})});
    }
    return curve;
}

} // namespace posicast::control
