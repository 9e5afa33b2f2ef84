#include "core/control/lti.hpp"
#include "core/control/number_text.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace posicast::control {
namespace {

// det(sI - A) by Faddeev-LeVerrier: exact for small integer matrices, no root finding needed.
Polynomial characteristicPolynomial(const Eigen::MatrixXd& a)
{
    const auto n = a.rows();
    std::vector<double> c(static_cast<std::size_t>(n + 1), 0.0);
    c[static_cast<std::size_t>(n)] = 1.0;
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
    for (Eigen::Index k = 1; k <= n; ++k) {
        m = a * m + c[static_cast<std::size_t>(n - k + 1)] * Eigen::MatrixXd::Identity(n, n);
        c[static_cast<std::size_t>(n - k)] = -(a * m).trace() / static_cast<double>(k);
    }
    return Polynomial(std::move(c));
}

// Numerator and denominator of C (xI - A)^{-1} B + D in the variable x (s or z).
std::pair<Polynomial, Polynomial> siso(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c,
                                       const Eigen::MatrixXd& d)
{
    if (b.cols() != 1 || c.rows() != 1 || d.rows() != 1 || d.cols() != 1)
        throw std::invalid_argument("state space: only single-input single-output systems convert to a transfer "
                                    "function (B has " + control::numberText(b.cols()) + " columns, C " +
                                    control::numberText(c.rows()) + " rows)");
    const Polynomial den = characteristicPolynomial(a);
    const Polynomial num = characteristicPolynomial(a - b * c) - den + d(0, 0) * den;
    return {num, den};
}

void checkSamplePeriod(double h)
{
    if (!(h > 0.0) || !std::isfinite(h))
        throw std::invalid_argument("sample period " + numberText(h) + " s must be positive and finite");
}

void checkShapes(const StateSpace& sys)
{
    const auto n = sys.A.rows();
    if (sys.A.cols() != n || sys.B.rows() != n || sys.C.cols() != n || sys.D.rows() != sys.C.rows() ||
        sys.D.cols() != sys.B.cols())
        throw std::invalid_argument("state space: A, B, C, D have inconsistent sizes");
}

} // namespace

TransferFunction::TransferFunction(Polynomial numerator, Polynomial denominator)
    : m_num(std::move(numerator)), m_den(std::move(denominator))
{
    if (m_den.isZero())
        throw std::invalid_argument("transfer function: the denominator is zero");
}

TransferFunction TransferFunction::fromDescending(const std::vector<double>& numerator, const std::vector<double>& denominator)
{
    const auto ascending = [](const std::vector<double>& d, const char* what) {
        for (double c : d)
            if (!std::isfinite(c))
                throw std::invalid_argument(std::string(what) + " has a coefficient that is not finite");
        return Polynomial(std::vector<double>(d.rbegin(), d.rend()));
    };
    const Polynomial den = ascending(denominator, "denominator");
    if (den.isZero())
        throw std::invalid_argument("denominator is zero (or empty)");
    return {ascending(numerator, "numerator"), den};
}

std::vector<std::complex<double>> TransferFunction::zeros() const
{
    return m_num.degree() > 0 ? m_num.roots() : std::vector<std::complex<double>>{};
}

TransferFunction series(const TransferFunction& a, const TransferFunction& b)
{
    return {a.numerator() * b.numerator(), a.denominator() * b.denominator()};
}

TransferFunction parallel(const TransferFunction& a, const TransferFunction& b)
{
    return {a.numerator() * b.denominator() + b.numerator() * a.denominator(), a.denominator() * b.denominator()};
}

TransferFunction feedback(const TransferFunction& g, const TransferFunction& h, int sign)
{
    if (sign != 1 && sign != -1)
        throw std::invalid_argument("feedback: sign " + control::numberText(sign) + " must be -1 or +1");
    const Polynomial den = g.denominator() * h.denominator() - static_cast<double>(sign) * (g.numerator() * h.numerator());
    return {g.numerator() * h.denominator(), den};
}

TransferFunction operator*(double k, const TransferFunction& g) { return {k * g.numerator(), g.denominator()}; }

ZeroPoleGain toZeroPoleGain(const TransferFunction& g)
{
    return {g.zeros(), g.poles(), g.numerator().leading() / g.denominator().leading()};
}

TransferFunction toTransferFunction(const ZeroPoleGain& zpk)
{
    return {zpk.gain * Polynomial::fromRoots(zpk.zeros), Polynomial::fromRoots(zpk.poles)};
}

StateSpace toStateSpace(const TransferFunction& g)
{
    if (!g.isProper())
        throw std::invalid_argument("transfer function: improper (numerator degree " + control::numberText(g.numerator().degree()) +
                                    " > denominator degree " + control::numberText(g.denominator().degree()) +
                                    "): it has no state-space realisation");
    const int n = g.denominator().degree();
    const double lead = g.denominator().leading();
    const double d = g.numerator().coefficient(n) / lead;
    // Strictly proper remainder: num/lead - d * den/lead.
    const Polynomial rest = (1.0 / lead) * g.numerator() - (d / lead) * g.denominator();
    StateSpace s{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, 1), Eigen::MatrixXd::Zero(1, n),
                 Eigen::MatrixXd::Constant(1, 1, d)};
    for (int i = 0; i < n; ++i) {
        if (i + 1 < n)
            s.A(i, i + 1) = 1.0;
        s.A(n - 1, i) = -g.denominator().coefficient(i) / lead;
        s.C(0, i) = rest.coefficient(i);
    }
    if (n > 0)
        s.B(n - 1, 0) = 1.0;
    return s;
}

