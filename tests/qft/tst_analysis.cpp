// Loop analysis: step responses against closed forms, stability by roots, margins and family checks on
// cases small enough to work by hand.
#include "core/qft/analysis.hpp"
#include "tests/common/qft_band_spec.hpp"
#include "tests/qft/first_order_loop.hpp"

#include <QTest>

#include <cmath>
#include <complex>

using namespace posicast::qft;

using posicast::qft::test::firstOrderLoop;

class TestAnalysis : public QObject {
    Q_OBJECT
private slots:
    void stepOfFirstOrder()
    {
        // 1/(s + 1): y(t) = 1 - e^{-t}, exact at the samples under ZOH of a step
        const auto y = stepResponse(Rational::fromDescending({1}, {1, 1}), 0.01, 501);
        for (int k = 0; k < 501; k += 50)
            QVERIFY(std::abs(y[static_cast<std::size_t>(k)] - (1.0 - std::exp(-0.01 * k))) < 1e-12);
    }
    void stepOfSecondOrderWithFeedthrough()
    {
        // (s^2 + 3 s + 1)/(s + 1)^2 = 1 + s/(s + 1)^2, so the step gives Y = 1/s + 1/(s + 1)^2,
        // y(t) = 1 + t e^{-t} (and y(0) = 1 from the feedthrough)
        const auto y = stepResponse(Rational::fromDescending({1, 3, 1}, {1, 2, 1}), 0.05, 201);
        QCOMPARE(y[0], 1.0);
        for (int k = 0; k < 201; k += 20) {
            const double t = 0.05 * k;
            QVERIFY(std::abs(y[static_cast<std::size_t>(k)] - (1.0 + t * std::exp(-t))) < 1e-10);
        }
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, stepResponse(Rational::fromDescending({1, 0}, {1}), 0.1, 3));
    }
    void stabilityByRoots()
    {
        const auto unstable = closedLoopStability(firstOrderLoop(0.5));
        QCOMPARE(unstable.size(), std::size_t{1});
        QVERIFY(!unstable[0].stable);
        QVERIFY(std::abs(unstable[0].maxRealPart - 0.5) < 1e-12);
        const auto stable = closedLoopStability(firstOrderLoop(2.0));
        QVERIFY(stable[0].stable);
        QVERIFY(std::abs(stable[0].maxRealPart + 1.0) < 1e-12);
    }
    void marginAndCheckOfOutputDisturbance()
    {
        // P = 1/(s - 1), G = 3 at 1 rad/s: L = 3/(j - 1), |1 + L| = |(j + 2)/(j - 1)| = sqrt(5/2),
        // |S| = sqrt(2/5) = -3.979 dB; against W = 0 dB the check margin is 3.979 dB.
        Design d = firstOrderLoop(3.0);
        d.specs = {posicast::test::bandSpec(SpecKind::OutputDisturbance, 0.5, 2.0, 1.0)};
        const auto rows = familyCheck(d, {1.0});
        QCOMPARE(rows.size(), std::size_t{1});
        QVERIFY(std::abs(rows[0].worstDb - 10.0 * std::log10(0.4)) < 1e-12);
        QVERIFY(std::abs(rows[0].marginDb + 10.0 * std::log10(0.4)) < 1e-12);
        QVERIFY(rows[0].pass());
        // Bound margin: |L0| = 3/sqrt 2 at phase -135 deg; with W = 1 the bound is |1 + L| >= 1, i.e.
        // g >= -2 cos(-135 deg) = sqrt 2; margin = 20 log10(3/sqrt2) - 20 log10(sqrt2) = 20 log10(1.5).
        const auto m = boundMargins(d);
        QCOMPARE(m.size(), std::size_t{1});
        QVERIFY(std::abs(m[0].marginDb - 20.0 * std::log10(1.5)) < 1e-9);
    }
    void checkOfTheEffortNoiseAndWeightedSensitivitySpecs()
    {
        // P = 1/(s - 1), G = 3 at 1 rad/s: L = 3/(j - 1), 1 + L = (j + 2)/(j - 1), |1 + L| = sqrt(5/2).
        //   u/d_I = G P/(1 + L) = 3/(j + 2): |.| = 3/sqrt 5
        //   u/n  = G/(1 + L) = 3 (j - 1)/(j + 2): |.| = 3 sqrt(2/5)
        //   W S with W(s) = 2 (s + 1)/(s + 4): |W(j)| = 2 sqrt(2/17), |S| = sqrt(2/5), |W S| = 4/sqrt 85
        Design d = firstOrderLoop(3.0);
        const auto spec = [](SpecKind kind, double limit) { return posicast::test::bandSpec(kind, 0.5, 2.0, limit); };
        Specification weighted = spec(SpecKind::WeightedSensitivity, 1.0);
        weighted.weight = Rational::fromDescending({2, 2}, {1, 4});
        d.specs = {spec(SpecKind::InputDisturbanceEffort, 2.0), spec(SpecKind::SensorNoise, 1.5), weighted};
        const auto rows = familyCheck(d, {1.0});
        QCOMPARE(rows.size(), std::size_t{3});
        QCOMPARE(rows[0].quantity, CheckQuantity::InputDisturbanceEffort);
        QVERIFY(std::abs(rows[0].worstDb - 20 * std::log10(3 / std::sqrt(5.0))) < 1e-12);
        QVERIFY(std::abs(rows[0].marginDb - (20 * std::log10(2.0) - 20 * std::log10(3 / std::sqrt(5.0)))) < 1e-12);
        QCOMPARE(rows[1].quantity, CheckQuantity::SensorNoise);
        QVERIFY(std::abs(rows[1].worstDb - 20 * std::log10(3 * std::sqrt(0.4))) < 1e-12);
        QVERIFY(std::abs(rows[1].marginDb - (20 * std::log10(1.5) - 20 * std::log10(3 * std::sqrt(0.4)))) < 1e-12);
        QVERIFY(!rows[1].pass());  // 1.897 > 1.5
        QCOMPARE(rows[2].quantity, CheckQuantity::WeightedSensitivity);
        QVERIFY(std::abs(rows[2].worstDb - 20 * std::log10(4 / std::sqrt(85.0))) < 1e-12);
        QCOMPARE(rows[2].limitDb, 0.0);
        QVERIFY(rows[2].pass());
    }

    void nominalLoopPhaseIsUnwrapped()
    {
        // 1/s^3 has phase -270 deg at every frequency; the grid keeps it there, not at +90
        Design d;
        d.plant = PlantFamily::fromCases({Rational::fromDescending({1}, {1, 0, 0, 0})});
        d.frequencies = {1.0};
        for (const auto& p : nominalLoop(d, {0.1, 1.0, 10.0}))
            QVERIFY(std::abs(p.phaseDeg + 270.0) < 1e-9);
    }

    void classicalMarginsOfAThirdOrderLoop()
    {
        // L = K/(s (s+1) (s+2)), K = 2. Phase crossover where atan w + atan(w/2) = 90 deg: w = sqrt 2, and
        // |L(j sqrt 2)| = K/(sqrt2 sqrt3 sqrt6) = K/6, so GM = 20 log10 3. Gain crossover: with x = w^2,
        // x (x+1) (x+4) = K^2, i.e. x^3 + 5x^2 + 4x - 4 = 0, solved here by bisection; PM = 90 - atan w - atan(w/2).
        const double k = 2.0;
        double lo = 0.0, hi = 1.0;
        for (int i = 0; i < 200; ++i) {
            const double x = 0.5 * (lo + hi);
            (x * x * x + 5 * x * x + 4 * x - 4 > 0 ? hi : lo) = x;
        }
        const double wc = std::sqrt(0.5 * (lo + hi));
        const double pmDeg = 90.0 - (std::atan(wc) + std::atan(wc / 2.0)) * 180.0 / M_PI;
        const StabilityMargins m = stabilityMargins(
            [k](double w) {
                const std::complex<double> s(0.0, w);
                return k / (s * (s + 1.0) * (s + 2.0));
            },
            0.01, 100.0);
        QVERIFY(std::abs(m.gainMarginDb - 20.0 * std::log10(3.0)) < 1e-6);
        QVERIFY(std::abs(m.phaseCrossoverRadPerSec - std::sqrt(2.0)) < 1e-6);
        QVERIFY(std::abs(m.phaseMarginDeg - pmDeg) < 1e-6);
        QVERIFY(std::abs(m.gainCrossoverRadPerSec - wc) < 1e-6);

        // K = 12: twice the critical gain, GM = -6.02 dB and a negative phase margin
        const StabilityMargins unstable = stabilityMargins(
            [](double w) {
                const std::complex<double> s(0.0, w);
                return 12.0 / (s * (s + 1.0) * (s + 2.0));
            },
            0.01, 100.0);
        QVERIFY(std::abs(unstable.gainMarginDb + 20.0 * std::log10(2.0)) < 1e-6);
        QVERIFY(unstable.phaseMarginDeg < 0.0);

        // a loop that never reaches -180 deg: no phase crossover
        const StabilityMargins first = stabilityMargins(
            [](double w) { return 10.0 / std::complex<double>(1.0, w); }, 0.01, 100.0);
        QVERIFY(std::isinf(first.gainMarginDb) && std::isnan(first.phaseCrossoverRadPerSec));
        QVERIFY(std::abs(first.phaseMarginDeg - (180.0 - std::atan(std::sqrt(99.0)) * 180.0 / M_PI)) < 1e-6);
    }
};

QTEST_APPLESS_MAIN(TestAnalysis)
#include "tst_analysis.moc"
