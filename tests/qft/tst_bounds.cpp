// QFT bounds against closed forms (one-point templates, where each spec is a circle on the complex
// plane of L) and against a brute-force evaluation of the specs on a fine (phase, gain) grid.
#include "core/qft/bounds.hpp"
#include "core/qft/design.hpp"
#include "tests/common/qft_band_spec.hpp"
#include "tests/common/qft_pendulum.hpp"

#include <QTest>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

using namespace posicast::qft;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;

FrequencyTemplate onePoint(std::complex<double> p)
{
    return {1.0, p, {p}};
}

Specification spec(SpecKind kind, double limit) { return posicast::test::bandSpec(kind, 0.1, 100.0, limit); }

bool contains(const GainSet& set, double gDb)
{
    for (const auto& i : set)
        if (gDb >= i.loDb && gDb <= i.hiDb)
            return true;
    return false;
}

double distanceToEdge(const GainSet& set, double gDb)
{
    double d = kInf;
    for (const auto& i : set)
        d = std::min({d, std::abs(gDb - i.loDb), std::abs(gDb - i.hiDb)});
    return d;
}

// The spec evaluated directly on L_i = g e^{j phi} P_i/P0 (no quadratic): true when every plant meets it.
// Limits are read from the spec as written (limit or |W(j omega)|), not through limitAt.
bool meetsDirectly(const Specification& s, const FrequencyTemplate& t, double phaseDeg, double gDb)
{
    const std::complex<double> l0 = std::polar(std::pow(10.0, gDb / 20.0), phaseDeg * kPi / 180.0);
    const std::complex<double> g = l0 / t.nominal;  // the controller that gives this L0
    const double w = s.kind == SpecKind::Tracking ? s.limitAt(t.omegaRadPerSec)
                     : s.weight                   ? std::abs(s.weight->frequencyResponse(t.omegaRadPerSec))
                                                  : s.limit;
    double tMin = kInf, tMax = 0.0;
    for (const auto& p : t.plants) {
        const std::complex<double> l = p * g;
        const double sens = std::abs(1.0 / (1.0 + l));
        const double comp = std::abs(l / (1.0 + l));
        tMin = std::min(tMin, comp);
        tMax = std::max(tMax, comp);
        switch (s.kind) {
        case SpecKind::RobustStability: if (comp > w) return false; break;
        case SpecKind::OutputDisturbance: if (sens > w) return false; break;
        case SpecKind::InputDisturbance: if (std::abs(p) * sens > w) return false; break;
        case SpecKind::ControlEffort: if (std::abs(g) * sens > w) return false; break;
        case SpecKind::InputDisturbanceEffort: if (std::abs(g * p / (1.0 + l)) > w) return false; break;  // u/d_I
        case SpecKind::SensorNoise: if (std::abs(-g / (1.0 + l)) > w) return false; break;             // u/n
        case SpecKind::WeightedSensitivity: if (w * sens > 1.0) return false; break;                   // |W S| <= 1
        case SpecKind::Tracking: break;
        }
    }
    return s.kind != SpecKind::Tracking || tMax <= w * tMin;
}
} // namespace

class TestBounds : public QObject {
    Q_OBJECT
private slots:
    void sensitivityOnePointIsTheCircle()
    {
        // |1/(1+g e^{j phi})| <= W  <=>  g^2 + 2 g cos(phi) + 1 - 1/W^2 >= 0; W < 1 leaves one positive root,
        // g* = -cos(phi) + sqrt(cos^2(phi) + 1/W^2 - 1): the allowed set is [g*, inf).
        const double w = 0.5;
        const auto s = spec(SpecKind::OutputDisturbance, w);
        const auto t = onePoint({0.3, -2.0});  // r = 1 for any nominal: the template point is the nominal
        const Bound b = computeBound(s, t, 1.0, 0);
        QCOMPARE(b.phasesDeg.size(), std::size_t{361});
        QCOMPARE(b.shape, BoundShape::Lower);
        for (std::size_t i = 0; i < b.phasesDeg.size(); ++i) {
            const double c = std::cos(b.phasesDeg[i] * kPi / 180.0);
            const double g = -c + std::sqrt(c * c + 1.0 / (w * w) - 1.0);
            QCOMPARE(b.allowed[i].size(), std::size_t{1});
            QVERIFY(std::abs(b.allowed[i][0].loDb - 20.0 * std::log10(g)) < 1e-9);
            QCOMPARE(b.allowed[i][0].hiDb, kInf);
        }
        // the numbers: 20 log10 3 = 9.54 dB at -180 deg, 20 log10 sqrt 3 = 4.77 dB at -90 deg
        QVERIFY(std::abs(allowedGains(s, t, -180.0)[0].loDb - 9.5424250943932) < 1e-9);
        QVERIFY(std::abs(allowedGains(s, t, -90.0)[0].loDb - 4.7712125471966) < 1e-9);
    }

