// The filter family: sections from roots, the Tustin and ZOH designers, the fixed-capacity real-time filter.
// Expected numbers are closed forms worked out in the comments (the Butterworth designs and zero-phase
// filtering are checked against scipy in tst_zero_phase_filter).
#include "core/control/iir.hpp"

#include <QTest>

#include <cmath>
#include <numbers>
#include <type_traits>

using namespace posicast::control;

namespace {
bool near(std::complex<double> a, std::complex<double> b, double tolerance)
{
    return std::abs(a - b) <= tolerance * std::max(1.0, std::abs(b));
}
} // namespace

class TestIir : public QObject {
    Q_OBJECT
private slots:
    void zohStepResponseInClosedForm()
    {
        // ZOH of M = 144/(s+12)^2 is exact for a step: y(kh) = 1 - e^{-12 kh} (1 + 12 kh).
        const TransferFunction m{Polynomial{144}, Polynomial{144, 24, 1}};
        const double h = 0.002;
        const Sos sos = zoh(m, h);
        QCOMPARE(sos.sections.size(), std::size_t{1});
        SosFilter<2> f;
        f.setCoefficients(FixedSos<2>::from(sos, "M"));
        for (int k = 0; k <= 500; ++k) {
            const double t = k * h;
            QVERIFY(std::abs(f.step(1.0) - (1.0 - std::exp(-12.0 * t) * (1.0 + 12.0 * t))) < 1e-12);
        }
        f.reset();
        QCOMPARE(f.step(1.0), 0.0);
    }

    void tustinFirstOrderByHand()
    {
        // a/(s + a) with s = c (z - 1)/(z + 1): a (z + 1) / ((c + a) z - (c - a)), so
        // b0 = b1 = a/(c + a), a1 = -(c - a)/(c + a).
        const double a = 6.069, h = 0.001, c = 2.0 / h;
        const Sos sos = tustin({Polynomial{a}, Polynomial{a, 1.0}}, h);
        QCOMPARE(sos.sections.size(), std::size_t{1});
        const SecondOrderSection& s = sos.sections[0];
        QVERIFY(std::abs(s.b0 - a / (c + a)) < 1e-15);
        QVERIFY(std::abs(s.b1 - a / (c + a)) < 1e-15);
        QVERIFY(std::abs(s.a1 + (c - a) / (c + a)) < 1e-15);
        QCOMPARE(s.b2, 0.0);
        QCOMPARE(s.a2, 0.0);
    }

