#pragma once
// Calibrations in the session library: a run recorded by Tools ▸ Calibrate or `posicast-cli calibrate
// --record` has the experiment source "calibrate", and keeps its excitation (kind, band, duration,
// amplitude) as an "excitation" event at tick 0, so that re-opening it identifies the excitation's own
// samples over its own band. Sessions recorded before that event existed are calibrations without it.

#include "core/ident/excitation.hpp"
#include "core/storage/session_store.hpp"

#include <optional>
#include <string>
#include <vector>

namespace posicast::storage {

// The experiment source of a calibration run.
inline constexpr const char* kCalibrationSource = "calibrate";

// The event that keeps a calibration's excitation: at tick 0, io::excitationJson as its payload.
Event excitationEvent(const ident::ExcitationSettings& excitation);

// Whether the session is a calibration (its experiment's source is kCalibrationSource).
bool isCalibration(const SessionSummary& session);

// The excitation a calibration kept, from its events (the first "excitation" event); nothing when it kept
// none (a session of an older build, or not a calibration). A payload that does not read strictly throws
// io::FileError "session ID: excitation: KEY: why".
std::optional<ident::ExcitationSettings> recordedExcitation(const SessionSummary& session, const std::vector<Event>& events);

// Two signals of a recorded session, for identification.
struct RecordedResponse {
    SessionSummary session;
    std::vector<double> input, output;   // from the first recorded tick; a calibration that kept its
                                         // excitation: its samples only (ident::excitationSamples)
    std::string inputUnit, outputUnit;
    std::optional<ident::ExcitationSettings> excitation;   // recordedExcitation
};

// Reads them (input and output name signals, e.g. r_shaped and acc). Throws DatabaseError (no such library
// or session, a damaged chunk), std::invalid_argument "session ID has no signal 'NAME'", io::FileError.
RecordedResponse readRecordedResponse(const std::string& libraryPath, std::int64_t sessionId, const std::string& input,
                                      const std::string& output);

// The calibrations of a library, newest first (none when the file does not exist yet); throws DatabaseError
// as SessionStore does for a file that is not a library.
std::vector<SessionSummary> calibrationSessions(const std::string& libraryPath);

} // namespace posicast::storage
