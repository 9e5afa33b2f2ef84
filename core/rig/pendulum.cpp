#include "core/rig/pendulum.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace posicast::rig {
namespace {

// The mass matrix of seed 001 Eq. 6 (reference/pendulum-model.md): the coefficients of (x'', th1'', th2'')
// once a1 = x'' - (l1/2) th1'', a2 = x'' - l1 th1'' - (l2/2) th2'', ap = x'' - l1 th1'' - l2 th2'' are
// expanded. It comes out symmetric.
Eigen::Matrix3d massMatrix(const PendulumParameters& p, double payloadMass)
{
    const double m = p.sliderMassKg, m1 = p.link1MassKg, m2 = p.link2MassKg, mp = payloadMass;
    const double l1 = p.link1LengthM, l2 = p.link2LengthM;
    const double j1 = p.link1InertiaKgM2, j2 = p.link2InertiaKgM2, jp = p.payloadInertiaKgM2;
    const double x1 = -(m1 * l1 / 2.0 + m2 * l1 + mp * l1);        // x'' with th1''
    const double x2 = -(m2 * l2 / 2.0 + mp * l2);                  // x'' with th2''
    const double t11 = m1 * l1 * l1 / 4.0 + j1 + m2 * l1 * l1 + j2 + mp * l1 * l1 + jp;
    const double t12 = m2 * l1 * l2 / 2.0 + j2 + mp * l1 * l2 + jp;
    const double t22 = m2 * l2 * l2 / 4.0 + j2 + mp * l2 * l2 + jp;
    Eigen::Matrix3d mass;
    mass << m + m1 + m2 + mp, x1, x2,
            x1, t11, t12,
            x2, t12, t22;
    return mass;
}

} // namespace

control::Status PendulumParameters::validate() const
{
    using control::checkRange;
    using control::Status;
    if (Status s = control::firstFailure({
            checkRange("sampleRateHz", sampleRateHz, kSampleRateHz),
            checkRange("substeps", substeps, kSubsteps),
            checkRange("sliderMassKg", sliderMassKg, kMassKg),
            checkRange("link1MassKg", link1MassKg, kMassKg),
            checkRange("link2MassKg", link2MassKg, kMassKg),
            checkRange("payloadMassKg", payloadMassKg, kMassKg),
            checkRange("link1InertiaKgM2", link1InertiaKgM2, kInertiaKgM2),
            checkRange("link2InertiaKgM2", link2InertiaKgM2, kInertiaKgM2),
            checkRange("payloadInertiaKgM2", payloadInertiaKgM2, kInertiaKgM2),
            checkRange("link1LengthM", link1LengthM, kLengthM),
            checkRange("link2LengthM", link2LengthM, kLengthM),
            checkRange("sliderFrictionKgS", sliderFrictionKgS, kFrictionKgS),
            checkRange("link1FrictionKgS", link1FrictionKgS, kFrictionKgS),
            checkRange("link2FrictionKgS", link2FrictionKgS, kFrictionKgS),
            checkRange("gravity", gravity, kGravity),
            checkRange("forceLimitN", forceLimitN, kForceLimitN),
            checkRange("payloadMassMinKg", payloadMassMinKg, kMassKg),
            checkRange("payloadMassMaxKg", payloadMassMaxKg, kMassKg),
            checkRange("coinForceN", coinForceN, kCoinForceN),
            checkRange("coinCorrelationS", coinCorrelationS, kCoinCorrelationS),
            checkRange("accelerometerNoiseG", accelerometerNoiseG, kAccelerometerNoiseG)});
        !s)
        return s;
    if (payloadMassMaxKg < payloadMassMinKg)
        return Status::failure("payloadMassMaxKg", control::message(payloadMassMaxKg, " kg is below payloadMassMinKg (",
                                                                    payloadMassMinKg, " kg)"));
    return {};
}

Pendulum::Pendulum(const PendulumParameters& parameters, std::uint64_t seed)
    : m_p((parameters.validate().orThrow(), parameters)), m_noise(seed)
{
    // Labels are stable keys (sessions store them); the interface translates them for people.
    m_info.name = "pendulum";
    m_info.description = "Two-staged pendulum on a slider with an uncertain payload (seed 001)";
    m_info.sampleRateHz = m_p.sampleRateHz;
    m_info.closesInnerLoop = false;
    m_info.command = {"force", "N", "push_force"};
    m_info.commandMin = -m_p.forceLimitN;
    m_info.commandMax = m_p.forceLimitN;
    m_info.channels = {{"x", "m", "slider_position"},
                       {"theta1", "rad", "link1_angle"},
                       {"theta2", "rad", "link2_angle"},
                       {"p", "m", "payload_position"},
                       {"acc", "g", "payload_acceleration"},
                       {"force", "N", "applied_force"}};
    m_info.positionChannel = 0;
    m_info.accelerationChannel = 4;
    m_info.appliedCommandChannel = 5;   // the clamped force, as the engine's u
    m_info.outputChannel = 3;
    reset(seed);
}

