// Specified-insensitivity shapers: the residual vibration of the result, recomputed here from its impulses
// by the closed form, stays under V over every band; the narrow-band limit is ZV; the duration is no
// longer than that of the shortest of ZVD, EI and two-hump EI that meets the same band.
#include "core/control/impulse_shapers.hpp"
#include "core/control/shaper_registry.hpp"
#include "core/control/specified_insensitivity.hpp"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

using namespace posicast::control;

namespace {

constexpr double pi = std::numbers::pi;

// V = e^{-zeta w t_n} |sum A_i e^{zeta w t_i} e^{j w_d t_i}| / sum A_i (Singer and Seering 1990), written out
// here apart from the library's residualVibration.
double closedFormVibration(const std::vector<Impulse>& impulses, double omega, double zeta)
{
    const double omegaD = omega * std::sqrt(1.0 - zeta * zeta);
    const double tn = impulses.back().time;
    double c = 0.0;
    double s = 0.0;
    double sum = 0.0;
    for (const Impulse& p : impulses) {
        c += p.amplitude * std::exp(zeta * omega * p.time) * std::cos(omegaD * p.time);
        s += p.amplitude * std::exp(zeta * omega * p.time) * std::sin(omegaD * p.time);
        sum += p.amplitude;
    }
    return std::exp(-zeta * omega * tn) * std::sqrt(c * c + s * s) / sum;
}

std::vector<Impulse> impulsesOf(const ImpulseSequence& s) { return {s.impulses().begin(), s.impulses().end()}; }

double worstOver(const std::vector<Impulse>& impulses, double w0, double w1, double zeta, int points = 4001)
{
    double worst = 0.0;
    for (int i = 0; i < points; ++i)
        worst = std::max(worst, closedFormVibration(impulses, w0 + (w1 - w0) * i / (points - 1), zeta));
    return worst;
}

// Undamped shapers of unit design frequency, from the literature (times in s for omega = 1 rad/s, period 2 pi):
// ZVD [1, 2, 1]/4 at 0, pi, 2 pi; EI (Singhose 1994, zeta = 0) [(1+V)/4, (1-V)/2, (1+V)/4] at 0, pi, 2 pi;
// two-hump EI (Singhose 1997): X = (V^2 (sqrt(1 - V^2) + 1))^(1/3), A1 = A4 = (3X^2 + 2X + 3V^2)/(16X),
// A2 = A3 = 1/2 - A1, at 0, pi, 2 pi, 3 pi.
std::vector<Impulse> zvdUnit() { return {{0, 0.25}, {pi, 0.5}, {2 * pi, 0.25}}; }
std::vector<Impulse> eiUnit(double v) { return {{0, (1 + v) / 4}, {pi, (1 - v) / 2}, {2 * pi, (1 + v) / 4}}; }
std::vector<Impulse> twoHumpEiUnit(double v)
{
    const double x = std::cbrt(v * v * (std::sqrt(1 - v * v) + 1));
    const double a1 = (3 * x * x + 2 * x + 3 * v * v) / (16 * x);
    return {{0, a1}, {pi, 0.5 - a1}, {2 * pi, 0.5 - a1}, {3 * pi, a1}};
}

// The shortest duration at which a shaper of unit design frequency keeps V <= v over [w0, w1] (undamped, so
// a shaper designed for omega_s is the unit one with times / omega_s): the frequency ratios r around 1 where
// V(r) <= v form an interval [r_lo, r_hi]; the band fits if w1/w0 <= r_hi/r_lo, and the shortest tuning
// puts w0 at r_lo, omega_s = w0 / r_lo. Infinity if it does not fit.
double shortestMeeting(const std::vector<Impulse>& unit, double v, double w0, double w1)
{
    const auto meets = [&](double r) { return closedFormVibration(unit, r, 0.0) <= v; };
    if (!meets(1.0))
        return std::numeric_limits<double>::infinity();
    double lo = 1.0;
    double hi = 1.0;
    constexpr double step = 1e-5;
    while (meets(lo - step) && lo > step)
        lo -= step;
    while (meets(hi + step))
        hi += step;
    if (w1 / w0 > hi / lo)
        return std::numeric_limits<double>::infinity();
    return unit.back().time * lo / w0;
}

} // namespace

