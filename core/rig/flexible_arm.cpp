#include "core/rig/flexible_arm.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace posicast::rig {
namespace {

// Roots of cos(bL) cosh(bL) = -1, the clamped-free beam's first three modes (beta_i L).
constexpr std::array<double, 3> kBetaL{1.8751040687119611, 4.6940911329741746, 7.8547574382376126};

// Clamped-free mode shape, normalised so that the integral of phi^2 over [0, L] is L and |phi(L)| = 2.
double modeShape(int i, double x, double lengthM)
{
    const double b = kBetaL[static_cast<std::size_t>(i)] / lengthM;
    const double bl = kBetaL[static_cast<std::size_t>(i)];
    const double sigma = (std::sinh(bl) - std::sin(bl)) / (std::cosh(bl) + std::cos(bl));
    return std::cosh(b * x) - std::cos(b * x) - sigma * (std::sinh(b * x) - std::sin(b * x));
}

// Integral of x phi_i(x) over [0, L] (composite Simpson, 2000 panels: exact to ~1e-12 here).
double firstMoment(int i, double lengthM)
{
    constexpr int n = 2000;
    const double h = lengthM / n;
    double sum = 0.0;
    for (int k = 0; k <= n; ++k) {
        const double x = k * h;
        const double w = (k == 0 || k == n) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
        sum += w * x * modeShape(i, x, lengthM);
    }
    return sum * h / 3.0;
}

} // namespace

control::Status FlexibleArmParameters::validate() const
{
    using control::checkRange;
    using control::Status;
    if (Status s = control::firstFailure({
            checkRange("sampleRateHz", sampleRateHz, kSampleRateHz),
            checkRange("substeps", substeps, kSubsteps),
            checkRange("hubInertiaKgM2", hubInertiaKgM2, kHubInertiaKgM2),
            checkRange("hubFrictionNmS", hubFrictionNmS, kHubFrictionNmS),
            checkRange("torqueLimitNm", torqueLimitNm, kTorqueLimitNm),
            checkRange("kpNmPerRad", kpNmPerRad, kKpNmPerRad),
            checkRange("kdNmSPerRad", kdNmSPerRad, kKdNmSPerRad),
            checkRange("beamLengthM", beamLengthM, kBeamLengthM),
            checkRange("beamWidthM", beamWidthM, kBeamWidthM),
            checkRange("beamThicknessM", beamThicknessM, kBeamThicknessM),
            checkRange("youngsModulusPa", youngsModulusPa, kYoungsModulusPa),
            checkRange("densityKgM3", densityKgM3, kDensityKgM3),
            checkRange("beamModalDamping", beamModalDamping, kBeamModalDamping),
            checkRange("beamModes", beamModes, kBeamModes),
            checkRange("encoderCountsPerRev", encoderCountsPerRev, kEncoderCountsPerRev),
            checkRange("accelerometerPositionM", accelerometerPositionM, kAccelerometerPositionM),
            checkRange("accelerometerNoiseG", accelerometerNoiseG, kAccelerometerNoiseG),
            checkRange("gravity", gravity, kGravity)});
        !s)
        return s;
    if (accelerometerPositionM > beamLengthM)
        return Status::failure("accelerometerPositionM",
                               control::message(accelerometerPositionM, " m is beyond the beam's end (beamLengthM = ",
                                                beamLengthM, " m)"));
    return {};
}

