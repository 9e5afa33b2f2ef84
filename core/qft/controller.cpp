#include "core/qft/controller.hpp"

#include "core/control/enum_names.hpp"
#include "core/control/number_text.hpp"

#include <cmath>
#include <stdexcept>

namespace posicast::qft {

namespace {
constexpr control::EnumName<ElementKind> kNames[] = {{ElementKind::Gain, "gain"},           {ElementKind::Integrator, "integrator"},
              {ElementKind::RealPole, "realPole"},   {ElementKind::RealZero, "realZero"},
              {ElementKind::ComplexPole, "complexPole"}, {ElementKind::ComplexZero, "complexZero"},
              {ElementKind::LeadLag, "leadLag"},     {ElementKind::Notch, "notch"}};

control::Polynomial corner(double w) { return control::Polynomial{1.0, 1.0 / w}; }               // s/w + 1
control::Polynomial quadratic(double wn, double zeta) { return control::Polynomial{1.0, 2.0 * zeta / wn, 1.0 / (wn * wn)}; }

// "realPole: corner frequency: 1e+308 is outside [0.0001, 1e+07] rad/s"
void require(double v, const char* what, const control::Range& range, ElementKind kind)
{
    if (const control::Status s = control::checkRange(what, v, range); !s)
        throw std::invalid_argument(std::string(elementKindName(kind)) + ": " + s.error().text());
}
} // namespace

const char* elementKindName(ElementKind kind)
{
    return control::enumName(kNames, kind);
}

std::optional<ElementKind> elementKindFromName(const std::string& name)
{
    return control::enumFromName(kNames, name);
}

void Element::validate() const
{
    switch (kind) {
    case ElementKind::Gain:
        if (!(std::isfinite(gain) && kGainMagnitude.contains(std::abs(gain))))
            throw std::invalid_argument(control::message("gain: k: ", gain, " is outside ", control::rangeText(kGainMagnitude),
                                                         " in magnitude"));
        break;
    case ElementKind::Integrator:
        break;
    case ElementKind::RealPole:
    case ElementKind::RealZero:
        require(omega, "corner frequency", kFrequencyRadS, kind);
        break;
    case ElementKind::ComplexPole:
        require(omega, "natural frequency", kFrequencyRadS, kind);
        require(zeta, "damping", kPoleDamping, kind);
        break;
    case ElementKind::ComplexZero:
        require(omega, "natural frequency", kFrequencyRadS, kind);
        require(zeta, "damping", kZeroDamping, kind);
        break;
    case ElementKind::LeadLag:
        require(omega, "zero frequency", kFrequencyRadS, kind);
        require(omega2, "pole frequency", kFrequencyRadS, kind);
        break;
    case ElementKind::Notch:
        require(omega, "natural frequency", kFrequencyRadS, kind);
        require(zeta, "zero damping", kZeroDamping, kind);
        require(zeta2, "pole damping", kPoleDamping, kind);
        break;
    }
}

std::complex<double> Element::response(std::complex<double> s) const
{
    auto quad = [&](double z) { return s * s / (omega * omega) + 2.0 * z * s / omega + 1.0; };
    switch (kind) {
    case ElementKind::Gain: return gain;
    case ElementKind::Integrator: return 1.0 / s;
    case ElementKind::RealPole: return 1.0 / (s / omega + 1.0);
    case ElementKind::RealZero: return s / omega + 1.0;
    case ElementKind::ComplexPole: return 1.0 / quad(zeta);
    case ElementKind::ComplexZero: return quad(zeta);
    case ElementKind::LeadLag: return (s / omega + 1.0) / (s / omega2 + 1.0);
    case ElementKind::Notch: return quad(zeta) / quad(zeta2);
    }
    return 1.0;
}

Rational Element::rational() const
{
    switch (kind) {
    case ElementKind::Gain: return {control::Polynomial{gain}, control::Polynomial{1.0}};
    case ElementKind::Integrator: return {control::Polynomial{1.0}, control::Polynomial{0.0, 1.0}};
    case ElementKind::RealPole: return {control::Polynomial{1.0}, corner(omega)};
    case ElementKind::RealZero: return {corner(omega), control::Polynomial{1.0}};
    case ElementKind::ComplexPole: return {control::Polynomial{1.0}, quadratic(omega, zeta)};
    case ElementKind::ComplexZero: return {quadratic(omega, zeta), control::Polynomial{1.0}};
    case ElementKind::LeadLag: return {corner(omega), corner(omega2)};
    case ElementKind::Notch: return {quadratic(omega, zeta), quadratic(omega, zeta2)};
    }
    return {};
}

Controller::Controller(std::vector<Element> elements) : m_elements(std::move(elements)) { validate(); }

std::complex<double> Controller::response(std::complex<double> s) const
{
    std::complex<double> r = 1.0;
    for (const Element& e : m_elements)
        r *= e.response(s);
    return r;
}

Rational Controller::rational() const
{
    Rational r;
    for (const Element& e : m_elements)
        r = r * e.rational();
    return r;
}

void Controller::validate() const
{
    for (const Element& e : m_elements)
        e.validate();
}

void Controller::validatePrefilter() const
{
    validate();
    for (std::size_t i = 0; i < m_elements.size(); ++i)
        if (m_elements[i].kind == ElementKind::Integrator)
            throw std::invalid_argument(control::message("element ", i, " is an integrator: F must be stable (a pole at "
                                                         "s = 0 belongs in the controller G)"));
}

void Controller::scaleGain(double factor)
{
    for (Element& e : m_elements)
        if (e.kind == ElementKind::Gain) {
            e.gain *= factor;
            return;
        }
    Element g;
    g.gain = factor;
    m_elements.insert(m_elements.begin(), g);
}

} // namespace posicast::qft
