// Automatic loop shaping: the controller structure's parameter map and high-frequency gain by hand, a
// one-parameter problem whose optimum is the bound's edge in closed form, seed 001's pendulum from
// scratch and from the seed's G (re-checked by the family check and the closed-loop roots, and no worse
// than the seed's G, which is itself feasible), and a cancel.
#include "core/qft/analysis.hpp"
#include "core/qft/loop_shaping.hpp"
#include "tests/common/qft_pendulum.hpp"

#include <QTest>

#include <cmath>

using namespace posicast::qft;

namespace {

bool familyPasses(const Design& d)
{
    for (const CheckRow& r : denseFamilyCheck(d, 50))
        if (r.quantity != CheckQuantity::PrefilterBand && !r.pass())
            return false;
    for (const StabilityResult& s : closedLoopStability(d))
        if (!s.stable)
            return false;
    return true;
}

} // namespace

class TestLoopShaping : public QObject {
    Q_OBJECT
private slots:
    void structureText()
    {
        const ControllerStructure s = ControllerStructure::parse("i1 Z2,p3cp1");
        QCOMPARE(s.integrators, 1);
        QCOMPARE(s.realZeros, 2);
        QCOMPARE(s.realPoles, 3);
        QCOMPARE(s.complexZeros, 0);
        QCOMPARE(s.complexPoles, 1);
        QCOMPARE(s.text(), std::string("i1z2p3cp1"));
        QCOMPARE(s.parameterCount(), 1 + 2 + 3 + 2);
        QCOMPARE(ControllerStructure::parse("zp").text(), std::string("z1p1"));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ControllerStructure::parse("z1q2"));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ControllerStructure::parse(""));
    }

    void parametersRoundTrip()
    {
        const Controller seed = posicast::test::seedPendulum().controller;
        const ControllerStructure s = ControllerStructure::of(seed);
        QCOMPARE(s.text(), std::string("z1p2"));
        const std::vector<double> x = s.parameters(seed);
        QCOMPARE(x.size(), std::size_t(4));
        QVERIFY(std::abs(x[0] - std::log10(6.2056462786187225)) < 1e-12);
        QVERIFY(std::abs(x[1] - std::log10(1.616)) < 1e-12);
        const Controller back = s.controller(x.data());
        for (double w : {0.1, 3.0, 70.0})
            QVERIFY(std::abs(back.atFrequency(w) - seed.atFrequency(w)) < 1e-12 * std::abs(seed.atFrequency(w)));
    }

    void highFrequencyGainOfTheSeed()
    {
        // 6.2056 (s/1.616 + 1)/((s/17.46 + 1)(s/29.17 + 1)) -> 6.2056 * 17.46 * 29.17 / 1.616 / s = 1955.8 / s
        const Controller seed = posicast::test::seedPendulum().controller;
        QCOMPARE(relativeDegree(seed), 1);
        QVERIFY(std::abs(highFrequencyGain(seed) - 6.2056462786187225 * 17.46 * 29.17 / 1.616) < 1e-9);
        QVERIFY(std::abs(highFrequencyGain(seed) - 1955.8085) < 1e-3);  // the seed's leading coefficient
        const std::complex<double> s(0.0, 1e7);  // and the limit itself
        QVERIFY(std::abs(std::abs(s * seed.response(s)) / highFrequencyGain(seed) - 1.0) < 1e-4);
    }

    void gainOnlyMeetsTheBoundAtItsEdge()
    {
        // P = 1/s, |1/(1 + L)| <= 0.5 at 1 rad/s, G = k: |1 - j k| >= 2, k >= sqrt(3); with the required
        // margin the lowest k sits that many dB above the edge.
        Design d;
        d.plant = PlantFamily::fromCases({Rational::fromDescending({1.0}, {1.0, 0.0})});
        d.frequencies = {1.0};
        Specification s;
        s.kind = SpecKind::OutputDisturbance;
        s.fromRadPerSec = s.toRadPerSec = 1.0;
        s.limit = 0.5;
        d.specs = {s};
        d.controller = Controller({Element{}});
        LoopShapingOptions o;
        o.structure = ControllerStructure::parse("k");
        o.globalEvaluations = 2000;
        const LoopShapingResult r = shapeLoop(d, o);
        QVERIFY(r.feasible);
        const double expected = std::sqrt(3.0) * std::pow(10.0, o.requiredMarginDb / 20.0);
        QVERIFY2(std::abs(r.highFrequencyGain / expected - 1.0) < 1e-4, qPrintable(QString::number(r.highFrequencyGain)));
    }

    void pendulumFromScratch()
    {
        Design d = posicast::test::seedPendulum();
        LoopShapingOptions o;
        o.structure = ControllerStructure::of(d.controller);
        o.globalEvaluations = 10000;
        const LoopShapingResult r = shapeLoop(d, o);
        QVERIFY(r.feasible);
        QVERIFY(r.evaluationsToFirstFeasible > 0 && r.evaluationsToFirstFeasible <= r.evaluations);
        QVERIFY(r.worstBoundMarginDb >= o.requiredMarginDb - 1e-6);
        QVERIFY(r.maxRealPart < 0.0);
        // the seed's G meets every bound with more than the required margin, so the optimum costs no more
        QVERIFY2(r.highFrequencyGain <= highFrequencyGain(d.controller), qPrintable(QString::number(r.highFrequencyGain)));
        d.controller = r.controller;
        QVERIFY(familyPasses(d));
    }

    void pendulumFromTheSeedsG()
    {
        Design d = posicast::test::seedPendulum();
        LoopShapingOptions o;
        o.structure = ControllerStructure::of(d.controller);
        o.fromCurrent = true;
        const LoopShapingResult r = shapeLoop(d, o);
        QVERIFY(r.feasible);
        QCOMPARE(r.evaluationsToFirstFeasible, 1);  // the start itself
        QVERIFY(r.highFrequencyGain < highFrequencyGain(d.controller));
        d.controller = r.controller;
        QVERIFY(familyPasses(d));
    }

    void cancelStopsEarly()
    {
        const Design d = posicast::test::seedPendulum();
        LoopShapingOptions o;
        o.structure = ControllerStructure::of(d.controller);
        int calls = 0;
        o.progress = [&](const LoopShapingProgress& p) {
            ++calls;
            return p.evaluations < 500;
        };
        const LoopShapingResult r = shapeLoop(d, o);
        QVERIFY(r.cancelled);
        QVERIFY(calls >= 2);
        QVERIFY(r.evaluations < 1000);
    }
};

QTEST_GUILESS_MAIN(TestLoopShaping)
#include "tst_loop_shaping.moc"
