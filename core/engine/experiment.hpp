#pragma once
// Rig and experiment files: JSON, read with QJsonDocument. Built-in files live in resources/rigs and
// resources/experiments, embedded as Qt resources (":/rigs/arm.json", "builtin:arm" on the command line).
// Unknown keys and bad values are rejected with ConfigError naming the file, the key and why.

#include "core/engine/commands.hpp"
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
#include <utility>
#include <vector>

namespace posicast::engine {

class ConfigError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;   // message: "FILE: KEY: why"
};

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
    // "uncertain": parameters of "parameters" that vary over the family (name = their key, min, max,
    // nominal = the value the rig runs with), described as a QFT plant family's parameters (uncertainty.hpp).
    std::vector<qft::UncertainParameter> uncertain;
};

struct ReferenceProgram {
    enum class Kind {
        Knob,        // constant `initial` until the operator moves it (Command::SetReference)
        Steps,       // levels[k] from startS + k intervalS on, held after the last (or repeated: `repeat`)
        SquareWave,  // offset + amplitude for the first half of each period from startS, offset for the second
        SetPoints,   // (time [s], value) pairs, ascending times; value held from its time on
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
};

enum class ModeSource { Model, Paper, Custom };

struct ShaperSettings {
    bool enabled = false;                 // shaped (true) or raw (false) reference drives the loop at start
    control::ShaperMethod method = control::ShaperMethod::Off; // shaper.method: a name of control's registry
    ModeSource modes = ModeSource::Model; // which closed-loop modes design the shaper
    std::vector<control::Mode> customModes;        // ModeSource::Custom
    std::uint32_t modeCount = 0;          // Model/Paper: use the first (lowest) N modes; 0 = all
    double eiTolerance = control::kTolerableVibration.defaultValue; // shaper.eiTolerance: V of the EI family
    double insensitivity = control::kInsensitivity.defaultValue;    // SI: relative band width I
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
};

struct ExperimentConfig {
    QString source;
    QString rig;                          // rig file or builtin name the experiment was written for ("" = any)
    double durationS = 10.0;
    std::uint64_t seed = 1;
    ReferenceProgram reference;
    ShaperSettings shaper;
    AdaptiveSettings adaptive;
    rig::RealTimeSettings realTime;       // the worker's scheduling when paced in real time ("realtime")
};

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