ArmMechanics::ArmMechanics(const FlexibleArmParameters& p)
    : m_accelerometerPositionM(p.accelerometerPositionM), m_modes(p.beamModes), m_n(1 + p.beamModes)
{
    p.validate().orThrow();
    // Assumed modes (docs/rigs.md): kinetic energy of hub + beam gives M, bending gives K.
    const double area = p.beamWidthM * p.beamThicknessM;
    const double rhoA = p.densityKgM3 * area;                                         // [kg/m]
    const double ei = p.youngsModulusPa * p.beamWidthM * std::pow(p.beamThicknessM, 3) / 12.0;
    const double length = p.beamLengthM;
    Eigen::Matrix4d mass = Eigen::Matrix4d::Identity();
    mass(0, 0) = p.hubInertiaKgM2 + rhoA * length * length * length / 3.0;
    m_damping(0, 0) = p.hubFrictionNmS;
    for (int i = 0; i < m_modes; ++i) {
        const double coupling = rhoA * firstMoment(i, length);
        const double beta = kBetaL[static_cast<std::size_t>(i)] / length;
        const double omega = beta * beta * std::sqrt(ei / rhoA);                      // clamped-free [rad/s]
        mass(0, i + 1) = mass(i + 1, 0) = coupling;
        mass(i + 1, i + 1) = rhoA * length;
        m_stiffness(i + 1, i + 1) = rhoA * length * omega * omega;
        m_damping(i + 1, i + 1) = 2.0 * p.beamModalDamping * omega * rhoA * length;
        m_modeAtSensor[static_cast<std::size_t>(i)] = modeShape(i, p.accelerometerPositionM, length);
        m_modeAtTip[static_cast<std::size_t>(i)] = modeShape(i, length, length);
    }
    m_massInverse = mass.inverse();   // identity rows of unused modes stay decoupled
}

ArmMechanics::State ArmMechanics::derivative(const State& x, double torqueNm) const noexcept
{
    const Eigen::Vector4d q = x.head<4>();
    const Eigen::Vector4d rate = x.tail<4>();
    Eigen::Vector4d force = -m_stiffness * q - m_damping * rate;
    force(0) += torqueNm;
    State dx;
    dx.head<4>() = rate;
    dx.tail<4>() = m_massInverse * force;
    return dx;
}

double ArmMechanics::sensorAcceleration(const State& dx) const noexcept
{
    // L_a theta'' + sum phi_i(L_a) q_i''
    double acceleration = m_accelerometerPositionM * dx(4);
    for (int i = 0; i < m_modes; ++i)
        acceleration += m_modeAtSensor[static_cast<std::size_t>(i)] * dx(5 + i);
    return acceleration;
}

double ArmMechanics::tipDeflection(const State& x) const noexcept
{
    double tip = 0.0;
    for (int i = 0; i < m_modes; ++i)
        tip += m_modeAtTip[static_cast<std::size_t>(i)] * x(1 + i);
    return tip;
}

TorqueDrivenArm::TorqueDrivenArm(const FlexibleArmParameters& parameters, std::uint64_t seed)
    : m_p(parameters), m_mechanics(parameters), m_noise(seed)
{
}