class TestSpecifiedInsensitivity : public QObject {
    Q_OBJECT
private slots:
    void residualVibrationStaysUnderTheToleranceOverTheBand()
    {
        for (const double v : {0.01, 0.05, 0.1}) {
            SpecifiedInsensitivitySpec spec;
            spec.bands = {{10.0, 14.0, 0.02, 0.02}};
            spec.tolerableVibration = v;
            const SpecifiedInsensitivityResult r = designSpecifiedInsensitivity(spec);
            const std::vector<Impulse> impulses = impulsesOf(r.sequence);
            double sum = 0.0;
            for (const Impulse& p : impulses) {
                QVERIFY(p.amplitude > 0.0); // a positive shaper
                sum += p.amplitude;
            }
            QVERIFY(std::abs(sum - 1.0) < 1e-12);
            const double worst = worstOver(impulses, 10.0, 14.0, 0.02);
            QVERIFY2(worst <= v + 1e-9, qPrintable(QStringLiteral("V = %1: worst %2").arg(v).arg(worst)));
            QVERIFY(std::abs(worst - r.worstVibration) < 1e-3); // the designer's own check agrees
            // It is not slack: a sequence this short cannot do much better than V somewhere in the band.
            QVERIFY(worst > 0.8 * v);
        }
    }

    void severalBandsAndADampingRangeAreMetTogether()
    {
        // Seed 001's three closed-loop modes, each +-10 % in frequency, damping ranges around the seed's.
        SpecifiedInsensitivitySpec spec;
        spec.bands = {{2.55, 3.11, 0.08, 0.11}, {6.14, 7.5, 0.19, 0.24}, {15.4, 18.8, 0.07, 0.09}};
        spec.tolerableVibration = 0.05;
        const SpecifiedInsensitivityResult r = designSpecifiedInsensitivity(spec);
        const std::vector<Impulse> impulses = impulsesOf(r.sequence);
        for (const InsensitivityBand& b : spec.bands)
            for (const double zeta : {b.lowDamping, 0.5 * (b.lowDamping + b.highDamping), b.highDamping})
                QVERIFY2(worstOver(impulses, b.lowFrequency, b.highFrequency, zeta) <= 0.05 + 1e-9,
                         qPrintable(QStringLiteral("band %1..%2 zeta %3").arg(b.lowFrequency).arg(b.highFrequency).arg(zeta)));
        // One program for all bands beats convolving one SI per band: shorter than the sum of the parts.
        double convolvedDuration = 0.0;
        for (const InsensitivityBand& b : spec.bands) {
            SpecifiedInsensitivitySpec one = spec;
            one.bands = {b};
            convolvedDuration += designSpecifiedInsensitivity(one).sequence.duration();
        }
        QVERIFY2(r.sequence.duration() < convolvedDuration,
                 qPrintable(QStringLiteral("%1 vs %2").arg(r.sequence.duration()).arg(convolvedDuration)));
    }

    void aBandOfOneFrequencyAtZeroVibrationIsZv()
    {
        // omega = 12 rad/s, zeta = 0.05: ZV is [1, K]/(1 + K) at 0 and pi/omega_d, K = exp(-zeta pi/sqrt(1-zeta^2)),
        // the shortest positive sequence with V = 0 there. The grid (a 64th of the damped period) holds pi/omega_d.
        const double omega = 12.0;
        const double zeta = 0.05;
        const double omegaD = omega * std::sqrt(1 - zeta * zeta);
        const double k = std::exp(-zeta * pi / std::sqrt(1 - zeta * zeta));
        SpecifiedInsensitivitySpec spec;
        spec.bands = {{omega, omega, zeta, zeta}};
        spec.tolerableVibration = 0.0;
        const SpecifiedInsensitivityResult r = designSpecifiedInsensitivity(spec);
        QCOMPARE(r.timeStep, 2 * pi / omegaD / 64);
        QCOMPARE(int(r.sequence.size()), 2);
        QVERIFY(std::abs(r.sequence.duration() - pi / omegaD) < 1e-12);
        QVERIFY(std::abs(r.sequence[0].amplitude - 1 / (1 + k)) < 1e-7);
        QVERIFY(std::abs(r.sequence[1].amplitude - k / (1 + k)) < 1e-7);
    }

