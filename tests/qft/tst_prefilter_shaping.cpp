// Automatic prefilter shaping: a problem whose best F is known in closed form, the lowest-order rule, and
// seed 001's pendulum, whose F from the paper leaves [alpha, beta] above 10 rad/s, re-checked by direct
// evaluation of |F T_i| on a grid finer than the one F is fitted on.
#include "core/qft/analysis.hpp"
#include "core/qft/prefilter_shaping.hpp"
#include "tests/common/qft_pendulum.hpp"

#include <QTest>

#include <cmath>

using namespace posicast::qft;

namespace {

// P = 1/s, G = 1: T = 1/(s + 1). alpha = 0.9 X, beta = 1.1 X with X = T/(s/5 + 1) = 5/(s^2 + 6 s + 5),
// so the band on |F| is [0.9, 1.1]/|j w/5 + 1|: F = sqrt(0.99)/(s/5 + 1) sits in its middle everywhere,
// with the margin (20 log10 1.1 - 20 log10 0.9)/2 dB.
Design firstOrderBand()
{
    Design d;
    d.plant = PlantFamily::fromCases({Rational::fromDescending({1.0}, {1.0, 0.0})});
    d.frequencies = {0.1, 1.0, 10.0, 100.0};
    Specification t;
    t.kind = SpecKind::Tracking;
    t.fromRadPerSec = 0.1;
    t.toRadPerSec = 100.0;
    t.alpha = Rational::fromDescending({4.5}, {1.0, 6.0, 5.0});
    t.beta = Rational::fromDescending({5.5}, {1.0, 6.0, 5.0});
    d.specs = {t};
    d.controller = Controller({Element{}});  // gain 1
    return d;
}


// min over omega (n per decade, 0.1..100 rad/s) and plants of the distance of |F T_i| inside [alpha, beta] [dB]
double directBandMargin(const Design& d, int perDecade)
{
    const std::vector<Rational> plants = d.plant.sample(d.sampling);
    const Specification& t = d.specs.front();
    double margin = INFINITY;
    for (int i = 0; i <= 3 * perDecade; ++i) {
        const double w = 0.1 * std::pow(10.0, static_cast<double>(i) / perDecade);
        const std::complex<double> g = d.controller.atFrequency(w), f = d.prefilter.atFrequency(w);
        const double a = 20 * std::log10(std::abs(t.alpha.frequencyResponse(w)));
        const double b = 20 * std::log10(std::abs(t.beta.frequencyResponse(w)));
        for (const Rational& p : plants) {
            const std::complex<double> l = p.frequencyResponse(w) * g;
            const double ft = 20 * std::log10(std::abs(f * l / (1.0 + l)));
            margin = std::min({margin, ft - a, b - ft});
        }
    }
    return margin;
}

} // namespace

class TestPrefilterShaping : public QObject {
    Q_OBJECT
private slots:
    void firstOrderBandIsFoundExactly()
    {
        const PrefilterShapingResult r = shapePrefilter(firstOrderBand());
        QVERIFY(r.feasible);
        QCOMPARE(r.structure.text(), std::string("p1"));  // the lowest order that fits
        const double expectedMargin = (20 * std::log10(1.1) - 20 * std::log10(0.9)) / 2;  // 0.8715 dB
        QVERIFY2(std::abs(r.marginDb - expectedMargin) < 1e-3, qPrintable(QString::number(r.marginDb)));
        const auto& e = r.prefilter.elements();
        QCOMPARE(e.size(), std::size_t(2));
        QVERIFY2(std::abs(e[0].gain - std::sqrt(0.99)) < 1e-4, qPrintable(QString::number(e[0].gain)));
        QVERIFY2(std::abs(e[1].omega - 5.0) < 5e-3, qPrintable(QString::number(e[1].omega)));
    }

    void aTooLowOrderReportsItsViolation()
    {
        // order 0: F = k, the band falls by 10 log10(1 + (w/5)^2) over 0.1..100 rad/s; the best k is
        // half-way, the violation half the fall less half the band's width
        PrefilterShapingOptions o;
        o.order = 0;
        const PrefilterShapingResult r = shapePrefilter(firstOrderBand(), o);
        QVERIFY(!r.feasible);
        const double fall = 10 * std::log10(1 + 400.0) - 10 * std::log10(1 + 0.0004);
        const double expected = (20 * std::log10(1.1) - 20 * std::log10(0.9)) / 2 - fall / 2;
        QVERIFY2(std::abs(r.marginDb - expected) < 1e-9, qPrintable(QString::number(r.marginDb)));
    }

    void pendulumPrefilterKeepsTheWholeFamilyInTheBand()
    {
        Design d = posicast::test::seedPendulum();
        d.specs = {d.specs[2]};  // tracking only: F does not change G's disturbance specs
        QVERIFY(directBandMargin(d, 400) < -20.0);  // the seed's F: 23 dB below alpha at 100 rad/s
        const PrefilterShapingResult r = shapePrefilter(d);
        QVERIFY(r.feasible);
        d.prefilter = r.prefilter;
        const double margin = directBandMargin(d, 400);  // 8 times the fit grid's density
        QVERIFY2(margin > 0.0, qPrintable(QString::number(margin)));
        QVERIFY(std::abs(margin - r.marginDb) < 0.02);
        for (const CheckRow& row : denseFamilyCheck(d, 50))
            QVERIFY(row.pass());
    }
};

QTEST_GUILESS_MAIN(TestPrefilterShaping)
#include "tst_prefilter_shaping.moc"