void TorqueDrivenArm::advance(double torqueNm, double dtS) noexcept
{
    m_torque = std::clamp(torqueNm, -m_p.torqueLimitNm, m_p.torqueLimitNm);
    const double longest = 1.0 / (m_p.sampleRateHz * m_p.substeps);
    const int steps = std::max(1, static_cast<int>(std::ceil(dtS / longest)));
    const double h = dtS / steps;
    for (int k = 0; k < steps; ++k) {
        const ArmMechanics::State k1 = m_mechanics.derivative(m_x, m_torque);
        const ArmMechanics::State k2 = m_mechanics.derivative(m_x + 0.5 * h * k1, m_torque);
        const ArmMechanics::State k3 = m_mechanics.derivative(m_x + 0.5 * h * k2, m_torque);
        const ArmMechanics::State k4 = m_mechanics.derivative(m_x + h * k3, m_torque);
        m_x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    m_accelerationG = m_mechanics.sensorAcceleration(m_mechanics.derivative(m_x, m_torque)) / m_p.gravity
                      + m_p.accelerometerNoiseG * m_noise.next();
}

FlexibleArm::FlexibleArm(const FlexibleArmParameters& parameters, std::uint64_t seed)
    : m_p(parameters), m_encoder((parameters.validate().orThrow(), parameters.encoderCountsPerRev)), m_noise(seed),
      m_mechanics(parameters)
{
    // Labels are stable keys (sessions store them); the interface translates them for people.
    m_info.name = "arm";
    m_info.description = "Flexible arm: DC motor under a PD loop with a thin beam (seed 000)";
    m_info.sampleRateHz = m_p.sampleRateHz;
    m_info.closesInnerLoop = true;
    m_info.command = {"setpoint", "rad", "shaft_setpoint"};
    m_info.commandMin = -1e3;
    m_info.commandMax = 1e3;
    m_info.channels = {{"theta", "rad", "shaft_angle_encoder"},
                       {"acc", "g", "tip_acceleration"},
                       {"torque", "N*m", "motor_torque"},
                       {"tip", "m", "tip_deflection"},
                       {"theta_true", "rad", "shaft_angle_true"}};
    m_info.positionChannel = 0;
    m_info.accelerationChannel = 1;
    m_info.outputChannel = 0;
    reset(seed);
}

void FlexibleArm::reset(std::uint64_t seed)
{
    m_noise.reseed(seed);
    m_x.setZero();
    m_holdAngle = 0.0;
    m_holdLatched = false;
    m_fault.clear();
}

FlexibleArm::State FlexibleArm::derivative(const State& x, double setPoint, double& torque) const noexcept
{
    const double demanded = m_p.kpNmPerRad * (setPoint - x(0)) - m_p.kdNmSPerRad * x(4);
    torque = std::clamp(demanded, -m_p.torqueLimitNm, m_p.torqueLimitNm);
    return m_mechanics.derivative(x, torque);
}

bool FlexibleArm::exchange(double command, Measurement& out) noexcept
{
    if (!std::isfinite(command))
        trip("the shaft set-point is not a finite number");
    const bool faultedNow = faulted();
    if (faultedNow && !m_holdLatched) {          // a trip (maybe from another thread) since the last tick
        m_holdAngle = m_x(0);
        m_holdLatched = true;
    }
    const double setPoint = faultedNow ? m_holdAngle : command;

    const double h = 1.0 / (m_p.sampleRateHz * m_p.substeps);
    double torque = 0.0;
    bool saturated = false;
    for (int k = 0; k < m_p.substeps; ++k) {
        // RK4 with the set-point held over the sample (the PD loop itself is continuous).
        const State k1 = derivative(m_x, setPoint, torque);
        saturated = saturated || std::fabs(torque) >= m_p.torqueLimitNm;
        const State k2 = derivative(m_x + 0.5 * h * k1, setPoint, torque);
        const State k3 = derivative(m_x + 0.5 * h * k2, setPoint, torque);
        const State k4 = derivative(m_x + h * k3, setPoint, torque);
        m_x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    if (!m_x.allFinite()) {
        m_x.setZero();
        m_fault.replace("the arm simulation diverged (non-finite state)");
        m_holdAngle = 0.0;
        m_holdLatched = true;
    }
    const State dx = derivative(m_x, setPoint, torque);

    // Tip acceleration at L_a in the inertial frame [m/s^2].
    out.values[0] = m_encoder.quantise(m_x(0));
    out.values[1] = m_mechanics.sensorAcceleration(dx) / m_p.gravity + m_p.accelerometerNoiseG * m_noise.next();
    out.values[2] = torque;
    out.values[3] = m_mechanics.tipDeflection(m_x);
    out.values[4] = m_x(0);
    out.saturated = saturated;
    return !faulted();
}

double FlexibleArm::safeCommand() const noexcept
{
    return m_holdLatched ? m_holdAngle : m_x(0);   // hold the shaft where it was when the fault came
}

void FlexibleArm::trip(const char* reason) noexcept
{
    // Only the latch here (any thread); the worker's next exchange() holds the shaft where it is then.
    m_fault.trip(reason);
}

ArmLinearModel FlexibleArm::linearModel() const
{
    const int n = m_mechanics.degreesOfFreedom();
    const Eigen::MatrixXd minv = m_mechanics.massInverse().topLeftCorner(n, n);
    Eigen::MatrixXd k = m_mechanics.stiffness().topLeftCorner(n, n);
    Eigen::MatrixXd d = m_mechanics.damping().topLeftCorner(n, n);
    k(0, 0) += m_p.kpNmPerRad;
    d(0, 0) += m_p.kdNmSPerRad;
    ArmLinearModel model;
    model.a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    model.a.topRightCorner(n, n).setIdentity();
    model.a.bottomLeftCorner(n, n) = -minv * k;
    model.a.bottomRightCorner(n, n) = -minv * d;
    model.b = Eigen::VectorXd::Zero(2 * n);
    model.b.tail(n) = minv.col(0) * m_p.kpNmPerRad;
    return model;
}

} // namespace posicast::rig