    void robustStabilityIsClosedAroundMinus180()
    {
        // |T| <= 1.2 at -180 deg: 0.44 g^2 - 2.88 g + 1.44 >= 0, roots 6/11 and 6:
        // |L0| <= 20 log10(6/11) = -5.2648 dB or >= 20 log10 6 = 15.5630 dB.
        const auto s = spec(SpecKind::RobustStability, 1.2);
        const auto t = onePoint({1.0, 0.0});
        const GainSet at180 = allowedGains(s, t, -180.0);
        QCOMPARE(at180.size(), std::size_t{2});
        QCOMPARE(at180[0].loDb, -kInf);
        QVERIFY(std::abs(at180[0].hiDb - 20.0 * std::log10(6.0 / 11.0)) < 1e-9);
        QVERIFY(std::abs(at180[1].loDb - 20.0 * std::log10(6.0)) < 1e-9);
        QCOMPARE(at180[1].hiDb, kInf);
        // The forbidden region exists where the discriminant W^2 C^2 - W^2 + 1 >= 0 with C < 0:
        // |phi + 180| <= acos(sqrt(1 - 1/W^2)) = 56.44 deg; elsewhere every gain is allowed.
        const double halfWidth = std::acos(std::sqrt(1.0 - 1.0 / 1.44)) * 180.0 / kPi;
        const Bound b = computeBound(s, t, 1.0, 0);
        QCOMPARE(b.shape, BoundShape::Closed);
        for (std::size_t i = 0; i < b.phasesDeg.size(); ++i) {
            const double off = std::abs(b.phasesDeg[i] + 180.0);
            if (std::abs(off - halfWidth) < 0.5)
                continue;
            QCOMPARE(b.allowed[i].size(), off < halfWidth ? std::size_t{2} : std::size_t{1});
        }
        QVERIFY(std::abs(halfWidth - 56.44) < 0.01);
    }

    void sensitivityAboveOneIsClosedToo()
    {
        // |S| <= 4 dB (W > 1): c > 0, so both roots are positive where cos(phi) < -sqrt(1 - 1/W^2)
        const auto s = spec(SpecKind::OutputDisturbance, fromDb(4.0));
        const Bound b = computeBound(s, onePoint({2.0, 1.0}), 1.0, 0);
        QCOMPARE(b.shape, BoundShape::Closed);
    }

    void contradictorySpecsGiveAnEmptyBound()
    {
        // P = 1: |S| <= 0.5 and |G S| = |T| <= 0.4 cannot both hold, since |T| = |1 - S| >= 1 - |S| = 0.5.
        Design d;
        d.plant = PlantFamily::fromCases({Rational{}});
        d.frequencies = {1.0};
        d.specs = {spec(SpecKind::OutputDisturbance, 0.5), spec(SpecKind::ControlEffort, 0.4)};
        const auto fb = computeBounds(d);
        QCOMPARE(fb.size(), std::size_t{1});
        QCOMPARE(fb[0].perSpec.size(), std::size_t{2});
        QCOMPARE(fb[0].perSpec[0].shape, BoundShape::Lower);
        QCOMPARE(fb[0].perSpec[1].shape, BoundShape::Upper);
        QCOMPARE(fb[0].combined.shape, BoundShape::Empty);
        QCOMPARE(marginDb(fb[0].combined.allowed[180], 0.0), -kInf);
    }

