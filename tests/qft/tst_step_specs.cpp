// Step-response specs: each model's step response, computed by core/control's exact ZOH state space (not
// by the formulas the models were designed with) and by the second-order closed form written here, has
// the stated overshoot, rise time, peak and settling time.
#include "core/qft/analysis.hpp"
#include "core/qft/step_specs.hpp"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace posicast::qft;

namespace {
constexpr double kDt = 1e-4;  // [s]

std::vector<double> step(const Rational& r, double durationS) { return stepResponse(r, kDt, static_cast<int>(durationS / kDt) + 1); }

// the second-order step in closed form: 1 - e^{-zeta wn t} sin(wd t + acos zeta)/sqrt(1 - zeta^2)
double secondOrderStep(double zeta, double wn, double t)
{
    const double root = std::sqrt(1 - zeta * zeta);
    return 1 - std::exp(-zeta * wn * t) * std::sin(wn * root * t + std::acos(zeta)) / root;
}
} // namespace

class TestStepSpecs : public QObject {
    Q_OBJECT
private slots:
    void dampingOfTheOvershoot()
    {
        for (double mp : {0.01, 0.05, 0.1, 0.25, 0.5}) {
            const double zeta = dampingFromOvershoot(mp);
            QVERIFY(std::abs(std::exp(-zeta * std::numbers::pi / std::sqrt(1 - zeta * zeta)) - mp) < 1e-12);
        }
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, dampingFromOvershoot(0.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, dampingFromOvershoot(1.2));
    }

    void upperModelHasTheOvershootAndSettling()
    {
        for (auto [mp, ts] : {std::pair{0.1, 1.5}, std::pair{0.02, 0.8}, std::pair{0.3, 4.0}}) {
            const Rational beta = upperTrackingModel(mp, ts);
            // closed form: the coefficients are wn^2 and 2 zeta wn; the response leaves 1 +- 2 % last at ts
            const std::vector<double> den = descending(beta.denominator());
            const double wn = std::sqrt(den[2]), zeta = den[1] / (2 * wn);
            QVERIFY(std::abs(zeta - dampingFromOvershoot(mp)) < 1e-12);
            QVERIFY2(std::abs(std::abs(secondOrderStep(zeta, wn, ts) - 1) - 0.02) < 1e-9, qPrintable(QString::number(ts)));
            for (double t = ts + 1e-4; t < 5 * ts; t += 1e-3)
                QVERIFY(std::abs(secondOrderStep(zeta, wn, t) - 1) <= 0.02 + 1e-12);
            // the state-space response
            const std::vector<double> y = step(beta, 3 * ts);
            const StepFigures f = stepFigures(y, kDt, 1.0, 1.0);
            QVERIFY2(std::abs(f.peak - 1 - mp) < 1e-6, qPrintable(QString::number(f.peak)));
            QVERIFY2(std::abs(f.settlingTimeS - ts) <= 2 * kDt, qPrintable(QString::number(f.settlingTimeS)));
        }
    }

    void lowerModelHasTheRiseTime()
    {
        // s3^3/(s + s3)^3 has no overshoot; its 10-90 % rise time is the stated one. By hand:
        // 1 - e^{-x}(1 + x + x^2/2) = 0.1 at x = 1.1021, = 0.9 at x = 5.3223 (Delta x = 4.2202).
        const Rational alpha = lowerTrackingModel(0.5);
        const double s3 = std::cbrt(descending(alpha.denominator())[3]);
        QVERIFY(std::abs(s3 - 4.2202 / 0.5) < 1e-3);
        const std::vector<double> y = step(alpha, 5.0);
        const StepFigures f = stepFigures(y, kDt, 1.0, 1.0);
        QVERIFY(f.peak <= 1.0 + 1e-9);
        QVERIFY2(std::abs(f.riseTimeS - 0.5) <= 2 * kDt, qPrintable(QString::number(f.riseTimeS)));
    }

    void outputDisturbanceWeightHasThePeakAndSettling()
    {
        // the step at the output decays as 1 - (second-order step): undershoot -Mp, settled from ts on
        const Rational w = outputDisturbanceWeight(0.1, 2.0);
        const std::vector<double> y = step(w, 6.0);
        QVERIFY(std::abs(y.front() - 1.0) < 1e-12);
        QVERIFY2(std::abs(*std::min_element(y.begin(), y.end()) + 0.1) < 1e-6, qPrintable(QString::number(*std::min_element(y.begin(), y.end()))));
        const StepFigures f = stepFigures(y, kDt, 0.0, 1.0);
        QVERIFY2(std::abs(f.settlingTimeS - 2.0) <= 2 * kDt, qPrintable(QString::number(f.settlingTimeS)));
    }

    void inputDisturbanceWeightHasThePeakAndSettling()
    {
        // K s/(s + wn)^2: y = K t e^{-wn t}, peak K/(e wn) at 1/wn, within 2 % of the peak from ts on
        const Rational w = inputDisturbanceWeight(0.05, 3.0);
        const std::vector<double> den = descending(w.denominator());
        const double wn = den[1] / 2, k = descending(w.numerator())[0];
        QVERIFY(std::abs(k / (std::numbers::e * wn) - 0.05) < 1e-12);
        QVERIFY(std::abs(k * 3.0 * std::exp(-wn * 3.0) - 0.02 * 0.05) < 1e-12);
        const std::vector<double> y = step(w, 10.0);
        const StepFigures f = stepFigures(y, kDt, 0.0, 0.05);
        QVERIFY(std::abs(f.peak - 0.05) < 1e-8);
        QVERIFY2(std::abs(f.settlingTimeS - 3.0) <= 2 * kDt, qPrintable(QString::number(f.settlingTimeS)));
    }

    void specsFromSteps()
    {
        // StepRequirement{overshoot, riseTimeS, peak, settlingTimeS}
        const Specification t = specFromStep(SpecKind::Tracking, {0.1, 0.8, 0.0, 1.5}, 0.1, 100);
        QCOMPARE(t.kind, SpecKind::Tracking);
        QVERIFY(t.limitAt(1.0) >= 1.0);  // beta above alpha
        QCOMPARE(specFromStep(SpecKind::OutputDisturbance, {0.0, 0.0, 0.1, 2.0}, 0.1, 100).kind, SpecKind::OutputDisturbance);
        QVERIFY(specFromStep(SpecKind::InputDisturbance, {0.0, 0.0, 0.05, 3.0}, 0.1, 100).weight.has_value());
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, specFromStep(SpecKind::Tracking, {0.1, 0.8, 0.0, -1.0}, 0.1, 100));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, specFromStep(SpecKind::ControlEffort, {0.1, 0.8, 0.0, 1.5}, 0.1, 100));
    }
};

QTEST_GUILESS_MAIN(TestStepSpecs)
#include "tst_step_specs.moc"