void Pendulum::reset(std::uint64_t seed)
{
    m_noise.reseed(seed);
    m_payloadMass = m_p.payloadMassKg;
    if (m_p.payloadMassMinKg < m_p.payloadMassMaxKg)
        m_payloadMass = m_p.payloadMassMinKg + (m_p.payloadMassMaxKg - m_p.payloadMassMinKg) * m_noise.uniformOpenZero();
    m_coinForce = 0.0;
    m_x.setZero();
    m_fault.clear();
}

Pendulum::State Pendulum::derivative(const State& x, double forceN, double payloadForceN) const noexcept
{
    const PendulumParameters& p = m_p;
    const double m1 = p.link1MassKg, m2 = p.link2MassKg, mp = m_payloadMass;
    const double l1 = p.link1LengthM, l2 = p.link2LengthM, g = p.gravity;
    const double s1 = std::sin(x(1));
    const double s12 = std::sin(x(1) + x(2));
    // Right-hand sides of Eq. 6 with the gravity terms moved over (sines kept: nonlinear).
    // The payload force enters by virtual work on p = x - l1 th1 - l2 th2: (1, -l1, -l2) payloadForce.
    Eigen::Vector3d rhs;
    rhs(0) = forceN - p.sliderFrictionKgS * x(3) + payloadForceN;
    rhs(1) = -p.link1FrictionKgS * x(4) - (m1 * l1 / 2.0 + m2 * l1 + mp * l1) * g * s1
             - (m2 * l2 / 2.0 + mp * l2) * g * s12 - l1 * payloadForceN;
    rhs(2) = -p.link2FrictionKgS * x(5) - (m2 * l2 / 2.0 + mp * l2) * g * s12 - l2 * payloadForceN;
    const Eigen::Vector3d accelerations = massMatrix(p, mp).ldlt().solve(rhs);
    State dx;
    dx.head<3>() = x.tail<3>();
    dx.tail<3>() = accelerations;
    return dx;
}

void Pendulum::integrate(double forceN, double payloadForceN, double hS) noexcept
{
    const State k1 = derivative(m_x, forceN, payloadForceN);
    const State k2 = derivative(m_x + 0.5 * hS * k1, forceN, payloadForceN);
    const State k3 = derivative(m_x + 0.5 * hS * k2, forceN, payloadForceN);
    const State k4 = derivative(m_x + hS * k3, forceN, payloadForceN);
    m_x += hS / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

bool Pendulum::exchange(double command, Measurement& out) noexcept
{
    if (!std::isfinite(command))
        trip("the force command is not a finite number");
    const double demanded = faulted() ? safeCommand() : command;
    const double force = std::clamp(demanded, -m_p.forceLimitN, m_p.forceLimitN);
    out.saturated = force != demanded;

    const double dt = 1.0 / m_p.sampleRateHz;
    if (m_p.coinForceN > 0.0) {
        // First-order Gauss-Markov force, stationary standard deviation coinForceN.
        const double a = std::exp(-dt / m_p.coinCorrelationS);
        m_coinForce = a * m_coinForce + m_p.coinForceN * std::sqrt(1.0 - a * a) * m_noise.next();
    }
    const double h = dt / m_p.substeps;
    for (int k = 0; k < m_p.substeps; ++k)
        integrate(force, m_coinForce, h);
    if (!m_x.allFinite()) {
        m_x.setZero();
        m_fault.replace("the pendulum simulation diverged (non-finite state)");
    }
    const State dx = derivative(m_x, force, m_coinForce);
    const double l1 = m_p.link1LengthM, l2 = m_p.link2LengthM;
    out.values[0] = m_x(0);
    out.values[1] = m_x(1);
    out.values[2] = m_x(2);
    out.values[3] = m_x(0) - l1 * m_x(1) - l2 * m_x(2);              // p (the model file's choice)
    const double ap = dx(3) - l1 * dx(4) - l2 * dx(5);                // ap = p''
    out.values[4] = ap / m_p.gravity + m_p.accelerometerNoiseG * m_noise.next();
    out.values[5] = force;
    return !faulted();
}

void Pendulum::trip(const char* reason) noexcept
{
    m_fault.trip(reason);
}

PendulumLinearModel Pendulum::linearModel() const
{
    const PendulumParameters& p = m_p;
    const double m1 = p.link1MassKg, m2 = p.link2MassKg, mp = m_payloadMass;
    const double l1 = p.link1LengthM, l2 = p.link2LengthM, g = p.gravity;
    PendulumLinearModel model;
    model.mass = massMatrix(p, mp);
    model.damping = Eigen::Vector3d(p.sliderFrictionKgS, p.link1FrictionKgS, p.link2FrictionKgS).asDiagonal();
    const double k2 = (m2 * l2 / 2.0 + mp * l2) * g;
    const double k1 = (m1 * l1 / 2.0 + m2 * l1 + mp * l1) * g;
    model.stiffness << 0.0, 0.0, 0.0,
                       0.0, k1 + k2, k2,
                       0.0, k2, k2;
    model.input = Eigen::Vector3d(1.0, 0.0, 0.0);
    return model;
}

} // namespace posicast::rig
