#include "core/qft/controller_structure.hpp"
#include "core/control/number_text.hpp"

#include <cctype>
#include <cmath>
#include <stdexcept>

namespace posicast::qft {

ControllerStructure ControllerStructure::parse(const std::string& text)
{
    ControllerStructure s;
    std::size_t i = 0;
    bool any = false;
    while (i < text.size()) {
        const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(text[i])));
        if (c == ' ' || c == ',' || c == '\t') {
            ++i;
            continue;
        }
        if (c == 'k') {  // the gain, always there
            ++i;
            any = true;
            continue;
        }
        const std::size_t start = i;
        int* count = nullptr;
        if (c == 'c' && i + 1 < text.size()) {
            const char d = static_cast<char>(std::tolower(static_cast<unsigned char>(text[i + 1])));
            count = d == 'z' ? &s.complexZeros : d == 'p' ? &s.complexPoles : nullptr;
            i += 2;
        } else {
            count = c == 'i' ? &s.integrators : c == 'z' ? &s.realZeros : c == 'p' ? &s.realPoles : nullptr;
            i += 1;
        }
        std::size_t digitsEnd = i;
        while (digitsEnd < text.size() && std::isdigit(static_cast<unsigned char>(text[digitsEnd])))
            ++digitsEnd;
        if (count == nullptr || digitsEnd - i > 2)
            throw std::invalid_argument("controller structure '" + text + "': bad token '"
                                        + text.substr(start, std::max<std::size_t>(digitsEnd - start, 1))
                                        + "' (use k, i, z, p, cz, cp with a count, e.g. z1p2)");
        *count += digitsEnd == i ? 1 : std::stoi(text.substr(i, digitsEnd - i));
        i = digitsEnd;
        any = true;
    }
    if (!any)
        throw std::invalid_argument("controller structure is empty (e.g. z1p2: one real zero, two real poles)");
    return s;
}

ControllerStructure ControllerStructure::of(const Controller& controller)
{
    ControllerStructure s;
    for (const Element& e : controller.elements()) {
        switch (e.kind) {
        case ElementKind::Gain: break;
        case ElementKind::Integrator: ++s.integrators; break;
        case ElementKind::RealPole: ++s.realPoles; break;
        case ElementKind::RealZero: ++s.realZeros; break;
        case ElementKind::ComplexPole: ++s.complexPoles; break;
        case ElementKind::ComplexZero: ++s.complexZeros; break;
        case ElementKind::LeadLag: ++s.realZeros, ++s.realPoles; break;
        case ElementKind::Notch: ++s.complexZeros, ++s.complexPoles; break;
        }
    }
    return s;
}

std::string ControllerStructure::text() const
{
    std::string out;
    auto add = [&](const char* letter, int n) {
        if (n > 0)
            out += letter + control::numberText(n);
    };
    add("i", integrators);
    add("z", realZeros);
    add("p", realPoles);
    add("cz", complexZeros);
    add("cp", complexPoles);
    return out.empty() ? "k" : out;
}

bool ControllerStructure::isComplexDamping(int parameter) const
{
    const int firstComplex = 1 + realZeros + realPoles;
    return parameter >= firstComplex && (parameter - firstComplex) % 2 == 1;
}

Controller ControllerStructure::controller(const double* x) const
{
    std::vector<Element> elements;
    Element gain;
    gain.gain = std::pow(10.0, x[0]);
    elements.push_back(gain);
    int p = 1;
    auto real = [&](ElementKind kind, int n) {
        for (int k = 0; k < n; ++k) {
            Element e;
            e.kind = kind;
            e.omega = std::pow(10.0, x[p++]);
            elements.push_back(e);
        }
    };
    auto pairs = [&](ElementKind kind, int n) {
        for (int k = 0; k < n; ++k) {
            Element e;
            e.kind = kind;
            e.omega = std::pow(10.0, x[p++]);
            e.zeta = x[p++];
            elements.push_back(e);
        }
    };
    for (int k = 0; k < integrators; ++k) {
        Element e;
        e.kind = ElementKind::Integrator;
        elements.push_back(e);
    }
    real(ElementKind::RealZero, realZeros);
    real(ElementKind::RealPole, realPoles);
    pairs(ElementKind::ComplexZero, complexZeros);
    pairs(ElementKind::ComplexPole, complexPoles);
    return Controller(std::move(elements));
}

std::vector<double> ControllerStructure::parameters(const Controller& controller) const
{
    if (!(of(controller) == *this))
        throw std::invalid_argument("the controller's structure " + of(controller).text() + " is not " + text());
    double k = 1.0;
    std::vector<double> zeros, poles, czeros, cpoles;  // log10 w (and zeta for pairs)
    for (const Element& e : controller.elements()) {
        switch (e.kind) {
        case ElementKind::Gain: k *= e.gain; break;
        case ElementKind::Integrator: break;
        case ElementKind::RealZero: zeros.push_back(std::log10(e.omega)); break;
        case ElementKind::RealPole: poles.push_back(std::log10(e.omega)); break;
        case ElementKind::LeadLag:
            zeros.push_back(std::log10(e.omega));
            poles.push_back(std::log10(e.omega2));
            break;
        case ElementKind::ComplexZero: czeros.insert(czeros.end(), {std::log10(e.omega), e.zeta}); break;
        case ElementKind::ComplexPole: cpoles.insert(cpoles.end(), {std::log10(e.omega), e.zeta}); break;
        case ElementKind::Notch:
            czeros.insert(czeros.end(), {std::log10(e.omega), e.zeta});
            cpoles.insert(cpoles.end(), {std::log10(e.omega), e.zeta2});
            break;
        }
    }
    if (!(k > 0.0))
        throw std::invalid_argument("automatic shaping needs a positive gain, got " + control::numberText(k));
    std::vector<double> x{std::log10(k)};
    for (const auto* part : {&zeros, &poles, &czeros, &cpoles})
        x.insert(x.end(), part->begin(), part->end());
    return x;
}

double highFrequencyGain(const Controller& controller)
{
    double g = 1.0;
    for (const Element& e : controller.elements()) {
        switch (e.kind) {
        case ElementKind::Gain: g *= std::abs(e.gain); break;
        case ElementKind::Integrator: break;                          // 1/s
        case ElementKind::RealPole: g *= e.omega; break;              // 1/(s/w + 1) -> w/s
        case ElementKind::RealZero: g /= e.omega; break;              // s/w + 1 -> s/w
        case ElementKind::ComplexPole: g *= e.omega * e.omega; break; // -> wn^2/s^2
        case ElementKind::ComplexZero: g /= e.omega * e.omega; break;
        case ElementKind::LeadLag: g *= e.omega2 / e.omega; break;    // -> w2/w
        case ElementKind::Notch: break;                               // -> 1
        }
    }
    return g;
}

int relativeDegree(const Controller& controller)
{
    const ControllerStructure s = ControllerStructure::of(controller);
    return s.poleCount() - s.zeroCount();
}

} // namespace posicast::qft
