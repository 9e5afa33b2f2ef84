#include "core/qft/step_specs.hpp"
#include "core/control/number_text.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace posicast::qft {

namespace {

constexpr double kPi = std::numbers::pi;

void require(bool ok, const std::string& what)
{
    if (!ok)
        throw std::invalid_argument(what);
}

// Bisection for f(x) = 0 on [lo, hi] with f(lo), f(hi) of opposite sign
template <class F>
double bisect(F f, double lo, double hi)
{
    double flo = f(lo);
    for (int i = 0; i < 200 && hi - lo > 1e-14 * std::max(1.0, hi); ++i) {
        const double mid = 0.5 * (lo + hi);
        const double fm = f(mid);
        if ((fm < 0) == (flo < 0))
            lo = mid, flo = fm;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

// x e^{-x} (critically damped disturbance response, normalised) = level, on the falling side x > 1
double fallingCrossing(double level) { return bisect([&](double x) { return x * std::exp(-x) - level; }, 1.0, 100.0); }

} // namespace

double dampingFromOvershoot(double overshoot)
{
    require(overshoot > 0 && overshoot < 1, "overshoot must be in (0, 1) (a fraction: 0.1 is 10 %), got "
                                                + control::numberText(overshoot));
    const double l = std::log(overshoot);
    return -l / std::sqrt(kPi * kPi + l * l);
}

double normalisedSettlingTime(double zeta, double band)
{
    require(zeta > 0 && zeta < 1, "damping must be in (0, 1), got " + control::numberText(zeta));
    require(band > 0 && band < 0.5, "settling band must be in (0, 0.5), got " + control::numberText(band));
    // y(x) - 1 = -e^{-zeta x} sin(wd x + acos zeta)/sqrt(1 - zeta^2), x = wn t, wd = sqrt(1 - zeta^2).
    // Its extremes are at wd x = k pi with |y - 1| = e^{-zeta k pi / wd}; the last one above the band
    // is followed by the last crossing of the band, found between it and the next extreme.
    const double wd = std::sqrt(1.0 - zeta * zeta);
    auto error = [&](double x) { return -std::exp(-zeta * x) * std::sin(wd * x + std::acos(zeta)) / wd; };
    int k = 1;
    while (std::exp(-zeta * (k + 1) * kPi / wd) > band)
        ++k;
    if (std::exp(-zeta * k * kPi / wd) <= band)  // even the first peak is inside: the crossing on the rise
        return bisect([&](double x) { return std::abs(error(x)) - band; }, 0.0, kPi / wd);
    const double sign = k % 2 == 1 ? 1.0 : -1.0;  // the k-th extreme is above 1 for odd k
    return bisect([&](double x) { return sign * error(x) - band; }, k * kPi / wd, (k + 1) * kPi / wd);
}

Rational upperTrackingModel(double overshoot, double settlingTimeS, double band)
{
    require(settlingTimeS > 0 && std::isfinite(settlingTimeS),
            "settling time must be positive, got " + control::numberText(settlingTimeS) + " s");
    const double zeta = dampingFromOvershoot(overshoot);
    const double wn = normalisedSettlingTime(zeta, band) / settlingTimeS;
    return Rational::fromDescending({wn * wn}, {1.0, 2.0 * zeta * wn, wn * wn});
}

Rational lowerTrackingModel(double riseTimeS)
{
    require(riseTimeS > 0 && std::isfinite(riseTimeS), "rise time must be positive, got " + control::numberText(riseTimeS) + " s");
    // s3^3/(s + s3)^3: y(x) = 1 - e^{-x}(1 + x + x^2/2), x = s3 t
    auto y = [](double x) { return 1.0 - std::exp(-x) * (1.0 + x + 0.5 * x * x); };
    const double x10 = bisect([&](double x) { return y(x) - 0.1; }, 0.0, 20.0);
    const double x90 = bisect([&](double x) { return y(x) - 0.9; }, 0.0, 20.0);
    const double s3 = (x90 - x10) / riseTimeS;
    return Rational::fromDescending({s3 * s3 * s3}, {1.0, 3.0 * s3, 3.0 * s3 * s3, s3 * s3 * s3});
}

Rational outputDisturbanceWeight(double peak, double settlingTimeS, double band)
{
    // 1 - wn^2/(s^2 + 2 zeta wn s + wn^2): the response to a unit step at the output is 1 - (the
    // second-order step), its undershoot the second order's overshoot
    const Rational m = upperTrackingModel(peak, settlingTimeS, band);
    const std::vector<double> den = descending(m.denominator());
    return Rational::fromDescending({1.0, den[1], 0.0}, den);
}

Rational inputDisturbanceWeight(double peak, double settlingTimeS, double band)
{
    require(peak > 0 && std::isfinite(peak), "disturbance peak must be positive, got " + control::numberText(peak));
    require(settlingTimeS > 0 && std::isfinite(settlingTimeS),
            "settling time must be positive, got " + control::numberText(settlingTimeS) + " s");
    require(band > 0 && band < 0.5, "settling band must be in (0, 0.5), got " + control::numberText(band));
    // y(t) = K t e^{-wn t}: peak K/(e wn) at t = 1/wn; |y| <= band * peak for wn t >= x_s
    const double xs = fallingCrossing(band / std::numbers::e);
    const double wn = xs / settlingTimeS;
    const double k = peak * std::numbers::e * wn;
    return Rational::fromDescending({k, 0.0}, {1.0, 2.0 * wn, wn * wn});
}

StepFigures stepFigures(const std::vector<double>& y, double dtS, double finalValue, double bandReference, double band)
{
    StepFigures f{0.0, 0.0, 0.0};
    double t10 = -1, t90 = -1;
    for (std::size_t k = 0; k < y.size(); ++k) {
        const double t = k * dtS;
        f.peak = std::max(f.peak, std::abs(y[k]));
        if (t10 < 0 && finalValue != 0 && y[k] >= 0.1 * finalValue)
            t10 = t;
        if (t90 < 0 && finalValue != 0 && y[k] >= 0.9 * finalValue)
            t90 = t;
        if (std::abs(y[k] - finalValue) > band * std::abs(bandReference))
            f.settlingTimeS = t + dtS;  // still outside at t: settled at the next sample at the earliest
    }
    f.riseTimeS = t10 >= 0 && t90 >= 0 ? t90 - t10 : 0.0;
    return f;
}

Specification specFromStep(SpecKind kind, const StepRequirement& step, double fromRadPerSec, double toRadPerSec)
{
    Specification s;
    s.kind = kind;
    s.fromRadPerSec = fromRadPerSec;
    s.toRadPerSec = toRadPerSec;
    switch (kind) {
    case SpecKind::Tracking:
        s.beta = upperTrackingModel(step.overshoot, step.settlingTimeS);
        s.alpha = lowerTrackingModel(step.riseTimeS);
        s.step = StepRequirement{step.overshoot, step.riseTimeS, 0.0, step.settlingTimeS};
        break;
    case SpecKind::OutputDisturbance:
        s.weight = outputDisturbanceWeight(step.peak, step.settlingTimeS);
        s.step = StepRequirement{0.0, 0.0, step.peak, step.settlingTimeS};
        break;
    case SpecKind::InputDisturbance:
        s.weight = inputDisturbanceWeight(step.peak, step.settlingTimeS);
        s.step = StepRequirement{0.0, 0.0, step.peak, step.settlingTimeS};
        break;
    default:
        throw std::invalid_argument(std::string("step figures are for tracking and disturbance specs, not ") + specKindName(kind));
    }
    s.validate();
    return s;
}

} // namespace posicast::qft
