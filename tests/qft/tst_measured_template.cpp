// Measured plants: CSV in and out, interpolation that is exact on a power law, and a measured template
// built from the parametric family's own frequency responses, which must give the family's bounds and check.
#include "core/qft/analysis.hpp"
#include "core/qft/frequency_grid.hpp"
#include "core/qft/measured_template.hpp"
#include "tests/common/qft_pendulum.hpp"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace posicast::qft;

namespace {

MeasuredPlant measure(const Rational& p, const std::vector<double>& omegas, const std::string& name)
{
    MeasuredPlant m{name, omegas, {}};
    for (double w : omegas)
        m.response.push_back(p.frequencyResponse(w));
    return m;
}

// Seed 001's family with the nominal plant on a corner of the box (so that it is one of the 16 samples),
// and the same family as that nominal case plus its 16 plants measured on the given grid.
std::pair<Design, Design> parametricAndMeasured(const std::vector<double>& grid, bool throughCsv)
{
    Design a = posicast::test::seedPendulum();
    a.plant = PlantFamily({{"M", 0.54, 0.66, 0.54}, {"c", 0.9, 1.1, 0.9}}, {"1"}, {"M", "c", "0"});
    Design b = a;
    b.plant = PlantFamily::fromCases({a.plant.nominal()});
    int i = 0;
    for (const Rational& p : a.plant.sample(a.sampling)) {
        MeasuredPlant m = measure(p, grid, "case " + std::to_string(++i));
        b.measured.push_back(throughCsv ? MeasuredPlant::fromCsv(m.toCsv(), m.name) : m);
    }
    return {a, b};
}

double worstEdgeDifference(const std::vector<FrequencyBounds>& x, const std::vector<FrequencyBounds>& y)
{
    double worst = 0.0;
    for (std::size_t f = 0; f < x.size(); ++f)
        for (std::size_t p = 0; p < x[f].combined.allowed.size(); ++p) {
            const GainSet& s = x[f].combined.allowed[p];
            const GainSet& t = y[f].combined.allowed[p];
            if (s.size() != t.size())
                return INFINITY;
            for (std::size_t k = 0; k < s.size(); ++k)
                for (auto [u, v] : {std::pair{s[k].loDb, t[k].loDb}, std::pair{s[k].hiDb, t[k].hiDb}})
                    if (u != v)
                        worst = std::max(worst, std::abs(u - v));
        }
    return worst;
}

} // namespace

class TestMeasuredTemplate : public QObject {
    Q_OBJECT
private slots:
    void csvRoundTrip()
    {
        const MeasuredPlant m = MeasuredPlant::fromCsv("# rig 2, payload 0.5 kg\n"
                                                       "frequency [rad/s]; magnitude [dB]; phase [deg]\n"
                                                       "1, 0, -90\n\n2\t-6.0206 -120\n4, -20, -200  # resonance past\n",
                                                       "rig 2");
        QCOMPARE(m.omegaRadPerSec.size(), std::size_t{3});
        QVERIFY(std::abs(m.response[0] - std::complex<double>(0.0, -1.0)) < 1e-12);
        QVERIFY(std::abs(std::abs(m.response[1]) - 0.5) < 1e-5);
        const MeasuredPlant back = MeasuredPlant::fromCsv(m.toCsv(), "again");
        for (std::size_t i = 0; i < 3; ++i)
            QVERIFY(std::abs(back.response[i] - m.response[i]) < 1e-12);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, MeasuredPlant::fromCsv("1, 0, 0\n1, 0, 0\n", "twice"));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, MeasuredPlant::fromCsv("1, 0\n2, 0\n", "two columns"));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, m.at(5.0));
    }

    void interpolationIsExactOnAPowerLaw()
    {
        // 1/(j w)^2 = -1/w^2: -40 dB/decade and -180 deg, straight lines in log10(omega)
        const MeasuredPlant m = measure(Rational::fromDescending({1}, {1, 0, 0}), {0.1, 1.0, 10.0}, "double integrator");
        for (double w : {0.13, 0.5, 3.3, 9.9}) {
            const std::complex<double> expected = -1.0 / (w * w);
            QVERIFY2(std::abs(m.at(w) / expected - 1.0) < 1e-12, qPrintable(QString::number(w)));
        }
    }

    void measuredFamilyGivesTheParametricBounds()
    {
        // measured exactly at the design frequencies (through CSV text) and on a 200-per-decade grid
        std::vector<double> grid = posicast::test::seedPendulum().frequencies;
        auto [a, b] = parametricAndMeasured(grid, true);
        const auto boundsA = computeBounds(a);
        QVERIFY(worstEdgeDifference(boundsA, computeBounds(b)) < 1e-6);
        auto [a2, b2] = parametricAndMeasured(logGridPerDecade(0.05, 200.0, 200), false);
        QVERIFY2(worstEdgeDifference(boundsA, computeBounds(b2)) < 0.01,
                 qPrintable(QString::number(worstEdgeDifference(boundsA, computeBounds(b2)))));
        // and the family check on the design frequencies
        const auto rowsA = familyCheck(a, a.frequencies), rowsB = familyCheck(b, b.frequencies);
        QCOMPARE(rowsA.size(), rowsB.size());
        for (std::size_t i = 0; i < rowsA.size(); ++i)
            QVERIFY(std::abs(rowsA[i].worstDb - rowsB[i].worstDb) < 1e-6);
    }

    void designFrequenciesOutsideTheDataAreNamed()
    {
        Design d = posicast::test::seedPendulum();
        d.measured.push_back(measure(d.plant.nominal(), {1.0, 10.0}, "short sweep"));
        try {
            d.validate().orThrow();
            QFAIL("a design frequency outside the measured range was accepted");
        } catch (const std::invalid_argument& e) {
            QVERIFY(QString::fromStdString(e.what()).contains(QLatin1String("'short sweep' has no data at the design frequency 0.1")));
        }
    }
};

QTEST_GUILESS_MAIN(TestMeasuredTemplate)
#include "tst_measured_template.moc"
