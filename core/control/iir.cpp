#include "core/control/iir.hpp"

#include "core/control/number_text.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace posicast::control {
namespace {

using Complex = std::complex<double>;

// Up to two roots whose product polynomial is one section's numerator or denominator.
struct RootGroup {
    std::array<Complex, 2> roots{};
    int size = 0;
    // 1 - |r| of the root nearest the unit circle: pole pairs near it are the ones that need care.
    double circleDistance() const
    {
        double d = 1.0 - std::abs(roots[0]);
        if (size == 2)
            d = std::min(d, 1.0 - std::abs(roots[1]));
        return std::abs(d);
    }
};

bool isReal(const Complex& r) { return std::abs(r.imag()) <= 1e-9 * std::max(1.0, std::abs(r)); }

// Conjugate pairs (one group each) and the real roots; throws if a complex root has no conjugate.
void splitRoots(const std::vector<Complex>& roots, const char* what, std::vector<RootGroup>& pairs,
                std::vector<double>& reals)
{
    std::vector<Complex> lower; // imaginary part < 0, waiting for their partner
    for (const Complex& r : roots) {
        if (!std::isfinite(r.real()) || !std::isfinite(r.imag()))
            throw std::invalid_argument(std::string("filter sections: a ") + what + " is not finite");
        if (isReal(r))
            reals.push_back(r.real());
        else if (r.imag() < 0.0)
            lower.push_back(r);
    }
    for (const Complex& r : roots) {
        if (isReal(r) || r.imag() < 0.0)
            continue;
        const auto partner = std::min_element(lower.begin(), lower.end(), [&](const Complex& a, const Complex& b) {
            return std::abs(a - std::conj(r)) < std::abs(b - std::conj(r));
        });
        if (partner == lower.end() || std::abs(*partner - std::conj(r)) > 1e-6 * std::max(1.0, std::abs(r)))
            throw std::invalid_argument(std::string("filter sections: the ") + what + " " + numberText(r.real()) +
                                        " + " + numberText(r.imag()) + "j has no complex conjugate");
        lower.erase(partner);
        pairs.push_back({{r, std::conj(r)}, 2});
    }
    if (!lower.empty())
        throw std::invalid_argument(std::string("filter sections: the ") + what + " " + numberText(lower[0].real()) +
                                    " " + numberText(lower[0].imag()) + "j has no complex conjugate");
    // Largest magnitude first, so that neighbours pair.
    std::sort(reals.begin(), reals.end(), [](double a, double b) { return std::abs(a) > std::abs(b); });
}

// Real roots two by two (a lone one last).
void pairReals(const std::vector<double>& reals, std::vector<RootGroup>& groups)
{
    for (std::size_t i = 0; i < reals.size(); i += 2) {
        if (i + 1 < reals.size())
            groups.push_back({{reals[i], reals[i + 1]}, 2});
        else
            groups.push_back({{reals[i], 0.0}, 1});
    }
}

double distance(const RootGroup& a, const RootGroup& b)
{
    double d = std::abs(a.roots[0] - b.roots[0]);
    for (int i = 0; i < a.size; ++i)
        for (int k = 0; k < b.size; ++k)
            d = std::min(d, std::abs(a.roots[static_cast<std::size_t>(i)] - b.roots[static_cast<std::size_t>(k)]));
    return d;
}

// Coefficients of prod (z - r) over the group, highest power first: {1, c1, c2} or {1, c1, 0}.
std::array<double, 3> monic(const RootGroup& g)
{
    const Polynomial p = Polynomial::fromRoots({g.roots.begin(), g.roots.begin() + g.size});
    return {1.0, p.coefficient(g.size - 1), p.coefficient(g.size - 2)};
}

// The section (zeros)/(poles) in z^-1: both divided by z^{poles.size}, so fewer zeros become delays.
SecondOrderSection section(const RootGroup& poles, const RootGroup* zeros)
{
    const std::array<double, 3> a = monic(poles);
    const std::array<double, 3> z = zeros ? monic(*zeros) : std::array<double, 3>{1.0, 0.0, 0.0};
    const int delay = poles.size - (zeros ? zeros->size : 0);
    std::array<double, 3> b{};
    for (int i = 0; i + delay < 3; ++i)
        b[static_cast<std::size_t>(i + delay)] = z[static_cast<std::size_t>(i)];
    return {b[0], b[1], b[2], a[1], a[2]};
}

void checkSamplePeriod(double h, const char* what)
{
    if (!(h > 0.0) || !std::isfinite(h))
        throw std::invalid_argument(std::string(what) + ": sample period " + numberText(h) +
                                    " s must be positive and finite");
}

} // namespace

SectionState steadyState(const SecondOrderSection& c, double u)
{
    const double y = dcGain(c) * u;
    return {y - c.b0 * u, c.b2 * u - c.a2 * y};
}

