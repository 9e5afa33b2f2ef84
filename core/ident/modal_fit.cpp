#include "core/ident/modal_fit.hpp"

#include "core/control/number_text.hpp"

#include <Eigen/Dense>
#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

namespace posicast::ident {

using control::numberText;
using Complex = std::complex<double>;

namespace {

// The model in partial fractions: complex pairs (a, conj a) with residues (c, conj c), real poles with real
// residues, and the direct term d.
struct Rational {
    std::vector<Complex> pairPoles, pairResidues;
    std::vector<double> realPoles, realResidues;
    double direct = 0.0;

    int basisSize() const { return int(2 * pairPoles.size() + realPoles.size()); }
    int parameterCount() const { return int(4 * pairPoles.size() + 2 * realPoles.size() + 1); }
    Complex at(Complex z) const
    {
        Complex h = direct;
        for (std::size_t i = 0; i < pairPoles.size(); ++i)
            h += pairResidues[i] / (z - pairPoles[i]) + std::conj(pairResidues[i]) / (z - std::conj(pairPoles[i]));
        for (std::size_t i = 0; i < realPoles.size(); ++i)
            h += realResidues[i] / (z - realPoles[i]);
        return h;
    }
};

struct Data {
    std::vector<std::size_t> bins; // Welch bin of each point (for the taper)
    std::vector<Complex> z;   // e^{j 2 pi f / fs}
    std::vector<Complex> h;
    std::vector<double> weight; // 1 / standard deviation
};

// The real basis of the poles at z (Gustavsen & Semlyen 1999, Eq. A.3): per pair 1/(z-a) + 1/(z-a*) and
// j/(z-a) - j/(z-a*), per real pole 1/(z-a).
void basisRow(const Rational& m, Complex z, Complex* row)
{
    int col = 0;
    for (const Complex& a : m.pairPoles) {
        const Complex p = 1.0 / (z - a), q = 1.0 / (z - std::conj(a));
        row[col++] = p + q;
        row[col++] = Complex(0.0, 1.0) * (p - q);
    }
    for (double a : m.realPoles)
        row[col++] = 1.0 / (z - a);
}

// Least squares with the columns scaled to unit norm (the basis spans orders of magnitude).
Eigen::VectorXd solveScaled(Eigen::MatrixXd a, const Eigen::VectorXd& b)
{
    Eigen::VectorXd scale(a.cols());
    for (Eigen::Index j = 0; j < a.cols(); ++j) {
        const double n = a.col(j).norm();
        scale(j) = n > 0.0 ? 1.0 / n : 1.0;
        a.col(j) *= scale(j);
    }
    Eigen::VectorXd x = a.colPivHouseholderQr().solve(b);
    return x.cwiseProduct(scale);
}

// One pole relocation (the SK step): fit sigma(z) H(z) = p(z) with sigma = 1 + sum c~ phi, then the zeros
// of sigma are the new poles: eig(A - b c~^T) (Gustavsen & Semlyen 1999, Eq. 10-11, B.1).
void relocate(Rational& m, const Data& d)
{
    const int nb = m.basisSize();
    const auto k = static_cast<Eigen::Index>(d.z.size());
    Eigen::MatrixXd a(2 * k, 2 * nb + 1);
    Eigen::VectorXd rhs(2 * k);
    std::vector<Complex> row(static_cast<std::size_t>(nb));
    for (Eigen::Index i = 0; i < k; ++i) {
        basisRow(m, d.z[std::size_t(i)], row.data());
        const double w = d.weight[std::size_t(i)];
        const Complex h = d.h[std::size_t(i)];
        for (int j = 0; j < nb; ++j) {
            const Complex phi = w * row[std::size_t(j)];
            const Complex minusHphi = -h * phi;
            a(i, j) = phi.real();
            a(k + i, j) = phi.imag();
            a(i, nb + 1 + j) = minusHphi.real();
            a(k + i, nb + 1 + j) = minusHphi.imag();
        }
        a(i, nb) = w;
        a(k + i, nb) = 0.0;
        rhs(i) = w * h.real();
        rhs(k + i) = w * h.imag();
    }
    const Eigen::VectorXd x = solveScaled(std::move(a), rhs);
    Eigen::MatrixXd state = Eigen::MatrixXd::Zero(nb, nb);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(nb);
    int col = 0;
    for (const Complex& p : m.pairPoles) {
        state(col, col) = p.real();
        state(col, col + 1) = p.imag();
        state(col + 1, col) = -p.imag();
        state(col + 1, col + 1) = p.real();
        b(col) = 2.0;
        col += 2;
    }
    for (double p : m.realPoles) {
        state(col, col) = p;
        b(col) = 1.0;
        ++col;
    }
    const Eigen::VectorXd ctilde = x.segment(nb + 1, nb);
    const Eigen::EigenSolver<Eigen::MatrixXd> eig(state - b * ctilde.transpose(), false);
    m.pairPoles.clear();
    m.realPoles.clear();
    for (Eigen::Index i = 0; i < eig.eigenvalues().size(); ++i) {
        Complex p = eig.eigenvalues()(i);
        if (std::abs(p) > 1.0)
            p = 1.0 / std::conj(p); // reflect into the unit circle: the rig is stable
        if (std::abs(p.imag()) < 1e-12)
            m.realPoles.push_back(p.real());
        else if (p.imag() > 0.0)
            m.pairPoles.push_back(p);
    }
    m.pairResidues.assign(m.pairPoles.size(), Complex{});
    m.realResidues.assign(m.realPoles.size(), 0.0);
}

// Residues and d for fixed poles: linear least squares.
void fitResidues(Rational& m, const Data& d)
{
    const int nb = m.basisSize();
    const auto k = static_cast<Eigen::Index>(d.z.size());
    Eigen::MatrixXd a(2 * k, nb + 1);
    Eigen::VectorXd rhs(2 * k);
    std::vector<Complex> row(static_cast<std::size_t>(nb));
    for (Eigen::Index i = 0; i < k; ++i) {
        basisRow(m, d.z[std::size_t(i)], row.data());
        const double w = d.weight[std::size_t(i)];
        for (int j = 0; j < nb; ++j) {
            a(i, j) = w * row[std::size_t(j)].real();
            a(k + i, j) = w * row[std::size_t(j)].imag();
        }
        a(i, nb) = w;
        a(k + i, nb) = 0.0;
        rhs(i) = w * d.h[std::size_t(i)].real();
        rhs(k + i) = w * d.h[std::size_t(i)].imag();
    }
    const Eigen::VectorXd x = solveScaled(std::move(a), rhs);
    int col = 0;
    for (Complex& c : m.pairResidues) {
        c = {x(col), x(col + 1)};
        col += 2;
    }
    for (double& c : m.realResidues)
        c = x(col++);
    m.direct = x(nb);
}

// Parameters: per pair (Re a, Im a, Re c, Im c), per real pole (a, c), then d.
Eigen::VectorXd packed(const Rational& m)
{
    Eigen::VectorXd p(m.parameterCount());
    int i = 0;
    for (std::size_t k = 0; k < m.pairPoles.size(); ++k) {
        p(i++) = m.pairPoles[k].real();
        p(i++) = m.pairPoles[k].imag();
        p(i++) = m.pairResidues[k].real();
        p(i++) = m.pairResidues[k].imag();
    }
    for (std::size_t k = 0; k < m.realPoles.size(); ++k) {
        p(i++) = m.realPoles[k];
        p(i++) = m.realResidues[k];
    }
    p(i) = m.direct;
    return p;
}

void unpack(Rational& m, const Eigen::VectorXd& p)
{
    int i = 0;
    for (std::size_t k = 0; k < m.pairPoles.size(); ++k) {
        m.pairPoles[k] = {p(i), p(i + 1)};
        m.pairResidues[k] = {p(i + 2), p(i + 3)};
        i += 4;
    }
    for (std::size_t k = 0; k < m.realPoles.size(); ++k) {
        m.realPoles[k] = p(i);
        m.realResidues[k] = p(i + 1);
        i += 2;
    }
    m.direct = p(i);
}

// Per pole and point: phi = 1/(z - a) and its derivative in a, for a and conj(a); or, with a taper, the DFT
// of the tapered impulse response rho(m) a^{m-1} and of its derivative rho(m) (m-1) a^{m-2}.
struct PoleTerms {
    std::vector<Complex> phi, dphi, phiConj, dphiConj;
};

class TaperedTransform {
public:
    explicit TaperedTransform(const WelchTaper& taper)
        : m_taper(taper), m_n(taper.segmentLength), m_value(fftw_alloc_complex(m_n)), m_slope(fftw_alloc_complex(m_n))
    {
        m_valuePlan = fftw_plan_dft_1d(int(m_n), m_value, m_value, FFTW_FORWARD, FFTW_ESTIMATE);
        m_slopePlan = fftw_plan_dft_1d(int(m_n), m_slope, m_slope, FFTW_FORWARD, FFTW_ESTIMATE);
    }
    ~TaperedTransform()
    {
        fftw_destroy_plan(m_valuePlan);
        fftw_destroy_plan(m_slopePlan);
        fftw_free(m_value);
        fftw_free(m_slope);
    }
    TaperedTransform(const TaperedTransform&) = delete;
    TaperedTransform& operator=(const TaperedTransform&) = delete;