    void noLongerThanTheShortestClassicalShaperThatMeetsTheBand()
    {
        // Undamped bands of several widths at V = 5 %; the classical shapers' durations from their closed forms.
        const double v = 0.05;
        for (const double ratio : {1.1, 1.25, 1.4, 2.0, 2.5}) {
            const double w0 = 10.0;
            const double w1 = w0 * ratio;
            const double classical = std::min({shortestMeeting(zvdUnit(), v, w0, w1), shortestMeeting(eiUnit(v), v, w0, w1),
                                               shortestMeeting(twoHumpEiUnit(v), v, w0, w1)});
            SpecifiedInsensitivitySpec spec;
            spec.bands = {{w0, w1}};
            spec.tolerableVibration = v;
            const SpecifiedInsensitivityResult r = designSpecifiedInsensitivity(spec);
            QVERIFY(worstOver(impulsesOf(r.sequence), w0, w1, 0.0) <= v + 1e-9);
            if (std::isfinite(classical)) // on a grid of h the shortest length is found to within one step
                QVERIFY2(r.sequence.duration() <= classical + r.timeStep,
                         qPrintable(QStringLiteral("ratio %1: SI %2 s, classical %3 s")
                                        .arg(ratio).arg(r.sequence.duration()).arg(classical)));
        }
        // The widest band fits none of the three: SI still meets it (that is what it is for).
        QVERIFY(!std::isfinite(shortestMeeting(twoHumpEiUnit(v), v, 10.0, 25.0)));
    }

    void theRegistryEntryDesignsForABandAroundEachMode()
    {
        const ShaperSpec spec{ShaperMethod::Si, 0.05, 0.4};
        const Mode mode{12.0, 0.05};
        const ImpulseSequence s = designShaper(spec, mode);
        QVERIFY(worstOver(impulsesOf(s), 12.0 * 0.8, 12.0 * 1.2, 0.05) <= 0.05 + 1e-9);
        // Two modes: the convolution, each band met.
        const std::vector<Mode> two{{3.0, 0.05}, {12.0, 0.02}};
        const ImpulseSequence both = designShaper(spec, two);
        QVERIFY(worstOver(impulsesOf(both), 2.4, 3.6, 0.05) <= 0.05 + 1e-9);
        QVERIFY(worstOver(impulsesOf(both), 9.6, 14.4, 0.02) <= 0.05 + 1e-9);
        QCOMPARE(parseShaperMethod("SI"), std::optional<ShaperMethod>(ShaperMethod::Si));
        QVERIFY(shaperMethodInfo(ShaperMethod::Si).usesInsensitivity);
    }

    void badSpecificationsAreRefusedNamingTheValue()
    {
        const auto refuses = [](const SpecifiedInsensitivitySpec& spec, const char* fragment) {
            try {
                designSpecifiedInsensitivity(spec);
            } catch (const std::invalid_argument& e) {
                return QString::fromUtf8(e.what()).contains(QString::fromUtf8(fragment));
            }
            return false;
        };
        SpecifiedInsensitivitySpec spec;
        QVERIFY(refuses(spec, "bands: 0"));
        spec.bands = {{10.0, 14.0}};
        spec.tolerableVibration = 0.0;
        QVERIFY(refuses(spec, "V = 0"));
        spec.tolerableVibration = 0.6;
        QVERIFY(refuses(spec, "V = 0.6"));
        spec.tolerableVibration = 0.05;
        spec.bands = {{-1.0, 14.0}};
        QVERIFY(refuses(spec, "omega_lo = -1"));
        spec.bands = {{10.0, 50.0}};
        QVERIFY(refuses(spec, "omega_hi = 50"));
        spec.bands = {{10.0, 14.0, 0.2, 0.1}};
        QVERIFY(refuses(spec, "zeta_hi = 0.1"));
        QVERIFY(!isValidShaperSpec({ShaperMethod::Si, 0.0, 0.4}));
        QVERIFY(isValidShaperSpec({ShaperMethod::Si, 0.0, 0.0}));
        QVERIFY(!isValidShaperSpec({ShaperMethod::Si, 0.05, 1.5}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, validateShaperSpec({ShaperMethod::Si, 0.05, -0.1}));
    }
};

QTEST_APPLESS_MAIN(TestSpecifiedInsensitivity)
#include "tst_specified_insensitivity.moc"
