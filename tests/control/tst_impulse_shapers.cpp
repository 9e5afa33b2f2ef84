// Impulse shaper designers against seed 001 Eq. 1-2 (hand formulas here), the 3-mode ZVD of seed 001 and
// the exact EI shapers (checked-in scripts under data/), the delayed-input zeros of seed 000 Eq. 8-9, and
// sampling: a 40 Hz ZV split over two samples against the same shaper rounded to the nearest sample.
#include "core/control/impulse_shapers.hpp"
#include "core/control/polynomial.hpp"
#include "core/control/streaming_shaper.hpp"
#include "tests/common/error_message.hpp"
#include "tests/common/test_data.hpp"

#include <QTest>

#include <cmath>
#include <numbers>
#include <vector>

using namespace posicast::control;

namespace {
constexpr double pi = std::numbers::pi;

std::vector<std::vector<double>> readCsv(const char* name) { return posicast::test::csvNumbers(name); }

bool near(double a, double b, double tolerance) { return std::abs(a - b) <= tolerance; }

// Unit step response of w^2/(s^2 + 2 zeta w s + w^2), 0 for t < 0.
double stepResponse(const Mode& m, double t)
{
    if (t < 0.0)
        return 0.0;
    const double c = std::sqrt(1.0 - m.damping * m.damping);
    const double wd = m.naturalFrequency * c;
    return 1.0 - std::exp(-m.damping * m.naturalFrequency * t) * (std::cos(wd * t) + m.damping / c * std::sin(wd * t));
}
} // namespace