double dcGain(const SecondOrderSection& c) { return (c.b0 + c.b1 + c.b2) / (1.0 + c.a1 + c.a2); }

std::complex<double> frequencyResponse(const Sos& sos, double omega)
{
    const Complex zInv = std::polar(1.0, -omega * sos.samplePeriod);
    Complex h = 1.0;
    for (const SecondOrderSection& c : sos.sections)
        h *= (c.b0 + zInv * (c.b1 + zInv * c.b2)) / (1.0 + zInv * (c.a1 + zInv * c.a2));
    return h;
}

DiscreteTransferFunction toDiscreteTransferFunction(const Sos& sos)
{
    // Polynomials in z^-1, ascending powers.
    Polynomial b{1.0};
    Polynomial a{1.0};
    for (const SecondOrderSection& c : sos.sections) {
        b = b * Polynomial{c.b0, c.b1, c.b2};
        a = a * Polynomial{1.0, c.a1, c.a2};
    }
    const std::size_t length = static_cast<std::size_t>(std::max({b.degree(), a.degree(), 0})) + 1;
    DiscreteTransferFunction h{b.ascending(), a.ascending(), sos.samplePeriod};
    h.b.resize(length, 0.0);
    h.a.resize(length, 0.0);
    return h;
}

Sos sections(const DiscreteZeroPoleGain& zpk)
{
    if (!std::isfinite(zpk.gain))
        throw std::invalid_argument("filter sections: the gain " + numberText(zpk.gain) + " is not finite");
    if (zpk.zeros.size() > zpk.poles.size())
        throw std::invalid_argument("filter sections: " + control::numberText(zpk.zeros.size()) + " zeros but only " +
                                    control::numberText(zpk.poles.size()) + " poles (not causal)");
    Sos sos{{}, zpk.samplePeriod};
    std::vector<RootGroup> polePairs;
    std::vector<double> realPoles;
    splitRoots(zpk.poles, "pole", polePairs, realPoles);
    std::vector<RootGroup> zeroGroups;
    std::vector<double> realZeros;
    splitRoots(zpk.zeros, "zero", zeroGroups, realZeros);

    // An odd number of poles leaves one real pole alone: it takes the real zero nearest to it when the real
    // zeros are odd in number too (the rest then pair up and fit the pole pairs).
    std::optional<double> lonePole;
    if (realPoles.size() % 2 == 1) {
        lonePole = realPoles.back();
        realPoles.pop_back();
    }
    pairReals(realPoles, polePairs);
    if (lonePole) {
        std::optional<double> loneZero;
        if (realZeros.size() % 2 == 1) {
            const auto nearest = std::min_element(realZeros.begin(), realZeros.end(), [&](double a, double b) {
                return std::abs(a - *lonePole) < std::abs(b - *lonePole);
            });
            loneZero = *nearest;
            realZeros.erase(nearest);
        }
        const RootGroup pole{{*lonePole, 0.0}, 1};
        const RootGroup zero{{loneZero.value_or(0.0), 0.0}, 1};
        sos.sections.push_back(section(pole, loneZero ? &zero : nullptr));
    }
    pairReals(realZeros, zeroGroups);

    // Pole pairs nearest the unit circle choose their zeros first; sections run from the best damped to the
    // least damped pair (as scipy's zpk2sos), so that the sharp resonances come last.
    std::sort(polePairs.begin(), polePairs.end(),
              [](const RootGroup& a, const RootGroup& b) { return a.circleDistance() < b.circleDistance(); });
    std::vector<SecondOrderSection> paired;
    for (const RootGroup& poles : polePairs) {
        const auto nearest = std::min_element(zeroGroups.begin(), zeroGroups.end(), [&](const RootGroup& a, const RootGroup& b) {
            return distance(a, poles) < distance(b, poles);
        });
        if (nearest == zeroGroups.end()) {
            paired.push_back(section(poles, nullptr));
        } else {
            paired.push_back(section(poles, &*nearest));
            zeroGroups.erase(nearest);
        }
    }
    sos.sections.insert(sos.sections.end(), paired.rbegin(), paired.rend());
    if (sos.sections.empty())
        sos.sections.push_back({});
    SecondOrderSection& first = sos.sections.front();
    first.b0 *= zpk.gain;
    first.b1 *= zpk.gain;
    first.b2 *= zpk.gain;
    return sos;
}

