#include "core/ident/spectra.hpp"

#include "core/control/number_text.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

namespace posicast::ident {

using control::numberText;

namespace {

// A real-to-complex FFTW plan of one length with its buffers, released with it.
class RealFft {
public:
    explicit RealFft(std::size_t n)
        : m_n(n), m_in(fftw_alloc_real(n)), m_out(fftw_alloc_complex(n / 2 + 1))
    {
        // FFTW_ESTIMATE: plan at once, no timing runs (a plan is made once per estimate).
        m_plan = fftw_plan_dft_r2c_1d(static_cast<int>(n), m_in, m_out, FFTW_ESTIMATE);
        if (m_plan == nullptr)
            throw std::runtime_error("FFTW: no plan for a transform of " + numberText(double(n)) + " samples");
    }
    ~RealFft()
    {
        fftw_destroy_plan(m_plan);
        fftw_free(m_in);
        fftw_free(m_out);
    }
    RealFft(const RealFft&) = delete;
    RealFft& operator=(const RealFft&) = delete;

    double* input() noexcept { return m_in; }
    void run() noexcept { fftw_execute(m_plan); }
    std::complex<double> bin(std::size_t k) const noexcept { return {m_out[k][0], m_out[k][1]}; }

private:
    std::size_t m_n;
    double* m_in;
    fftw_complex* m_out;
    fftw_plan m_plan = nullptr;
};

std::vector<double> hann(std::size_t n)
{
    // The periodic Hann window (the DFT-even form Welch's estimate uses).
    std::vector<double> w(n);
    for (std::size_t i = 0; i < n; ++i)
        w[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * double(i) / double(n));
    return w;
}

struct Segmenting {
    std::size_t length = 0;
    std::size_t step = 0;
    std::size_t count = 0;
};

Segmenting segmenting(std::size_t samples, double sampleRateHz, const WelchOptions& options)
{
    if (!(sampleRateHz > 0.0) || !std::isfinite(sampleRateHz))
        throw std::invalid_argument("sample rate = " + numberText(sampleRateHz) + " Hz: must be > 0");
    if (!(options.overlap >= 0.0 && options.overlap <= 0.95))
        throw std::invalid_argument("overlap = " + numberText(options.overlap) + ": must be in [0, 0.95]");
    Segmenting s;
    s.length = options.segmentLength != 0 ? options.segmentLength : samples / 4;
    if (s.length < 16)
        throw std::invalid_argument("segment length = " + numberText(double(s.length))
                                    + " samples: must be at least 16 (the record has " + numberText(double(samples)) + ")");
    if (samples < s.length)
        throw std::invalid_argument("record of " + numberText(double(samples)) + " samples: shorter than one segment of "
                                    + numberText(double(s.length)));
    s.step = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(double(s.length) * (1.0 - options.overlap))));
    s.count = 1 + (samples - s.length) / s.step;
    return s;
}

// Accumulates conj(X_a) X_b over segments of the windowed, mean-removed signals.
struct Accumulator {
    std::vector<double> aa, bb;
    std::vector<std::complex<double>> ab;
};

void accumulate(std::span<const double> a, std::span<const double> b, const Segmenting& s, const std::vector<double>& window,
                Accumulator& acc, bool cross)
{
    const std::size_t bins = s.length / 2 + 1;
    acc.aa.assign(bins, 0.0);
    acc.bb.assign(cross ? bins : 0, 0.0);
    acc.ab.assign(cross ? bins : 0, {});
    RealFft fa(s.length);
    std::unique_ptr<RealFft> fb = cross ? std::make_unique<RealFft>(s.length) : nullptr;
    for (std::size_t seg = 0; seg < s.count; ++seg) {
        const std::size_t start = seg * s.step;
        const auto fill = [&](std::span<const double> x, RealFft& f) {
            double mean = 0.0;
            for (std::size_t i = 0; i < s.length; ++i)
                mean += x[start + i];
            mean /= double(s.length);
            for (std::size_t i = 0; i < s.length; ++i)
                f.input()[i] = (x[start + i] - mean) * window[i];
            f.run();
        };
        fill(a, fa);
        if (cross)
            fill(b, *fb);
        for (std::size_t k = 0; k < bins; ++k) {
            const std::complex<double> xa = fa.bin(k);
            acc.aa[k] += std::norm(xa);
            if (cross) {
                const std::complex<double> xb = fb->bin(k);
                acc.bb[k] += std::norm(xb);
                acc.ab[k] += std::conj(xa) * xb;
            }
        }
    }
}

