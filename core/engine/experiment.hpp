#pragma once
// Rig and experiment files: JSON, read strictly by core/io's JsonReader. Built-in files live in
// resources/rigs and resources/experiments, embedded as Qt resources (":/rigs/arm.json", "builtin:arm" on
// the command line). Unknown keys, wrong types and values outside a parameter's range are rejected with
// ConfigError "FILE: KEY: why". Every range is stated once, beside its parameter, and checked by the
// struct's validate() (the rig's parameters in core/rig, the experiment's here).

#include "core/control/parameter_range.hpp"
#include "core/engine/commands.hpp"
#include "core/ident/excitation.hpp"
#include "core/io/json_reader.hpp"
#include "core/qft/plant_family.hpp"
#include "core/rig/flexible_arm.hpp"
#include "core/rig/pendulum.hpp"
#include "core/rig/realtime.hpp"

#include <QString>
#include <QStringList>

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace posicast::engine {

using ConfigError = io::FileError;   // message: "FILE: KEY: why"
using control::Range;

// Time in a program or a run [s]: up to a day.
inline constexpr Range kProgramTimeS{0.0, 86400.0, "s"};
// A reference value in the rig's position unit [m or rad].
inline constexpr Range kReferenceValue{-1e3, 1e3, "m or rad"};
// Steps and set points in one program.
inline constexpr std::size_t kMaxProgramPoints = 10000;
// Every seed (a rig's noise, a study's draw, the QFT designer's global stage), in files and on the command line.
inline constexpr Range kSeed{0.0, 1e9, ""};

enum class RigKind { Arm, Pendulum };

struct RigConfig {
    QString source;                       // file name (or "builtin:NAME") it came from
    RigKind kind = RigKind::Arm;
    rig::FlexibleArmParameters arm;
    rig::PendulumParameters pendulum;
    // Outer loop (rigs that do not close their own loop): u = G (F r_shaped - y). Seed 001's by default.
    control::TransferFunction prefilter = control::TransferFunction::fromDescending({6.0688}, {1.0, 6.069});
    control::TransferFunction controller =
        control::TransferFunction::fromDescending({1955.8085, 1955.8085 * 1.616}, {1.0, 17.46 + 29.17, 17.46 * 29.17});
    // Each coefficient of F and G (descending powers of s, as the file writes them).
    static constexpr Range kOuterLoopCoefficient{-1e12, 1e12, ""};
    // F(0): the level the output settles at per unit of reference (the pendulum's plant integrates, so the
    // closed loop's own DC gain is 1). Seed 001's F: 0.99995.
    static constexpr Range kPrefilterDcGain{0.5, 2.0, ""};
    // "uncertain": parameters of "parameters" that vary over the family (name = their key, min, max,
    // nominal = the value the rig runs with), described as a QFT plant family's parameters (uncertainty.hpp).
    std::vector<qft::UncertainParameter> uncertain;
    // "excitationLimit": the largest peak deviation an excitation program (sweep, multisine, pulses) may
    // swing the reference by [m or rad]; 0 = the kind's default, kArmExcitationLimitRad or
    // kPendulumExcitationLimitM.
    double excitationLimit = 0.0;
    static constexpr Range kExcitationLimit{0.0, 1e3, "m or rad"};
    // The arm: 0.5 rad, the steps seed 000's operator made (the PD loop's torque stays well inside its
    // limit); the pendulum: 0.3 m, seed 001's square wave (the slider's travel on the rig of Fig. 9).
    static constexpr double kArmExcitationLimitRad = 0.5;
    static constexpr double kPendulumExcitationLimitM = 0.3;

    double sampleRateHz() const;          // of the simulation it describes [Hz]
    double peakExcitation() const;        // excitationLimit, or the kind's default

    // The rig's parameters (keys "parameters.NAME"); the pendulum's F and G: bounded coefficients
    // ("prefilter.numerator[0]"), F stable with F(0) in kPrefilterDcGain, G's poles stable but for the
    // integrators its denominator declares (trailing zero coefficients, s = 0 exactly); then what is derived
    // from them: the closed loop must be stable, and a failure names the inputs that make it unstable.
    control::Status validate() const;
};

// The experiment a rig of this kind runs when none is named (its demonstration): "builtin:arm-adaptive-zv",
// "builtin:pendulum-square-zvd".
QString defaultExperiment(RigKind kind);

struct ReferenceProgram {
    enum class Kind {
        Knob,        // constant `initial` until the operator moves it (Command::SetReference)
        Steps,       // levels[k] from startS + k intervalS on, held after the last (or repeated: `repeat`)
        SquareWave,  // offset + amplitude for the first half of each period from startS, offset for the second
        SetPoints,   // (time [s], value) pairs, ascending times; value held from its time on
        Sweep,       // excitation programs (core/ident/excitation.hpp) from startS, then `excitation.offset` held:
        Multisine,   //   a logarithmic sine sweep over [fromHz, toHz], a multisine over the band,
        Pulses,      //   a train of pulses of alternating sign
    };
    Kind kind = Kind::Knob;
    double initial = 0.0;                 // before the program starts
    double startS = 0.0;
    double intervalS = 4.0;               // Steps
    std::vector<double> levels;           // Steps
    bool repeat = false;                  // Steps: after the last level start again from levels[0]
    double amplitude = 0.0;               // SquareWave
    double periodS = 0.0;                 // SquareWave
    double offset = 0.0;                  // SquareWave
    std::vector<std::pair<double, double>> setPoints;   // SetPoints
    // Sweep, Multisine, Pulses: band, amplitude (the peak deviation), offset (the resting level), the
    // excitation's durationS and the pulses' width and period; its kind is the program's (excitationKind).
    ident::ExcitationSettings excitation;
    static constexpr Range kIntervalS{1e-3, 86400.0, "s"};
    static constexpr Range kPeriodS{1e-3, 86400.0, "s"};
    // initial, levels, amplitude, offset and set-point values: kReferenceValue; times: kProgramTimeS;
    // at most kMaxProgramPoints levels or set points; an excitation's keys: ident::ExcitationSettings's
    // ranges. Keys as the experiment file spells them.
    control::Status validate() const;
    // What needs the rig: an excitation's band below half its sample rate, its amplitude within the rig's
    // peakExcitation(). Ok for the other kinds.
    control::Status validateOn(const ExcitationBounds& rig) const;
    bool isExcitation() const noexcept { return isExcitation(kind); }
    static bool isExcitation(Kind kind) noexcept;   // Sweep, Multisine, Pulses
    // `excitation` with its kind set from the program's.
    ident::ExcitationSettings excitationSettings() const;
};

// The excitation's kind of an excitation program (Sweep, Multisine or Pulses), and back.
ident::ExcitationKind excitationKind(ReferenceProgram::Kind kind);
ReferenceProgram::Kind referenceKind(ident::ExcitationKind kind);
// The program that runs an excitation from t = 0, resting at its offset before and after it.
ReferenceProgram excitationProgram(const ident::ExcitationSettings& excitation);

// Why step metrics (control::StepMeter) do not apply to a reference of this kind, for
// control::MetricOptions::stepsNotMeasured: an excitation (sweep, multisine, pulses) moves the reference every
// tick, so it has no steps; its kind's name (referenceKindName). Empty for the stepwise kinds. The one
// decision: `posicast-cli run` asks it of its experiment, storage::sessionMetrics of a recorded session.
std::string stepsNotMeasured(ReferenceProgram::Kind kind);

// One spelling per kind, in files and in recorded events: "knob", "steps", "square", "setpoints", "sweep",
// "multisine", "pulses".
const char* referenceKindName(ReferenceProgram::Kind kind);
// Also reads the spellings older sessions recorded ("square_wave", "set_points").
std::optional<ReferenceProgram::Kind> parseReferenceKind(const QString& name);

enum class ModeSource { Model, Paper, Custom };
// One spelling per source, in files and session descriptions: "model", "paper", "custom".
const char* modeSourceName(ModeSource source);
std::optional<ModeSource> parseModeSource(const QString& name);

struct ShaperSettings {
    bool enabled = false;                 // shaped (true) or raw (false) reference drives the loop at start
    control::ShaperMethod method = control::ShaperMethod::Off; // shaper.method: a name of control's registry
    ModeSource modes = ModeSource::Model; // which closed-loop modes design the shaper
    std::vector<control::Mode> customModes;        // ModeSource::Custom
    std::uint32_t modeCount = 0;          // Model/Paper: use the first (lowest) N modes; 0 = all (at most kMaxShaperModes)
    double eiTolerance = control::kTolerableVibration.defaultValue; // shaper.eiTolerance: V of the EI family
    double insensitivity = control::kInsensitivity.defaultValue;    // SI: relative band width I
    // eiTolerance, insensitivity: the registry's kTolerableVibration and kInsensitivity (one range for
    // files, the command line and the designers); customModes: control::Mode's ranges.

    control::Status validate() const;
};

// Seed 000 §4: RLS on A x1 + B x2 = x3 - ym, mapped to (omega_n, zeta) by Eq. 17 with the guards.
// The shaper's method says what is retuned: ZV the delayed input (Eq. 18), PoleZero A and B directly,
// ZVD/ZVDD/EI a redesign for the estimated mode.
struct AdaptiveSettings {
    bool enabled = false;
    double startS = 0.0;                  // adaptation postponed until then (seed 000 Fig. 7: 2 s)
    double modelFrequencyRadS = 12.0;     // M(s) omega_m (seed 000: 144/(s+12)^2)
    double modelDamping = 1.0;            // zeta_m
    double initialA = 1.0;                // seed 000: A = 1, B = 0 (no compensation at start)
    double initialB = 0.0;
    double memoryS = 2.0;                 // RLS forgetting time, lambda = exp(-h / memory) [s]
    double initialCovariance = 10.0;
    double maximumTrace = 0.0;            // covariance trace bound; <= 0: the initial covariance's trace
    double excitationThreshold = 0.0;     // RLS updates only when max(|x1|, |x2|/wm) reaches it [position unit]
    double minimumA = 0.01;               // A_min
    double maximumDamping = 0.9;          // zeta_max (with A = 1, B = 0 it gives seed 000's T = 0.6 s)

    // startS: kProgramTimeS.
    static constexpr Range kModelFrequencyRadS{0.1, 1e4, "rad/s"};
    static constexpr Range kModelDamping{0.1, 10.0, ""};
    static constexpr Range kInitialA{-1e3, 1e3, ""};
    static constexpr Range kInitialB{-1e3, 1e3, "s"};
    static constexpr Range kMemoryS{0.01, 3600.0, "s"};           // 0.01 s: a hundredth of a second of data
    static constexpr Range kInitialCovariance{1e-6, 1e6, ""};
    static constexpr Range kMaximumTrace{0.0, 1e9, ""};            // 0: the initial covariance's trace
    static constexpr Range kExcitationThreshold{0.0, 1e3, "m or rad"};
    static constexpr Range kMinimumA{1e-4, 1.0, ""};
    static constexpr Range kMaximumDamping{0.0, 1.0, "", true, true};

    control::Status validate() const;
};

struct ExperimentConfig {
    QString source;
    QString rig;                          // rig file or builtin name the experiment was written for (empty: the key is absent, any rig)
    double durationS = 10.0;
    static constexpr Range kDurationS{1e-3, 86400.0, "s"};
    std::uint64_t seed = 1;               // kSeed
    ReferenceProgram reference;
    ShaperSettings shaper;
    AdaptiveSettings adaptive;
    rig::RealTimeSettings realTime;       // the worker's scheduling when paced in real time ("realtime")

    // Every part (keys "reference.levels[2]", "shaper.eiTolerance", "adaptive.memoryS"), then adaptation
    // needing a shaper to tune.
    control::Status validate() const;
};

// What a rig allows an excitation: sampleRateHz its drive's rate (a serial rig's own), the limit its config's.
ExcitationBounds excitationBounds(const RigConfig& rig, double sampleRateHz);

// Parse from JSON bytes; name is what error messages call the file.
RigConfig parseRigConfig(const QByteArray& json, const QString& name);
ExperimentConfig parseExperimentConfig(const QByteArray& json, const QString& name);

// From a path, or "builtin:NAME" / a bare built-in name ("arm", "pendulum") for the embedded files.
RigConfig loadRigConfig(const QString& pathOrBuiltin);
ExperimentConfig loadExperimentConfig(const QString& pathOrBuiltin);

QStringList builtinRigs();          // names usable as "builtin:NAME"
QStringList builtinExperiments();

std::unique_ptr<rig::Rig> makeRig(const RigConfig& config, std::uint64_t seed);

} // namespace posicast::engine
