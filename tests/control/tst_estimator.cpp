// Estimation of A and B (seed 000 Eq. 14-16) in the adaptive loop of the seed: the pole/zero shaper
// runs on the current estimates and drives a simulated second-order plant (RK4, independent of the
// library). Expected values are Eq. 13 for the simulated plant, by hand:
//   wn = 4 pi rad/s (2 Hz, the arm's first mode), zeta = 0.05, wm = 12, zeta_m = 1:
//   A = 144 / (16 pi^2) = 0.911891,  B = 2 (0.05 * 4 pi - 12) / (16 pi^2) = -0.144022.
#include "core/control/estimator.hpp"
#include "core/control/pole_zero_shaper.hpp"
#include "tests/control/support/second_order_plant.hpp"

#include <QTest>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

using namespace posicast::control;

namespace {
constexpr double kH = 0.002; // 500 Hz, the seed's rate
const double kWn = 4.0 * std::numbers::pi;
constexpr double kZeta = 0.05;
const double kA = 144.0 / (kWn * kWn);
const double kB = 2.0 * (kZeta * kWn - 12.0) / (kWn * kWn);

double squareWave(double t) { return std::fmod(t, 4.0) < 2.0 ? 1.0 : 0.0; } // steps every 2 s

struct Run {
    double a = 0.0, b = 0.0;
    double maxTrace = 0.0;
    double maxDeviation = 0.0; // max |A - A_true| + |B - B_true| after the first 10 s
};

// The adaptive loop: u = C(A_k, B_k) r, y = P u (+ noise), estimator(u, y).
Run simulate(Estimator& est, double seconds, const std::function<double(double)>& reference, double noise = 0.0,
             std::function<void(int, Estimator&)> onTick = {})
{
    PoleZeroShaper shaper(est.options().model, kH, est.a(), est.b());
    posicast::testing::SecondOrderPlant plant(kWn, kZeta, kH);
    std::mt19937 rng(7);
    std::normal_distribution<double> gauss(0.0, noise > 0.0 ? noise : 1.0);
    Run run;
    const int n = static_cast<int>(std::lround(seconds / kH));
    for (int k = 0; k < n; ++k) {
        const double t = k * kH;
        const double y = plant.output() + (noise > 0.0 ? gauss(rng) : 0.0);
        const double u = shaper.step(reference(t));
        const Estimator::Estimate e = est.step(u, y);
        shaper.setParameters(e.a, e.b);
        plant.advance(u);
        run.maxTrace = std::max(run.maxTrace, est.rls().covariance().trace());
        if (t > 10.0)
            run.maxDeviation = std::max(run.maxDeviation, std::abs(e.a - kA) + std::abs(e.b - kB));
        if (onTick)
            onTick(k, est);
    }
    run.a = est.a();
    run.b = est.b();
    return run;
}
} // namespace

class TestEstimator : public QObject {
    Q_OBJECT
private slots:
    void regressorsSatisfyEq16()
    {
        // Open loop u = square wave into the plant; with the true A, B the residual of Eq. 16,
        // A x1 + B x2 - (x3 - ym), is small against the size of x3 - ym.
        Regressors reg(ReferenceModel{}, kH);
        posicast::testing::SecondOrderPlant plant(kWn, kZeta, kH);
        double worstResidual = 0.0, largestTarget = 0.0;
        for (int k = 0; k < 5000; ++k) {
            const double u = squareWave(k * kH);
            const Regressors::Sample s = reg.step(u, plant.output());
            worstResidual = std::max(worstResidual, std::abs(kA * s.x1 + kB * s.x2 - (s.x3 - s.ym)));
            largestTarget = std::max(largestTarget, std::abs(s.x3 - s.ym));
            plant.advance(u);
        }
        QVERIFY2(worstResidual < 1e-3 * largestTarget, qPrintable(QStringLiteral("%1 of %2").arg(worstResidual).arg(largestTarget)));
    }