    void terms(Complex a, const std::vector<std::size_t>& bins, PoleTerms& t)
    {
        Complex power = 1.0, previous = 0.0; // a^{m-1}, a^{m-2}
        m_value[0][0] = m_value[0][1] = m_slope[0][0] = m_slope[0][1] = 0.0;
        for (std::size_t m = 1; m < m_n; ++m) {
            const double rho = m_taper.lagWeights[m];
            const Complex v = rho * power, dv = rho * double(m - 1) * previous;
            m_value[m][0] = v.real();
            m_value[m][1] = v.imag();
            m_slope[m][0] = dv.real();
            m_slope[m][1] = dv.imag();
            previous = power;
            power *= a;
        }
        fftw_execute(m_valuePlan);
        fftw_execute(m_slopePlan);
        const auto at = [](fftw_complex* x, std::size_t k) { return Complex(x[k][0], x[k][1]); };
        t.phi.resize(bins.size());
        t.dphi.resize(bins.size());
        t.phiConj.resize(bins.size());
        t.dphiConj.resize(bins.size());
        for (std::size_t i = 0; i < bins.size(); ++i) {
            const std::size_t k = bins[i] % m_n, mirror = (m_n - k) % m_n;
            t.phi[i] = at(m_value, k);
            t.dphi[i] = at(m_slope, k);
            t.phiConj[i] = std::conj(at(m_value, mirror)); // the sequence of conj(a) is the conjugate one
            t.dphiConj[i] = std::conj(at(m_slope, mirror));
        }
    }

private:
    const WelchTaper& m_taper;
    std::size_t m_n;
    fftw_complex* m_value;
    fftw_complex* m_slope;
    fftw_plan m_valuePlan = nullptr;
    fftw_plan m_slopePlan = nullptr;
};

PoleTerms analyticTerms(Complex a, const Data& d)
{
    PoleTerms t;
    for (const Complex& z : d.z) {
        const Complex p = 1.0 / (z - a), pc = 1.0 / (z - std::conj(a));
        t.phi.push_back(p);
        t.dphi.push_back(p * p);
        t.phiConj.push_back(pc);
        t.dphiConj.push_back(pc * pc);
    }
    return t;
}

// Weighted residuals (Re, Im stacked) and their Jacobian in the packed parameters.
double residuals(const Rational& m, const Data& d, Eigen::VectorXd& r, Eigen::MatrixXd* jacobian,
                 TaperedTransform* taper)
{
    const auto k = static_cast<Eigen::Index>(d.z.size());
    std::vector<PoleTerms> pair(m.pairPoles.size()), real(m.realPoles.size());
    for (std::size_t q = 0; q < m.pairPoles.size(); ++q) {
        if (taper)
            taper->terms(m.pairPoles[q], d.bins, pair[q]);
        else
            pair[q] = analyticTerms(m.pairPoles[q], d);
    }
    for (std::size_t q = 0; q < m.realPoles.size(); ++q) {
        if (taper)
            taper->terms(m.realPoles[q], d.bins, real[q]);
        else
            real[q] = analyticTerms(m.realPoles[q], d);
    }
    r.resize(2 * k);
    if (jacobian)
        jacobian->resize(2 * k, m.parameterCount());
    const Complex j(0.0, 1.0);
    for (Eigen::Index i = 0; i < k; ++i) {
        const auto n = std::size_t(i);
        const double w = d.weight[n];
        Complex model = m.direct;
        for (std::size_t q = 0; q < m.pairPoles.size(); ++q)
            model += m.pairResidues[q] * pair[q].phi[n] + std::conj(m.pairResidues[q]) * pair[q].phiConj[n];
        for (std::size_t q = 0; q < m.realPoles.size(); ++q)
            model += m.realResidues[q] * real[q].phi[n];
        const Complex e = w * (model - d.h[n]);
        r(i) = e.real();
        r(k + i) = e.imag();
        if (!jacobian)
            continue;
        int col = 0;
        const auto put = [&](Complex v) {
            (*jacobian)(i, col) = w * v.real();
            (*jacobian)(k + i, col) = w * v.imag();
            ++col;
        };
        for (std::size_t q = 0; q < m.pairPoles.size(); ++q) {
            const Complex c = m.pairResidues[q];
            const PoleTerms& t = pair[q];
            put(c * t.dphi[n] + std::conj(c) * t.dphiConj[n]);         // d/d Re a
            put(j * c * t.dphi[n] - j * std::conj(c) * t.dphiConj[n]); // d/d Im a
            put(t.phi[n] + t.phiConj[n]);                               // d/d Re c
            put(j * t.phi[n] - j * t.phiConj[n]);                       // d/d Im c
        }
        for (std::size_t q = 0; q < m.realPoles.size(); ++q) {
            put(m.realResidues[q] * real[q].dphi[n]);
            put(real[q].phi[n]);
        }
        put(1.0);
    }
    return r.squaredNorm();
}

// Levenberg-Marquardt from the vector-fitting solution; returns J^T J at the optimum.
Eigen::MatrixXd refine(Rational& m, const Data& d, double& sse, TaperedTransform* taper = nullptr)
{
    Eigen::VectorXd r;
    Eigen::MatrixXd jac;
    sse = residuals(m, d, r, &jac, taper);
    double lambda = 1e-3;
    for (int it = 0; it < 50; ++it) {
        const Eigen::MatrixXd jtj = jac.transpose() * jac;
        const Eigen::VectorXd g = jac.transpose() * r;
        Eigen::MatrixXd damped = jtj;
        damped.diagonal() += lambda * jtj.diagonal().cwiseMax(1e-300);
        const Eigen::VectorXd step = damped.ldlt().solve(-g);
        Rational trial = m;
        unpack(trial, packed(m) + step);
        bool stable = true;
        for (const Complex& a : trial.pairPoles)
            stable = stable && std::abs(a) < 1.0;
        for (double a : trial.realPoles)
            stable = stable && std::abs(a) < 1.0;
        Eigen::VectorXd rt;
        const double trialSse = stable ? residuals(trial, d, rt, nullptr, taper) : std::numeric_limits<double>::infinity();
        if (trialSse < sse) {
            const double gain = (sse - trialSse) / sse;
            m = trial;
            sse = residuals(m, d, r, &jac, taper);
            lambda = std::max(lambda / 10.0, 1e-12);
            if (gain < 1e-12)
                break;
        } else {
            lambda *= 10.0;
            if (lambda > 1e12)
                break;
        }
    }
    return jac.transpose() * jac;
}

Rational vectorFit(const Data& d, int pairs, int reals, double fromHz, double toHz, double fs, int iterations)
{
    Rational m;
    const double lo = std::max(fromHz, 1e-3), hi = std::max(toHz, lo * 1.01);
    for (int i = 0; i < pairs; ++i) {
        const double f = pairs == 1 ? std::sqrt(lo * hi) : lo * std::pow(hi / lo, double(i) / double(pairs - 1));
        const double w = 2.0 * std::numbers::pi * f;
        m.pairPoles.push_back(std::exp(Complex(-0.01 * w, w) / fs)); // Gustavsen's start: alpha = beta / 100
    }
    for (int i = 0; i < reals; ++i) {
        const double f = reals == 1 ? lo : lo * std::pow(hi / lo, double(i) / double(reals - 1));
        m.realPoles.push_back(std::exp(-2.0 * std::numbers::pi * f / fs));
    }
    m.pairResidues.assign(m.pairPoles.size(), Complex{});
    m.realResidues.assign(m.realPoles.size(), 0.0);
    for (int it = 0; it < iterations; ++it) {
        const std::vector<Complex> before = m.pairPoles;
        relocate(m, d);
        if (m.pairPoles.size() == before.size()) {
            double change = 0.0;
            for (std::size_t i = 0; i < before.size(); ++i)
                change = std::max(change, std::abs(m.pairPoles[i] - before[i]));
            if (change < 1e-12)
                break;
        }
    }
    fitResidues(m, d);
    return m;
}

struct ContinuousMode {
    double wn, zeta;
};

ContinuousMode toContinuous(Complex a, double fs)
{
    const Complex s = fs * std::log(a);
    const double wn = std::abs(s);
    return {wn, -s.real() / wn};
}

} // namespace

double IdentifiedMode::frequencyHz() const noexcept { return mode.naturalFrequency / (2.0 * std::numbers::pi); }

Complex ModalFit::response(double frequencyHz) const
{
    const Complex z = std::exp(Complex(0.0, 2.0 * std::numbers::pi * frequencyHz / sampleRateHz));
    Complex h = direct;
    for (std::size_t i = 0; i < poles.size(); ++i) {
        if (poles[i].imag() == 0.0)
            h += residues[i] / (z - poles[i]);
        else
            h += residues[i] / (z - poles[i]) + std::conj(residues[i]) / (z - std::conj(poles[i]));
    }
    return h;
}

std::vector<FrfPoint> frfPoints(const Spectra& spectra, const ModalFitOptions& options)
{
    const double to = options.toHz > 0.0 ? options.toHz : 0.45 * spectra.sampleRateHz;
    std::vector<FrfPoint> points;
    double peak = 0.0;
    for (std::size_t k = 1; k < spectra.frequencyHz.size(); ++k)
        peak = std::max(peak, std::abs(spectra.frf(k)));
    for (std::size_t k = 1; k < spectra.frequencyHz.size(); ++k) {
        const double f = spectra.frequencyHz[k];
        if (f < options.fromHz || f > to || spectra.coherence(k) < options.minimumCoherence)
            continue;
        // A floor on the deviation: a coherence of 1 (no noise at all) would give a weight without bound.
        const double sd = std::max(spectra.frfStandardDeviation(k), 1e-9 * peak);
        points.push_back({f, spectra.frf(k), sd, k});
    }
    return points;
}

ModalFit fitModes(const Spectra& spectra, const ModalFitOptions& options)
{
    const WelchTaper taper{spectra.segmentLength, hannLagWeights(spectra.segmentLength)};
    return fitModes(frfPoints(spectra, options), spectra.sampleRateHz, options, &taper);
}

ModalFit fitModes(const std::vector<FrfPoint>& points, double sampleRateHz, const ModalFitOptions& options,
                  const WelchTaper* taper)
{
    if (!(sampleRateHz > 0.0))
        throw std::invalid_argument("sample rate = " + numberText(sampleRateHz) + " Hz: must be > 0");
    if (options.maxModes < 1 || options.maxModes > 20)
        throw std::invalid_argument("maximum modes = " + numberText(options.maxModes) + ": must be in [1, 20]");
    if (options.toHz > 0.0 && options.toHz <= options.fromHz)
        throw std::invalid_argument("band " + numberText(options.fromHz) + " to " + numberText(options.toHz)
                                    + " Hz: the upper end must lie above the lower");
    if (points.size() < 8)
        throw std::invalid_argument(numberText(double(points.size()))
                                    + " frequency points with enough coherence: at least 8 are needed for a modal fit");
    Data d;
    for (const FrfPoint& p : points) {
        d.z.push_back(std::exp(Complex(0.0, 2.0 * std::numbers::pi * p.frequencyHz / sampleRateHz)));
        d.h.push_back(p.response);
        d.weight.push_back(1.0 / p.standardDeviation);
        d.bins.push_back(p.bin);
    }
    const double lo = points.front().frequencyHz, hi = points.back().frequencyHz;
    const double m = 2.0 * double(points.size());

    // Orders 1..maxModes pairs, with and without two real poles; the smallest BIC wins.
    Rational best;
    double bestBic = std::numeric_limits<double>::infinity(), bestSse = 0.0;
    Eigen::MatrixXd bestInformation;
    for (int pairs = 1; pairs <= options.maxModes; ++pairs) {
        for (int reals : {0, 2}) {
            Rational model = vectorFit(d, pairs, reals, lo, hi, sampleRateHz, options.iterations);
            if (model.parameterCount() >= m)
                continue;
            double sse = 0.0;
            Eigen::MatrixXd information = refine(model, d, sse);
            const double bic = m * std::log(sse / m) + double(model.parameterCount()) * std::log(m);
            if (std::isfinite(bic) && bic < bestBic) {
                bestBic = bic;
                best = model;
                bestSse = sse;
                bestInformation = std::move(information);
            }
        }
    }
    if (!std::isfinite(bestBic))
        throw std::invalid_argument("modal fit: no model order fits the " + numberText(double(points.size())) + " points");
    std::unique_ptr<TaperedTransform> transform = taper ? std::make_unique<TaperedTransform>(*taper) : nullptr;
    const double dof = std::max(1.0, m - double(best.parameterCount()));
    const double top = options.toHz > 0.0 ? options.toHz : 0.45 * sampleRateHz;
    // Covariance s^2 (J^T J)^-1 with s^2 = SSE / (M - P), times the window's equivalent noise bandwidth in
    // bins (1.5 for Hann) when the points are Welch bins: neighbouring bins share that much information, and
    // least squares counts them as independent. The modes' by the delta method on s = fs ln a.
    const double correlatedBins = taper ? 1.5 : 1.0;
    std::vector<IdentifiedMode> modes;
    for (;;) {
        // The chosen order against what Welch's estimate makes of it (WelchTaper).
        if (transform)
            bestInformation = refine(best, d, bestSse, transform.get());
        const Eigen::MatrixXd covariance =
            (correlatedBins * bestSse / dof) * bestInformation.completeOrthogonalDecomposition().pseudoInverse();
        modes.clear();
        std::vector<std::pair<std::size_t, double>> insignificant; // pair, relative sigma of omega_n
        for (std::size_t i = 0; i < best.pairPoles.size(); ++i) {
            const Complex a = best.pairPoles[i];
            const ContinuousMode cm = toContinuous(a, sampleRateHz);
            if (!(cm.zeta <= options.maximumDamping) || cm.wn < 2.0 * std::numbers::pi * options.fromHz
                || cm.wn > 2.0 * std::numbers::pi * top)
                continue; // background: kept in the model, not a mode of the band
            const double h = 1e-7 * std::abs(a);
            const ContinuousMode dr1 = toContinuous(a + h, sampleRateHz), dr0 = toContinuous(a - h, sampleRateHz);
            const ContinuousMode di1 = toContinuous(a + Complex(0, h), sampleRateHz);
            const ContinuousMode di0 = toContinuous(a - Complex(0, h), sampleRateHz);
            const Eigen::Matrix2d g{{(dr1.wn - dr0.wn) / (2 * h), (di1.wn - di0.wn) / (2 * h)},
                                    {(dr1.zeta - dr0.zeta) / (2 * h), (di1.zeta - di0.zeta) / (2 * h)}};
            const auto base = static_cast<Eigen::Index>(4 * i);
            const Eigen::Matrix2d c = g * covariance.block<2, 2>(base, base) * g.transpose();
            IdentifiedMode mode;
            mode.mode = {cm.wn, cm.zeta};
            mode.naturalFrequencySigma = std::sqrt(std::max(0.0, c(0, 0)));
            mode.dampingSigma = std::sqrt(std::max(0.0, c(1, 1)));
            mode.peakGain = std::abs(best.pairResidues[i]) / std::max(1e-300, 1.0 - std::abs(a));
            // A mode is a pole pair the data pin down: damped (not a line on the unit circle), its frequency
            // within maximumRelativeSigma, its damping not lost in its own uncertainty.
            const bool significant = cm.zeta >= options.minimumDamping
                                     && mode.naturalFrequencySigma <= options.maximumRelativeSigma * cm.wn
                                     && mode.dampingSigma <= std::max(0.5 * cm.zeta, 0.005);
            if (!significant) {
                // An undamped line ranks as the least determined.
                insignificant.emplace_back(i, cm.zeta < options.minimumDamping ? 1e300 : mode.naturalFrequencySigma / cm.wn);
                continue;
            }
            mode.halfPowerDamping = halfPowerDamping(points, mode.frequencyHz());
            modes.push_back(mode);
        }
        if (insignificant.empty() || best.pairPoles.size() == 1)
            break;
        // Drop the least determined pair and fit again without it.
        const std::size_t worst =
            std::max_element(insignificant.begin(), insignificant.end(), [](const auto& x, const auto& y) { return x.second < y.second; })
                ->first;
        best.pairPoles.erase(best.pairPoles.begin() + std::ptrdiff_t(worst));
        best.pairResidues.erase(best.pairResidues.begin() + std::ptrdiff_t(worst));
        fitResidues(best, d);
        bestInformation = refine(best, d, bestSse, nullptr);
    }

    ModalFit fit;
    fit.sampleRateHz = sampleRateHz;
    fit.points = points.size();
    fit.polePairs = int(best.pairPoles.size());
    fit.realPoles = int(best.realPoles.size());
    fit.normalisedError = std::sqrt(bestSse / std::max(1.0, m - double(best.parameterCount())));
    fit.direct = best.direct;
    for (std::size_t i = 0; i < best.pairPoles.size(); ++i) {
        fit.poles.push_back(best.pairPoles[i]);
        fit.residues.push_back(best.pairResidues[i]);
    }
    for (std::size_t i = 0; i < best.realPoles.size(); ++i) {
        fit.poles.emplace_back(best.realPoles[i], 0.0);
        fit.residues.emplace_back(best.realResidues[i], 0.0);
    }
    fit.modes = std::move(modes);
    std::sort(fit.modes.begin(), fit.modes.end(),
              [](const IdentifiedMode& x, const IdentifiedMode& y) { return x.mode.naturalFrequency < y.mode.naturalFrequency; });
    return fit;
}

std::optional<double> halfPowerDamping(const std::vector<FrfPoint>& points, double frequencyHz)
{
    if (points.size() < 3)
        return std::nullopt;
    std::size_t k = 0;
    for (std::size_t i = 1; i < points.size(); ++i)
        if (std::abs(points[i].frequencyHz - frequencyHz) < std::abs(points[k].frequencyHz - frequencyHz))
            k = i;
    // Climb to the local maximum of |H|.
    const auto mag = [&](std::size_t i) { return std::abs(points[i].response); };
    while (k + 1 < points.size() && mag(k + 1) > mag(k))
        ++k;
    while (k > 0 && mag(k - 1) > mag(k))
        --k;
    if (k == 0 || k + 1 == points.size())
        return std::nullopt;
    const double peak = mag(k), half = peak / std::numbers::sqrt2;
    const auto crossing = [&](int direction) -> std::optional<double> {
        std::size_t i = k;
        while (true) {
            if ((direction < 0 && i == 0) || (direction > 0 && i + 1 == points.size()))
                return std::nullopt;
            const std::size_t j = direction < 0 ? i - 1 : i + 1;
            if (mag(j) > peak)
                return std::nullopt; // another, higher peak before the -3 dB point: not isolated
            if (mag(j) <= half) {
                const double t = (mag(i) - half) / (mag(i) - mag(j));
                return points[i].frequencyHz + t * (points[j].frequencyHz - points[i].frequencyHz);
            }
            i = j;
        }
    };
    const std::optional<double> f1 = crossing(-1), f2 = crossing(+1);
    if (!f1 || !f2)
        return std::nullopt;
    return (*f2 - *f1) / (2.0 * points[k].frequencyHz);
}

} // namespace posicast::ident
