#pragma once
// Linear time-invariant SISO models: transfer functions in s, zero/pole/gain, state space (Eigen),
// the conversions between them, frequency responses, series/parallel/feedback, and discretisation to
// a sample period by zero-order hold (ZOH) or Tustin (bilinear, optionally prewarped).
//
// Which discretisation each block of Posicast uses, and why:
//  - Plant simulation (rigs): ZOH. The DAC holds u constant over a sample, so the ZOH equivalent gives
//    the exact samples of the continuous plant's output; it maps poles exactly (z = e^{p h}).
//  - The pole/zero shaper C = M + A(1-M) + B s M: Tustin. Its job is to put zeros on the plant's
//    discrete poles, which the held command sees at e^{p h}. Tustin maps a zero s0 to
//    (1 + s0 h/2)/(1 - s0 h/2) = e^{s0 h} (1 + O((s0 h)^3)); ZOH maps poles exactly but moves the
//    zeros by O(h). At 500 Hz on a wn = 15 rad/s, zeta = 0.05 plant the ringing left 1 s after a
//    unit step is 2.6e-5 with Tustin against 4e-3 with ZOH (tst_pole_zero_shaper).
//  - The regressors (Eq. 14) on the command, x3 = M u: ZOH, since u is held by the DAC: a true
//    staircase, for which ZOH gives the exact samples of M u.
//  - The regressors on the measurement, x1 = (1-M) y, x2 = s M y, ym = M y: Tustin. y is the sample
//    of a smooth signal; ZOH would treat it as a staircase and add a half-sample lag. With this mix
//    all four signals are the samples at t_k of the continuous ones, Eq. 16 holds to O(h^2), and the
//    estimates are the continuous A, B of Eq. 13: on a simulated 2 Hz, zeta = 0.05 plant at 500 Hz
//    the bias in B is 1e-4, against 8.5e-4 (all Tustin) and 2.4 % (all ZOH) (tst_estimator).
//  - Controllers G and prefilters F (QFT designs): Tustin prewarped at the crossover frequency. Tustin
//    keeps stability and maps the whole jw axis onto the unit circle; prewarping makes the discrete
//    loop's gain and phase exact at crossover, where the stability margins are decided.

#include "core/control/mode.hpp"
#include "core/control/polynomial.hpp"

#include <Eigen/Dense>

#include <complex>
#include <optional>
#include <vector>

namespace posicast::control {

// num(s) / den(s), den not zero (the constructor throws otherwise). It may be improper: a QFT controller's
// lone zero s/w + 1 is one; what realises it (toStateSpace, tustin, zoh) refuses an improper one. The one
// continuous transfer function of Posicast: rigs' loops, experiments' F and G, QFT plants, controllers,
// weights and tracking bounds (qft::Rational names it there).
class TransferFunction {
public:
    TransferFunction() : m_num{1.0}, m_den{1.0} {} // 1
    TransferFunction(Polynomial numerator, Polynomial denominator);
    // Coefficients in descending powers of s, as written on paper: {1, 10, 25} is s^2 + 10 s + 25. Throws
    // std::invalid_argument for a non-finite coefficient or an empty or zero denominator.
    static TransferFunction fromDescending(const std::vector<double>& numerator, const std::vector<double>& denominator);
    static TransferFunction gain(double k) { return {Polynomial{k}, Polynomial{1.0}}; }

    const Polynomial& numerator() const { return m_num; }
    const Polynomial& denominator() const { return m_den; }
    bool isProper() const { return m_num.degree() <= m_den.degree(); }
    std::vector<std::complex<double>> poles() const { return m_den.roots(); }
    std::vector<std::complex<double>> zeros() const;

    std::complex<double> operator()(std::complex<double> s) const { return m_num(s) / m_den(s); }
    std::complex<double> frequencyResponse(double omega) const { return (*this)({0.0, omega}); } // omega [rad/s]

    friend bool operator==(const TransferFunction& a, const TransferFunction& b) = default; // same coefficients

private:
    Polynomial m_num;
    Polynomial m_den;
};

TransferFunction series(const TransferFunction& a, const TransferFunction& b);   // a b
TransferFunction parallel(const TransferFunction& a, const TransferFunction& b); // a + b
// Closed loop of forward path g and feedback path h: g / (1 + g h) (negative feedback, sign = -1) or
// g / (1 - g h) (positive, sign = +1).
TransferFunction feedback(const TransferFunction& g, const TransferFunction& h, int sign = -1);
TransferFunction operator*(double k, const TransferFunction& g);
inline TransferFunction operator*(const TransferFunction& a, const TransferFunction& b) { return series(a, b); }

// k * prod(s - z_i) / prod(s - p_i). Complex zeros and poles come in conjugate pairs.
struct ZeroPoleGain {
    std::vector<std::complex<double>> zeros;
    std::vector<std::complex<double>> poles;
    double gain = 1.0;
};
ZeroPoleGain toZeroPoleGain(const TransferFunction& g);
TransferFunction toTransferFunction(const ZeroPoleGain& zpk);

// x' = A x + B u, y = C x + D u (one input, one output for the conversions).
struct StateSpace {
    Eigen::MatrixXd A, B, C, D;
};
// Controllable canonical form of a proper transfer function (throws std::invalid_argument for an improper one).
StateSpace toStateSpace(const TransferFunction& g);
// G(s) = C (sI - A)^{-1} B + D via det(sI - A + B C) - det(sI - A) + D det(sI - A) (single input/output).
TransferFunction toTransferFunction(const StateSpace& sys);
// C (jw I - A)^{-1} B + D for a single-input single-output system.
std::complex<double> frequencyResponse(const StateSpace& sys, double omega);

// x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k], sample period h [s].
struct DiscreteStateSpace {
    Eigen::MatrixXd A, B, C, D;
    double samplePeriod = 0.0;
};
// b(z^-1) / a(z^-1), coefficients of z^0, z^-1, z^-2, ...; a[0] = 1.
struct DiscreteTransferFunction {
    std::vector<double> b;
    std::vector<double> a;
    double samplePeriod = 0.0;
};

// Exact ZOH equivalent: exp([[A, B], [0, 0]] h) = [[Ad, Bd], [0, I]].
DiscreteStateSpace discretiseZoh(const StateSpace& sys, double samplePeriod);
// Tustin, s = c (z - 1)/(z + 1) with c = 2/h, or c = w0 / tan(w0 h / 2) when prewarped at w0 [rad/s]
// (then the discrete frequency response equals the continuous one exactly at w0; w0 < pi/h).
DiscreteStateSpace discretiseTustin(const StateSpace& sys, double samplePeriod,
                                    std::optional<double> prewarpFrequency = std::nullopt);
DiscreteTransferFunction toDiscreteTransferFunction(const DiscreteStateSpace& sys);
// H(e^{j w h}).
std::complex<double> frequencyResponse(const DiscreteTransferFunction& h, double omega);

// The underdamped modes of a continuous state matrix: one per complex conjugate eigenvalue pair
// -zeta wn +- j wn sqrt(1 - zeta^2), sorted by wn (zeta < 0 for an unstable pair).
std::vector<Mode> underdampedModes(const Eigen::MatrixXd& stateMatrix);

} // namespace posicast::control