    void discretisationMixIsUnbiased()
    {
        // Why Regressors filters y by Tustin and u by ZOH (lti.hpp): fitted on the same open-loop data,
        // that mix recovers Eq. 13; filtering both by Tustin or both by ZOH leaves a visible bias in B.
        struct Fit {
            ModelFilter onY, onU;
            Rls2 rls;
        };
        auto fit = [](Discretisation y, Discretisation u) {
            RlsOptions o;
            o.forgetting = std::exp(-kH / 2.0);
            return Fit{ModelFilter(ReferenceModel{}, kH, y), ModelFilter(ReferenceModel{}, kH, u), Rls2(o, {1.0, 0.0})};
        };
        Fit fits[] = {fit(Discretisation::tustin, Discretisation::zoh), fit(Discretisation::tustin, Discretisation::tustin),
                      fit(Discretisation::zoh, Discretisation::zoh)};
        posicast::testing::SecondOrderPlant plant(kWn, kZeta, kH);
        for (int k = 0; k < 15000; ++k) {
            const double u = squareWave(k * kH), y = plant.output();
            for (Fit& f : fits) {
                const ModelFilter::Outputs fy = f.onY.step(y), fu = f.onU.step(u);
                f.rls.update({fy.complement, fy.derivative}, fu.model - fy.model); // Eq. 14, 16
            }
            plant.advance(u);
        }
        double bias[3];
        for (int i = 0; i < 3; ++i)
            bias[i] = std::abs(fits[i].rls.estimate()(1) - kB) / std::abs(kB);
        qInfo("relative bias in B: Tustin y + ZOH u %.2g, all Tustin %.2g, all ZOH %.2g", bias[0], bias[1], bias[2]);
        QVERIFY(bias[0] < 1e-3);
        QVERIFY(bias[1] > 3.0 * bias[0]);
        QVERIFY(bias[2] > 10.0 * bias[0] && bias[2] > 1e-2);
    }

    // Noise-free and deterministic: what docs/adaptive.md claims, 0.01 % (5.7e-5 and 6.9e-5 measured).
    void convergesToEq13WithinAHundredthOfAPercent()
    {
        Estimator est;
        const Run run = simulate(est, 30.0, squareWave);
        qInfo("A = %.6f (Eq. 13: %.6f), B = %.6f (Eq. 13: %.6f)", run.a, kA, run.b, kB);
        QVERIFY2(std::abs(run.a - kA) < 1e-4 * std::abs(kA), qPrintable(QString::number(run.a, 'g', 9)));
        QVERIFY2(std::abs(run.b - kB) < 1e-4 * std::abs(kB), qPrintable(QString::number(run.b, 'g', 9)));
        QVERIFY(run.maxTrace <= 20.0 + 1e-9); // trace(P0) = 2 * 10
    }

    void noisyMeasurementStaysBounded()
    {
        // Noise of 2 mrad RMS on y (the encoder's count is 3.1 mrad): estimates stay near Eq. 13,
        // the covariance within its bound.
        EstimatorOptions o;
        o.excitationThreshold = 0.01;
        Estimator est(o);
        const Run run = simulate(est, 60.0, squareWave, 2e-3);
        qInfo("noisy: A = %.5f, B = %.5f, max deviation after 10 s %.4f, max trace %.3f", run.a, run.b, run.maxDeviation,
              run.maxTrace);
        QVERIFY(run.maxTrace <= 20.0 + 1e-9);
        QVERIFY2(std::abs(run.a - kA) < 0.01 * kA, qPrintable(QString::number(run.a)));
        QVERIFY2(std::abs(run.b - kB) < 0.01 * std::abs(kB), qPrintable(QString::number(run.b)));
        QVERIFY(run.maxDeviation < 0.01);
    }

    void poorExcitationDoesNotWindUp()
    {
        // One step, then the reference rests for 200 s: the regressors decay to zero. Plain exponential
        // forgetting (written out here with the same lambda and data) winds the covariance up like
        // lambda^-k; the stabilised RLS keeps trace(P) <= trace(P0) = 20.
        Estimator est;
        const double lambda = std::exp(-kH / est.options().memory);
        Eigen::Matrix2d plainP = Eigen::Matrix2d::Identity() * 10.0;
        double plainMaxTrace = 0.0;
        const Run run = simulate(est, 210.0, [](double t) { return t < 1.0 ? 0.0 : 1.0; }, 0.0,
                                 [&](int, Estimator& e) {
                                     const Eigen::Vector2d phi(e.lastRegressors().x1, e.lastRegressors().x2);
                                     const Eigen::Vector2d k = plainP * phi / (lambda + phi.dot(plainP * phi));
                                     plainP = (plainP - k * phi.transpose() * plainP) / lambda;
                                     plainMaxTrace = std::max(plainMaxTrace, plainP.trace());
                                 });
        qInfo("resting reference: stabilised max trace %.3f, plain forgetting max trace %.3g, A = %.5f, B = %.5f",
              run.maxTrace, plainMaxTrace, run.a, run.b);
        QVERIFY(run.maxTrace <= 20.0 + 1e-9);
        QVERIFY(plainMaxTrace > 1e6 * run.maxTrace);
        QVERIFY(std::abs(run.a - kA) < 0.01 * kA); // one step was enough here, and rest did not spoil it
    }

