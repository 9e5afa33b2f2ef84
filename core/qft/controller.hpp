#pragma once
// The controller G (and the prefilter F) as an editable list of elements. Every element except the gain
// and the integrator has unit DC gain (corner form, s/w + 1), so moving a pole or a zero does not change
// the low-frequency gain; the overall gain is the gain element.

#include "core/control/parameter_range.hpp"
#include "core/qft/rational.hpp"

#include <complex>
#include <optional>
#include <string>
#include <vector>

namespace posicast::qft {

enum class ElementKind {
    Gain,         // k
    Integrator,   // 1/s
    RealPole,     // 1/(s/w + 1)
    RealZero,     // s/w + 1
    ComplexPole,  // wn^2/(s^2 + 2 zeta wn s + wn^2)
    ComplexZero,  // (s^2 + 2 zeta wn s + wn^2)/wn^2
    LeadLag,      // (s/w + 1)/(s/w2 + 1): lead when w < w2, lag when w > w2
    Notch,        // (s^2 + 2 zeta wn s + wn^2)/(s^2 + 2 zeta2 wn s + wn^2)
};

const char* elementKindName(ElementKind kind);  // "gain", "integrator", ... (JSON)
std::optional<ElementKind> elementKindFromName(const std::string& name);

struct Element {
    ElementKind kind = ElementKind::Gain;
    double gain = 1.0;   // Gain: k
    double omega = 1.0;  // [rad/s] corner (real pole/zero, lead/lag zero) or natural frequency wn
    double omega2 = 1.0; // [rad/s] lead/lag: the pole's corner
    double zeta = 0.7;   // complex pair damping; notch: the zeros' damping
    double zeta2 = 0.7;  // notch: the poles' damping

    // The ranges validate() checks: finite and bounded, and every pole stable (a complex pole pair or a notch's
    // poles need some damping; only an integrator sits on the jw axis, and only where it is declared as one).
    static constexpr control::Range kGainMagnitude{1e-12, 1e12, ""};       // |k|
    static constexpr control::Range kFrequencyRadS{1e-4, 1e7, "rad/s"};    // omega, omega2
    static constexpr control::Range kZeroDamping{0.0, 100.0, ""};          // zeta of zeros (0: zeros on the jw axis)
    static constexpr control::Range kPoleDamping{0.0, 100.0, "", true};    // zeta of poles: (0, 100], a stable pair

    // Throws std::invalid_argument naming the element, the value and its range.
    void validate() const;
    std::complex<double> response(std::complex<double> s) const;
    Rational rational() const;
};

class Controller {
public:
    Controller() = default;
    explicit Controller(std::vector<Element> elements);

    const std::vector<Element>& elements() const { return m_elements; }
    std::vector<Element>& elements() { return m_elements; }

    std::complex<double> response(std::complex<double> s) const;
    std::complex<double> atFrequency(double omegaRadPerSec) const { return response({0.0, omegaRadPerSec}); }
    Rational rational() const;  // the product of the elements
    void validate() const;
    // A prefilter F: valid, and stable (no integrator); throws naming the element ("element 1 is an integrator ...").
    void validatePrefilter() const;

    // Multiplies the overall gain by factor (the first gain element, or a new one at the front).
    void scaleGain(double factor);

private:
    std::vector<Element> m_elements;
};

} // namespace posicast::qft
