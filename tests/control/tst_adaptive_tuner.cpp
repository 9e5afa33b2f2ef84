// The adaptive tuner: the estimator's (A, B) -> Eq. 17 mode -> any impulse shaper, retuned while running.
// The plant is the simulated 2 Hz, zeta = 0.05 mode of tst_estimator (RK4, independent of the library).
#include "core/control/adaptive_tuner.hpp"
#include "core/control/estimator.hpp"
#include "tests/control/support/second_order_plant.hpp"

#include <QTest>

#include <cmath>
#include <utility>
#include <vector>
#include <numbers>

using namespace posicast::control;

namespace {
constexpr double kH = 0.002;
const double kWn = 4.0 * std::numbers::pi;
constexpr double kZeta = 0.05;
double squareWave(double t) { return std::fmod(t, 4.0) < 2.0 ? 1.0 : 0.0; }

struct LoopResult {
    Mode finalMode;
    double residual;         // peak |y - r| over the last 1.0 s of the final 2 s step (after the shaper ended)
    double unshapedResidual; // the same for the unshaped plant
};

LoopResult adaptiveLoop(ShaperMethod method)
{
    AdaptiveTunerOptions o;
    o.spec.method = method;
    o.sampleRate = 1.0 / kH;
    AdaptiveShaperTuner tuner(o);
    Estimator est; // default M, 500 Hz, A = 1, B = 0
    posicast::testing::SecondOrderPlant plant(kWn, kZeta, kH), unshaped(kWn, kZeta, kH);
    LoopResult result{{}, 0.0, 0.0};
    const int n = static_cast<int>(40.0 / kH);
    for (int k = 0; k < n; ++k) {
        const double t = k * kH;
        const double r = squareWave(t);
        if (t >= 39.0) { // last step at 38 s; every shaper here is shorter than 1 s
            result.residual = std::max(result.residual, std::abs(plant.output() - r));
            result.unshapedResidual = std::max(result.unshapedResidual, std::abs(unshaped.output() - r));
        }
        const double u = tuner.step(r);
        const Estimator::Estimate e = est.step(u, plant.output());
        tuner.update(e.a, e.b);
        plant.advance(u);
        unshaped.advance(r);
    }
    result.finalMode = tuner.tuning().mode;
    return result;
}
} // namespace

class TestAdaptiveTuner : public QObject {
    Q_OBJECT
private slots:
    void seedStartIsTheSixTenthsDelay()
    {
        // From A = 1, B = 0 the ZV (delayed-input) shaper has T = 0.600609 s (tst_delayed_input_tuning):
        // at 500 Hz the second impulse K2 = 0.001521 falls at 300.30 samples, split 0.70 / 0.30 over
        // samples 300 and 301 (seed 000: "300 memory locations for a 0.6 secs delay at 500 Hz").
        AdaptiveTunerOptions o;
        AdaptiveShaperTuner tuner(o);
        // Without a design yet the guarded estimate is designed for (seed 000's start).
        QCOMPARE(tuner.update(1.0, 0.0), RetuneOutcome::Retuned);
        QVERIFY(tuner.tuning().zetaMaxActed);
        const auto taps = tuner.taps().taps();
        QCOMPARE(taps.size(), std::size_t{3});
        QCOMPARE(taps[1].delay, 300u);
        QCOMPARE(taps[2].delay, 301u);
        const double k2 = 0.001521, f = 0.600609 * 500.0 - 300.0;
        QVERIFY(std::abs(taps[0].gain - (1.0 - k2)) < 1e-6);
        QVERIFY(std::abs(taps[1].gain - (1.0 - f) * k2) < 1e-6);
        QVERIFY(std::abs(taps[2].gain - f * k2) < 1e-6);
        // The same estimate again does not retune: it sits at the guard, the design is held.
        QCOMPARE(tuner.update(1.0, 0.0), RetuneOutcome::Held);
        QCOMPARE(tuner.taps().taps()[1].delay, 300u);
    }

