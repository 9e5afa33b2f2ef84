#pragma once
// The two-staged pendulum of seed 001, simulated: a slider pushed by a force carrying two links and an
// uncertain payload, Eq. 6 exactly as restated in reference/pendulum-model.md (nonlinear; the 3x3 mass
// matrix is assembled and solved at each evaluation), Table 1 parameters, RK4 at the sample rate.
//
// Command: the push force F [N] (the engine closes the loop with the seed's G and F on the slider x).
// Channels: x [m], theta1 [rad], theta2 [rad], p = x - l1 theta1 - l2 theta2 (payload) [m],
//           acc = p'' / g (payload accelerometer) [g], force (applied, after the limit) [N].

#include "core/control/parameter_range.hpp"
#include "core/rig/fault_latch.hpp"
#include "core/rig/noise.hpp"
#include "core/rig/rig.hpp"

#include <Eigen/Dense>

namespace posicast::rig {

// Each parameter with its physical range (Range, checked by validate() and nowhere else): what a lab
// pendulum can mean, so that a file cannot ask for unbounded work (sample rate x substeps RK4 steps/s).
struct PendulumParameters {
    using Range = control::Range;
    double sampleRateHz = 1000.0;
    static constexpr Range kSampleRateHz{10.0, 10e3, "Hz"};
    int substeps = 1;                       // RK4 steps per sample
    static constexpr Range kSubsteps{1, 100, "steps"};
    // Table 1 of seed 001
    static constexpr Range kMassKg{1e-3, 100.0, "kg"};          // every mass below
    double sliderMassKg = 0.1;              // m
    double link1MassKg = 0.1;               // m1
    double link2MassKg = 0.2;               // m2
    double payloadMassKg = 0.2;             // mp, nominal
    static constexpr Range kInertiaKgM2{0.0, 10.0, "kg·m²"};    // every inertia below
    double link1InertiaKgM2 = 7.5e-4;       // J1 about its centre
    double link2InertiaKgM2 = 0.0082;       // J2
    double payloadInertiaKgM2 = 0.001;      // Jp
    static constexpr Range kLengthM{0.01, 10.0, "m"};           // both links
    double link1LengthM = 0.3;              // l1
    double link2LengthM = 0.7;              // l2
    static constexpr Range kFrictionKgS{0.0, 1e3, "kg/s"};      // every friction below
    double sliderFrictionKgS = 1.0;         // c (a velocity term: F - c x')
    double link1FrictionKgS = 0.01;         // c1 (kg m^2/s in consistent units; Table 1 prints kg/s)
    double link2FrictionKgS = 0.01;         // c2
    double gravity = 9.81;                  // [m/s^2]
    static constexpr Range kGravity{0.1, 30.0, "m/s²"};
    // Actuator and uncertainty
    double forceLimitN = 20.0;              // |F| <= limit
    static constexpr Range kForceLimitN{1e-3, 1e4, "N"};
    double payloadMassMinKg = 0.2;          // reset(seed) draws mp uniformly in [min, max] when min < max (kMassKg)
    double payloadMassMaxKg = 0.2;          // at least payloadMassMinKg
    double coinForceN = 0.0;                // moving coins: random horizontal force on the payload, std [N]
    static constexpr Range kCoinForceN{0.0, 100.0, "N"};
    double coinCorrelationS = 0.2;          // its correlation time (first-order Gauss-Markov) [s]
    static constexpr Range kCoinCorrelationS{1e-3, 100.0, "s"};
    double accelerometerNoiseG = 0.0;       // white noise on acc, std [g]
    static constexpr Range kAccelerometerNoiseG{0.0, 10.0, "g"};

    // The first parameter outside its range, keyed as the rig file spells it ("sliderMassKg").
    control::Status validate() const;
};

// Linearised about rest (sin q = q): M q'' + C q' + K q = b F, q = (x, theta1, theta2).
struct PendulumLinearModel {
    Eigen::Matrix3d mass;
    Eigen::Matrix3d damping;
    Eigen::Matrix3d stiffness;
    Eigen::Vector3d input;
};

class Pendulum final : public Rig {
public:
    using State = Eigen::Matrix<double, 6, 1>;   // (x, theta1, theta2, x', theta1', theta2')

    explicit Pendulum(const PendulumParameters& parameters, std::uint64_t seed = 1);

    const RigInfo& info() const noexcept override { return m_info; }
    void reset(std::uint64_t seed) override;
    bool exchange(double command, Measurement& out) noexcept override;
    bool faulted() const noexcept override { return m_fault.latched(); }
    std::string faultMessage() const override { return m_fault.message(); }
    double safeCommand() const noexcept override { return 0.0; }
    void trip(const char* reason) noexcept override;

    const PendulumParameters& parameters() const { return m_p; }
    double payloadMassKg() const { return m_payloadMass; }   // this run's draw
    const State& state() const { return m_x; }
    void setState(const State& x) { m_x = x; }

    // Eq. 6 solved for the accelerations: x' = f(x, F, payload force). Exposed for tests.
    State derivative(const State& x, double forceN, double payloadForceN) const noexcept;
    // One RK4 step of h seconds with the force held (zero-order hold).
    void integrate(double forceN, double payloadForceN, double hS) noexcept;

    PendulumLinearModel linearModel() const;

private:
    PendulumParameters m_p;
    RigInfo m_info;
    GaussianNoise m_noise;
    double m_payloadMass = 0.2;
    double m_coinForce = 0.0;
    State m_x = State::Zero();
    FaultLatch m_fault;
};

} // namespace posicast::rig
