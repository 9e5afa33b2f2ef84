#pragma once
// Excitation programs for identification, usable on any rig: a logarithmic sine sweep over a band, a
// multisine (Schroeder phases, lines evenly spread in log frequency) and a pulse train. Each is a signal
// offset + amplitude * s(t) with |s| <= 1, so the amplitude is the limit the rig sees. Designed at design
// time (validate, designExcitation); an ExcitationWaveform is then evaluated sample by sample in closed
// form, without allocation (the engine's tick runs it as a reference program).

#include "core/control/parameter_range.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace posicast::ident {

enum class ExcitationKind { Sweep, Multisine, Pulses };

// Lines of a multisine.
inline constexpr std::size_t kMultisineLines = 64;

struct ExcitationSettings {
    ExcitationKind kind = ExcitationKind::Sweep;
    double fromHz = 0.3;      // band [Hz], 0 < from < to < fs / 2
    double toHz = 50.0;
    double durationS = 60.0;  // [s], at least four periods of fromHz
    double amplitude = 0.1;   // peak deviation from the offset [the reference's unit], > 0
    double offset = 0.0;      // the level the excitation swings about, and rests at after it
    double pulseWidthS = 0.0; // Pulses: 0 = 1 / (2 toHz); below the period
    double pulsePeriodS = 0.0; // Pulses: 0 = min(5 / fromHz, durationS / 4)

    static constexpr control::Range kBandHz{0.0, 1e4, "Hz", true};           // fromHz, toHz
    static constexpr control::Range kDurationS{0.0, 3600.0, "s", true};
    static constexpr control::Range kAmplitude{0.0, 1e3, "", true};
    static constexpr control::Range kOffset{-1e3, 1e3, ""};
    static constexpr control::Range kPulseTimeS{0.0, 3600.0, "s"};           // pulseWidthS, pulsePeriodS (0: default)

    // The ranges above, from < to, the duration against fromHz, the pulse width against its period; and,
    // when sampleRateHz > 0 (the rig is known), toHz below half the sample rate. Keys as the members are named.
    control::Status validate(double sampleRateHz) const;
};

// Throws std::invalid_argument naming the bad value and its range (validate with a known, positive rate).
void validateExcitation(const ExcitationSettings& settings, double sampleRateHz);

// Samples of the excitation at sampleRateHz: floor(durationS fs).
std::size_t excitationSamples(const ExcitationSettings& settings, double sampleRateHz);

// The one spelling of each kind, in files, events and on the command line: "sweep", "multisine", "pulses".
const char* excitationKindName(ExcitationKind kind);
std::optional<ExcitationKind> parseExcitationKind(std::string_view name);

// An excitation ready to evaluate at any time: fixed-size, trivially copyable, closed-form arithmetic.
struct ExcitationWaveform {
    ExcitationSettings settings{};
    double sweepRateS = 1.0;                        // Sweep: L = T / ln(f1 / f0) [s]
    double pulseWidthS = 0.0, pulsePeriodS = 1.0;   // Pulses, defaults resolved [s]
    std::array<double, kMultisineLines> lineHz{};   // Multisine: distinct lines on the record's grid
    std::uint32_t lineCount = 0;
    double peak = 1.0;                              // Multisine: the sum's largest |value| over the record's samples

    // offset + amplitude s(t) for 0 <= t < durationS [s after the excitation's start]; offset outside
    // (before it, and at rest after it). No allocation, no throw.
    double value(double timeS) const noexcept;
};

// Validates (throws std::invalid_argument as validateExcitation) and designs the waveform for sampleRateHz.
ExcitationWaveform designExcitation(const ExcitationSettings& settings, double sampleRateHz);

// The excitation at every sample k / fs, k = 0 .. durationS fs - 1, within offset +- amplitude.
// Sweep: s = sin(2 pi f0 L (e^{t/L} - 1)), L = T / ln(f1/f0) (Farina's exponential sweep), faded in and out
// over 2 % of T by a raised cosine. Multisine: 64 lines log-spaced over the band on the record's frequency
// grid, Schroeder phases, scaled to peak 1. Pulses: rectangular pulses of pulseWidthS every pulsePeriodS,
// alternating sign.
std::vector<double> excitationSignal(const ExcitationSettings& settings, double sampleRateHz);

} // namespace posicast::ident