    void noiseOnARestingReferenceIsGated()
    {
        // Converge on 30 s of square wave, then rest for 200 s with 2 mrad of noise on y. Without the
        // gate the noise-only data would pull A, B towards C = 0 (errors in the variables); with the
        // gate at 5 sigma = 10 mrad the estimate stays where the steps put it and P stays bounded.
        auto run = [](double threshold) {
            EstimatorOptions o;
            o.excitationThreshold = threshold;
            Estimator est(o);
            return simulate(est, 230.0, [](double t) { return t < 30.0 ? squareWave(t) : 1.0; }, 2e-3);
        };
        const Run gated = run(0.01);
        const Run ungated = run(0.0);
        qInfo("noise at rest: gated A = %.4f B = %.4f, ungated A = %.4f B = %.4f (Eq. 13: %.4f, %.4f)", gated.a, gated.b,
              ungated.a, ungated.b, kA, kB);
        QVERIFY(gated.maxTrace <= 20.0 + 1e-9 && ungated.maxTrace <= 20.0 + 1e-9);
        QVERIFY2(std::abs(gated.a - kA) < 0.02 * kA, qPrintable(QString::number(gated.a)));
        QVERIFY2(std::abs(gated.b - kB) < 0.05 * std::abs(kB), qPrintable(QString::number(gated.b)));
        QVERIFY(std::abs(ungated.a - kA) > 0.1 * kA); // the drift the gate prevents
    }

    void postponedFrozenAndReset()
    {
        EstimatorOptions o;
        o.startDelay = 2.0; // seed 000 Fig. 7
        Estimator est(o);
        bool changedEarly = false;
        double frozenA = 0.0;
        bool changedWhileFrozen = false;
        simulate(est, 12.0, squareWave, 0.0, [&](int k, Estimator& e) {
            const double t = k * kH;
            if (t < 2.0 - kH / 2)
                changedEarly |= e.a() != 1.0 || e.b() != 0.0;
            if (k == 4000) { // t = 8 s
                e.freeze(true);
                frozenA = e.a();
            }
            if (k > 4000)
                changedWhileFrozen |= e.a() != frozenA;
        });
        QVERIFY(!changedEarly);
        QVERIFY(!changedWhileFrozen);
        QVERIFY(std::abs(frozenA - 1.0) > 0.05); // it did adapt between 2 s and 8 s
        QVERIFY(est.frozen());
        est.reset();
        QCOMPARE(est.a(), 1.0);
        QCOMPARE(est.b(), 0.0);
        QCOMPARE(est.rls().covariance(), (Eigen::Matrix2d::Identity() * 10.0).eval());
        // The first adapting sample is t = 2 s exactly (k = 1000).
        Estimator second(o);
        for (int k = 0; k < 1001; ++k) {
            const Estimator::Estimate e = second.step(1.0, 0.0);
            QCOMPARE(e.adapting, k >= 1000);
        }
    }

    void invalidOptionsAreNamed()
    {
        EstimatorOptions o;
        o.samplePeriod = -1.0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Estimator{o});
        o = {};
        o.startDelay = -2.0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Estimator{o});
        // A faulty sample changes nothing.
        Estimator est;
        est.step(1.0, 0.5);
        const double a = est.a(), b = est.b(), x1 = est.lastRegressors().x1;
        const Estimator::Estimate e = est.step(1.0, std::nan(""));
        QVERIFY(!e.updated && e.a == a && e.b == b);
        QCOMPARE(est.lastRegressors().x1, x1);
        QVERIFY(std::isfinite(est.step(1.0, 0.5).a));
        RlsOptions r;
        r.forgetting = 1.5;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Rls2{r});
    }
};

QTEST_APPLESS_MAIN(TestEstimator)
#include "tst_estimator.moc"
