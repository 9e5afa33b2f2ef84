#include "core/ident/excitation.hpp"

#include "core/control/number_text.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace posicast::ident {

using control::numberText;

void validateExcitation(const ExcitationSettings& s, double fs)
{
    if (!(fs > 0.0))
        throw std::invalid_argument("sample rate = " + numberText(fs) + " Hz: must be > 0");
    if (!(s.fromHz > 0.0 && s.fromHz < s.toHz))
        throw std::invalid_argument("band " + numberText(s.fromHz) + " to " + numberText(s.toHz)
                                    + " Hz: must satisfy 0 < from < to");
    if (!(s.toHz < 0.5 * fs))
        throw std::invalid_argument("upper band edge = " + numberText(s.toHz) + " Hz: must lie below half the sample rate ("
                                    + numberText(0.5 * fs) + " Hz)");
    if (!(s.durationS >= 4.0 / s.fromHz && s.durationS <= 3600.0))
        throw std::invalid_argument("duration = " + numberText(s.durationS) + " s: must be in [" + numberText(4.0 / s.fromHz)
                                    + ", 3600] (four periods of the lowest frequency)");
    if (!(s.amplitude > 0.0 && std::isfinite(s.amplitude) && std::isfinite(s.offset)))
        throw std::invalid_argument("amplitude = " + numberText(s.amplitude) + ": must be > 0");
    if (s.pulseWidthS < 0.0 || s.pulsePeriodS < 0.0 || (s.pulsePeriodS > 0.0 && s.pulseWidthS >= s.pulsePeriodS))
        throw std::invalid_argument("pulse width = " + numberText(s.pulseWidthS) + " s: must be >= 0 and below the period ("
                                    + numberText(s.pulsePeriodS) + " s)");
}

std::size_t excitationLength(const ExcitationSettings& s, double fs)
{
    return static_cast<std::size_t>(std::floor(s.durationS * fs));
}

std::vector<double> excitationSignal(const ExcitationSettings& s, double fs)
{
    validateExcitation(s, fs);
    const std::size_t n = excitationLength(s, fs);
    std::vector<double> x(n, 0.0);
    const double twoPi = 2.0 * std::numbers::pi;
    switch (s.kind) {
    case ExcitationKind::Sweep: {
        const double rate = s.durationS / std::log(s.toHz / s.fromHz); // L [s]
        const double fade = 0.02 * s.durationS;
        for (std::size_t k = 0; k < n; ++k) {
            const double t = double(k) / fs;
            const double edge = std::min({1.0, t / fade, (s.durationS - t) / fade});
            const double taper = 0.5 - 0.5 * std::cos(std::numbers::pi * std::max(0.0, edge));
            x[k] = taper * std::sin(twoPi * s.fromHz * rate * (std::exp(t / rate) - 1.0));
        }
        break;
    }
    case ExcitationKind::Multisine: {
        // Lines on the record's grid (multiples of 1/T), distinct, log-spaced; Schroeder phases for a low crest.
        std::vector<double> lines;
        const double df = 1.0 / s.durationS;
        for (int i = 0; i < 64; ++i) {
            const double f = s.fromHz * std::pow(s.toHz / s.fromHz, double(i) / 63.0);
            const double onGrid = std::max(1.0, std::round(f / df)) * df;
            if (lines.empty() || onGrid > lines.back())
                lines.push_back(onGrid);
        }
        const double count = double(lines.size());
        double peak = 0.0;
        for (std::size_t k = 0; k < n; ++k) {
            const double t = double(k) / fs;
            double v = 0.0;
            for (std::size_t i = 0; i < lines.size(); ++i)
                v += std::cos(twoPi * lines[i] * t - std::numbers::pi * double(i) * double(i + 1) / count);
            x[k] = v;
            peak = std::max(peak, std::abs(v));
        }
        for (double& v : x)
            v /= peak;
        break;
    }
    case ExcitationKind::Pulses: {
        const double width = s.pulseWidthS > 0.0 ? s.pulseWidthS : 0.5 / s.toHz;
        const double period = s.pulsePeriodS > 0.0 ? s.pulsePeriodS : std::min(5.0 / s.fromHz, s.durationS / 4.0);
        for (std::size_t k = 0; k < n; ++k) {
            const double t = double(k) / fs;
            const auto pulse = static_cast<long long>(std::floor(t / period));
            if (t - double(pulse) * period < width)
                x[k] = pulse % 2 == 0 ? 1.0 : -1.0;
        }
        break;
    }
    }
    for (double& v : x)
        v = s.offset + s.amplitude * v;
    return x;
}

} // namespace posicast::ident
