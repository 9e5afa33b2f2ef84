#pragma once
// The IIR filter family (in the manner of the iir1 library): coefficients apart from state, every filter
// run as a cascade of second-order sections in direct form II transposed, designers that return
// coefficients.
//
//  - SecondOrderSection: the coefficients of one section b(z^-1)/a(z^-1) of order <= 2, a0 = 1.
//  - Sos: a cascade of sections at a sample period, as the designers return it (design time, any length).
//  - FixedSos<N> / SosFilter<N>: the same cascade in fixed arrays for the real-time path: trivially
//    copyable (it crosses the command queue), step() never allocates, and a new design with the same
//    number of sections swaps in keeping the state (no jump at rest).
//  - Designers: butterworthLowPass, tustin (optionally prewarped), zoh, and sections() for any discrete
//    transfer function or zero/pole/gain.
//  - Zero-phase (forward-backward) filtering of a whole record is in zero_phase_filter.hpp.
//
// Why sections: a transfer function of order n in one piece needs its coefficients to many more digits
// than its roots (a 10th-order Butterworth at fc/fs = 0.05 loses about seven digits); a cascade of
// second-order sections keeps each root pair's digits and is the usual realisation (MATLAB's and scipy's
// sos). Why direct form II transposed: two state values per section (the minimum), five multiplies, and
// the same state convention as scipy.signal.sosfilt, so tests and start-up states (sosfilt_zi) compare.

#include "core/control/lti.hpp"
#include "core/control/number_text.hpp"

#include <array>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace posicast::control {

// y = (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2) u. A first-order section has b2 = a2 = 0.
struct SecondOrderSection {
    double b0 = 1.0, b1 = 0.0, b2 = 0.0;
    double a1 = 0.0, a2 = 0.0;

    friend bool operator==(const SecondOrderSection&, const SecondOrderSection&) = default;
};

// The two state values of one section.
using SectionState = std::array<double, 2>;

// One sample through one section, direct form II transposed: y = b0 u + s0, s0 = b1 u - a1 y + s1,
// s1 = b2 u - a2 y. The only realisation of a recursive filter in Posicast.
inline double stepSection(const SecondOrderSection& c, SectionState& s, double u) noexcept
{
    const double y = c.b0 * u + s[0];
    s[0] = c.b1 * u - c.a1 * y + s[1];
    s[1] = c.b2 * u - c.a2 * y;
    return y;
}

// The state a section holds after a constant input u has passed for ever (scipy's lfilter_zi times u):
// y = H(1) u, s1 = (b2 - a2 H(1)) u, s0 = y - b0 u. Needs 1 + a1 + a2 != 0 (no pole at z = 1).
SectionState steadyState(const SecondOrderSection& c, double u);

// H(1) = (b0 + b1 + b2) / (1 + a1 + a2).
double dcGain(const SecondOrderSection& c);

// A cascade of sections at a sample period [s] (0 if the design does not say).
struct Sos {
    std::vector<SecondOrderSection> sections;
    double samplePeriod = 0.0;
};

// H(e^{j omega h}), omega [rad/s], h the cascade's sample period.
std::complex<double> frequencyResponse(const Sos& sos, double omega);
// The cascade multiplied out into one b(z^-1)/a(z^-1) (for display and tests; never run in this form).
DiscreteTransferFunction toDiscreteTransferFunction(const Sos& sos);

// A discrete zero/pole/gain k prod(z - z_i) / prod(z - p_i); no more zeros than poles (causal).
struct DiscreteZeroPoleGain {
    std::vector<std::complex<double>> zeros;
    std::vector<std::complex<double>> poles;
    double gain = 1.0;
    double samplePeriod = 0.0;
};

// The cascade of a zero/pole/gain: complex roots in conjugate pairs, each pole pair (closest to the unit
// circle first) with its nearest zeros, a lone real pole with the real zero nearest to it; the gain in the
// first section. Throws std::invalid_argument for more zeros than poles, a root without its conjugate or
// a non-finite value.
Sos sections(const DiscreteZeroPoleGain& zpk);
// The cascade of b(z^-1)/a(z^-1) through its roots. Throws std::invalid_argument for a[0] = 0, empty or
// non-finite coefficients.
Sos sections(const DiscreteTransferFunction& h);

// Butterworth low-pass of order 1..10, cut-off 0 < cutoffHz < sampleRateHz / 2, as scipy.signal.butter:
// the analog prototype's poles s_k = wc exp(j pi (2k + N + 1) / (2N)) with the prewarped wc = 2 fs tan(pi
// fc / fs), mapped by the bilinear transform z = (2 fs + s) / (2 fs - s), N zeros at z = -1, unit DC gain.
// Throws std::invalid_argument naming the bad value.
Sos butterworthLowPass(int order, double cutoffHz, double sampleRateHz);

// Tustin (bilinear) equivalent of g at the sample period h [s]: s = c (z - 1)/(z + 1) with c = 2/h, or
// c = w0 / tan(w0 h / 2) when prewarped at w0 [rad/s] (then H(e^{j w0 h}) = g(j w0) exactly; 0 < w0 < pi/h).
// Poles and zeros map one by one, z = (c + s)/(c - s); the zeros at infinity of a strictly proper g go to
// z = -1. Throws std::invalid_argument for an improper g, a bad h or w0, or a root at s = c.
Sos tustin(const TransferFunction& g, double samplePeriod, std::optional<double> prewarpFrequency = std::nullopt);

// Zero-order-hold equivalent of g at h [s] (the exact samples of g's output to a held input; poles map to
// z = e^{p h}): through the state space (discretiseZoh), then sections(). Throws for an improper g or bad h.
Sos zoh(const TransferFunction& g, double samplePeriod);

// A cascade of at most MaxSections sections in fixed arrays: what the real-time path holds and what
// crosses the command queue.
template <std::size_t MaxSections>
struct FixedSos {
    std::array<SecondOrderSection, MaxSections> sections{};
    std::uint32_t count = 0; // sections in use; 0 is the identity

    // Throws std::invalid_argument naming `what` if sos has more than MaxSections sections.
    static FixedSos from(const Sos& sos, const std::string& what)
    {
        if (sos.sections.size() > MaxSections)
            throw std::invalid_argument(what + ": " + control::numberText(sos.sections.size()) +
                                        " second-order sections, at most " + control::numberText(MaxSections));
        FixedSos f;
        for (std::size_t i = 0; i < sos.sections.size(); ++i)
            f.sections[i] = sos.sections[i];
        f.count = static_cast<std::uint32_t>(sos.sections.size());
        return f;
    }
};

// The real-time filter: a FixedSos and its state. Never allocates, locks or throws.
template <std::size_t MaxSections>
class SosFilter {
public:
    // New coefficients. The same number of sections keeps the state, so that a retune at rest does not
    // jump; another number starts from rest.
    void setCoefficients(const FixedSos<MaxSections>& c) noexcept
    {
        if (c.count != m_c.count)
            reset();
        m_c = c;
    }
    double step(double u) noexcept
    {
        for (std::uint32_t i = 0; i < m_c.count; ++i)
            u = stepSection(m_c.sections[i], m_state[i], u);
        return u;
    }
    void reset() noexcept { m_state.fill(SectionState{}); }

    const FixedSos<MaxSections>& coefficients() const { return m_c; }
    const SectionState& state(std::size_t section) const { return m_state[section]; }

private:
    FixedSos<MaxSections> m_c{};
    std::array<SectionState, MaxSections> m_state{};
};

} // namespace posicast::control
