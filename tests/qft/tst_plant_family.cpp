// Plant families from parameter expressions (muparser) and explicit cases; template sampling.
#include "core/qft/plant_family.hpp"

#include <QTest>

#include <cmath>

using namespace posicast::qft;

namespace {
PlantFamily pendulumLike()
{
    // seed 001 Eq. 8: 1/(M s^2 + c s), M = 0.6 +- 10 %, c = 1 +- 10 %
    return PlantFamily({{"M", 0.54, 0.66, 0.6}, {"c", 0.9, 1.1, 1.0}}, {"1"}, {"M", "c", "0"});
}
} // namespace

class TestPlantFamily : public QObject {
    Q_OBJECT
private slots:
    void expressionsGiveTheNominalPlant()
    {
        const Rational p = pendulumLike().nominal();
        QCOMPARE(p.denominator().degree(), 2);
        QCOMPARE(p.denominator().coefficient(2), 0.6);
        QCOMPARE(p.denominator().coefficient(1), 1.0);
        QCOMPARE(p.denominator().coefficient(0), 0.0);
        // at 1 rad/s: 1/(-0.6 + 1 j)
        const auto v = p.frequencyResponse(1.0);
        const auto expected = 1.0 / std::complex<double>(-0.6, 1.0);
        QVERIFY(std::abs(v - expected) < 1e-15);
    }
    void expressionsMayCombineParameters()
    {
        const PlantFamily f({{"k", 1, 3, 2}, {"w", 2, 4, 3}}, {"k*w^2"}, {"1", "2*0.1*w", "w^2"});
        const Rational p = f.evaluate({3.0, 4.0});
        QCOMPARE(p.numerator().coefficient(0), 48.0);
        QVERIFY(std::abs(p.denominator().coefficient(1) - 0.8) < 1e-15);
        QCOMPARE(p.denominator().coefficient(0), 16.0);
    }
    void samplingEdgesAndGrid()
    {
        const auto f = pendulumLike();
        // 5 x 5 grid: 16 points on the boundary, 25 with the interior; 2 x 2: the four corners (seed Fig. 7)
        QCOMPARE(f.sample({5, false}).size(), std::size_t{16});
        QCOMPARE(f.sample({5, true}).size(), std::size_t{25});
        const auto corners = f.sample({2, false});
        QCOMPARE(corners.size(), std::size_t{4});
        QCOMPARE(corners[0].denominator().coefficient(2), 0.54);
        QCOMPARE(corners[0].denominator().coefficient(1), 0.9);
        QCOMPARE(corners[3].denominator().coefficient(2), 0.66);
        QCOMPARE(corners[3].denominator().coefficient(1), 1.1);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, f.sample({1, false}));
    }
    void explicitCasesAreAppended()
    {
        const Rational extra = Rational::fromDescending({2}, {1, 1});
        const PlantFamily f({{"M", 0.5, 0.7, 0.6}}, {"1"}, {"M", "1", "0"}, {extra});
        QCOMPARE(f.sample({3, false}).size(), std::size_t{3});  // M = 0.5, 0.7 and the case
        const auto onlyCases = PlantFamily::fromCases({extra, Rational{}});
        QCOMPARE(onlyCases.nominal(), extra);
        QCOMPARE(onlyCases.sample({5, false}).size(), std::size_t{2});
    }
    void fixedParameterTakesOneValue()
    {
        const PlantFamily f({{"M", 0.6, 0.6, 0.6}, {"c", 0.9, 1.1, 1.0}}, {"1"}, {"M", "c", "0"});
        QCOMPARE(f.sample({5, false}).size(), std::size_t{2});  // only c's two ends are edges
        QCOMPARE(f.sample({5, true}).size(), std::size_t{5});
    }
    void badInputIsNamed()
    {
        auto message = [](auto&& make) {
            try {
                make();
            } catch (const std::invalid_argument& e) {
                return QString::fromStdString(e.what());
            }
            return QString();
        };
        QVERIFY(message([] { PlantFamily({{"M", 1, 2, 1.5}}, {"1"}, {"M*", "0"}); }).contains(QLatin1String("'M*'")));
        QVERIFY(message([] { PlantFamily({{"M", 1, 2, 1.5}}, {"1"}, {"Q", "0"}); }).contains(QLatin1String("'Q'")));
        QVERIFY(message([] { PlantFamily({{"M", 2, 1, 1.5}}, {"1"}, {"M", "0"}); }).contains(QLatin1String("'M'")));
        QVERIFY(message([] { PlantFamily({{"M", 1, 2, 1.5}}, {"1"}, {"0"}); }).contains(QLatin1String("zero")));
        QVERIFY(message([] { PlantFamily({{"M", 1, 2, 1.5}, {"M", 1, 2, 1.5}}, {"1"}, {"M"}); }).contains(QLatin1String("twice")));
    }
};

QTEST_APPLESS_MAIN(TestPlantFamily)
#include "tst_plant_family.moc"
