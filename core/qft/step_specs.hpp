#pragma once
// Step-response specifications turned into frequency-domain ones (the figures-of-merit route of Houpis,
// Rasmussen and Garcia-Sanz, "Quantitative Feedback Theory: Fundamentals and Applications", 2nd ed., CRC
// 2006, ch. 3; second-order figures of merit as in D'Azzo and Houpis): a model transfer function whose
// step response has exactly the stated figure, used as alpha, beta or a disturbance weight W(s).
//
//   beta (upper tracking model), 2nd order: wn^2/(s^2 + 2 zeta wn s + wn^2), zeta from the overshoot
//       Mp = exp(-zeta pi / sqrt(1 - zeta^2)), wn so that the step settles (stays within +-band) at ts.
//   alpha (lower tracking model), 3rd order: s3^3/(s + s3)^3, the slowest allowed response: its 10-90 %
//       rise time is the stated one (no overshoot).
//   output disturbance weight, 2nd order: s (s + 2 zeta wn)/(s^2 + 2 zeta wn s + wn^2) = 1 - beta-like:
//       a step dO at the output decays with an undershoot of the stated peak and settles at ts.
//   input disturbance weight, 2nd-order denominator: K s/(s + wn)^2, the step response K t e^{-wn t}
//       peaks at the stated y_peak (t = 1/wn) and stays within band * y_peak from ts on.

#include "core/qft/specification.hpp"

namespace posicast::qft {

// zeta of the second-order step with overshoot [fraction, 0 < Mp < 1]
double dampingFromOvershoot(double overshoot);
// wn * ts of a second-order step with damping zeta (0 < zeta < 1) that stays within 1 +- band after ts
// (the last time it leaves the band, from the exact response)
double normalisedSettlingTime(double zeta, double band);

Rational upperTrackingModel(double overshoot, double settlingTimeS, double band = 0.02);
Rational lowerTrackingModel(double riseTimeS);
Rational outputDisturbanceWeight(double peak, double settlingTimeS, double band = 0.02);
Rational inputDisturbanceWeight(double peak, double settlingTimeS, double band = 0.02);

// Step response figures of a model on its closed form or a sampled response (for reports and tests):
struct StepFigures {
    double peak;          // max y (tracking) or max |y| (disturbance)
    double riseTimeS;     // 10-90 % of the final value (tracking)
    double settlingTimeS; // the last time |y - final| > band * reference
};
// A sampled step response y at t = k dt; final value and the band's reference as given.
StepFigures stepFigures(const std::vector<double>& y, double dtS, double finalValue, double bandReference,
                        double band = 0.02);

// A spec from step figures, over [fromRadPerSec, toRadPerSec], by kind: Tracking (overshoot, rise and
// settling time), OutputDisturbance or InputDisturbance (peak and settling time); the other figures of
// `step` are not read. Throws std::invalid_argument naming the bad figure and its allowed range, or the
// kind when it is none of the three. The spec keeps its figures in Specification::step.
Specification specFromStep(SpecKind kind, const StepRequirement& step, double fromRadPerSec, double toRadPerSec);

} // namespace posicast::qft