    void tustinPrewarpedIsExactAtItsFrequency()
    {
        // G = 1955.8 (s + 1.616) / ((s + 17.46)(s + 29.17)), the pendulum's controller; prewarped at 30 rad/s
        // the discrete response equals G(j 30); without prewarping it misses by the frequency warp.
        const TransferFunction g{1955.8085 * Polynomial{1.616, 1.0}, Polynomial{17.46 * 29.17, 17.46 + 29.17, 1.0}};
        const double h = 0.01, w0 = 30.0;
        QVERIFY(near(frequencyResponse(tustin(g, h, w0), w0), g.frequencyResponse(w0), 1e-12));
        QVERIFY(!near(frequencyResponse(tustin(g, h), w0), g.frequencyResponse(w0), 1e-3));
        // Plain Tustin maps w to the analog 2/h tan(w h / 2).
        const double warped = 2.0 / h * std::tan(w0 * h / 2.0);
        QVERIFY(near(frequencyResponse(tustin(g, h), w0), g.frequencyResponse(warped), 1e-12));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, tustin(g, h, std::numbers::pi / h));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, tustin(g, 0.0));
    }

    void tustinAgreesWithTheStateSpaceRoute()
    {
        // Two derivations of the same bilinear map: root by root here, trapezoidal state update in lti.
        const TransferFunction g{Polynomial{2.0, 0.5, 3.0}, Polynomial{40.0, 3.0, 7.0, 1.0}};
        const double h = 0.004;
        const Sos sos = tustin(g, h, 12.0);
        const DiscreteTransferFunction viaStateSpace = toDiscreteTransferFunction(discretiseTustin(toStateSpace(g), h, 12.0));
        for (double w : {0.1, 3.0, 12.0, 100.0, 700.0})
            QVERIFY2(near(frequencyResponse(sos, w), frequencyResponse(viaStateSpace, w), 1e-10), qPrintable(QString::number(w)));
    }

    void sectionsPairConjugatePoles()
    {
        // (1 - 0.5 z^-1) / ((1 - 1.2 z^-1 + 0.72 z^-2)(1 - 0.3 z^-1)) times 2: poles 0.6 +- 0.6j and 0.3.
        // Multiplied out: a = 1 - 1.5 z^-1 + 1.08 z^-2 - 0.216 z^-3, b = 2 - z^-1.
        const DiscreteTransferFunction h{{2.0, -1.0}, {1.0, -1.5, 1.08, -0.216}, 0.01};
        const Sos sos = sections(h);
        QCOMPARE(sos.sections.size(), std::size_t{2});
        // The lone real pole takes the real zero: (1 - 0.5 z^-1)/(1 - 0.3 z^-1) with the gain 2.
        const SecondOrderSection& first = sos.sections[0];
        QVERIFY(std::abs(first.a1 + 0.3) < 1e-12);
        QCOMPARE(first.a2, 0.0);
        QVERIFY(std::abs(first.b0 - 2.0) < 1e-12);
        QVERIFY(std::abs(first.b1 + 1.0) < 1e-12);
        // In z, b is 2 z^3 - z^2 = 2 z^2 (z - 0.5): the pair takes the two zeros at z = 0,
        // z^2 / (z^2 - 1.2 z + 0.72) = 1 / (1 - 1.2 z^-1 + 0.72 z^-2).
        const SecondOrderSection& second = sos.sections[1];
        QVERIFY(std::abs(second.a1 + 1.2) < 1e-12);
        QVERIFY(std::abs(second.a2 - 0.72) < 1e-12);
        QVERIFY(std::abs(second.b0 - 1.0) < 1e-12);
        QVERIFY(std::abs(second.b1) < 1e-12);
        QVERIFY(std::abs(second.b2) < 1e-12);
        for (double w : {0.0, 10.0, 100.0, 314.0})
            QVERIFY(near(frequencyResponse(sos, w), frequencyResponse(h, w), 1e-12));
        // And back to one transfer function.
        const DiscreteTransferFunction back = toDiscreteTransferFunction(sos);
        QCOMPARE(back.a.size(), std::size_t{4});
        for (std::size_t k = 0; k < 4; ++k)
            QVERIFY(std::abs(back.a[k] - h.a[k]) < 1e-12);
        QVERIFY(std::abs(back.b[0] - 2.0) < 1e-12 && std::abs(back.b[1] + 1.0) < 1e-12 && std::abs(back.b[2]) < 1e-12);
    }

    void sectionsRefuseWhatIsNoFilter()
    {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sections(DiscreteTransferFunction{{1.0}, {0.0, 1.0}, 0.01}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sections(DiscreteTransferFunction{{std::nan("")}, {1.0}, 0.01}));
        DiscreteZeroPoleGain acausal{{0.5, 0.2}, {0.1}, 1.0, 0.01};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sections(acausal));
        DiscreteZeroPoleGain unpaired{{}, {{0.5, 0.5}}, 1.0, 0.01};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sections(unpaired));
        Sos three{{{}, {}, {}}, 0.01};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, FixedSos<2>::from(three, "G"));
        try {
            (void)FixedSos<2>::from(three, "controller G");
        } catch (const std::invalid_argument& e) {
            QVERIFY(QString::fromUtf8(e.what()).contains(QStringLiteral("controller G: 3")));
        }
    }

    void coefficientSwapKeepsState()
    {
        static_assert(std::is_trivially_copyable_v<FixedSos<4>>, "FixedSos crosses the command queue by copy");
        // Two first-order filters: y = 0.5 u + 0.5 u[-1] + 0.2 y[-1] and y = 0.1 u + 0.3 u[-1] - 0.4 y[-1].
        FixedSos<2> f0;
        f0.sections[0] = {0.5, 0.5, 0.0, -0.2, 0.0};
        f0.count = 1;
        FixedSos<2> g0;
        g0.sections[0] = {0.1, 0.3, 0.0, 0.4, 0.0};
        g0.count = 1;
        SosFilter<2> f;
        f.setCoefficients(f0);
        // By hand with u = 1: y0 = 0.5, s = 0.5 + 0.2*0.5 = 0.6; y1 = 0.5 + 0.6 = 1.1, s = 0.5 + 0.22 = 0.72.
        QCOMPARE(f.step(1.0), 0.5);
        QVERIFY(std::abs(f.step(1.0) - 1.1) < 1e-15);
        QVERIFY(std::abs(f.state(0)[0] - 0.72) < 1e-15);
        f.setCoefficients(g0);
        QVERIFY(std::abs(f.state(0)[0] - 0.72) < 1e-15); // state kept
        // Next output with g's coefficients and the kept state: 0.1 + 0.72 = 0.82; s = 0.3 - 0.4*0.82.
        QVERIFY(std::abs(f.step(1.0) - 0.82) < 1e-15);
        QVERIFY(std::abs(f.state(0)[0] - (0.3 - 0.4 * 0.82)) < 1e-15);
        // Another number of sections starts from rest.
        FixedSos<2> two = g0;
        two.count = 2;
        f.setCoefficients(two);
        QCOMPARE(f.state(0)[0], 0.0);
        // The steady state of a section for a constant input is what it reaches by running: 0.4/1.4 of u.
        const SectionState s = steadyState(g0.sections[0], 2.0);
        SosFilter<2> settled;
        settled.setCoefficients(g0);
        double y = 0.0;
        for (int k = 0; k < 200; ++k)
            y = settled.step(2.0);
        QVERIFY(std::abs(y - 2.0 * 0.4 / 1.4) < 1e-14);
        QVERIFY(std::abs(settled.state(0)[0] - s[0]) < 1e-14);
    }
};

QTEST_APPLESS_MAIN(TestIir)
#include "tst_iir.moc"
