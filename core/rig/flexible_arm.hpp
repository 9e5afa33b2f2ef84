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
    using State = Eigen::Matrix<double, 8, 1>;   // room for 3 beam modes: (theta, q1..q3, rates)
    State derivative(const State& x, double setPoint, double& torque) const noexcept;

    FlexibleArmParameters m_p;
    RigInfo m_info;
    Encoder m_encoder;
    GaussianNoise m_noise;
    int m_n = 0;                                  // degrees of freedom = 1 + beamModes
    Eigen::Matrix4d m_massInverse = Eigen::Matrix4d::Identity();
    Eigen::Matrix4d m_stiffness = Eigen::Matrix4d::Zero();   // beam only (the PD adds to theta)
    Eigen::Matrix4d m_damping = Eigen::Matrix4d::Zero();
    std::array<double, 3> m_modeAtSensor{};      // phi_i(L_a)
    std::array<double, 3> m_modeAtTip{};         // phi_i(L_b)
    State m_x = State::Zero();
    double m_holdAngle = 0.0;                     // the safe set-point, latched at the fault
    bool m_holdLatched = false;                   // m_holdAngle belongs to the present fault
    FaultLatch m_fault;
};

} // namespace posicast::rig
