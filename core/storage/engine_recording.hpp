#pragma once
// A recorder attached to a running engine's recorder queue, with the rig and experiment described in the
// session and their starting state as events at tick 0. Used by `posicast-cli run --record` and by the
// workbench's Record action.

#include "core/engine/engine.hpp"
#include "core/engine/experiment.hpp"
#include "core/storage/recorder.hpp"
#include "core/storage/what_if.hpp"

#include <QString>

#include <memory>
#include <string>
#include <vector>

namespace posicast::storage {

// Opens the library at databasePath (empty: the default one) and starts recording worker's frames. The
// worker must have been made with a recorder queue (std::logic_error otherwise). Throws DatabaseError
// naming the file when it cannot open or write it. onError is called from the recorder's thread.
// serialDrive: the frames come from a serial rig and rig is only the model it was designed from.
std::unique_ptr<Recorder> startEngineRecording(const std::string& databasePath, const QString& rigName,
                                               const engine::RigConfig& rig, const engine::ExperimentConfig& experiment,
                                               bool serialDrive, engine::Engine& worker,
                                               const std::vector<std::string>& tags, Recorder::ErrorCallback onError,
                                               RunLength length = RunLength::Experiment);

// The worker's timing at the end of a run (docs/engine.md "Timing statistics") as the payload of a
// "timing" event: ticks, policy, lateness / compute / exchangeWait percentiles [s], missed deadlines,
// skipped ticks, frames dropped.
std::string timingEventPayload(const engine::EngineStatistics& stats);
// Adds that event at the last tick; call after the worker stopped and before recorder.stop().
void recordTiming(Recorder& recorder, const engine::EngineStatistics& stats);

} // namespace posicast::storage