    void inputDisturbanceOnePoint()
    {
        // |P/(1+L)| <= W <=> |1+L| >= |P|/W: with |P| = 2, W = 0.5, the root g = -C + sqrt(C^2 + 15).
        const auto s = spec(SpecKind::InputDisturbance, 0.5);
        const auto t = onePoint(std::polar(2.0, -2.0));
        for (double phase : {-300.0, -180.0, -45.0}) {
            const double c = std::cos(phase * kPi / 180.0);
            const GainSet a = allowedGains(s, t, phase);
            QCOMPARE(a.size(), std::size_t{1});
            QVERIFY(std::abs(a[0].loDb - 20.0 * std::log10(-c + std::sqrt(c * c + 15.0))) < 1e-9);
        }
    }

    void marginsFromGainAndPhaseMargin()
    {
        // PM 45 deg: W = 1/(2 sin 22.5 deg) = 1.30656; GM 6 dB: W = 1/(10^(6/20) - 1) = 0.99542
        QVERIFY(std::abs(robustStabilityFromMargins(0, 45, 1, 10).limit - 1.3065629648763766) < 1e-12);
        QVERIFY(std::abs(robustStabilityFromMargins(6, 45, 1, 10).limit - 1.0 / (std::pow(10.0, 0.3) - 1.0)) < 1e-12);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, robustStabilityFromMargins(0, 0, 1, 10));
    }

    void marginSigns()
    {
        const GainSet s{{-kInf, -5.0}, {15.0, kInf}};
        QCOMPARE(marginDb(s, -8.0), 3.0);
        QCOMPARE(marginDb(s, 20.0), 5.0);
        QCOMPARE(marginDb(s, 0.0), -5.0);
        QCOMPARE(marginDb(s, 12.0), -3.0);
        QCOMPARE(marginDb(GainSet{{-kInf, kInf}}, 3.0), kInf);
    }

    void bruteForceAgreesOnRandomFamilies()
    {
        // Random five-point templates and every spec kind: membership in the solved set must match the
        // direct evaluation of the spec at every (phase, gain) grid point not within 0.01 dB of an edge.
        std::mt19937 rng(20261214);
        std::uniform_real_distribution<double> mag(0.5, 2.0), ang(-0.6, 0.6), lim(0.3, 3.0);
        int checked = 0;
        for (int trial = 0; trial < 6; ++trial) {
            FrequencyTemplate t{2.0, std::polar(1.5, -2.0), {}};
            for (int i = 0; i < 5; ++i)
                t.plants.push_back(t.nominal * std::polar(mag(rng), ang(rng)));
            for (SpecKind kind : {SpecKind::RobustStability, SpecKind::OutputDisturbance, SpecKind::InputDisturbance,
                                  SpecKind::ControlEffort, SpecKind::Tracking, SpecKind::InputDisturbanceEffort,
                                  SpecKind::SensorNoise, SpecKind::WeightedSensitivity}) {
                Specification s = spec(kind, lim(rng));
                if (kind == SpecKind::WeightedSensitivity && trial % 2 == 1)  // W(s) = 2 (s + 1)/(s + 4) at 2 rad/s
                    s.weight = Rational::fromDescending({2.0, 2.0}, {1.0, 4.0});
                if (kind == SpecKind::InputDisturbance)
                    s.limit *= 0.5;
                s.alpha = Rational::fromDescending({1.0}, {1.0, 1.0});
                s.beta = Rational::fromDescending({lim(rng) + 1.2}, {1.0, 1.0});  // spread > 1
                for (double phase = -360.0; phase <= 0.0; phase += 7.5) {
                    const GainSet a = allowedGains(s, t, phase);
                    for (double gDb = -40.0; gDb <= 40.0; gDb += 0.25) {
                        if (distanceToEdge(a, gDb) < 0.01)
                            continue;
                        QVERIFY2(contains(a, gDb) == meetsDirectly(s, t, phase, gDb),
                                 qPrintable(QStringLiteral("%1 at %2 deg, %3 dB").arg(specKindName(kind)).arg(phase).arg(gDb)));
                        ++checked;
                    }
                }
            }
        }
        QVERIFY(checked > 100000);
    }

    void trackingOfLargeTemplatesEqualsEveryPair()
    {
        // The tracking bound solves only the pairs that can hold max |T| and min |T|; the full computation
        // intersects the bound of every two-point template {P_i, P_k} (both ordered pairs, nothing left
        // out). Seed 001's family as a 10 x 10 grid (100 plants) and a random 40-point template.
        const Design d = posicast::test::seedPendulum(10, true);
        const Specification& tracking = d.specs[2];
        std::vector<FrequencyTemplate> templates;
        for (const FrequencyTemplate& t : designTemplates(d))
            if (t.omegaRadPerSec == 0.2 || t.omegaRadPerSec == 1.0 || t.omegaRadPerSec == 5.0)
                templates.push_back(t);
        QCOMPARE(templates.size(), std::size_t(3));
        QCOMPARE(templates[0].plants.size(), std::size_t(100));
        std::mt19937 rng(17);
        std::uniform_real_distribution<double> mag(0.4, 2.5), ang(-1.2, 1.2);
        FrequencyTemplate random{5.0, std::polar(0.8, -2.5), {}};
        for (int i = 0; i < 40; ++i)
            random.plants.push_back(random.nominal * std::polar(mag(rng), ang(rng)));
        templates.push_back(random);
        int edges = 0;
        for (const FrequencyTemplate& t : templates) {
            for (double phase = -360.0; phase <= 0.0; phase += 6.0) {
                GainSet full{{-kInf, kInf}};
                for (std::size_t i = 0; i < t.plants.size(); ++i)
                    for (std::size_t k = i + 1; k < t.plants.size(); ++k)
                        full = intersect(full, allowedGains(tracking, {t.omegaRadPerSec, t.nominal, {t.plants[i], t.plants[k]}}, phase));
                const GainSet fast = allowedGains(tracking, t, phase);
                QCOMPARE(fast.size(), full.size());
                for (std::size_t j = 0; j < fast.size(); ++j) {
                    for (auto [a, b] : {std::pair{fast[j].loDb, full[j].loDb}, std::pair{fast[j].hiDb, full[j].hiDb}}) {
                        QVERIFY2(a == b || std::abs(a - b) < 0.01,
                                 qPrintable(QStringLiteral("%1 rad/s, %2 deg: %3 vs %4 dB").arg(t.omegaRadPerSec).arg(phase).arg(a).arg(b)));
                        edges += std::isfinite(a) ? 1 : 0;
                    }
                }
            }
        }
        QVERIFY2(edges > 150, qPrintable(QString::number(edges)));
    }

    void intersectionOfSets()
    {
        const GainSet a{{-kInf, 0.0}, {10.0, kInf}};
        const GainSet b{{-5.0, 20.0}};
        const GainSet c = intersect(a, b);
        QCOMPARE(c.size(), std::size_t{2});
        QCOMPARE(c[0].loDb, -5.0);
        QCOMPARE(c[0].hiDb, 0.0);
        QCOMPARE(c[1].loDb, 10.0);
        QCOMPARE(c[1].hiDb, 20.0);
    }

    void rejectsBadInput()
    {
        const auto t = onePoint({1.0, 0.0});
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, computeBound(spec(SpecKind::OutputDisturbance, -1.0), t, 1.0, 0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, computeBound(spec(SpecKind::OutputDisturbance, 1.0), t, 0.0, 0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 computeBound(spec(SpecKind::OutputDisturbance, 1.0), FrequencyTemplate{1.0, 0.0, {1.0}}, 1.0, 0));
    }
};

QTEST_APPLESS_MAIN(TestBounds)
#include "tst_bounds.moc"