    void everyMethodConvergesInTheLoop_data()
    {
        QTest::addColumn<int>("method");
        QTest::newRow("zv") << int(ShaperMethod::Zv);
        QTest::newRow("zvd") << int(ShaperMethod::Zvd);
        QTest::newRow("zvdd") << int(ShaperMethod::Zvdd);
        QTest::newRow("ei") << int(ShaperMethod::Ei);
    }
    void everyMethodConvergesInTheLoop()
    {
        QFETCH(int, method);
        const LoopResult r = adaptiveLoop(static_cast<ShaperMethod>(method));
        qInfo("final mode wn = %.4f (true %.4f), zeta = %.5f (true 0.05); residual %.2g, unshaped %.3f",
              r.finalMode.naturalFrequency, kWn, r.finalMode.damping, r.residual, r.unshapedResidual);
        QVERIFY(std::abs(r.finalMode.naturalFrequency - kWn) < 0.01 * kWn);
        QVERIFY(std::abs(r.finalMode.damping - kZeta) < 0.01 * kZeta);
        // Unshaped, the 2 Hz mode still rings with an envelope of e^{-0.05 * 4 pi * 1 s} = 0.53 one second
        // after the step. ZV-type shapers leave (nearly) nothing; EI by design leaves V = 5 % at the mode.
        QVERIFY(r.unshapedResidual > 0.4);
        const double allowed = static_cast<ShaperMethod>(method) == ShaperMethod::Ei ? 0.08 : 0.01;
        QVERIFY2(r.residual < allowed * r.unshapedResidual, qPrintable(QString::number(r.residual)));
    }

    void retuneAtRestKeepsTheOutput()
    {
        AdaptiveTunerOptions o;
        o.spec.method = ShaperMethod::Zvd;
        AdaptiveShaperTuner tuner(o);
        QCOMPARE(tuner.update(0.9, -0.14), RetuneOutcome::Retuned);
        for (int k = 0; k < 2000; ++k) // 4 s at rest, longer than the ZVD (about 0.5 s)
            tuner.step(1.0);
        QVERIFY(std::abs(tuner.step(1.0) - 1.0) < 1e-12);
        QCOMPARE(tuner.update(0.5, -0.05), RetuneOutcome::Retuned); // a very different mode
        QVERIFY(std::abs(tuner.step(1.0) - 1.0) < 1e-12);
        // History kept: a step after the retune is shaped by the new taps over the old, resting input.
        const double first = tuner.step(2.0);
        QVERIFY(std::abs(first - (1.0 + tuner.taps().taps()[0].gain)) < 1e-12);
    }