class TestImpulseShapers : public QObject {
    Q_OBJECT
private slots:
    void zvIsSeedEquation1()
    {
        const Mode mode{5.0, 0.1};
        // Seed 001 Eq. 1: F2 = exp(-zeta pi / sqrt(1 - zeta^2)), t2 = pi / (wn sqrt(1 - zeta^2)); scaled to sum 1.
        const double k = std::exp(-0.1 * pi / std::sqrt(1.0 - 0.01));
        const double t2 = pi / (5.0 * std::sqrt(1.0 - 0.01));
        const ImpulseSequence zv = designZv(mode);
        QCOMPARE(zv.size(), std::size_t{2});
        QVERIFY(near(zv[0].time, 0.0, 0.0) && near(zv[1].time, t2, 1e-15));
        QVERIFY(near(zv[0].amplitude, 1.0 / (1.0 + k), 1e-15));
        QVERIFY(near(zv[1].amplitude, k / (1.0 + k), 1e-15));
        QVERIFY(residualVibration(zv, mode) < 1e-14);
    }
    void zvdIsSeedEquation2()
    {
        const Mode mode{5.0, 0.1};
        // Seed 001 Eq. 2: third impulse K^2 at t3 = 2 pi / (wn sqrt(1 - zeta^2)); the middle one is 2K (the
        // derivative condition; the extracted text of the paper shows only the third). Sum scaled to 1.
        const double k = std::exp(-0.1 * pi / std::sqrt(1.0 - 0.01));
        const double t2 = pi / (5.0 * std::sqrt(1.0 - 0.01));
        const double t3 = 2.0 * pi / (5.0 * std::sqrt(1.0 - 0.01));
        const double s = (1.0 + k) * (1.0 + k);
        const ImpulseSequence zvd = designZvd(mode);
        QCOMPARE(zvd.size(), std::size_t{3});
        QVERIFY(near(zvd[1].time, t2, 1e-15) && near(zvd[2].time, t3, 1e-15));
        QVERIFY(near(zvd[0].amplitude, 1.0 / s, 1e-15));
        QVERIFY(near(zvd[1].amplitude, 2.0 * k / s, 1e-15));
        QVERIFY(near(zvd[2].amplitude, k * k / s, 1e-15));
        // Zero vibration and zero slope at the mode: V(1 +- e) = O(e^2).
        QVERIFY(residualVibration(zvd, mode) < 1e-14);
        const double e = 1e-3;
        QVERIFY(residualVibration(zvd, {5.0 * (1.0 + e), 0.1}) < 10.0 * e * e);
        QVERIFY(residualVibration(designZv(mode), {5.0 * (1.0 + e), 0.1}) > 0.1 * e);
    }
    void zvddAndHigherAreBinomial()
    {
        const Mode mode{3.0, 0.05};
        const double k = std::exp(-0.05 * pi / std::sqrt(1.0 - 0.0025));
        const double t = pi / (3.0 * std::sqrt(1.0 - 0.0025));
        const ImpulseSequence zvdd = designZvdd(mode);
        const double expected[] = {1.0, 3.0 * k, 3.0 * k * k, k * k * k};
        QCOMPARE(zvdd.size(), std::size_t{4});
        for (int i = 0; i < 4; ++i) {
            QVERIFY(near(zvdd[i].amplitude, expected[i] / std::pow(1.0 + k, 3), 1e-15));
            QVERIFY(near(zvdd[i].time, i * t, 1e-14));
        }
        // ZV-D^4: (1 + Kz)^5, e.g. the middle coefficient 10 K^2 / (1 + K)^5.
        const ImpulseSequence zvd4 = designZvDn(mode, 4);
        QCOMPARE(zvd4.size(), std::size_t{6});
        QVERIFY(near(zvd4[2].amplitude, 10.0 * k * k / std::pow(1.0 + k, 5), 1e-15));
        QVERIFY(near(zvd4.amplitudeSum(), 1.0, 1e-15));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, designZvDn(mode, -1));
    }
    void convolutionMergesCoincidentImpulses()
    {
        // ZV * ZV for the same mode: [1, K] * [1, K] = [1, 2K, K^2] at [0, T, 2T], i.e. ZVD (3 impulses, not 4).
        const Mode mode{7.0, 0.2};
        const ImpulseSequence zvTwice = designShaper({ShaperMethod::Zv}, std::vector<Mode>{mode, mode});
        const ImpulseSequence zvd = designZvd(mode);
        QCOMPARE(zvTwice.size(), std::size_t{3});
        for (std::size_t i = 0; i < 3; ++i) {
            QVERIFY(near(zvTwice[i].time, zvd[i].time, 1e-12));
            QVERIFY(near(zvTwice[i].amplitude, zvd[i].amplitude, 1e-15));
        }
    }
    void threeModeZvdOfSeed001()
    {
        const std::vector<Mode> modes{{2.83, 0.0935}, {6.82, 0.215}, {17.1, 0.0813}};
        const ImpulseSequence s = designShaper({ShaperMethod::Zvd}, modes);
        QCOMPARE(s.size(), std::size_t{27});
        QVERIFY(near(s.amplitudeSum(), 1.0, 1e-14));
        // By hand: the first impulse is prod 1/(1+K_i)^2, the last prod K_i^2/(1+K_i)^2 at 2 (T1 + T2 + T3).
        double first = 1.0, last = 1.0, duration = 0.0;
        for (const Mode& m : modes) {
            const double c = std::sqrt(1.0 - m.damping * m.damping);
            const double k = std::exp(-m.damping * pi / c);
            first /= (1.0 + k) * (1.0 + k);
            last *= k * k / ((1.0 + k) * (1.0 + k));
            duration += 2.0 * pi / (m.naturalFrequency * c);
        }
        QVERIFY(near(s[0].amplitude, first, 1e-15));
        QVERIFY(near(s[26].amplitude, last, 1e-15));
        QVERIFY(near(s.duration(), duration, 1e-12));
        qInfo("3-mode ZVD: 27 impulses over %.4f s (seed 001: 450 steps of 0.01 s)", s.duration());
        // Every impulse against numpy's convolution (data/make_shaper_reference.py).
        const auto reference = readCsv("zvd3_reference.csv");
        QCOMPARE(reference.size(), std::size_t{27});
        for (std::size_t i = 0; i < 27; ++i) {
            QVERIFY2(near(s[i].time, reference[i][0], 1e-12), qPrintable(QString::number(i)));
            QVERIFY2(near(s[i].amplitude, reference[i][1], 1e-14), qPrintable(QString::number(i)));
        }
        for (const Mode& m : modes)
            QVERIFY(residualVibration(s, m) < 1e-12);
    }
    void eiAgainstExactSolution()
    {
        // Rows: zeta, V, A1, A2, A3, t2 [T_d], r_lo, r_hi from data/make_ei_reference.py (fsolve on the EI
        // constraints, independent of the curve fit).
        for (const auto& row : readCsv("ei_reference.csv")) {
            const double zeta = row[0], v = row[1];
            const Mode mode{10.0, zeta};
            const ImpulseSequence ei = designEi(mode, v);
            const double td = 2.0 * pi / (10.0 * std::sqrt(1.0 - zeta * zeta));
            const QByteArray what = QStringLiteral("zeta %1 V %2").arg(zeta).arg(v).toLatin1();
            QCOMPARE(ei.size(), std::size_t{3});
            QVERIFY2(near(ei.amplitudeSum(), 1.0, 1e-14), what);
            QVERIFY2(near(ei[0].amplitude, row[2], 0.01), what);
            QVERIFY2(near(ei[1].amplitude, row[3], 0.01), what);
            QVERIFY2(near(ei[2].amplitude, row[4], 0.01), what);
            QVERIFY2(near(ei[1].time / td, row[5], 0.0015), what);
            QVERIFY2(near(ei[2].time, td, 1e-14), what);
            // V at the design frequency is the tolerable vibration; ~0 at the two zero frequencies.
            QVERIFY2(near(residualVibration(ei, mode), v, 1e-12), what);
            const double zeroTolerance = v <= 0.05 ? 0.001 : 0.008;
            QVERIFY2(residualVibration(ei, {10.0 * row[6], zeta}) < zeroTolerance, what);
            QVERIFY2(residualVibration(ei, {10.0 * row[7], zeta}) < zeroTolerance, what);
        }
    }
    void badValuesAreNamed()
    {
        const auto message = [](auto&& f) { return posicast::test::messageOf<std::invalid_argument>(f); };
        QVERIFY(message([] { designZv({10.0, 1.0}); }).contains(QStringLiteral("zeta = 1")));
        QVERIFY(message([] { designZvd({10.0, -0.1}); }).contains(QStringLiteral("zeta = -0.1")));
        QVERIFY(message([] { designZv({10.0, std::nan("")}); }).contains(QStringLiteral("zeta = nan")));
        QVERIFY(message([] { designZv({0.0, 0.1}); }).contains(QStringLiteral("omega_n = 0")));
        QVERIFY(message([] { designZv({-3.0, 0.1}); }).contains(QStringLiteral("omega_n = -3")));
        QVERIFY(message([] { designEi({10.0, 0.1}, 0.2); }).contains(QStringLiteral("V = 0.2")));
        QVERIFY(message([] { designEi({10.0, 0.1}, std::nan("")); }).contains(QStringLiteral("V = nan")));
        QVERIFY(message([] { designEi({10.0, 0.35}, 0.05); }).contains(QStringLiteral("zeta = 0.35")));
        QVERIFY(message([] { designShaper({ShaperMethod::Zv}, std::vector<Mode>{}); }).contains(QStringLiteral("no mode")));
        QVERIFY(message([] { ImpulseSequence{{0.1, 0.5}, {0.1, 0.5}}; }).contains(QStringLiteral("impulse 2")));
        QVERIFY(!tryDesignShaper({ShaperMethod::Ei, 0.05}, std::vector<Mode>{{10.0, 0.5}}).has_value());
        QVERIFY(tryDesignShaper({ShaperMethod::Ei, 0.05}, std::vector<Mode>{{10.0, 0.3}}).has_value());
    }
    void delayedInputZerosSitAtPlantPoles()
    {
        const Mode mode{12.0, 0.08};
        const DelayedInputShaper c = DelayedInputShaper::design(mode);
        // Eq. 7: K1 = 1/(1+K), K2 = K/(1+K) (= ZV), T = pi / b.
        const ImpulseSequence zv = designZv(mode);
        QVERIFY(near(c.k1, zv[0].amplitude, 1e-15) && near(c.k2, zv[1].amplitude, 1e-15));
        QVERIFY(near(c.delay, zv[1].time, 1e-15));
        // Plant poles from the characteristic polynomial s^2 + 2 zeta wn s + wn^2 (Eq. 2).
        auto poles = Polynomial{144.0, 2.0 * 0.08 * 12.0, 1.0}.roots();
        const std::complex<double> upper = poles[0].imag() > 0 ? poles[0] : poles[1];
        const auto zeros = c.zeros(3);
        QCOMPARE(zeros.size(), std::size_t{6});
        // Eq. 9: s = -a +- j n b, n = 1, 3, 5: the n = 1 pair is the plant's pole pair.
        QVERIFY(std::abs(zeros[0] - upper) < 1e-12);
        QVERIFY(std::abs(zeros[1] - std::conj(upper)) < 1e-12);
        for (int p = 0; p < 3; ++p) {
            const std::complex<double> expected(upper.real(), (2 * p + 1) * upper.imag());
            QVERIFY(std::abs(zeros[2 * static_cast<std::size_t>(p)] - expected) < 1e-10);
            // and C(s) = K1 + K2 e^{-sT} vanishes there.
            const std::complex<double> value = c.k1 + c.k2 * std::exp(-zeros[2 * static_cast<std::size_t>(p)] * c.delay);
            QVERIFY(std::abs(value) < 1e-14);
        }
    }
    void sensitivityOfUndampedZvIsCosine()
    {
        // Undamped ZV: V(r) = |1 + e^{j pi r}| / 2 = |cos(pi r / 2)|.
        const Mode mode{4.0, 0.0};
        const auto curve = sensitivityCurve(designZv(mode), mode, 0.5, 1.5, 11);
        QCOMPARE(curve.size(), std::size_t{11});
        for (const auto& p : curve)
            QVERIFY(near(p.residualVibration, std::abs(std::cos(pi * p.frequencyRatio / 2.0)), 1e-14));
        QVERIFY(near(curve[5].frequencyRatio, 1.0, 1e-15));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sensitivityCurve(designZv(mode), mode, 0.0, 1.0, 5));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sensitivityCurve(designZv(mode), mode, 1.0, 0.5, 5));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sensitivityCurve(designZv(mode), mode, 0.5, 1.5, 1));
    }
    void splitBeatsRoundingAtFortyHertz()
    {
        // 40 Hz, zeta 0.05, sampled so that T = pi/omega_d is exactly 12.5 samples (998.75 Hz).
        const Mode mode{2.0 * pi * 40.0, 0.05};
        const double halfPeriodS = pi / (mode.naturalFrequency * std::sqrt(1.0 - 0.05 * 0.05));
        const double rate = 12.5 / halfPeriodS;
        const ImpulseSequence zv = designZv(mode);
        const ShaperTaps split = ShaperTaps::sample(zv, rate);
        QCOMPARE(split.size(), std::size_t{3}); // 0, 12, 13
        const ImpulseSequence rounded{{0.0, zv[0].amplitude}, {std::round(12.5) / rate, zv[1].amplitude}};

        // By the residual-vibration formula (unshaped: V = 1).
        const double vSplit = residualVibration(split.sequence(), mode);
        const double vRounded = residualVibration(rounded, mode);

        // On the plant, exactly: the shaper's staircase output u[k] drives the plant through a zero-order
        // hold, so y(t) = sum_k (u[k] - u[k-1]) s(t - k/rate) with s the closed-form step response.
        const auto simulatedRatio = [&](const ShaperTaps& taps) {
            StreamingShaper shaper(64, taps);
            std::vector<double> du;
            double previous = 0.0;
            for (int k = 0; k < 40; ++k) {
                const double u = shaper.step(1.0);
                du.push_back(u - previous);
                previous = u;
            }
            // V compares with the vibration of an unshaped step applied at the last impulse t_n (the DESIGN.md
            // formula's factor e^{-zeta w t_n}): the largest |y - 1| e^{zeta wn t} (decay taken out) against
            // that of s(t - t_n), over two periods after the shaper has ended.
            const double tn = taps.maxDelay() / rate;
            const double t0 = 14.0 / rate, window = 2.0 / 40.0;
            double shaped = 0.0, unshaped = 0.0;
            for (int i = 0; i <= 4000; ++i) {
                const double t = t0 + window * i / 4000.0;
                double y = 0.0;
                for (std::size_t k = 0; k < du.size(); ++k)
                    y += du[k] * stepResponse(mode, t - static_cast<double>(k) / rate);
                const double envelope = std::exp(mode.damping * mode.naturalFrequency * t);
                shaped = std::max(shaped, std::abs(y - 1.0) * envelope);
                unshaped = std::max(unshaped, std::abs(stepResponse(mode, t - tn) - 1.0) * envelope);
            }
            return shaped / unshaped;
        };
        const double simSplit = simulatedRatio(split);
        const double simRounded = simulatedRatio(ShaperTaps::sample(rounded, rate));
        qInfo("40 Hz ZV at %.2f Hz: residual vibration split %.3f %% (plant %.3f %%), rounded %.3f %% (plant %.3f %%)",
              rate, 100.0 * vSplit, 100.0 * simSplit, 100.0 * vRounded, 100.0 * simRounded);
        QVERIFY(vSplit < 0.01);
        QVERIFY(simSplit < 0.01);
        QVERIFY(vRounded > 0.03);
        QVERIFY(simRounded > 0.03);
        QVERIFY(near(simSplit, vSplit, 1e-4));
        QVERIFY(near(simRounded, vRounded, 1e-4));
    }
};

QTEST_APPLESS_MAIN(TestImpulseShapers)
#include "tst_impulse_shapers.moc"