TransferFunction toTransferFunction(const StateSpace& sys)
{
    checkShapes(sys);
    auto [num, den] = siso(sys.A, sys.B, sys.C, sys.D);
    return {num, den};
}

std::complex<double> frequencyResponse(const StateSpace& sys, double omega)
{
    checkShapes(sys);
    const auto n = sys.A.rows();
    const Eigen::MatrixXcd jwMinusA =
        std::complex<double>(0.0, omega) * Eigen::MatrixXcd::Identity(n, n) - sys.A.cast<std::complex<double>>();
    const Eigen::VectorXcd x = jwMinusA.partialPivLu().solve(sys.B.col(0).cast<std::complex<double>>());
    return (sys.C.row(0).cast<std::complex<double>>() * x)(0) + sys.D(0, 0);
}

DiscreteStateSpace discretiseZoh(const StateSpace& sys, double samplePeriod)
{
    checkShapes(sys);
    checkSamplePeriod(samplePeriod);
    const auto n = sys.A.rows();
    const auto m = sys.B.cols();
    Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + m, n + m);
    augmented.topLeftCorner(n, n) = sys.A * samplePeriod;
    augmented.topRightCorner(n, m) = sys.B * samplePeriod;
    const Eigen::MatrixXd e = augmented.exp();
    return {e.topLeftCorner(n, n), e.topRightCorner(n, m), sys.C, sys.D, samplePeriod};
}

DiscreteStateSpace discretiseTustin(const StateSpace& sys, double samplePeriod, std::optional<double> prewarpFrequency)
{
    checkShapes(sys);
    checkSamplePeriod(samplePeriod);
    // With s = c (z-1)/(z+1) the bilinear rule is the trapezoidal one with the step 2/c.
    double step = samplePeriod;
    if (prewarpFrequency) {
        const double w0 = *prewarpFrequency;
        if (!(w0 > 0.0) || !(w0 < std::numbers::pi / samplePeriod))
            throw std::invalid_argument("prewarp frequency " + numberText(w0) +
                                        " rad/s must lie in (0, pi/h) = (0, " +
                                        numberText(std::numbers::pi / samplePeriod) + ")");
        step = 2.0 * std::tan(w0 * samplePeriod / 2.0) / w0;
    }
    const auto n = sys.A.rows();
    const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
    const auto lu = (identity - 0.5 * step * sys.A).partialPivLu();
    const Eigen::MatrixXd ad = lu.solve(identity + 0.5 * step * sys.A);
    const Eigen::MatrixXd bd = lu.solve(step * sys.B);
    const Eigen::MatrixXd cd = sys.C * lu.inverse();
    return {ad, bd, cd, sys.D + 0.5 * sys.C * bd, samplePeriod};
}

DiscreteTransferFunction toDiscreteTransferFunction(const DiscreteStateSpace& sys)
{
    auto [num, den] = siso(sys.A, sys.B, sys.C, sys.D);
    // Polynomials in z of degree n; b_k, a_k multiply z^{-k} after dividing by z^n.
    const int n = den.degree();
    DiscreteTransferFunction h{std::vector<double>(static_cast<std::size_t>(n + 1)),
                               std::vector<double>(static_cast<std::size_t>(n + 1)), sys.samplePeriod};
    for (int k = 0; k <= n; ++k) {
        h.b[static_cast<std::size_t>(k)] = num.coefficient(n - k);
        h.a[static_cast<std::size_t>(k)] = den.coefficient(n - k);
    }
    return h;
}

std::complex<double> frequencyResponse(const DiscreteTransferFunction& h, double omega)
{
    const std::complex<double> zInv = std::polar(1.0, -omega * h.samplePeriod);
    auto eval = [&](const std::vector<double>& c) {
        std::complex<double> acc = 0.0;
        for (auto it = c.rbegin(); it != c.rend(); ++it)
            acc = acc * zInv + *it;
        return acc;
    };
    return eval(h.b) / eval(h.a);
}

std::vector<Mode> underdampedModes(const Eigen::MatrixXd& stateMatrix)
{
    if (stateMatrix.rows() != stateMatrix.cols())
        throw std::invalid_argument("modal analysis: the state matrix is " + control::numberText(stateMatrix.rows()) + "x" +
                                    control::numberText(stateMatrix.cols()) + ", not square");
    std::vector<Mode> modes;
    const Eigen::VectorXcd ev = stateMatrix.eigenvalues();
    for (const auto& lambda : ev) {
        const double wn = std::abs(lambda);
        // One entry per conjugate pair; a real eigenvalue is no oscillation.
        if (lambda.imag() > 1e-9 * wn)
            modes.push_back({wn, -lambda.real() / wn});
    }
    std::sort(modes.begin(), modes.end(),
              [](const Mode& a, const Mode& b) { return a.naturalFrequency < b.naturalFrequency; });
    return modes;
}

} // namespace posicast::control
