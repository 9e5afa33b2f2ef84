#pragma once
// Welch's averaged periodogram: auto- and cross-spectra of an input u and an output y, the H1 estimate of
// the frequency response H = S_uy / S_uu with its coherence, and one-sided power spectral densities.
// Design-time code (allocates; throws std::invalid_argument naming the bad value).

#include <complex>
#include <span>
#include <vector>

namespace posicast::ident {

struct WelchOptions {
    // Samples per segment; 0 = a quarter of the record (seven segments at 50 % overlap), at least 16.
    std::size_t segmentLength = 0;
    double overlap = 0.5; // fraction of a segment shared with the next, in [0, 0.95]
};

// One-sided spectra at frequencies k fs / N (k = 0 .. N/2), Hann window, each segment's mean removed.
// Densities: [unit^2 / Hz]; S_uy = E[conj(U) Y] so that H1 = S_uy / S_uu.
struct Spectra {
    double sampleRateHz = 0.0;
    std::size_t segmentLength = 0;
    std::size_t segments = 0;              // averaged segments (n_d)
    std::vector<double> frequencyHz;
    std::vector<double> inputPsd;          // S_uu
    std::vector<double> outputPsd;         // S_yy
    std::vector<std::complex<double>> crossPsd; // S_uy

    std::complex<double> frf(std::size_t k) const;  // H1 = S_uy / S_uu (0 where S_uu = 0)
    double coherence(std::size_t k) const;          // |S_uy|^2 / (S_uu S_yy), in [0, 1]
    // The standard deviation of |H1| from n_d segments: sqrt((1 - g^2) / (2 n_d g^2)) |H1|
    // (Bendat & Piersol, Random Data, 4th ed., Table 9.6).
    double frfStandardDeviation(std::size_t k) const;
};

// Throws for u and y of different lengths, fewer samples than one segment, sampleRateHz <= 0, an
// overlap outside [0, 0.95] or a segment shorter than 16 samples.
Spectra welch(std::span<const double> u, std::span<const double> y, double sampleRateHz, const WelchOptions& options = {});

// The normalised autocorrelation of the Hann window of N samples, rho(m) = R_w(m) / R_w(0), m = 0 .. N-1.
std::vector<double> hannLagWeights(std::size_t segmentLength);

// The one-sided PSD of a single signal by the same estimator [unit^2 / Hz], at Spectra::frequencyHz.
std::vector<double> welchPsd(std::span<const double> x, double sampleRateHz, const WelchOptions& options = {});

} // namespace posicast::ident