Sos sections(const DiscreteTransferFunction& h)
{
    if (h.b.empty() || h.a.empty())
        throw std::invalid_argument("filter sections: empty numerator or denominator");
    if (h.a[0] == 0.0)
        throw std::invalid_argument("filter sections: a[0] is zero");
    const auto finite = [](double x) { return std::isfinite(x); };
    if (!std::all_of(h.b.begin(), h.b.end(), finite) || !std::all_of(h.a.begin(), h.a.end(), finite))
        throw std::invalid_argument("filter sections: a coefficient is not finite");
    // B(z) = sum b_k z^{n-k} and A(z) likewise: the coefficient of z^j is b_{n-j}.
    const std::size_t n = std::max(h.b.size(), h.a.size()) - 1;
    const auto inZ = [n](const std::vector<double>& c) {
        std::vector<double> ascending(n + 1, 0.0);
        for (std::size_t k = 0; k < c.size(); ++k)
            ascending[n - k] = c[k];
        return Polynomial(std::move(ascending));
    };
    const Polynomial num = inZ(h.b);
    const Polynomial den = inZ(h.a);
    DiscreteZeroPoleGain zpk;
    zpk.poles = den.degree() > 0 ? den.roots() : std::vector<Complex>{};
    zpk.zeros = num.degree() > 0 ? num.roots() : std::vector<Complex>{};
    zpk.gain = num.leading() / den.leading();
    zpk.samplePeriod = h.samplePeriod;
    return sections(zpk);
}

Sos butterworthLowPass(int order, double cutoffHz, double sampleRateHz)
{
    if (order < 1 || order > 10)
        throw std::invalid_argument("Butterworth order must be 1 to 10, got " + control::numberText(order));
    if (!(sampleRateHz > 0.0) || !std::isfinite(sampleRateHz))
        throw std::invalid_argument("sample rate must be positive, got " + numberText(sampleRateHz) + " Hz");
    if (!(cutoffHz > 0.0) || !(cutoffHz < sampleRateHz / 2.0))
        throw std::invalid_argument("cut-off must lie between 0 and the Nyquist frequency " +
                                    numberText(sampleRateHz / 2.0) + " Hz, got " + numberText(cutoffHz) + " Hz");
    using std::numbers::pi;
    const double twoFs = 2.0 * sampleRateHz;
    const double wc = twoFs * std::tan(pi * cutoffHz / sampleRateHz); // prewarped [rad/s]
    DiscreteZeroPoleGain zpk;
    zpk.zeros.assign(static_cast<std::size_t>(order), -1.0);
    zpk.samplePeriod = 1.0 / sampleRateHz;
    Complex dc = 1.0; // prod (1 - p_k): with the N zeros at -1, H(1) = k dc^-1 2^N
    for (int k = 0; k < order; ++k) {
        const Complex s = wc * std::polar(1.0, pi * (2.0 * k + order + 1.0) / (2.0 * order));
        const Complex p = (twoFs + s) / (twoFs - s);
        zpk.poles.push_back(p);
        dc *= 1.0 - p;
    }
    zpk.gain = dc.real() / std::pow(2.0, order);
    return sections(zpk);
}

Sos tustin(const TransferFunction& g, double samplePeriod, std::optional<double> prewarpFrequency)
{
    checkSamplePeriod(samplePeriod, "Tustin");
    if (g.numerator().degree() > g.denominator().degree())
        throw std::invalid_argument("Tustin: the transfer function is improper (numerator degree " +
                                    control::numberText(g.numerator().degree()) + " > denominator degree " +
                                    control::numberText(g.denominator().degree()) + ")");
    double c = 2.0 / samplePeriod;
    if (prewarpFrequency) {
        const double w0 = *prewarpFrequency;
        if (!(w0 > 0.0) || !(w0 < std::numbers::pi / samplePeriod))
            throw std::invalid_argument("prewarp frequency " + numberText(w0) + " rad/s must lie in (0, pi/h) = (0, " +
                                        numberText(std::numbers::pi / samplePeriod) + ")");
        c = w0 / std::tan(w0 * samplePeriod / 2.0);
    }
    const ZeroPoleGain continuous = toZeroPoleGain(g);
    DiscreteZeroPoleGain zpk;
    zpk.samplePeriod = samplePeriod;
    // s - s0 = (c - s0)(z - z0)/(z + 1) with z0 = (c + s0)/(c - s0).
    Complex gain = continuous.gain;
    const auto map = [c](const Complex& s0) {
        if (std::abs(c - s0) <= 1e-12 * c)
            throw std::invalid_argument("Tustin: a root at s = " + numberText(s0.real()) +
                                        " maps to infinity (it equals 2/h or the prewarped constant)");
        return (c + s0) / (c - s0);
    };
    for (const Complex& s0 : continuous.zeros) {
        zpk.zeros.push_back(map(s0));
        gain *= c - s0;
    }
    for (const Complex& s0 : continuous.poles) {
        zpk.poles.push_back(map(s0));
        gain /= c - s0;
    }
    zpk.zeros.resize(zpk.poles.size(), -1.0);
    zpk.gain = gain.real();
    return sections(zpk);
}

Sos zoh(const TransferFunction& g, double samplePeriod)
{
    checkSamplePeriod(samplePeriod, "ZOH");
    return sections(toDiscreteTransferFunction(discretiseZoh(toStateSpace(g), samplePeriod)));
}

} // namespace posicast::control
