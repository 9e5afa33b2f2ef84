#include "core/ident/excitation.hpp"

#include "core/control/enum_names.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace posicast::ident {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Pulses: the width and the period with their defaults resolved [s].
double pulseWidth(const ExcitationSettings& s) { return s.pulseWidthS > 0.0 ? s.pulseWidthS : 0.5 / s.toHz; }
double pulsePeriod(const ExcitationSettings& s)
{
    return s.pulsePeriodS > 0.0 ? s.pulsePeriodS : std::min(5.0 / s.fromHz, s.durationS / 4.0);
}

// The multisine's sum of cosines before it is scaled to peak 1: Schroeder phases pi i (i + 1) / N.
double multisineSum(const ExcitationWaveform& w, double t) noexcept
{
    const double count = double(w.lineCount);
    double v = 0.0;
    for (std::uint32_t i = 0; i < w.lineCount; ++i)
        v += std::cos(kTwoPi * w.lineHz[i] * t - std::numbers::pi * double(i) * double(i + 1) / count);
    return v;
}

} // namespace

control::Status ExcitationSettings::validate(double sampleRateHz) const
{
    using control::checkRange;
    using control::message;
    using control::Status;
    if (Status s = control::firstFailure({checkRange("fromHz", fromHz, kBandHz), checkRange("toHz", toHz, kBandHz),
                                          checkRange("durationS", durationS, kDurationS),
                                          checkRange("amplitude", amplitude, kAmplitude), checkRange("offset", offset, kOffset),
                                          checkRange("pulseWidthS", pulseWidthS, kPulseTimeS),
                                          checkRange("pulsePeriodS", pulsePeriodS, kPulseTimeS)});
        !s)
        return s;
    if (!(fromHz < toHz))
        return Status::failure("toHz", message(toHz, " Hz must be above fromHz (", fromHz, " Hz)"));
    if (sampleRateHz > 0.0 && !(toHz < 0.5 * sampleRateHz))
        return Status::failure("toHz", message(toHz, " Hz must lie below half the rig's sample rate (", 0.5 * sampleRateHz,
                                               " Hz of ", sampleRateHz, " Hz)"));
    if (durationS < 4.0 / fromHz)
        return Status::failure("durationS", message(durationS, " s is shorter than four periods of fromHz (", 4.0 / fromHz, " s)"));
    if (kind == ExcitationKind::Pulses && !(pulseWidth(*this) < pulsePeriod(*this)))
        return Status::failure("pulseWidthS", message(pulseWidth(*this), " s must be below the pulse period (",
                                                      pulsePeriod(*this), " s)"));
    return {};
}

void validateExcitation(const ExcitationSettings& settings, double sampleRateHz)
{
    if (!(sampleRateHz > 0.0))
        throw std::invalid_argument(control::message("sample rate = ", sampleRateHz, " Hz: must be > 0"));
    settings.validate(sampleRateHz).orThrow();
}

std::size_t excitationSamples(const ExcitationSettings& settings, double sampleRateHz)
{
    return static_cast<std::size_t>(std::floor(settings.durationS * sampleRateHz));
}

constexpr control::EnumName<ExcitationKind> kExcitationKindNames[] = {
    {ExcitationKind::Sweep, "sweep"}, {ExcitationKind::Multisine, "multisine"}, {ExcitationKind::Pulses, "pulses"}};

const char* excitationKindName(ExcitationKind kind)
{
    return control::enumName(kExcitationKindNames, kind, "");
}

std::optional<ExcitationKind> parseExcitationKind(std::string_view name)
{
    return control::enumFromName(kExcitationKindNames, name);
}

double ExcitationWaveform::value(double t) const noexcept
{
    const ExcitationSettings& s = settings;
    if (!(t >= 0.0 && t < s.durationS))
        return s.offset;
    double unit = 0.0;   // s(t), |s| <= 1
    switch (s.kind) {
    case ExcitationKind::Sweep: {
        const double fade = 0.02 * s.durationS;
        const double edge = std::min({1.0, t / fade, (s.durationS - t) / fade});
        const double taper = 0.5 - 0.5 * std::cos(std::numbers::pi * std::max(0.0, edge));
        unit = taper * std::sin(kTwoPi * s.fromHz * sweepRateS * (std::exp(t / sweepRateS) - 1.0));
        break;
    }
    case ExcitationKind::Multisine:
        unit = multisineSum(*this, t) / peak;
        break;
    case ExcitationKind::Pulses: {
        const double pulse = std::floor(t / pulsePeriodS);
        if (t - pulse * pulsePeriodS < pulseWidthS)
            unit = std::fmod(pulse, 2.0) == 0.0 ? 1.0 : -1.0;
        break;
    }
    }
    return s.offset + s.amplitude * unit;
}

ExcitationWaveform designExcitation(const ExcitationSettings& s, double fs)
{
    validateExcitation(s, fs);
    ExcitationWaveform w;
    w.settings = s;
    w.sweepRateS = s.durationS / std::log(s.toHz / s.fromHz);
    w.pulseWidthS = pulseWidth(s);
    w.pulsePeriodS = pulsePeriod(s);
    if (s.kind == ExcitationKind::Multisine) {
        // Lines on the record's grid (multiples of 1/T), distinct, log-spaced; Schroeder phases for a low crest.
        const double df = 1.0 / s.durationS;
        for (std::size_t i = 0; i < kMultisineLines; ++i) {
            const double f = s.fromHz * std::pow(s.toHz / s.fromHz, double(i) / double(kMultisineLines - 1));
            const double onGrid = std::max(1.0, std::round(f / df)) * df;
            if (w.lineCount == 0 || onGrid > w.lineHz[w.lineCount - 1])
                w.lineHz[w.lineCount++] = onGrid;
        }
        // Scaled to peak 1 over the samples the rig sees.
        double peak = 0.0;
        const std::size_t n = excitationSamples(s, fs);
        for (std::size_t k = 0; k < n; ++k)
            peak = std::max(peak, std::abs(multisineSum(w, double(k) / fs)));
        w.peak = peak > 0.0 ? peak : 1.0;
    }
    return w;
}

std::vector<double> excitationSignal(const ExcitationSettings& settings, double fs)
{
    const ExcitationWaveform w = designExcitation(settings, fs);
    std::vector<double> x(excitationSamples(settings, fs));
    for (std::size_t k = 0; k < x.size(); ++k)
        x[k] = w.value(double(k) / fs);
    return x;
}

} // namespace posicast::ident
