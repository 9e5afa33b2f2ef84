#pragma once
// Excitation programs for identification, usable on any rig: a logarithmic sine sweep over a band, a
// multisine (Schroeder phases, lines evenly spread in log frequency) and a pulse train. Each is a signal
// offset + amplitude * s(t) with |s| <= 1, so the amplitude is the limit the rig sees. Design-time code.

#include <cstddef>
#include <vector>

namespace posicast::ident {

enum class ExcitationKind { Sweep, Multisine, Pulses };

struct ExcitationSettings {
    ExcitationKind kind = ExcitationKind::Sweep;
    double fromHz = 0.3;      // band [Hz], 0 < from < to < fs / 2
    double toHz = 50.0;
    double durationS = 60.0;  // [s]
    double amplitude = 0.1;   // peak deviation from the offset [the reference's unit], > 0
    double offset = 0.0;      // the level the excitation swings about
    double pulseWidthS = 0.0; // Pulses: 0 = 1 / (2 toHz)
    double pulsePeriodS = 0.0; // Pulses: 0 = 5 / fromHz... at most durationS / 4
};

// Throws std::invalid_argument naming the bad value and its range.
void validateExcitation(const ExcitationSettings& settings, double sampleRateHz);

// The excitation's samples at fs: floor(durationS fs).
std::size_t excitationLength(const ExcitationSettings& settings, double sampleRateHz);

// The excitation at every sample k / fs, k = 0 .. durationS fs - 1, within offset +- amplitude.
// Sweep: s = sin(2 pi f0 L (e^{t/L} - 1)), L = T / ln(f1/f0) (Farina's exponential sweep), faded in and out
// over 2 % of T. Multisine: 64 lines log-spaced over the band on the record's frequency grid, Schroeder
// phases, scaled to peak 1. Pulses: rectangular pulses of pulseWidthS every pulsePeriodS, alternating sign.
std::vector<double> excitationSignal(const ExcitationSettings& settings, double sampleRateHz);

} // namespace posicast::ident
