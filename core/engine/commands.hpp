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
#include "core/ident/excitation.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace posicast::engine {

inline constexpr std::size_t kMaxShaperModes = 4;
inline constexpr std::size_t kMaxOuterLoopOrder = 8;
inline constexpr std::size_t kMaxOuterLoopSections = (kMaxOuterLoopOrder + 1) / 2;
inline constexpr std::size_t kMaxLiveProgramLevels = 16;      // Steps levels a program changed mid-run holds
inline constexpr std::size_t kMaxLiveProgramSetPoints = 128;  // set points a program changed mid-run holds

struct ReferenceProgram;

// What a rig allows an excitation program: a band below half its sample rate [Hz] and a peak deviation
// within its limit [m or rad] (RigConfig::peakExcitation). 0: not known, and an excitation is refused.
struct ExcitationBounds {
    double sampleRateHz = 0.0;
    double peakDeviation = 0.0;
};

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

// A reference program in fixed arrays, for a program changed while the worker runs (Command::SetProgram).
// Its times count from the tick the command is applied; before startS it holds the r then commanded. An
// excitation swings about that r too (its offset is the r commanded when it is applied) and rests there.
struct LiveProgram {
    enum class Kind : std::uint8_t { Knob, Steps, SquareWave, SetPoints, Sweep, Multisine, Pulses };   // as ReferenceProgram::Kind
    Kind kind = Kind::Knob;
    double startS = 0.0;                  // [s] after the change
    double intervalS = 4.0;               // Steps [s]
    std::array<double, kMaxLiveProgramLevels> levels{};
    std::uint32_t levelCount = 0;
    bool repeat = false;
    double amplitude = 0.0;               // SquareWave
    double periodS = 0.0;                 // SquareWave [s]
    double offset = 0.0;                  // SquareWave
    std::array<std::pair<double, double>, kMaxLiveProgramSetPoints> setPoints{};   // (time after the change [s], value)
    std::uint32_t setPointCount = 0;
    ident::ExcitationWaveform excitation{};   // Sweep, Multisine, Pulses: designed for the rig's rate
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
        SetProgram,        // a new reference program (built by setProgram), from this tick and the r now commanded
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
    LiveProgram program{};           // SetProgram

    static Command of(Kind kind, double value = 0.0);
    // Designs the impulse sequence of spec at design time; throws std::invalid_argument for a bad spec.
    static Command setShaper(const ShaperSpec& spec);
    // Discretises F and G (Tustin, control::tustin) at sampleRateHz; throws std::invalid_argument if improper or too long.
    // Copies program into fixed arrays; its `initial` is ignored (the program starts from the r commanded
    // when it is applied); an excitation is designed for rig (its rate and limit). Throws
    // std::invalid_argument naming the bad value (a non-positive interval or period, non-finite values,
    // times not ascending, more levels or set points than the arrays hold, an excitation the rig refuses).
    static Command setProgram(const ReferenceProgram& program, const ExcitationBounds& rig = {});
    static Command setOuterLoop(const control::TransferFunction& prefilter, const control::TransferFunction& controller,
                                double sampleRateHz);
};

} // namespace posicast::engine
