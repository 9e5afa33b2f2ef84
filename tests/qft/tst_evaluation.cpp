// The verdict on a design (qft::evaluate) on a loop small enough to work by hand (first_order_loop.hpp):
// P = 1/(s - 1), G = k, one closed-loop pole at 1 - k, and
// |S(j w)|^2 = |j w - 1|^2 / |j w - 1 + k|^2 = (w^2 + 1) / (w^2 + (k - 1)^2).
#include "core/qft/evaluation.hpp"
#include "tests/common/qft_band_spec.hpp"
#include "tests/qft/first_order_loop.hpp"

#include <QTest>

#include <cmath>

using namespace posicast::qft;

namespace {

Design loop(double k) { return posicast::qft::test::firstOrderLoop(k); }

Specification outputDisturbance(double limit)
{
    return posicast::test::bandSpec(SpecKind::OutputDisturbance, 0.5, 2.0, limit);
}

// |S(j w)| [dB] of the loop with gain k, by the closed form above.
double sensitivityDb(double k, double w) { return 10.0 * std::log10((w * w + 1.0) / (w * w + (k - 1.0) * (k - 1.0))); }

} // namespace

class TestEvaluation : public QObject {
    Q_OBJECT
private slots:
    void passingDesign()
    {
        // k = 3: |S|^2 = (w^2 + 1)/(w^2 + 4) rises with w, at most 5/8 (-2.04 dB) at w = 2 < 0 dB.
        Design d = loop(3.0);
        d.specs = {outputDisturbance(1.0)};
        const Evaluation e = evaluate(d, 50);
        QVERIFY(e.pass());
        QVERIFY(e.failing.empty());
        QCOMPARE(e.atDesignFrequencies.size(), std::size_t{1});
        QVERIFY(std::abs(e.atDesignFrequencies[0].marginDb + sensitivityDb(3.0, 1.0)) < 1e-9);
        // The dense grid's worst point is its highest frequency, 2 rad/s.
        QCOMPARE(e.denseWorst.size(), std::size_t{1});
        const CheckRow& worst = e.denseWorst[0];
        QVERIFY(std::abs(worst.omegaRadPerSec - 2.0) < 1e-9);
        QVERIFY(std::abs(worst.worstDb - sensitivityDb(3.0, 2.0)) < 1e-9);
        // One plant, stable: its pole is 1 - k = -2, so eight time constants are 4 s.
        QCOMPARE(e.stablePlants, std::size_t{1});
        QVERIFY(std::abs(e.maxRealPart + 2.0) < 1e-12);
        QVERIFY(std::abs(e.settlingHorizonS() - 4.0) < 1e-9);
        // The bound margin belongs to the design-frequency row (tst_analysis: 20 log10 1.5 dB).
        const BoundMargin* m = e.boundMarginOf(e.atDesignFrequencies[0]);
        QVERIFY(m != nullptr);
        QVERIFY(std::abs(m->marginDb - 20.0 * std::log10(1.5)) < 1e-9);
    }

    void failingBetweenTheDesignFrequencies()
    {
        // W = 0.7 (-3.10 dB): at the design frequency 1 rad/s |S| = -3.98 dB passes, but towards 2 rad/s
        // |S| rises to -2.04 dB and fails: the verdict is FAIL, and the worst failure is listed first.
        Design d = loop(3.0);
        d.specs = {outputDisturbance(0.7)};
        const Evaluation e = evaluate(d, 50);
        QVERIFY(e.atDesignFrequencies[0].pass());
        QVERIFY(!e.pass());
        QVERIFY(e.stable());
        QVERIFY(!e.failing.empty());
        const CheckRow& first = e.failing.front();
        QVERIFY(std::abs(first.omegaRadPerSec - 2.0) < 1e-9);
        QVERIFY(std::abs(first.marginDb - (20.0 * std::log10(0.7) - sensitivityDb(3.0, 2.0))) < 1e-9);
        for (std::size_t i = 1; i < e.failing.size(); ++i)
            QVERIFY(e.failing[i - 1].marginDb <= e.failing[i].marginDb);
        // Every failing frequency is where the closed form fails: |S(w)| > W, i.e. w^2 > (4 * 0.49 - 1)/0.51.
        const double threshold = std::sqrt((4.0 * 0.49 - 1.0) / 0.51);
        for (const CheckRow& r : e.failing)
            QVERIFY2(r.omegaRadPerSec > threshold - 1e-9, qPrintable(QString::number(r.omegaRadPerSec)));
    }

    void unstableFamilyFailsWithoutSpecs()
    {
        // k = 0.5: the pole 1 - k = +0.5 is unstable; with no spec at all the verdict is still FAIL.
        const Evaluation unstable = evaluate(loop(0.5), 50);
        QVERIFY(unstable.failing.empty());
        QVERIFY(!unstable.stable());
        QVERIFY(!unstable.pass());
        QVERIFY(std::abs(unstable.maxRealPart - 0.5) < 1e-12);
        QVERIFY(evaluate(loop(2.0), 50).pass());
    }
};

QTEST_APPLESS_MAIN(TestEvaluation)
#include "tst_evaluation.moc"
