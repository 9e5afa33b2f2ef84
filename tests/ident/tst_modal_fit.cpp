// Welch spectra, the H1 estimate and the modal fit on synthetic records with known modes: the truth is put
// in by construction (each mode a discrete second-order section with poles e^{pT}, p = -zeta wn +- j wd,
// which is what a zero-order-hold input gives), so the recovered wn and zeta are checked against it.
#include "core/ident/modal_fit.hpp"
#include "core/ident/spectra.hpp"

#include <QTest>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <vector>

using namespace posicast;
using namespace posicast::ident;

namespace {

constexpr double kRate = 500.0; // [Hz]

struct TrueMode {
    double hz;
    double zeta;
    double gain;
};

// y = sum over modes of (b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2) u, poles exactly e^{pT}. The numerator
// is the ZOH image of gain wn^2 / (s^2 + 2 zeta wn s + wn^2) (its DC gain `gain`), b1 = b2 for simplicity
// (a zero at z = -1): the modes, not the zeros, are what is checked.
std::vector<double> simulate(const std::vector<double>& u, const std::vector<TrueMode>& modes)
{
    std::vector<double> y(u.size(), 0.0);
    for (const TrueMode& m : modes) {
        const double wn = 2.0 * std::numbers::pi * m.hz;
        const std::complex<double> p(-m.zeta * wn, wn * std::sqrt(1.0 - m.zeta * m.zeta));
        const std::complex<double> z = std::exp(p / kRate);
        const double a1 = -2.0 * z.real(), a2 = std::norm(z);
        const double b = m.gain * (1.0 + a1 + a2) / 2.0; // DC gain (b1 + b2)/(1 + a1 + a2) = gain
        double y1 = 0.0, y2 = 0.0, u1 = 0.0, u2 = 0.0;
        for (std::size_t k = 0; k < u.size(); ++k) {
            const double v = b * u1 + b * u2 - a1 * y1 - a2 * y2;
            y2 = y1;
            y1 = v;
            u2 = u1;
            u1 = u[k];
            y[k] += v;
        }
    }
    return y;
}

std::vector<double> whiteNoise(std::size_t n, unsigned seed, double sigma = 1.0)
{
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g(0.0, sigma);
    std::vector<double> x(n);
    for (double& v : x)
        v = g(rng);
    return x;
}

double rms(const std::vector<double>& x)
{
    double s = 0.0;
    for (double v : x)
        s += v * v;
    return std::sqrt(s / double(x.size()));
}

// The identified mode nearest in frequency to the true one.
const IdentifiedMode& nearest(const ModalFit& fit, const TrueMode& truth)
{
    std::size_t best = 0;
    for (std::size_t i = 1; i < fit.modes.size(); ++i)
        if (std::abs(fit.modes[i].frequencyHz() - truth.hz) < std::abs(fit.modes[best].frequencyHz() - truth.hz))
            best = i;
    return fit.modes[best];
}

} // namespace

