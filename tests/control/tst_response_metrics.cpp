// Response metrics per step against closed forms and data/make_shaper_reference.py: overshoot
// exp(-zeta pi / sqrt(1 - zeta^2)) and the exact x % settling crossing of a second-order step response;
// a first-order step (2 % settling at tau ln 50), a steady tone for the residual acceleration and the RMS
// acceleration (amplitude / sqrt 2 over whole periods); the online meter fed sample by sample; a reference
// that is not stepwise (stepsNotMeasured) gives no steps and keeps the acceleration figures.
#include "core/control/response_metrics.hpp"
#include "tests/common/test_data.hpp"

#include <QTest>

#include <cmath>
#include <numbers>
#include <vector>

using namespace posicast::control;

namespace {
double stepResponse(double wn, double zeta, double t)
{
    if (t < 0.0)
        return 0.0;
    const double c = std::sqrt(1.0 - zeta * zeta);
    return 1.0 - std::exp(-zeta * wn * t) * (std::cos(wn * c * t) + zeta / c * std::sin(wn * c * t));
}

std::vector<std::vector<double>> settlingReference() { return posicast::test::csvNumbers("settling_reference.csv"); }
} // namespace

class TestResponseMetrics : public QObject {
    Q_OBJECT
private slots:
    void secondOrderStep()
    {
        const double rate = 10000.0;
        for (const auto& row : settlingReference()) { // wn, zeta, percent, overshoot, settling time
            const double wn = row[0], zeta = row[1];
            const std::size_t stepAt = 100;
            const auto n = static_cast<std::size_t>(20.0 / (zeta * wn) * rate);
            std::vector<double> r(n, 0.0), y(n, 0.0);
            for (std::size_t k = stepAt; k < n; ++k) {
                r[k] = 1.0;
                y[k] = stepResponse(wn, zeta, static_cast<double>(k - stepAt) / rate);
            }
            MetricOptions options;
            options.settlingBand = row[2] / 100.0;
            const auto m = stepMetrics(r, y, rate, options);
            QCOMPARE(m.size(), std::size_t{1});
            QCOMPARE(m[0].begin, stepAt);
            const double closedForm = std::exp(-zeta * std::numbers::pi / std::sqrt(1.0 - zeta * zeta));
            QVERIFY(std::abs(row[3] - closedForm) < 1e-9); // the script agrees with the closed form
            QVERIFY2(std::abs(m[0].overshoot - closedForm) < 1e-6, qPrintable(QString::number(m[0].overshoot)));
            QVERIFY2(std::abs(m[0].settlingTime - row[4]) < 1e-6,
                     qPrintable(QStringLiteral("%1 vs %2").arg(m[0].settlingTime, 0, 'g', 10).arg(row[4], 0, 'g', 10)));
        }
    }
    void perStepOfMultiStepReference()
    {
        // 0 -> 1 at 1 s, 1 -> -0.5 at 12 s, on wn = 4, zeta = 0.3 (decayed to 2e-6 between the steps);
        // the output is the superposition of the two scaled step responses.
        const double rate = 10000.0, wn = 4.0, zeta = 0.3;
        const auto n = static_cast<std::size_t>(24.0 * rate);
        std::vector<double> r(n), y(n);
        for (std::size_t k = 0; k < n; ++k) {
            const double t = static_cast<double>(k) / rate;
            r[k] = k >= 120000 ? -0.5 : (k >= 10000 ? 1.0 : 0.0);
            y[k] = stepResponse(wn, zeta, t - 1.0) - 1.5 * stepResponse(wn, zeta, t - 12.0);
        }
        MetricOptions twoPercent;
        twoPercent.settlingBand = 0.02;
        const auto m = stepMetrics(r, y, rate, twoPercent);
        QCOMPARE(m.size(), std::size_t{2});
        QCOMPARE(m[0].end, std::size_t{120000});
        QCOMPARE(m[1].from, 1.0);
        QCOMPARE(m[1].to, -0.5);
        const double overshoot = std::exp(-zeta * std::numbers::pi / std::sqrt(1.0 - zeta * zeta));
        const double settling = settlingReference()[2][4]; // wn 4, zeta 0.3, 2 %
        for (const auto& s : m) {
            QVERIFY(std::abs(s.overshoot - overshoot) < 1e-5);
            QVERIFY(std::abs(s.settlingTime - settling) < 1e-5);
        }
    }
    void residualRmsOfSineIsAmplitudeOverRootTwo()
    {
        // After a step to 2, the output rings as 2 + 0.1 cos(2 pi 5 t): over whole periods RMS = 0.1/sqrt(2).
        const double rate = 1000.0;
        std::vector<double> r(3001, 2.0), y(3001, 2.0);
        r[0] = 0.0;
        y[0] = 0.0;
        for (std::size_t k = 1; k < y.size(); ++k)
            y[k] = 2.0 + 0.1 * std::cos(2.0 * std::numbers::pi * 5.0 * static_cast<double>(k - 1) / rate);
        MetricOptions options;
        options.residualWindow = 1.0; // samples 1001..3000: 2000 samples = 10 periods
        const auto m = stepMetrics(r, y, rate, options);
        QCOMPARE(m.size(), std::size_t{1});
        QVERIFY(std::abs(m[0].residualRms - 0.1 / std::sqrt(2.0)) < 1e-12);
        QVERIFY(std::isnan(m[0].settlingTime)); // never inside a 2 % band of 0.04
        QVERIFY(std::abs(m[0].overshoot - 0.05) < 1e-6);
        options.residualWindow = 5.0;
        QVERIFY(std::isnan(stepMetrics(r, y, rate, options)[0].residualRms));
    }
    void firstOrderStep()
    {
        const double rate = 1000.0, tau = 0.2; // [Hz], [s]
        const std::size_t n = 3000, stepAt = 100;
        std::vector<double> r(n, 0.0), y(n, 0.0);
        for (std::size_t k = stepAt; k < n; ++k) {
            r[k] = 1.0;
            y[k] = 1.0 - std::exp(-static_cast<double>(k - stepAt) / rate / tau);
        }
        MetricOptions o;
        o.settlingBand = 0.02;
        o.residualWindow = 1.0;
        const ResponseMetrics m = responseMetrics({r, y, {}, {}}, rate, o);
        QCOMPARE(m.settlingBand, 0.02);
        QCOMPARE(m.steps.size(), std::size_t{1});
        const StepMetrics& s = m.steps[0];
        QCOMPARE(s.settlingBand, 0.02);
        QCOMPARE(s.overshoot, 0.0);
        // 1 - e^{-t/tau} >= 0.98  <=>  t >= tau ln 50 (interpolated between samples).
        QVERIFY2(std::abs(s.settlingTime - tau * std::log(50.0)) < 1e-5, qPrintable(QString::number(s.settlingTime, 'g', 10)));
        // Residual RMS of y - 1 = -e^{-k dt/tau} over samples k = 1000 .. 2899 after the step (1 s on, to the
        // end): a geometric series, sum q^k = q^1000 (1 - q^1900) / (1 - q) with q = e^{-2 dt / tau}.
        const double q = std::exp(-2.0 / rate / tau);
        const double rms = std::sqrt(std::pow(q, 1000) * (1.0 - std::pow(q, 1900)) / (1.0 - q) / 1900.0);
        QVERIFY2(std::abs(s.residualRms - rms) < 1e-9 * rms, qPrintable(QString::number(s.residualRms, 'g', 10)));
        QVERIFY(std::isnan(s.rmsAcceleration));
        QVERIFY(std::isnan(m.rmsAcceleration));
        QVERIFY(std::isnan(m.residualAcceleration));
        // The seed's 3 % band (the default): t = tau ln(100/3).
        QVERIFY(std::abs(stepMetrics(r, y, rate)[0].settlingTime - tau * std::log(100.0 / 3.0)) < 1e-5);
    }
    void residualAccelerationAndRms()
    {
        const double rate = 1000.0;
        const std::size_t n = 2000; // 2 s: ten whole periods of 5 Hz
        std::vector<double> shaped(n, 1.0), acc(n);
        for (std::size_t k = 0; k < 500; ++k)
            shaped[k] = static_cast<double>(k) / 500.0; // moves until t = 0.5 s
        for (std::size_t k = 0; k < n; ++k)
            acc[k] = 0.3 * std::sin(2.0 * std::numbers::pi * 5.0 * static_cast<double>(k) / rate);
        const ResponseMetrics m = responseMetrics({shaped, shaped, shaped, acc}, rate);
        // The peaks at t = 0.05 + 0.2 k lie on the grid: half peak-to-peak is the amplitude.
        QVERIFY(std::abs(m.residualAcceleration - 0.3) < 1e-12);
        // sum sin^2 over whole periods sampled evenly is n/2: RMS = 0.3 / sqrt 2.
        QVERIFY(std::abs(m.rmsAcceleration - 0.3 / std::sqrt(2.0)) < 1e-12);
        QCOMPARE(rmsRatio(m.rmsAcceleration, m.rmsAcceleration / 2.0), 0.5);
        QVERIFY(std::isnan(rmsRatio(StepMetrics::kNone, m.rmsAcceleration)));
        QVERIFY(std::isnan(rmsRatio(0.0, m.rmsAcceleration)));
    }
    void negativeStep()
    {
        const double rate = 1000.0;
        const std::size_t n = 1000, stepAt = 100;
        std::vector<double> r(n, 2.0), y(n, 2.0);
        std::fill(r.begin() + stepAt, r.end(), 1.0); // down by 1
        for (std::size_t k = stepAt; k < n; ++k)
            y[k] = k < 300 ? 0.8 : 1.0;               // 0.2 below the target: 20 % overshoot
        MetricOptions o;
        o.settlingBand = 0.02;
        const auto m = stepMetrics(r, y, rate, o);
        QVERIFY(std::abs(m[0].overshoot - 0.2) < 1e-12);
        // |y - 1| falls from 0.2 at sample 299 to 0 at 300: the 2 % band (0.02) is crossed at 299.9.
        QVERIFY(std::abs(m[0].settlingTime - 0.1999) < 1e-9);
    }
    void meterReportsEachStepAsItCloses()
    {
        // Steps at samples 10 and 20 (0 -> 1 -> 3); y follows r one sample late, so each step's error is the
        // whole step for one sample and 0 after it: overshoot 0, settling (1 - band) samples (interpolated).
        const double rate = 100.0;
        StepMeter meter(rate);
        std::vector<StepMetrics> closed;
        double previous = 0.0;
        for (std::size_t k = 0; k < 30; ++k) {
            const double r = k >= 20 ? 3.0 : (k >= 10 ? 1.0 : 0.0);
            if (meter.add({r, previous, r, 0.5}))
                closed.push_back(meter.completed());
            previous = r;
        }
        QCOMPARE(closed.size(), std::size_t{1}); // the first step closed when the second came
        QCOMPARE(closed[0].begin, std::size_t{10});
        QCOMPARE(closed[0].end, std::size_t{20});
        QVERIFY(meter.finish());
        QVERIFY(!meter.finish()); // nothing open any more
        const StepMetrics& second = meter.completed();
        QCOMPARE(second.from, 1.0);
        QCOMPARE(second.to, 3.0);
        QCOMPARE(second.end, std::size_t{30});
        for (const StepMetrics* s : {static_cast<const StepMetrics*>(&closed[0]), &second}) {
            QCOMPARE(s->overshoot, 0.0);
            // |e| goes from |step| to 0 between the step's sample and the next: (1 - 0.03) / 1 of a sample.
            QVERIFY(std::abs(s->settlingTime - 0.97 / rate) < 1e-12);
            QCOMPARE(s->rmsAcceleration, 0.5);
            QCOMPARE(s->residualAcceleration, 0.0);
        }
        QCOMPARE(meter.samples(), std::size_t{30});
        QCOMPARE(meter.rmsAcceleration(), 0.5);
    }
    void referenceThatIsNotStepwiseHasNoSteps()
    {
        // r moves every sample (a 1 Hz sine, as an excitation does) and stops at 1 s; acc is a 5 Hz tone of
        // 0.3 over 2 s (ten whole periods): RMS 0.3 / sqrt 2 over the record, and half its peak-to-peak after
        // r stopped is the amplitude (the peaks at 1.05 + 0.2 k s lie on the grid).
        const double rate = 1000.0;
        const std::size_t n = 2000;
        std::vector<double> r(n, 0.0), acc(n);
        for (std::size_t k = 0; k < n; ++k) {
            const double t = static_cast<double>(k) / rate;
            r[k] = k < 1000 ? std::sin(2.0 * std::numbers::pi * t) : 0.0;
            acc[k] = 0.3 * std::sin(2.0 * std::numbers::pi * 5.0 * t);
        }
        QVERIFY(stepMetrics(r, r, rate).size() > 900); // what the reason stops: a "step" per sample
        MetricOptions options;
        options.stepsNotMeasured = "sweep";
        const ResponseMetrics m = responseMetrics({r, r, {}, acc}, rate, options);
        QVERIFY(m.steps.empty());
        QCOMPARE(m.stepsNotMeasured, std::string("sweep"));
        QVERIFY(std::abs(m.rmsAcceleration - 0.3 / std::sqrt(2.0)) < 1e-12);
        QVERIFY(std::abs(m.residualAcceleration - 0.3) < 1e-12);
        QVERIFY(responseMetrics({r, r, {}, acc}, rate).stepsNotMeasured.empty()); // measured by default

        StepMeter meter(rate, options);
        QVERIFY(!meter.measuresSteps());
        for (std::size_t k = 0; k < n; ++k)
            QVERIFY(!meter.add({r[k], r[k], r[k], acc[k]}));
        QVERIFY(!meter.finish());
        QVERIFY(std::abs(meter.rmsAcceleration() - 0.3 / std::sqrt(2.0)) < 1e-12);
    }
    void badInputIsNamed()
    {
        const std::vector<double> a(10, 0.0), b(9, 0.0);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, stepMetrics(a, b, 100.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, stepMetrics(a, a, 0.0));
        MetricOptions bad;
        bad.settlingBand = 1.5;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, stepMetrics(a, a, 100.0, bad));
        QVERIFY(stepMetrics(a, a, 100.0).empty()); // a constant reference has no step
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, StepMeter(-1.0));
        MetricOptions negative;
        negative.residualWindow = -1.0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, StepMeter(100.0, negative));
    }
};

QTEST_APPLESS_MAIN(TestResponseMetrics)
#include "tst_response_metrics.moc"
