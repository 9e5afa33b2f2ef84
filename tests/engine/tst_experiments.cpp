// Headless experiments, the seeds' figures as checks:
//  - arm, adaptive delayed input from A = 1, B = 0 (seed 000 Fig. 5-6): T starts at 0.6 s, converges to
//    the arm's half period (from its model, tests/rig/data/arm_modes.json), overshoot falls vs unshaped;
//  - arm, adaptive pole/zero cancellation (Fig. 3-4): overshoot reduced within the first step, gone from
//    the third;
//  - pendulum, 0.3 m square wave (seed 001 Fig. 10): the 27-impulse ZVD cuts the payload's 3 % settling
//    time at least 3 times and lowers its RMS acceleration.
#include "core/control/response_metrics.hpp"
#include "core/engine/pipeline.hpp"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <cmath>
#include <numbers>

using namespace posicast;
using namespace posicast::engine;

namespace {
struct Run {
    std::vector<double> r, out, acc, delay, a, b;
    std::vector<control::StepMetrics> steps;
    double rmsAcceleration(std::size_t begin, std::size_t end) const
    {
        double sum = 0.0;
        for (std::size_t i = begin; i < end; ++i)
            sum += acc[i] * acc[i];
        return std::sqrt(sum / double(end - begin));
    }
};

Run run(const char* rigName, const char* experimentName, posicast::control::ShaperMethod method, bool adaptive)
{
    ExperimentConfig e = loadExperimentConfig(QLatin1String(experimentName));
    e.shaper.method = method;
    e.shaper.enabled = method != posicast::control::ShaperMethod::Off;
    e.adaptive.enabled = adaptive;
    Pipeline p(loadRigConfig(QLatin1String(rigName)), e);
    Run out;
    Frame f;
    while (!p.finished()) {
        p.step(f);
        out.r.push_back(f.values[kChanReference]);
        out.out.push_back(f.values[kChanOutput]);
        out.acc.push_back(f.values[kChanAcceleration]);
        out.delay.push_back(f.values[kChanDelay]);
        out.a.push_back(f.values[kChanEstimateA]);
        out.b.push_back(f.values[kChanEstimateB]);
    }
    control::MetricOptions options;
    options.settlingBand = 0.03;
    out.steps = control::stepMetrics(out.r, out.out, p.sampleRateHz(), options);
    return out;
}

double armHalfPeriodFromModel()
{
    QFile f(QStringLiteral(POSICAST_SOURCE_DIR "/tests/rig/data/arm_modes.json"));
    if (!f.open(QIODevice::ReadOnly))
        qFatal("arm_modes.json");
    return QJsonDocument::fromJson(f.readAll()).object()[QStringLiteral("half_period_s")].toDouble();
}
} // namespace

