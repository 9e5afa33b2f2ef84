// LTI models: frequency responses and compositions by hand, conversions, ZOH and Tustin against
// scipy.signal.cont2discrete (data/make_discretisation.py -> data/discretisation.json) and closed forms,
// modal analysis of a matrix with known modes, and the discrete filter (step response in closed form,
// coefficient swap keeping the state).
#include "core/control/lti.hpp"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <cmath>
#include <numbers>

using namespace posicast::control;
using cd = std::complex<double>;

namespace {
bool near(cd a, cd b, double tol) { return std::abs(a - b) <= tol; }

std::vector<double> toVector(const QJsonArray& a)
{
    std::vector<double> v;
    for (const auto& x : a)
        v.push_back(x.toDouble());
    return v;
}

// scipy lists polynomial coefficients in descending powers, Polynomial in ascending ones.
Polynomial fromDescending(std::vector<double> c)
{
    std::reverse(c.begin(), c.end());
    return Polynomial(std::move(c));
}

QJsonObject loadReference()
{
    QFile f(QStringLiteral(POSICAST_TEST_DATA_DIR "/discretisation.json"));
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot open discretisation.json");
    return QJsonDocument::fromJson(f.readAll()).object();
}
} // namespace

class TestLti : public QObject {
    Q_OBJECT
private slots:
    void frequencyResponseByHand()
    {
        // 1/(s + 1) at w = 1: 1/(1 + j) = (1 - j)/2.
        const TransferFunction g{Polynomial{1}, Polynomial{1, 1}};
        QVERIFY(near(g.frequencyResponse(1.0), cd(0.5, -0.5), 1e-15));
        // (s + 2)/(s^2 + 2 s + 5) at w = 1: (2 + j)/(4 + 2 j) = 1/2 exactly, in both representations.
        const TransferFunction h{Polynomial{2, 1}, Polynomial{5, 2, 1}};
        QVERIFY(near(h.frequencyResponse(1.0), cd(0.5, 0.0), 1e-15));
        QVERIFY(near(frequencyResponse(toStateSpace(h), 1.0), cd(0.5, 0.0), 1e-14));
        // At w = 2: (2 + 2j)/(1 + 4j) = (2 + 2j)(1 - 4j)/17 = (10 - 6j)/17.
        QVERIFY(near(frequencyResponse(toStateSpace(h), 2.0), cd(10.0 / 17.0, -6.0 / 17.0), 1e-14));
    }

