#pragma once
// "What if": a recorded session's reference re-run through the simulated rig with another shaper, in
// process and as fast as the machine goes, so the two responses can be compared side by side. Also how a
// run is described in a session (rig and experiment JSON), since re-running reads that description back.

#include "core/engine/experiment.hpp"
#include "core/engine/frame.hpp"
#include "core/storage/session_reader.hpp"

#include <QString>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace posicast::storage {

// A session that cannot be re-run (no rig file recorded, serial rig without a model, ...); the message
// names the session and what is missing.
class WhatIfError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// How long a run lasts: its experiment's durationS, or until the operator stops it (a live run, whose
// durationS is only a bound and is not recorded).
enum class RunLength { Experiment, UntilStopped };

// The session description of a run. rig: {"source","kind","drive"} and, for a rig with an outer loop,
// "outerLoop" {"prefilter","controller"} as {"num","den"} in descending powers of s. experiment: {"source",
// "seed","shaper","shaperOn","modes","adaptive","program"} with "durationS" (or "untilStopped": true),
// "shapedModes" [{"naturalFrequency","damping"}, ...] (the modes the shaper was designed for; with a shaper),
// "eiTolerance" (EI) and "adaptiveStartS" (adaptive). "program" is the reference program: "kind" (engine::referenceKindName:
// knob, steps, square, setpoints, sweep, multisine, pulses), "initial", and its own parameters
// (ReferenceProgram's names; an excitation's as ident::ExcitationSettings names them).
// serialDrive: the frames came from a serial rig, the rig file is only the model it was designed from.
SessionInfo describeRun(const QString& rigName, const engine::RigConfig& rig,
                        const engine::ExperimentConfig& experiment, bool serialDrive,
                        RunLength length = RunLength::Experiment);

// The recorded reference as set points (ReferenceProgram::Kind::SetPoints): one at every tick where r
// changes, at time tick / rateHz, holding the recorded value exactly; `initial` is the first sample.
// Steps, square waves and knob moves give one set point per move; a continuously moving knob gives one
// per tick it moved.
engine::ReferenceProgram setPointsFromRecording(const Series& reference, double rateHz);

struct WhatIfShaper {
    control::ShaperMethod method = control::ShaperMethod::Off;   // Off: the raw reference drives the loop
    std::optional<bool> adaptive;                // unset: as recorded (always off without a shaper)
    std::optional<engine::ModeSource> modes;     // Model or Paper; unset: as recorded
};

struct WhatIfOptions {
    WhatIfShaper shaper;
    std::optional<engine::RigConfig> modelRig;   // simulate this rig instead of the recorded rig file;
                                                 // required for a session recorded from a serial rig
    std::string recordTo;                        // library to record the re-run in; empty: not recorded
};

struct WhatIfResult {
    engine::ExperimentConfig experiment;         // the re-run's: the recorded one with the set points and shaper
    engine::FrameLayout layout;
    std::vector<engine::Frame> frames;           // every tick, from tick 0
    std::int64_t sessionId = 0;                  // the recorded re-run (tag "what-if"), 0 if not recorded
};

// The experiment of the session as recorded (its file with the recorded duration, seed and shaper).
// Throws WhatIfError naming what the session does not record, ConfigError for a file that no longer loads.
engine::ExperimentConfig recordedExperiment(const SessionSummary& session);

// Re-runs the session's recorded r with options.shaper on the same simulated rig and seed, for as many
// ticks as were recorded. Everything else is the recorded experiment. Throws WhatIfError, ConfigError,
// DatabaseError (recording), std::invalid_argument (a shaper that cannot be designed).
WhatIfResult whatIf(const SessionReader& session, const WhatIfOptions& options);

// A channel of the frames, by name (empty if the layout has no such channel).
std::vector<double> channelValues(const WhatIfResult& run, const char* name);

} // namespace posicast::storage
