// Controller elements against their closed forms, and the seed's G and F as element lists.
#include "core/qft/controller.hpp"

#include <QTest>

#include <cmath>

using namespace posicast::qft;

namespace {
Element make(ElementKind kind, double omega = 1.0, double omega2 = 1.0, double zeta = 0.7, double zeta2 = 0.7)
{
    Element e;
    e.kind = kind;
    e.omega = omega;
    e.omega2 = omega2;
    e.zeta = zeta;
    e.zeta2 = zeta2;
    return e;
}
bool near(std::complex<double> a, std::complex<double> b) { return std::abs(a - b) <= 1e-12 * (1.0 + std::abs(b)); }
} // namespace

class TestController : public QObject {
    Q_OBJECT
private slots:
    void elementsAtTheirCorner()
    {
        const std::complex<double> j(0.0, 1.0);
        // at s = j w: a real pole is 1/(1+j) (-3.01 dB, -45 deg), a complex pole 1/(2 j zeta)
        QVERIFY(near(make(ElementKind::RealPole, 4.0).response(4.0 * j), 1.0 / (1.0 + j)));
        QVERIFY(near(make(ElementKind::RealZero, 4.0).response(4.0 * j), 1.0 + j));
        QVERIFY(near(make(ElementKind::ComplexPole, 3.0, 1, 0.1).response(3.0 * j), 1.0 / (0.2 * j)));
        QVERIFY(near(make(ElementKind::ComplexZero, 3.0, 1, 0.1).response(3.0 * j), 0.2 * j));
        QVERIFY(near(make(ElementKind::Notch, 3.0, 1, 0.05, 0.5).response(3.0 * j), 0.1));
        QVERIFY(near(make(ElementKind::Integrator).response(2.0 * j), 1.0 / (2.0 * j)));
        // lead (s/1 + 1)/(s/10 + 1): the maximum phase lead asin((10-1)/(10+1)) = 54.9 deg at sqrt(10)
        const auto lead = make(ElementKind::LeadLag, 1.0, 10.0).response(std::sqrt(10.0) * j);
        QVERIFY(std::abs(std::arg(lead) - std::asin(9.0 / 11.0)) < 1e-12);
    }
    void rationalMatchesResponse()
    {
        Element k;
        k.gain = 3.0;
        const Controller c({k, make(ElementKind::Integrator), make(ElementKind::RealPole, 2.0),
                            make(ElementKind::ComplexZero, 5.0, 1, 0.3), make(ElementKind::LeadLag, 1, 7),
                            make(ElementKind::Notch, 4, 1, 0.1, 0.6), make(ElementKind::ComplexPole, 9, 1, 0.2)});
        const Rational r = c.rational();
        for (double w : {0.1, 1.0, 4.0, 30.0})
            QVERIFY(near(r.frequencyResponse(w), c.atFrequency(w)));
    }
    void seedControllerAsElements()
    {
        // G = 1955.8085 (s + 1.616)/((s + 17.46)(s + 29.17)) in corner form:
        // k = 1955.8085 * 1.616 / (17.46 * 29.17), zero at 1.616, poles at 17.46 and 29.17 rad/s.
        Element k;
        k.gain = 1955.8085 * 1.616 / (17.46 * 29.17);
        const Controller g({k, make(ElementKind::RealZero, 1.616), make(ElementKind::RealPole, 17.46),
                            make(ElementKind::RealPole, 29.17)});
        const Rational r = g.rational();
        // normalise to a monic denominator and compare with the seed's polynomials
        const double lead = r.denominator().leading();
        QVERIFY(std::abs(r.numerator().coefficient(1) / lead - 1955.8085) < 1e-9);
        QVERIFY(std::abs(r.numerator().coefficient(0) / lead - 1955.8085 * 1.616) < 1e-8);
        QVERIFY(std::abs(r.denominator().coefficient(1) / lead - (17.46 + 29.17)) < 1e-12);
        QVERIFY(std::abs(r.denominator().coefficient(0) / lead - 17.46 * 29.17) < 1e-10);
    }
    void scaleGainAddsOrScales()
    {
        Controller c({make(ElementKind::Integrator)});
        c.scaleGain(2.0);
        QCOMPARE(c.elements().front().kind, ElementKind::Gain);
        c.scaleGain(3.0);
        QCOMPARE(c.elements().size(), std::size_t{2});
        QCOMPARE(c.elements().front().gain, 6.0);
    }
    void rejectsBadElements()
    {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Controller({make(ElementKind::RealPole, -1.0)}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Controller({make(ElementKind::ComplexPole, 1.0, 1, -0.1)}));
        Element zero;
        zero.gain = 0.0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Controller({zero}));
        QCOMPARE(elementKindFromName("leadLag"), std::optional<ElementKind>(ElementKind::LeadLag));
        QCOMPARE(elementKindFromName("nope"), std::nullopt);
    }
};

QTEST_APPLESS_MAIN(TestController)
#include "tst_controller.moc"