    void multiModeConvolvesTheFixedModes()
    {
        // ZVD on the estimated 2 Hz mode and a fixed (30 rad/s, 0.02) mode: 3 x 3 impulses, each of
        // which may split over two samples; zero vibration on both modes to within the grid's effect.
        AdaptiveTunerOptions o;
        o.spec.method = ShaperMethod::Zvd;
        o.fixedModes = {{30.0, 0.02}};
        AdaptiveShaperTuner tuner(o);
        const double a = 144.0 / (kWn * kWn), b = 2.0 * (kZeta * kWn - 12.0) / (kWn * kWn);
        QCOMPARE(tuner.update(a, b), RetuneOutcome::Retuned);
        QVERIFY(tuner.taps().size() >= 9 && tuner.taps().size() <= 18);
        QVERIFY(std::abs(tuner.taps().gainSum() - 1.0) < 1e-12);
        // Simulate both modes on the shaped step: neither rings after the shaper is done.
        posicast::testing::SecondOrderPlant first(kWn, kZeta, kH), second(30.0, 0.02, kH);
        double worst = 0.0;
        for (int k = 0; k < 2500; ++k) {
            if (k * kH > 1.5)
                worst = std::max({worst, std::abs(first.output() - 1.0), std::abs(second.output() - 1.0)});
            const double u = tuner.step(1.0);
            first.advance(u);
            second.advance(u);
        }
        QVERIFY2(worst < 5e-3, qPrintable(QString::number(worst)));
        o.fixedModes = {{1, 0.1}, {2, 0.1}, {3, 0.1}, {4, 0.1}};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, AdaptiveShaperTuner{o});
    }

    void undesignableModeKeepsTheTaps()
    {
        // EI's fit holds for zeta <= 0.3; the start A = 1, B = 0 gives zeta = 0.9 (guarded): no design,
        // the shaper stays the identity and says so.
        AdaptiveTunerOptions o;
        o.spec.method = ShaperMethod::Ei;
        AdaptiveShaperTuner tuner(o);
        QCOMPARE(tuner.update(1.0, 0.0), RetuneOutcome::Refused);
        QCOMPARE(tuner.lastOutcome(), RetuneOutcome::Refused);
        QCOMPARE(tuner.taps().size(), std::size_t{1});
        // Negative zeta from the guard (A = 1, B = -1: zeta = -5 -> -0.9) cannot be shaped either.
        o.spec.method = ShaperMethod::Zv;
        AdaptiveShaperTuner zv(o);
        QCOMPARE(zv.update(1.0, -1.0), RetuneOutcome::Refused);
        QCOMPARE(zv.taps().size(), std::size_t{1});
    }

    void aProgramDesignedShaperIsNeverRedesignedInTheLoop()
    {
        // SI solves a linear program (allocating, milliseconds): in a tick it is refused, whatever the
        // estimate, and the shaper stays what it was (here the identity: nothing adopted yet).
        AdaptiveTunerOptions o;
        o.spec.method = ShaperMethod::Si;
        o.spec.tolerableVibration = 0.05;
        AdaptiveShaperTuner tuner(o);
        // Eq. 17 inverted for the 2.4 Hz, zeta = 0.05 mode: well inside every impulse method's range.
        const double wn = 1.2 * kWn;
        const double a = 144.0 / (wn * wn), b = 2.0 * (kZeta * wn - 12.0) / (wn * wn);
        QCOMPARE(tuner.update(a, b), RetuneOutcome::Refused);
        QCOMPARE(tuner.taps().size(), std::size_t{1});
        o.spec.method = ShaperMethod::Zv;
        AdaptiveShaperTuner zv(o);
        QCOMPARE(zv.update(a, b), RetuneOutcome::Retuned);
    }

    void aGuardLimitHoldsTheLastGoodDesign()
    {
        // A good estimate, then one below A_min (0.01): the map would clamp it to A_min (wn = 10 wm),
        // the tuner keeps the design it has. Then one at zeta_max (A = 1, B = 0: zeta_m = 1 -> 0.9).
        AdaptiveTunerOptions o;
        o.spec.method = ShaperMethod::Zvd;
        AdaptiveShaperTuner tuner(o);
        const double a = 144.0 / (kWn * kWn), b = 2.0 * (kZeta * kWn - 12.0) / (kWn * kWn);
        QCOMPARE(tuner.update(a, b), RetuneOutcome::Retuned);
        const ShaperTaps good = tuner.taps();
        QCOMPARE(tuner.update(0.001, b), RetuneOutcome::Held);
        QVERIFY(tuner.tuning().aMinActed);
        QCOMPARE(tuner.update(1.0, 0.0), RetuneOutcome::Held);
        QVERIFY(tuner.tuning().zetaMaxActed);
        QCOMPARE(tuner.update(std::nan(""), b), RetuneOutcome::Refused);
        QCOMPARE(tuner.taps().size(), good.size());
        for (std::size_t i = 0; i < good.size(); ++i) {
            QCOMPARE(tuner.taps().taps()[i].delay, good.taps()[i].delay);
            QCOMPARE(tuner.taps().taps()[i].gain, good.taps()[i].gain);
        }
        QCOMPARE(tuner.modes()[0].naturalFrequency, tuner.map()(a, b).mode.naturalFrequency);
        // Within the retune tolerance (1e-3 of wn, 1e-3 of zeta): nothing to do. wn = wm / sqrt(A), so
        // A (1 - 5e-4) moves wn by 2.5e-4 of itself (3.1e-3 rad/s), and zeta = B wn / 2 + zeta_m wm / wn
        // by (B/2 - zeta_m wm / wn^2) dwn = (-0.072 - 0.076) 3.1e-3 = -4.6e-4.
        QCOMPARE(tuner.update(a * (1.0 - 5e-4), b), RetuneOutcome::Unchanged);
        const double wn = 1.05 * kWn; // Eq. 13 for a mode 5 % higher
        QCOMPARE(tuner.update(144.0 / (wn * wn), 2.0 * (kZeta * wn - 12.0) / (wn * wn)), RetuneOutcome::Retuned);
    }

    void theCurrentTolerableVibrationStays()
    {
        // EI designed with V = 0.05, then a design with V = 0.10 is adopted at run time: the next retunes
        // keep V = 0.10. EI's defining property (Singhose): the residual vibration at the design mode is
        // V exactly (the fit's A3 solves for it), so V shows in the continuous sequence of the taps' mode.
        AdaptiveTunerOptions o;
        o.spec = {ShaperMethod::Ei, 0.05};
        o.sampleRate = 20000.0; // fine grid: the sampled taps' V is close to the continuous one
        AdaptiveShaperTuner tuner(o);
        const Mode designed{kWn, kZeta};
        const ShaperSpec wider{ShaperMethod::Ei, 0.10};
        QVERIFY(tuner.adopt(wider, std::span<const Mode>(&designed, 1), designShaper(wider, designed), {1.0, 0.0}));
        const double wn = 1.2 * kWn;
        const double a = 144.0 / (wn * wn), b = 2.0 * (kZeta * wn - 12.0) / (wn * wn);
        QCOMPARE(tuner.update(a, b), RetuneOutcome::Retuned);
        QCOMPARE(tuner.spec().tolerableVibration, 0.10);
        const double v = residualVibration(tuner.taps().sequence(), tuner.tuning().mode);
        QVERIFY2(std::abs(v - 0.10) < 0.005, qPrintable(QString::number(v)));
        // An adopted V out of the registry's range is refused, the current one stays.
        QVERIFY(!tuner.adopt({ShaperMethod::Ei, 0.5}, std::span<const Mode>(&designed, 1), designShaper(wider, designed),
                             {1.0, 0.0}));
        QCOMPARE(tuner.spec().tolerableVibration, 0.10);
    }

    void adoptedFixedModesStayWhileTheFirstIsRetuned()
    {
        // A three-mode ZVD (3^3 = 27 impulses) adopted, then the first mode re-tuned: still 27 impulses,
        // modes 2 and 3 unchanged and still unshaken by the sampled taps.
        AdaptiveTunerOptions o;
        o.spec.method = ShaperMethod::Zvd;
        o.sampleRate = 1000.0;
        o.maxDuration = 10.0;
        AdaptiveShaperTuner tuner(o);
        const std::vector<Mode> modes{{3.22, 0.05}, {11.68, 0.02}, {19.87, 0.01}};
        QVERIFY(tuner.adopt(o.spec, modes, designShaper(o.spec, modes), {1.0, 0.0}));
        const double wn = 3.5, zeta = 0.08;
        const double a = 144.0 / (wn * wn), b = 2.0 * (zeta * wn - 12.0) / (wn * wn);
        QCOMPARE(tuner.update(a, b), RetuneOutcome::Retuned);
        QCOMPARE(tuner.modes().size(), std::size_t{3});
        QVERIFY(std::abs(tuner.modes()[0].naturalFrequency - wn) < 1e-9);
        QCOMPARE(tuner.modes()[1].naturalFrequency, 11.68);
        QCOMPARE(tuner.modes()[2].naturalFrequency, 19.87);
        QCOMPARE(designShaper(o.spec, tuner.modes()).size(), std::size_t{27});
        for (const Mode& m : {Mode{wn, zeta}, modes[1], modes[2]})
            QVERIFY(residualVibration(tuner.taps().sequence(), m) < 0.01);
    }

    void poleZeroTakesOnlyGuardedEstimates()
    {
        // Seed 000 Eq. 12 with the estimates, but A < A_min (0.01 here) or a non-finite A or B is refused:
        // the compensator keeps the last good pair.
        AdaptiveTunerOptions o;
        o.spec.method = ShaperMethod::PoleZero;
        AdaptiveShaperTuner tuner(o);
        QCOMPARE(tuner.update(0.5, 0.01), RetuneOutcome::Retuned);
        QCOMPARE(tuner.poleZero().a(), 0.5);
        QCOMPARE(tuner.poleZero().b(), 0.01);
        for (const auto& [a, b] : {std::pair{0.005, 0.01}, std::pair{-1.0, 0.0}, std::pair{std::nan(""), 0.0},
                                   std::pair{0.4, HUGE_VAL}, std::pair{0.4, std::nan("")}}) {
            QCOMPARE(tuner.update(a, b), RetuneOutcome::Refused);
            QCOMPARE(tuner.poleZero().a(), 0.5);
            QCOMPARE(tuner.poleZero().b(), 0.01);
        }
        // At zeta_max the pole/zero shaper still takes the estimate (Eq. 12 is defined for any zeta).
        QCOMPARE(tuner.update(1.0, 0.0), RetuneOutcome::Retuned);
        QCOMPARE(tuner.poleZero().a(), 1.0);
        // The output is the pole/zero filter's: at rest under 1 it is 1 whatever A and B.
        tuner.reset(1.0);
        QVERIFY(std::abs(tuner.step(1.0) - 1.0) < 1e-12);
    }
};

QTEST_APPLESS_MAIN(TestAdaptiveTuner)
#include "tst_adaptive_tuner.moc"
