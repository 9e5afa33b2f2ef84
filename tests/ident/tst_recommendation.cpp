// Excitation programs and the shaper ranking: the signals stay within their amplitude and band; the
// predicted vibration is the residual-vibration formula weighted by the measured |H|^2.
#include "core/control/impulse_shapers.hpp"
#include "core/ident/excitation.hpp"
#include "core/ident/recommendation.hpp"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace posicast;
using namespace posicast::ident;

namespace {

// The response of one mode wn^2 / (s^2 + 2 zeta wn s + wn^2) on a grid of points.
std::vector<FrfPoint> oneMode(const control::Mode& m)
{
    std::vector<FrfPoint> points;
    for (double f = 0.2; f <= 20.0; f += 0.01) {
        const std::complex<double> s(0.0, 2.0 * std::numbers::pi * f);
        const double wn = m.naturalFrequency;
        points.push_back({f, wn * wn / (s * s + 2.0 * m.damping * wn * s + wn * wn), 1.0, 0});
    }
    return points;
}

} // namespace

class TestRecommendation : public QObject {
    Q_OBJECT
private slots:
    void excitationsStayWithinTheirLimits()
    {
        for (const ExcitationKind kind : {ExcitationKind::Sweep, ExcitationKind::Multisine, ExcitationKind::Pulses}) {
            const ExcitationSettings s{kind, 0.5, 20.0, 20.0, 0.2, 1.0, 0.0, 0.0};
            const std::vector<double> x = excitationSignal(s, 500.0);
            QCOMPARE(x.size(), std::size_t(10000));
            double lo = 1e9, hi = -1e9;
            for (double v : x) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
            QVERIFY(lo >= 0.8 - 1e-12 && hi <= 1.2 + 1e-12);
            QVERIFY(hi - lo > 0.3); // it does swing: at least 3/4 of the allowed range
        }
        // The exponential sweep's instantaneous frequency f0 e^{t/L}: at T/2 it is the band's geometric mean,
        // sqrt(0.5 * 20) = 3.16 Hz: about 3.16 zero crossings per ... per half second -> count them over 1 s.
        const ExcitationSettings sweep{ExcitationKind::Sweep, 0.5, 20.0, 20.0, 1.0, 0.0, 0.0, 0.0};
        const std::vector<double> x = excitationSignal(sweep, 1000.0);
        int crossings = 0;
        for (std::size_t k = 9501; k < 10500; ++k)
            crossings += (x[k - 1] < 0.0) != (x[k] < 0.0);
        QVERIFY2(std::abs(crossings / 2.0 - std::sqrt(10.0)) < 0.6, qPrintable(QString::number(crossings)));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, excitationSignal({ExcitationKind::Sweep, 5.0, 2.0}, 500.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, excitationSignal({ExcitationKind::Sweep, 0.5, 300.0}, 500.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 excitationSignal({ExcitationKind::Sweep, 0.5, 20.0, 60.0, -1.0}, 500.0));
    }

    void predictedVibrationIsTheWeightedResidual()
    {
        const control::Mode mode{2.0 * std::numbers::pi * 2.0, 0.05};
        const std::vector<FrfPoint> points = oneMode(mode);
        const std::vector<IdentifiedMode> modes{{mode, 0.0, 0.0, 1.0, std::nullopt}};
        // The identity leaves everything: R = 1.
        QVERIFY(std::abs(predictedVibration(control::ImpulseSequence{}, points, modes, 1.0) - 1.0) < 1e-12);
        // A ZV on the mode: by hand, R^2 = sum |H|^2 V^2 / sum |H|^2 with V from the residual formula.
        const control::ImpulseSequence zv = control::designZv(mode);
        double num = 0.0, den = 0.0;
        for (const FrfPoint& p : points) {
            const double w = 2.0 * std::numbers::pi * p.frequencyHz, wd = w * std::sqrt(1.0 - 0.0025);
            const double t = zv[1].time, a1 = zv[0].amplitude, a2 = zv[1].amplitude;
            const std::complex<double> sum = a1 * std::exp(-0.05 * w * t) + a2 * std::polar(1.0, wd * t);
            num += std::norm(p.response) * std::norm(sum);
            den += std::norm(p.response);
        }
        QVERIFY(std::abs(predictedVibration(zv, points, modes, 1.0) - std::sqrt(num / den)) < 1e-9);

        // Ranking: every impulse method of the registry appears, best first; the first is within the
        // acceptable band of the lowest vibration, and the more insensitive ZVD beats ZV over the damping range.
        const std::vector<ShaperCandidate> ranking = recommendShapers(points, modes);
        std::size_t impulseMethods = 0;
        for (const control::ShaperMethodInfo& info : control::shaperMethods())
            impulseMethods += info.kind == control::ShaperKind::Impulse;
        QCOMPARE(ranking.size(), impulseMethods);
        double lowest = 1.0;
        for (const ShaperCandidate& c : ranking)
            lowest = std::min(lowest, c.predictedVibration);
        QVERIFY(ranking.front().predictedVibration <= std::max(1.1 * lowest, lowest + 0.005));
        const auto find = [&](control::ShaperMethod m) {
            return *std::find_if(ranking.begin(), ranking.end(), [&](const auto& c) { return c.spec.method == m; });
        };
        QVERIFY(find(control::ShaperMethod::Zvd).predictedVibration < find(control::ShaperMethod::Zv).predictedVibration);
        QVERIFY(std::abs(find(control::ShaperMethod::Zvd).durationS - 2.0 * control::halfPeriod(mode)) < 1e-12);
        // Smoothing of ZV: two impulses A1, A2 a T apart spread by T sqrt(A1 A2).
        const ShaperCandidate& z = find(control::ShaperMethod::Zv);
        QVERIFY(std::abs(z.smoothingS - z.durationS * std::sqrt(z.sequence[0].amplitude * z.sequence[1].amplitude)) < 1e-12);
        QVERIFY(recommendShapers(points, {}).empty());
    }
};

QTEST_APPLESS_MAIN(TestRecommendation)
#include "tst_recommendation.moc"
