#pragma once
// The flexible arm of seed 000 §5, simulated: a brush DC motor under a PD inner loop (direct torque control
// through a current amplifier) carrying a thin clamped beam modelled by two assumed (clamped-free) modes.
// 500 Hz, shaft encoder 2000 counts/rev, accelerometer at L = 0.38 m with noise, torque limit.
// The derivation is in docs/rigs.md.
//
// Command: the shaft set-point [rad] of the PD loop (the rig closes its own inner loop).
// Channels: theta (encoder, quantised) [rad], acc (tip accelerometer) [g], torque [N*m],
//           tip (true tip deflection from the rotating frame) [m], theta_true [rad].

#include "core/control/parameter_range.hpp"
#include "core/rig/encoder.hpp"
#include "core/rig/fault_latch.hpp"
#include "core/rig/noise.hpp"
#include "core/rig/rig.hpp"

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace posicast::rig {

// Each parameter with its physical range (Range, checked by validate() and nowhere else): what a lab arm
// can mean, so that a file cannot ask for unbounded work (sample rate x substeps is the RK4 steps per second).
struct FlexibleArmParameters {
    using Range = control::Range;
    double sampleRateHz = 500.0;
    static constexpr Range kSampleRateHz{10.0, 10e3, "Hz"};
    int substeps = 4;                     // RK4 steps per sample (the PD loop is analog: continuous)
    static constexpr Range kSubsteps{1, 100, "steps"};
    // Motor and hub
    double hubInertiaKgM2 = 5e-4;         // motor rotor + hub J_h [kg m^2]
    static constexpr Range kHubInertiaKgM2{1e-7, 1.0, "kg·m²"};
    double hubFrictionNmS = 1e-4;         // viscous b_m [N m s/rad]
    static constexpr Range kHubFrictionNmS{0.0, 10.0, "N·m·s"};
    double torqueLimitNm = 1.5;           // amplifier/motor limit [N m]
    static constexpr Range kTorqueLimitNm{1e-3, 100.0, "N·m"};
    // PD inner loop, tuned for the motor without the beam: omega_c = 52 rad/s, zeta = 0.4 on J_h
    double kpNmPerRad = 1.352;            // [N m/rad]
    static constexpr Range kKpNmPerRad{1e-4, 1e4, "N·m/rad"};
    double kdNmSPerRad = 0.0208;          // [N m s/rad]
    static constexpr Range kKdNmSPerRad{0.0, 1e3, "N·m·s/rad"};
    // Beam: a steel plate, clamped at the hub
    double beamLengthM = 0.40;
    static constexpr Range kBeamLengthM{0.01, 10.0, "m"};
    double beamWidthM = 0.04;
    static constexpr Range kBeamWidthM{1e-3, 1.0, "m"};
    double beamThicknessM = 1.0e-3;
    static constexpr Range kBeamThicknessM{1e-5, 0.1, "m"};
    double youngsModulusPa = 200e9;
    static constexpr Range kYoungsModulusPa{1e6, 1e12, "Pa"};
    double densityKgM3 = 7850.0;
    static constexpr Range kDensityKgM3{10.0, 25e3, "kg/m³"};
    double beamModalDamping = 0.01;       // structural zeta of each clamped-free mode
    static constexpr Range kBeamModalDamping{0.0, 1.0, "", false, true};
    int beamModes = 2;                    // assumed modes
    static constexpr Range kBeamModes{1, 3, "modes"};
    // Sensors
    int encoderCountsPerRev = 2000;
    static constexpr Range kEncoderCountsPerRev{4, 1 << 24, "counts"};
    double accelerometerPositionM = 0.38; // L of seed 000 Eq. 19, on the beam: at most beamLengthM
    static constexpr Range kAccelerometerPositionM{0.0, 10.0, "m"};
    double accelerometerNoiseG = 0.02;    // white noise standard deviation per sample [g]
    static constexpr Range kAccelerometerNoiseG{0.0, 10.0, "g"};
    double gravity = 9.81;                // [m/s^2]
    static constexpr Range kGravity{0.1, 30.0, "m/s²"};

    // The first parameter outside its range, keyed as the rig file spells it ("hubFrictionNmS").
    control::Status validate() const;
};

// The linear model of the closed inner loop: x' = A x + B u, state (theta, q_1..q_n, theta', q_1'..q_n').
struct ArmLinearModel {
    Eigen::MatrixXd a;
    Eigen::VectorXd b;
};

// The arm's mechanics without the inner loop: the hub and the beam's assumed modes driven by the motor
// torque (docs/rigs.md). FlexibleArm runs it under its continuous PD; posicast-hil (TorqueDrivenArm) under
// the firmware's, with the torque the amplifier makes from the board's PWM.
class ArmMechanics {
public:
    using State = Eigen::Matrix<double, 8, 1>;   // room for 3 beam modes: (theta, q1..q3, rates)

    explicit ArmMechanics(const FlexibleArmParameters& parameters);

    int degreesOfFreedom() const noexcept { return m_n; }   // 1 + beamModes
    // x' for the torque at the hub [N m] (no limit applied here).
    State derivative(const State& x, double torqueNm) const noexcept;
    // Tip acceleration at the accelerometer in the inertial frame [m/s^2], from the state and its derivative.
    double sensorAcceleration(const State& dx) const noexcept;
    double tipDeflection(const State& x) const noexcept;    // [m], from the rotating frame
    // The mass-normalised matrices of x'' = M^-1 (tau e_0 - K q - D q'), for linear models.
    const Eigen::Matrix4d& massInverse() const noexcept { return m_massInverse; }
    const Eigen::Matrix4d& stiffness() const noexcept { return m_stiffness; }
    const Eigen::Matrix4d& damping() const noexcept { return m_damping; }

private:
    double m_accelerometerPositionM;
    int m_modes;
    int m_n;
    Eigen::Matrix4d m_massInverse = Eigen::Matrix4d::Identity();
    Eigen::Matrix4d m_stiffness = Eigen::Matrix4d::Zero();   // beam only (the PD adds to theta)
    Eigen::Matrix4d m_damping = Eigen::Matrix4d::Zero();
    std::array<double, 3> m_modeAtSensor{};      // phi_i(L_a)
    std::array<double, 3> m_modeAtTip{};         // phi_i(L_b)
};

// The arm with the torque as its input and no inner loop: a hardware-in-the-loop plant. advance() holds
// the torque (clamped to torqueLimitNm, as the amplifier does) over dt with RK4 in steps of at most
// 1 / (sampleRateHz substeps); the accelerometer reading carries accelerometerNoiseG per advance().
class TorqueDrivenArm {
public:
    explicit TorqueDrivenArm(const FlexibleArmParameters& parameters, std::uint64_t seed = 1);

    void advance(double torqueNm, double dtS) noexcept;
    double shaftAngle() const noexcept { return m_x(0); }           // [rad], true (no encoder)
    double shaftRate() const noexcept { return m_x(4); }            // [rad/s]
    double accelerationG() const noexcept { return m_accelerationG; }   // tip accelerometer [g], with noise
    double tipDeflection() const noexcept { return m_mechanics.tipDeflection(m_x); }
    double appliedTorque() const noexcept { return m_torque; }      // [N m], after the limit

private:
    FlexibleArmParameters m_p;
    ArmMechanics m_mechanics;
    GaussianNoise m_noise;
    ArmMechanics::State m_x = ArmMechanics::State::Zero();
    double m_accelerationG = 0.0;
    double m_torque = 0.0;
};

class FlexibleArm final : public Rig {
public:
    explicit FlexibleArm(const FlexibleArmParameters& parameters, std::uint64_t seed = 1);

    const RigInfo& info() const noexcept override { return m_info; }
    void reset(std::uint64_t seed) override;
    bool exchange(double command, Measurement& out) noexcept override;
    bool faulted() const noexcept override { return m_fault.latched(); }
    std::string faultMessage() const override { return m_fault.message(); }
    double safeCommand() const noexcept override;
    void trip(const char* reason) noexcept override;

    const FlexibleArmParameters& parameters() const { return m_p; }
    // The closed inner loop linearised (no torque limit): for modal analysis.
    ArmLinearModel linearModel() const;

private:
    using State = ArmMechanics::State;
    State derivative(const State& x, double setPoint, double& torque) const noexcept;

    FlexibleArmParameters m_p;
    RigInfo m_info;
    Encoder m_encoder;
    GaussianNoise m_noise;
    ArmMechanics m_mechanics;
    State m_x = State::Zero();
    double m_holdAngle = 0.0;                     // the safe set-point, latched at the fault
    bool m_holdLatched = false;                   // m_holdAngle belongs to the present fault
    FaultLatch m_fault;
};

} // namespace posicast::rig