// One-sided density scale: 2 / (fs sum w^2 n_d), the DC and Nyquist bins once.
std::vector<double> densityScale(const Segmenting& s, const std::vector<double>& window, double sampleRateHz)
{
    double power = 0.0;
    for (double w : window)
        power += w * w;
    std::vector<double> scale(s.length / 2 + 1, 2.0 / (sampleRateHz * power * double(s.count)));
    scale.front() *= 0.5;
    if (s.length % 2 == 0)
        scale.back() *= 0.5;
    return scale;
}

} // namespace

std::complex<double> Spectra::frf(std::size_t k) const
{
    return inputPsd[k] > 0.0 ? crossPsd[k] / inputPsd[k] : std::complex<double>{};
}

double Spectra::coherence(std::size_t k) const
{
    const double d = inputPsd[k] * outputPsd[k];
    return d > 0.0 ? std::clamp(std::norm(crossPsd[k]) / d, 0.0, 1.0) : 0.0;
}

double Spectra::frfStandardDeviation(std::size_t k) const
{
    const double g2 = coherence(k);
    if (g2 <= 0.0)
        return std::abs(frf(k)) + 1.0; // no information at this frequency
    return std::sqrt((1.0 - g2) / (2.0 * double(segments) * g2)) * std::abs(frf(k));
}

Spectra welch(std::span<const double> u, std::span<const double> y, double sampleRateHz, const WelchOptions& options)
{
    if (u.size() != y.size())
        throw std::invalid_argument("input of " + numberText(double(u.size())) + " samples and output of "
                                    + numberText(double(y.size())) + ": must be the same length");
    const Segmenting s = segmenting(u.size(), sampleRateHz, options);
    const std::vector<double> window = hann(s.length);
    Accumulator acc;
    accumulate(u, y, s, window, acc, true);
    const std::vector<double> scale = densityScale(s, window, sampleRateHz);
    Spectra out;
    out.sampleRateHz = sampleRateHz;
    out.segmentLength = s.length;
    out.segments = s.count;
    const std::size_t bins = s.length / 2 + 1;
    out.frequencyHz.resize(bins);
    out.inputPsd.resize(bins);
    out.outputPsd.resize(bins);
    out.crossPsd.resize(bins);
    for (std::size_t k = 0; k < bins; ++k) {
        out.frequencyHz[k] = double(k) * sampleRateHz / double(s.length);
        out.inputPsd[k] = acc.aa[k] * scale[k];
        out.outputPsd[k] = acc.bb[k] * scale[k];
        out.crossPsd[k] = acc.ab[k] * scale[k];
    }
    return out;
}

std::vector<double> hannLagWeights(std::size_t segmentLength)
{
    // R_w(m) = sum_n w_n w_{n+m} as the inverse DFT of |W|^2 over 2N points (no wrap-around).
    const std::size_t n = segmentLength, padded = 2 * segmentLength;
    const std::vector<double> window = hann(n);
    RealFft forward(padded);
    std::fill(forward.input(), forward.input() + padded, 0.0);
    std::copy(window.begin(), window.end(), forward.input());
    forward.run();
    std::vector<double> rho(n);
    // |W_k|^2 is real and even: R(m) = (1/2N) sum_k |W_k|^2 cos(2 pi k m / 2N), summed through a real FFT of
    // the power sequence (even, so its DFT is real).
    RealFft backward(padded);
    for (std::size_t k = 0; k < padded; ++k) {
        const std::size_t kk = k <= padded / 2 ? k : padded - k;
        backward.input()[k] = std::norm(forward.bin(kk));
    }
    backward.run();
    const double r0 = backward.bin(0).real();
    for (std::size_t m = 0; m < n; ++m)
        rho[m] = backward.bin(m).real() / r0;
    return rho;
}

std::vector<double> welchPsd(std::span<const double> x, double sampleRateHz, const WelchOptions& options)
{
    const Segmenting s = segmenting(x.size(), sampleRateHz, options);
    const std::vector<double> window = hann(s.length);
    Accumulator acc;
    accumulate(x, x, s, window, acc, false);
    const std::vector<double> scale = densityScale(s, window, sampleRateHz);
    for (std::size_t k = 0; k < acc.aa.size(); ++k)
        acc.aa[k] *= scale[k];
    return acc.aa;
}

} // namespace posicast::ident
