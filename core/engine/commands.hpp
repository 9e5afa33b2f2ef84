#pragma once
// Commands into the real-time worker. A Command is fixed-size and trivially copyable, so it crosses the
// lock-free command queue without allocation; everything that needs design work (an impulse sequence, a
// discretised controller) is computed by the builder on the sending thread, and the worker only copies.
// The worker applies commands at a tick boundary, before the tick's reference is read.

#include "core/control/iir.hpp"
#include "core/control/impulse_sequence.hpp"
#include "core/control/lti.hpp"
#include "core/control/mode.hpp"
#include "core/control/shaper_registry.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace posicast::engine {

inline constexpr std::size_t kMaxShaperModes = 4;
inline constexpr std::size_t kMaxOuterLoopOrder = 8;
inline constexpr std::size_t kMaxOuterLoopSections = (kMaxOuterLoopOrder + 1) / 2;

// F(z) or G(z) of the outer loop as second-order sections, in fixed arrays.
using OuterLoopSections = control::FixedSos<kMaxOuterLoopSections>;

// What shaper to run (a method of control's shaper registry). Impulse methods with modeCount > 1
// convolve one sequence per mode (multi-mode); adaptation re-tunes modes[0] and keeps the others.
struct ShaperSpec {
    control::ShaperMethod method = control::ShaperMethod::Off;
    std::uint32_t modeCount = 0;
    std::array<control::Mode, kMaxShaperModes> modes{};
    double eiTolerance = control::kTolerableVibration.defaultValue; // EI family: tolerable vibration V
    double insensitivity = control::kInsensitivity.defaultValue;    // SI: relative band width I
    double modelFrequencyRadS = 12.0;      // PoleZero: reference model M(s) omega_m [rad/s] (seed 000: 12)
    double modelDamping = 1.0;             // PoleZero: zeta_m (seed 000: M = 144/(s+12)^2)
};

struct Command {
    enum class Kind : std::uint8_t {
        ShaperOn,          // the shaped reference drives the loop
        ShaperOff,         // the raw reference drives the loop (the shaper keeps running, for a bumpless return)
        SetShaper,         // shaper + impulses (built by setShaper)
        AdaptiveOn,        // RLS runs and retunes the shaper every tick
        AdaptiveOff,       // RLS stops and the shaper returns to its last SetShaper design
        Freeze,            // RLS stops and the shaper keeps what it has learnt
        Unfreeze,
        ResetEstimates,    // estimates back to the experiment's initial A, B (covariance too)
        SetReference,      // operator knob: r = value from now on (the reference program stops)
        ResumeProgram,     // the reference program takes over again from the current time
        SetOuterLoop,      // new F and G (built by setOuterLoop); rigs that close their own loop ignore it
        EmergencyStop,     // latch: the rig is tripped and gets its safe command until Pipeline::reset()
    };

    Kind kind = Kind::ShaperOn;
    double value = 0.0;          // SetReference: r in the rig's position unit
    ShaperSpec shaper{};         // SetShaper
    control::ImpulseSequence impulses{};   // SetShaper (impulse methods; on continuous time, unit sum)
    double poleZeroA = 1.0;      // SetShaper, PoleZero: A, B of seed 000 Eq. 13 for the first mode
    double poleZeroB = 0.0;      // [s]
    OuterLoopSections prefilter{};   // SetOuterLoop: F(z)
    OuterLoopSections controller{};  // SetOuterLoop: G(z)

    static Command of(Kind kind, double value = 0.0);
    // Designs the impulse sequence of spec at design time; throws std::invalid_argument for a bad spec.
    static Command setShaper(const ShaperSpec& spec);
    // Discretises F and G (Tustin, control::tustin) at sampleRateHz; throws std::invalid_argument if improper or too long.
    static Command setOuterLoop(const control::TransferFunction& prefilter, const control::TransferFunction& controller,
                                double sampleRateHz);
};

} // namespace posicast::engine
