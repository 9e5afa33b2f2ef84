#pragma once
// The session library: what sessions a database holds, their descriptions, and the edits a person makes
// afterwards (rename, notes, tags, delete). Samples are written by the Recorder and read by SessionReader.

#include "core/storage/database.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace posicast::storage {

// Kinds of Event::kind (strings in the file, so new kinds need no migration).
namespace event_kind {
inline constexpr const char* kShaperToggled = "shaper_toggled";       // {"on": true}
inline constexpr const char* kMethodChanged = "method_changed";       // {"method": "ZVD"}
inline constexpr const char* kParameterChanged = "parameter_changed"; // {"name": "wn", "value": 12.5}
inline constexpr const char* kEstimatesFrozen = "estimates_frozen";   // {"frozen": true}
inline constexpr const char* kReferenceProgram = "reference_program"; // {"program": "steps", ...}
inline constexpr const char* kNote = "note";                          // {"text": "..."}
inline constexpr const char* kFault = "fault";                        // {"message": "..."}
inline constexpr const char* kTiming = "timing";                      // the worker's timing at the end (engine_recording.hpp)
inline constexpr const char* kExcitation = "excitation";              // a calibration's program (calibration_session.hpp)
} // namespace event_kind

struct Event {
    std::int64_t tick = 0;
    std::string kind;            // one of event_kind
    std::string payloadJson = "{}";
};

// What a person says about a session: its name, notes and tags (edited during or after the recording).
struct SessionDetails {
    std::string name;
    std::string notes;
    std::vector<std::string> tags;
};

// What is known about a session before its first frame.
struct SessionInfo {
    std::string name;
    std::string rig;                  // e.g. "flexible-arm"
    std::string rigParamsJson = "{}";
    std::string experimentJson = "{}";
    std::string appVersion;
    std::vector<std::string> tags;
    std::string notes;
};

struct SignalInfo {
    std::int64_t id = 0;
    int position = 0;       // index in the frame (the flags signal comes after the channels)
    std::string name;
    std::string unit;
    std::string label;
    double rateHz = 0.0;
};

// Name of the extra signal that carries Frame::flags (engine::FrameFlag bits, exact in a double).
inline constexpr const char* kFlagsSignal = "flags";

struct SessionSummary {
    std::int64_t id = 0;
    std::string name;
    std::string startedUtc;
    std::optional<std::string> endedUtc;   // empty: the end was never written
    std::optional<std::string> endReason;  // set when a recording stopped on an error
    std::string rig;
    std::string rigParamsJson;
    std::string experimentJson;
    std::string appVersion;
    double sampleRateHz = 0.0;
    std::string notes;
    std::vector<std::string> tags;
    std::optional<std::int64_t> firstTick;
    std::optional<std::int64_t> lastTick;
    std::int64_t frameCount = 0;

    bool interrupted() const { return !endedUtc.has_value(); }
    double durationS() const; // from the first to the last recorded tick, 0 without frames
};

class SessionStore {
public:
    // Opens the library; ReadWrite creates it if missing, ReadOnly (for listing) never writes and refuses a
    // missing file with NoSuchLibrary. Throws DatabaseError as Database does.
    explicit SessionStore(const std::string& path, Database::Mode mode = Database::Mode::ReadWrite);

    // All sessions, newest first; search (if not empty) matches name, rig, notes or a tag, ignoring case.
    std::vector<SessionSummary> list(const std::string& search = {}) const;
    // Throws DatabaseError if there is no session with that id.
    SessionSummary get(std::int64_t id) const;

    void rename(std::int64_t id, const std::string& name);
    void setNotes(std::int64_t id, const std::string& notes);
    void setTags(std::int64_t id, const std::vector<std::string>& tags);
    void addEvent(std::int64_t id, const Event& event);   // e.g. a note written during replay
    void remove(std::int64_t id);                          // with its signals, chunks, events and tags

    Database& database() { return m_db; }

private:
    void requireSession(std::int64_t id) const;

    Database m_db;
};

// Replaces a session's tags (empty ones are left out); inside the caller's transaction.
void replaceTags(const Database& db, std::int64_t session, const std::vector<std::string>& tags);

// Reads one session's summary from any open database (shared by the store and the reader).
SessionSummary readSummary(const Database& db, std::int64_t id);

// The default library: the setting "storage/databasePath" if set, else sessions.posicast in
// QStandardPaths::AppDataLocation (created if missing).
std::string defaultDatabasePath();
// Stores the library path in the settings (empty: back to the default).
void setDefaultDatabasePath(const std::string& path);

} // namespace posicast::storage