class TestModalFit : public QObject {
    Q_OBJECT
private slots:
    void welchOfWhiteNoiseIsItsVariance()
    {
        // White noise of variance s^2 at rate fs has the one-sided density 2 s^2 / fs; the average over the
        // bins of 7 segments x (N/2) bins has a relative standard deviation ~ 1/sqrt(7 * 1875) ~ 0.9 %.
        const std::vector<double> x = whiteNoise(15000, 3, 2.0);
        const std::vector<double> psd = welchPsd(x, kRate);
        double mean = 0.0;
        for (std::size_t k = 1; k + 1 < psd.size(); ++k)
            mean += psd[k];
        mean /= double(psd.size() - 2);
        QVERIFY2(std::abs(mean / (2.0 * 4.0 / kRate) - 1.0) < 0.03, qPrintable(QString::number(mean)));
        // The identity system: H1 = 1, coherence 1 at every bin.
        const Spectra s = welch(x, x, kRate);
        QCOMPARE(s.segments, std::size_t(7));
        for (std::size_t k = 1; k < s.frequencyHz.size(); ++k) {
            QVERIFY(std::abs(s.frf(k) - 1.0) < 1e-12);
            QVERIFY(std::abs(s.coherence(k) - 1.0) < 1e-12);
        }
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, welch(x, std::vector<double>(10), kRate));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, welch(x, x, kRate, {.segmentLength = 8}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, welch(x, x, kRate, {.segmentLength = 0, .overlap = 0.99}));
    }

    void oneMode()
    {
        // Noise-free: the only error is leakage. Its mean (the window's smearing) is in the tapered model; what
        // is left is its randomness over 7 segments of one realisation, which also lowers the coherence and so
        // enters the stated uncertainty: recovered within 3 sigma, and sigma is small (coherence ~ 1 near the
        // peak): wn within 0.05 %, zeta within 2 %.
        const std::vector<TrueMode> truth{{2.0, 0.05, 1.0}};
        const std::vector<double> u = whiteNoise(60000, 1);
        const ModalFit fit = fitModes(welch(u, simulate(u, truth), kRate), {.fromHz = 0.2, .toHz = 20.0});
        QCOMPARE(fit.modes.size(), std::size_t(1));
        const IdentifiedMode& m = fit.modes.front();
        QVERIFY2(std::abs(m.frequencyHz() / 2.0 - 1.0) < 5e-4, qPrintable(QString::number(m.frequencyHz())));
        QVERIFY2(std::abs(m.mode.damping / 0.05 - 1.0) < 0.02, qPrintable(QString::number(m.mode.damping)));
        QVERIFY(std::abs(m.mode.naturalFrequency - 4.0 * std::numbers::pi) <= 3.0 * m.naturalFrequencySigma);
        QVERIFY(std::abs(m.mode.damping - 0.05) <= 3.0 * m.dampingSigma);
        // Half power on an isolated peak: the bins are 1/30 Hz apart against a half-power band of 0.2 Hz,
        // so linear interpolation of |H| gets zeta within ~10 %.
        QVERIFY(m.halfPowerDamping.has_value());
        QVERIFY2(std::abs(*m.halfPowerDamping / 0.05 - 1.0) < 0.1, qPrintable(QString::number(*m.halfPowerDamping)));
    }

    void twoCloseModes()
    {
        // 5.0 and 5.4 Hz, half-power bands 0.2 and 0.32 Hz: they overlap in |H| (no half-power damping for
        // both), but the rational fit separates them; tolerances as for one mode.
        const std::vector<TrueMode> truth{{5.0, 0.02, 1.0}, {5.4, 0.03, 0.7}};
        const std::vector<double> u = whiteNoise(60000, 2);
        const ModalFit fit = fitModes(welch(u, simulate(u, truth), kRate), {.fromHz = 1.0, .toHz = 20.0});
        QCOMPARE(fit.modes.size(), std::size_t(2));
        for (const TrueMode& t : truth) {
            const IdentifiedMode& m = nearest(fit, t);
            QVERIFY2(std::abs(m.frequencyHz() / t.hz - 1.0) < 5e-4, qPrintable(QString::number(m.frequencyHz())));
            QVERIFY2(std::abs(m.mode.damping / t.zeta - 1.0) < 0.02, qPrintable(QString::number(m.mode.damping)));
            QVERIFY(std::abs(m.frequencyHz() - t.hz) <= 3.0 * m.naturalFrequencySigma / (2.0 * std::numbers::pi));
            QVERIFY(std::abs(m.mode.damping - t.zeta) <= 3.0 * m.dampingSigma);
        }
    }

    void threeModesInNoise()
    {
        // Output noise at 20 dB SNR (noise RMS = 0.1 x signal RMS), white. Near a mode's peak the noise is
        // small against |H| (coherence near 1), so wn is determined to a fraction of the half-power band:
        // tolerance 1 % on wn, 15 % on zeta; and the stated uncertainty covers the truth: within 3 sigma.
        const std::vector<TrueMode> truth{{1.5, 0.05, 1.0}, {7.0, 0.03, 0.3}, {18.0, 0.02, 0.1}};
        const std::vector<double> u = whiteNoise(60000, 4);
        std::vector<double> y = simulate(u, truth);
        const std::vector<double> noise = whiteNoise(y.size(), 5, 0.1 * rms(y));
        for (std::size_t k = 0; k < y.size(); ++k)
            y[k] += noise[k];
        const ModalFit fit = fitModes(welch(u, y, kRate), {.fromHz = 0.3, .toHz = 40.0});
        QVERIFY2(fit.modes.size() >= 3, qPrintable(QString::number(fit.modes.size())));
        for (const TrueMode& t : truth) {
            const IdentifiedMode& m = nearest(fit, t);
            const double wn = 2.0 * std::numbers::pi * t.hz;
            const QString what = QStringLiteral("%1 Hz: wn %2 +- %3, zeta %4 +- %5")
                                     .arg(t.hz)
                                     .arg(m.mode.naturalFrequency)
                                     .arg(m.naturalFrequencySigma)
                                     .arg(m.mode.damping)
                                     .arg(m.dampingSigma);
            qInfo("%s", qPrintable(what));
            QVERIFY2(std::abs(m.mode.naturalFrequency / wn - 1.0) < 0.01, qPrintable(what));
            QVERIFY2(std::abs(m.mode.damping / t.zeta - 1.0) < 0.15, qPrintable(what));
            QVERIFY2(std::abs(m.mode.naturalFrequency - wn) <= 3.0 * m.naturalFrequencySigma, qPrintable(what));
            QVERIFY2(std::abs(m.mode.damping - t.zeta) <= 3.0 * m.dampingSigma, qPrintable(what));
            QVERIFY(m.naturalFrequencySigma > 0.0 && m.dampingSigma > 0.0);
        }
    }
};

QTEST_APPLESS_MAIN(TestModalFit)
#include "tst_modal_fit.moc"
