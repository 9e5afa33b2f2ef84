#pragma once
// A parametric modal fit of a measured frequency response: a discrete-time rational model in partial
// fractions, H(z) = sum_i c_i / (z - a_i) + d, fitted by vector fitting (the Sanathanan-Koerner iteration
// in a partial-fraction basis: B. Gustavsen, A. Semlyen, "Rational approximation of frequency domain
// responses by vector fitting", IEEE Trans. Power Delivery 14(3), 1999), then refined by Levenberg-Marquardt
// on the weighted least-squares error, whose Jacobian gives each parameter's covariance. The model order
// is chosen by the Bayesian information criterion. Poles map to continuous time exactly, s = fs ln z
// (a zero-order-hold input has the poles e^{pT}), so each underdamped pair is a mode (omega_n, zeta) with a
// standard deviation. Half-power damping is the cross-check on isolated peaks. Design-time code.

#include "core/control/mode.hpp"
#include "core/ident/spectra.hpp"

#include <complex>
#include <optional>
#include <vector>

namespace posicast::ident {

struct FrfPoint {
    double frequencyHz = 0.0;
    std::complex<double> response;
    double standardDeviation = 1.0; // of the response, the fit's weight is its inverse
    std::size_t bin = 0;            // its index in the Welch spectra it came from (k: f = k fs / N)
};

// What Welch's estimate does to a response: for an input whose spectrum is smooth over a bin, the expected
// H1 is the DFT of the impulse response tapered by the window's normalised autocorrelation rho(m)
// (E[conj(U_w) Y_w] = s^2 sum_m h_m R_w(m) e^{-j w m}), which widens lightly damped peaks. The final fit
// compares that tapered model with the estimate, so the damping is not biased by the segment length.
struct WelchTaper {
    std::size_t segmentLength = 0;  // N
    std::vector<double> lagWeights; // rho(m) = R_w(m) / R_w(0), m = 0 .. N-1
};

struct ModalFitOptions {
    double fromHz = 0.0;          // the band the fit uses; 0 = above DC
    double toHz = 0.0;            // 0 = up to 0.45 fs
    int maxModes = 6;             // the largest number of complex pole pairs tried
    double minimumCoherence = 0.2; // bins of lower coherence are left out
    double maximumDamping = 0.5;  // pole pairs damped more than this are background, not modes
    double minimumDamping = 0.002; // pairs below are lines on the unit circle (periodic disturbances), dropped
    double maximumRelativeSigma = 0.05; // a pair whose omega_n is less certain than this is dropped
    int iterations = 30;          // vector-fitting iterations per order
};

struct IdentifiedMode {
    control::Mode mode;                   // omega_n [rad/s], zeta [-]
    double naturalFrequencySigma = 0.0;   // one standard deviation of omega_n [rad/s]
    double dampingSigma = 0.0;            // one standard deviation of zeta [-]
    double peakGain = 0.0;                // |c| / (1 - |a|): the mode's own peak in the fitted response
    std::optional<double> halfPowerDamping; // (f2 - f1) / (2 f_peak) on the measured |H|, isolated peaks only

    double frequencyHz() const noexcept;
};

struct ModalFit {
    std::vector<IdentifiedMode> modes;    // ascending in omega_n
    int polePairs = 0;                    // the chosen order
    int realPoles = 0;
    double normalisedError = 0.0;         // weighted RMS residual (about 1 when the noise model is right)
    std::size_t points = 0;               // FRF points used
    double sampleRateHz = 0.0;
    std::vector<std::complex<double>> poles;  // z-domain, a_i (pairs listed once, upper half plane)
    std::vector<std::complex<double>> residues;
    double direct = 0.0;                  // d

    std::complex<double> response(double frequencyHz) const; // the fitted H at e^{j 2 pi f / fs}
};

// The points of an H1 estimate in a band with coherence at least options.minimumCoherence.
std::vector<FrfPoint> frfPoints(const Spectra& spectra, const ModalFitOptions& options);

// Throws std::invalid_argument for fewer points than the smallest model needs, a bad band or rate. With a
// taper (points from Welch spectra), the final refinement fits the tapered model.
ModalFit fitModes(const std::vector<FrfPoint>& points, double sampleRateHz, const ModalFitOptions& options = {},
                  const WelchTaper* taper = nullptr);
ModalFit fitModes(const Spectra& spectra, const ModalFitOptions& options = {});

// Half-power damping of the peak nearest to frequencyHz on |H| of points (ascending frequencies): the
// peak's bin, the two -3 dB crossings (interpolated linearly) found before |H| rises above the peak again.
std::optional<double> halfPowerDamping(const std::vector<FrfPoint>& points, double frequencyHz);

} // namespace posicast::ident