class TestExperiments : public QObject {
    Q_OBJECT
private slots:
    void armAdaptiveDelayedInputConvergesToTheHalfPeriod()
    {
        const Run unshaped = run("arm", "builtin:arm-adaptive-zv", posicast::control::ShaperMethod::Off, false);
        const Run tuned = run("arm", "builtin:arm-adaptive-zv", posicast::control::ShaperMethod::Zv, true);
        QCOMPARE(tuned.steps.size(), std::size_t(8));
        // Start: A = 1, B = 0 -> wn = 12 rad/s, zeta = zeta_max = 0.9 (Eq. 17 + guard): T = pi / (12 sqrt(1 - 0.81)).
        const double startT = std::numbers::pi / (12.0 * std::sqrt(1.0 - 0.81));
        QVERIFY(std::abs(tuned.delay.front() - startT) < 1e-9);
        QVERIFY(std::abs(startT - 0.6) < 0.001);
        const double halfPeriod = armHalfPeriodFromModel();
        const double finalT = tuned.delay.back();
        qInfo("T: %.4f s -> %.4f s (model half period %.4f s); A %.4f, B %.4f", tuned.delay.front(), finalT,
              halfPeriod, tuned.a.back(), tuned.b.back());
        QVERIFY(std::abs(finalT - halfPeriod) < 0.02);
        // Settled at the end of every step from the second on; from the third on it only wobbles (K1 and T
        // move a little during each transient, as in seed 000 Fig. 6), within 10 %.
        for (std::size_t k = 1; k < tuned.steps.size(); ++k)
            QVERIFY(std::abs(tuned.delay[tuned.steps[k].end - 1] - halfPeriod) < 0.02);
        for (std::size_t i = tuned.steps[2].begin; i < tuned.delay.size(); ++i)
            QVERIFY2(std::abs(tuned.delay[i] - finalT) < 0.10 * finalT, qPrintable(QString::number(i)));
        for (std::size_t k = 0; k < tuned.steps.size(); ++k)
            qInfo("step %zu: overshoot %.1f %% (unshaped %.1f %%), 3 %% settling %.3f s (unshaped %.3f s)", k,
                  100 * tuned.steps[k].overshoot, 100 * unshaped.steps[k].overshoot, tuned.steps[k].settlingTime,
                  unshaped.steps[k].settlingTime);
        QVERIFY(tuned.steps[0].overshoot < 0.8 * unshaped.steps[0].overshoot);   // reduced within the first step
        for (std::size_t k = 2; k < tuned.steps.size(); ++k) {
            QVERIFY(tuned.steps[k].overshoot < 0.2 * unshaped.steps[k].overshoot);
            QVERIFY(tuned.steps[k].settlingTime < 0.5 * unshaped.steps[k].settlingTime);
        }
    }
    void armAdaptivePoleZeroRemovesTheOvershoot()
    {
        const Run unshaped = run("arm", "builtin:arm-adaptive-pz", posicast::control::ShaperMethod::Off, false);
        const Run tuned = run("arm", "builtin:arm-adaptive-pz", posicast::control::ShaperMethod::PoleZero, true);
        QCOMPARE(tuned.a.front(), 1.0);   // seed 000 §5: A = 1, B = 0 at the start
        QCOMPARE(tuned.b.front(), 0.0);
        for (std::size_t k = 0; k < tuned.steps.size(); ++k)
            qInfo("step %zu: overshoot %.1f %% (unshaped %.1f %%)", k, 100 * tuned.steps[k].overshoot,
                  100 * unshaped.steps[k].overshoot);
        QVERIFY(unshaped.steps[0].overshoot > 0.4);
        QVERIFY(tuned.steps[0].overshoot < 0.5 * unshaped.steps[0].overshoot);
        for (std::size_t k = 2; k < tuned.steps.size(); ++k)
            QVERIFY(tuned.steps[k].overshoot < 0.05);                           // gone from the third step
    }
    void pendulumTwentySevenImpulseShaperSettlesThreeTimesFaster()
    {
        const Run unshaped = run("pendulum", "builtin:pendulum-square-zvd", posicast::control::ShaperMethod::Off, false);
        const Run shaped = run("pendulum", "builtin:pendulum-square-zvd", posicast::control::ShaperMethod::Zvd, false);
        QCOMPARE(shaped.steps.size(), std::size_t(4));
        for (std::size_t k = 0; k < shaped.steps.size(); ++k) {
            const control::StepMetrics& u = unshaped.steps[k];
            const control::StepMetrics& s = shaped.steps[k];
            const double rmsU = unshaped.rmsAcceleration(u.begin, u.end);
            const double rmsS = shaped.rmsAcceleration(s.begin, s.end);
            qInfo("step %zu (%.1f -> %.1f m): payload 3 %% settling %.2f s unshaped, %.2f s shaped (%.1f x); "
                  "RMS acceleration %.4f g unshaped, %.4f g shaped (%.1f x)", k, s.from, s.to, u.settlingTime,
                  s.settlingTime, u.settlingTime / s.settlingTime, rmsU, rmsS, rmsU / rmsS);
            QVERIFY(std::abs(s.to - s.from) == 0.3);
            QVERIFY(s.settlingTime * 3.0 <= u.settlingTime);
            QVERIFY(rmsS < rmsU);
        }
    }
};

QTEST_GUILESS_MAIN(TestExperiments)
#include "tst_experiments.moc"