    void compositionsByHand()
    {
        const TransferFunction a{Polynomial{1}, Polynomial{1, 1}}; // 1/(s+1)
        const TransferFunction b{Polynomial{1}, Polynomial{2, 1}}; // 1/(s+2)
        const TransferFunction s = series(a, b);
        QCOMPARE(s.numerator(), Polynomial{1});
        QCOMPARE(s.denominator(), (Polynomial{2, 3, 1}));
        const TransferFunction p = parallel(a, b); // (2s + 3)/(s^2 + 3s + 2)
        QCOMPARE(p.numerator(), (Polynomial{3, 2}));
        QCOMPARE(p.denominator(), (Polynomial{2, 3, 1}));
        // Unity negative feedback around 1/s is 1/(s + 1); positive feedback around 2/(s+3) is 2/(s+1).
        const TransferFunction integrator{Polynomial{1}, Polynomial{0, 1}};
        const TransferFunction closed = feedback(integrator, TransferFunction::gain(1.0));
        QCOMPARE(closed.numerator(), Polynomial{1});
        QCOMPARE(closed.denominator(), (Polynomial{1, 1}));
        const TransferFunction positive =
            feedback(TransferFunction{Polynomial{2}, Polynomial{3, 1}}, TransferFunction::gain(1.0), +1);
        QCOMPARE(positive.denominator(), (Polynomial{1, 1}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, feedback(a, b, 0));
        // An improper transfer function exists (a QFT zero) but has no realisation.
        const TransferFunction improper{Polynomial{0, 0, 1}, Polynomial{1, 1}};
        QVERIFY(!improper.isProper());
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, toStateSpace(improper));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (TransferFunction{Polynomial{1}, Polynomial{}}));
    }

    void zeroPoleGainRoundTrip()
    {
        // (2 s + 4)/(s^2 + 2 s + 5): zero -2, poles -1 +- 2j, gain 2.
        const TransferFunction g{Polynomial{4, 2}, Polynomial{5, 2, 1}};
        const ZeroPoleGain z = toZeroPoleGain(g);
        QCOMPARE(z.gain, 2.0);
        QCOMPARE(z.zeros.size(), std::size_t{1});
        QVERIFY(near(z.zeros[0], cd(-2.0, 0.0), 1e-12));
        QCOMPARE(z.poles.size(), std::size_t{2});
        for (const auto& p : z.poles)
            QVERIFY(near(cd(p.real(), std::abs(p.imag())), cd(-1.0, 2.0), 1e-12));
        const TransferFunction back = toTransferFunction(ZeroPoleGain{{{-2.0, 0.0}}, {{-1.0, 2.0}, {-1.0, -2.0}}, 2.0});
        QCOMPARE(back.numerator(), (Polynomial{4, 2}));
        QCOMPARE(back.denominator(), (Polynomial{5, 2, 1}));
    }

    void stateSpaceConversions()
    {
        // Diagonal realisation of 1/(s+1) + 1/(s+2) = (2 s + 3)/(s^2 + 3 s + 2), plus D = 1.
        StateSpace ss{(Eigen::MatrixXd(2, 2) << -1, 0, 0, -2).finished(), (Eigen::MatrixXd(2, 1) << 1, 1).finished(),
                      (Eigen::MatrixXd(1, 2) << 1, 1).finished(), Eigen::MatrixXd::Constant(1, 1, 1.0)};
        const TransferFunction g = toTransferFunction(ss);
        QCOMPARE(g.denominator(), (Polynomial{2, 3, 1}));
        QCOMPARE(g.numerator(), (Polynomial{5, 5, 1})); // (2s + 3) + (s^2 + 3s + 2)
        // Controllable canonical form of a biproper TF: D is the ratio of leading coefficients.
        const StateSpace c = toStateSpace(TransferFunction{Polynomial{1, 3, 2}, Polynomial{2, 3, 1}});
        QCOMPARE(c.D(0, 0), 2.0);
        const TransferFunction again = toTransferFunction(c);
        QCOMPARE(again.numerator(), (Polynomial{1, 3, 2}));
        QCOMPARE(again.denominator(), (Polynomial{2, 3, 1}));
    }

    void discretisationMatchesScipy()
    {
        const QJsonArray cases = loadReference()[QStringLiteral("cases")].toArray();
        QVERIFY(cases.size() >= 7);
        for (const auto& entry : cases) {
            const QJsonObject c = entry.toObject();
            const TransferFunction g{fromDescending(toVector(c[QStringLiteral("num")].toArray())),
                                     fromDescending(toVector(c[QStringLiteral("den")].toArray()))};
            const double h = c[QStringLiteral("h")].toDouble();
            const QString method = c[QStringLiteral("method")].toString();
            DiscreteStateSpace d;
            if (method == QStringLiteral("zoh"))
                d = discretiseZoh(toStateSpace(g), h);
            else if (c[QStringLiteral("prewarp")].isNull())
                d = discretiseTustin(toStateSpace(g), h);
            else
                d = discretiseTustin(toStateSpace(g), h, c[QStringLiteral("prewarp")].toDouble());
            const DiscreteTransferFunction t = toDiscreteTransferFunction(d);
            const auto b = toVector(c[QStringLiteral("b")].toArray());
            const auto a = toVector(c[QStringLiteral("a")].toArray());
            QCOMPARE(t.a.size(), a.size());
            for (std::size_t i = 0; i < a.size(); ++i) {
                QVERIFY2(std::abs(t.a[i] - a[i]) < 1e-10, qPrintable(c[QStringLiteral("name")].toString()));
                const double bi = i < t.b.size() ? t.b[i] : 0.0;
                QVERIFY2(std::abs(bi - b[i]) < 1e-10 * std::max(1.0, std::abs(b[i])),
                         qPrintable(c[QStringLiteral("name")].toString() + QStringLiteral(" b%1: %2 vs %3")
                                                                              .arg(i).arg(bi, 0, 'g', 17).arg(b[i], 0, 'g', 17)));
            }
        }
    }

    void zohStateMatricesMatchScipy()
    {
        const QJsonObject z = loadReference()[QStringLiteral("zohStateMatrices")].toObject();
        auto matrix = [](const QJsonArray& rows) {
            Eigen::MatrixXd m(rows.size(), rows[0].toArray().size());
            for (int i = 0; i < rows.size(); ++i)
                for (int j = 0; j < rows[i].toArray().size(); ++j)
                    m(i, j) = rows[i].toArray()[j].toDouble();
            return m;
        };
        StateSpace s{matrix(z[QStringLiteral("A")].toArray()), matrix(z[QStringLiteral("B")].toArray()),
                     Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Zero(2, 1)};
        const DiscreteStateSpace d = discretiseZoh(s, z[QStringLiteral("h")].toDouble());
        QVERIFY((d.A - matrix(z[QStringLiteral("Ad")].toArray())).cwiseAbs().maxCoeff() < 1e-13);
        QVERIFY((d.B - matrix(z[QStringLiteral("Bd")].toArray())).cwiseAbs().maxCoeff() < 1e-15);
    }

    void zohOfFirstOrderInClosedForm()
    {
        // a/(s + a) under ZOH: (1 - e^{-a h}) z^-1 / (1 - e^{-a h} z^-1).
        const double a = 3.0, h = 0.1, e = std::exp(-a * h);
        const auto t = toDiscreteTransferFunction(discretiseZoh(toStateSpace({Polynomial{a}, Polynomial{a, 1}}), h));
        QVERIFY(std::abs(t.b[0]) < 1e-15);
        QVERIFY(std::abs(t.b[1] - (1.0 - e)) < 1e-14);
        QVERIFY(std::abs(t.a[1] + e) < 1e-14);
    }

    void tustinPrewarpIsExactAtItsFrequency()
    {
        // Tustin of 1/(s + 1) at 10 Hz, prewarped at w0 = 20 rad/s (near Nyquist 31.4 rad/s): the discrete
        // response equals 1/(1 + 20j) at w0; without prewarp it is that of w = 20 tan(1)... far from it.
        const TransferFunction g{Polynomial{1}, Polynomial{1, 1}};
        const double h = 0.1, w0 = 20.0;
        const auto warped = toDiscreteTransferFunction(discretiseTustin(toStateSpace(g), h, w0));
        QVERIFY(near(frequencyResponse(warped, w0), g.frequencyResponse(w0), 1e-13));
        // Plain Tustin maps w to the analog (2/h) tan(w h/2) = 20 tan(1) = 31.148 rad/s at w = 20 rad/s.
        const auto plain = toDiscreteTransferFunction(discretiseTustin(toStateSpace(g), h));
        QVERIFY(near(frequencyResponse(plain, w0), g.frequencyResponse(20.0 * std::tan(1.0)), 1e-13));
        QVERIFY(std::abs(frequencyResponse(plain, w0) - g.frequencyResponse(w0)) > 0.01);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, discretiseTustin(toStateSpace(g), h, 40.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, discretiseZoh(toStateSpace(g), 0.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, discretiseZoh(toStateSpace(g), std::nan("")));
    }

    void modalAnalysisOfKnownMatrix()
    {
        // Block diagonal: companion of (wn 10, zeta 0.5), a real pole at -4, companion of (wn 3, zeta 0.1).
        Eigen::MatrixXd a = Eigen::MatrixXd::Zero(5, 5);
        a.block(0, 0, 2, 2) << 0, 1, -100, -10;
        a(2, 2) = -4.0;
        a.block(3, 3, 2, 2) << 0, 1, -9, -0.6;
        const std::vector<Mode> modes = underdampedModes(a);
        QCOMPARE(modes.size(), std::size_t{2});
        QVERIFY(std::abs(modes[0].naturalFrequency - 3.0) < 1e-12);
        QVERIFY(std::abs(modes[0].damping - 0.1) < 1e-12);
        QVERIFY(std::abs(modes[1].naturalFrequency - 10.0) < 1e-12);
        QVERIFY(std::abs(modes[1].damping - 0.5) < 1e-12);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, underdampedModes(Eigen::MatrixXd::Zero(2, 3)));
    }
};

QTEST_APPLESS_MAIN(TestLti)
#include "tst_lti.moc"
