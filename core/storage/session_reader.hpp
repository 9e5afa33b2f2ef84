#pragma once
// Reading one recorded session for replay, export and comparison, on its own read-only connection (so it
// can run while a recorder writes). Interrupted sessions read like finished ones.

#include "core/storage/database.hpp"
#include "core/storage/session_store.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace posicast::storage {

// Samples of one signal on their ticks (ticks ascend; gaps where frames were dropped).
struct Series {
    std::vector<std::int64_t> ticks;
    std::vector<double> values;
};

// Per pixel column: the smallest and largest sample in its tick range (NaN where there is none).
struct Envelope {
    std::int64_t fromTick = 0;
    double ticksPerPixel = 0.0;
    std::vector<double> min;
    std::vector<double> max;
};

// A stored chunk whose samples fail their checks (length, checksum, min/max, tick range).
struct ChunkDamage {
    std::string signal;
    std::int64_t firstTick = 0;  // the chunk's tick range, both ends included
    std::int64_t lastTick = 0;
    double fromS = 0.0;          // the same range in seconds from the session's first tick
    double toS = 0.0;
    std::string what;            // e.g. "checksum mismatch"
};

// What SessionReader::verify found.
struct VerifyReport {
    std::int64_t sessionId = 0;
    std::uint64_t chunks = 0;      // chunks read
    std::uint64_t unchecked = 0;   // chunks without a checksum (recorded before schema 3)
    std::vector<ChunkDamage> damage;
    std::vector<std::string> problems; // damage that is not one chunk's (e.g. a signal with missing samples)
    bool ok() const { return damage.empty() && problems.empty(); }
};

// "signal 'acc', ticks 2048-3071 (4.096-6.142 s): checksum mismatch"
std::string describe(const ChunkDamage& damage);

// Thrown when a read meets a damaged chunk; the message names the signal and the time range.
class DamagedChunk : public DatabaseError {
public:
    DamagedChunk(const std::string& databasePath, std::int64_t sessionId, ChunkDamage damage);
    const ChunkDamage& damage() const { return m_damage; }

private:
    ChunkDamage m_damage;
};

// The most ticks a session may span and samples a chunk may hold: integers read from a file outside
// these are damage, refused before any arithmetic on them.
inline constexpr std::int64_t kMaxTick = std::int64_t(1) << 53;          // exact in a double
inline constexpr std::int64_t kMaxChunkSamples = std::int64_t(1) << 20;
inline constexpr double kMaxSampleRateHz = 1e6;

class SessionReader {
public:
    // Throws DatabaseError (not a Posicast file, newer schema, damaged, no such session, a summary whose
    // numbers are out of range, signals out of order or none at all: signalList() is never empty). mode: ReadOnly (a snapshot when no recorder writes) or ReadOnlyLive
    // (follows a recorder; for windows that stay open).
    SessionReader(const std::string& databasePath, std::int64_t sessionId,
                  Database::Mode mode = Database::Mode::ReadOnly);

    const SessionSummary& summary() const { return m_summary; }
    const std::vector<SignalInfo>& signalList() const { return m_signals; }
    // Index into signalList() by name, or -1.
    int signalIndex(const std::string& name) const;

    // Recorded tick range [firstTick, endTick): endTick is one past the last recorded tick.
    std::int64_t firstTick() const;
    std::int64_t endTick() const;

    // Samples of signalList()[signal] with fromTick <= tick < toTick. Throws DamagedChunk.
    Series samples(int signal, std::int64_t fromTick, std::int64_t toTick) const;

    // The first tick at or after `tick` where a chunk of signalList()[signal] starts, endTick() if none: where
    // a reader that walks the session window by window resumes after an empty window.
    std::int64_t nextChunkTick(int signal, std::int64_t tick) const;

    // Min/max per pixel over [fromTick, toTick). A chunk that falls inside one pixel contributes its
    // stored min/max without its samples being read, so a zoomed-out view of a long session is cheap;
    // only chunks that straddle pixel borders are decoded.
    Envelope overview(int signal, std::int64_t fromTick, std::int64_t toTick, int pixels) const;

    // Events with fromTick <= tick < toTick, in tick order.
    std::vector<Event> events(std::int64_t fromTick, std::int64_t toTick) const;
    std::vector<Event> events() const;

    // Reads every chunk of the session and checks it: length, checksum, stored min/max, tick range, and
    // that every signal holds as many samples as the session has frames.
    VerifyReport verify() const;

    const Database& database() const { return m_db; }

private:
    const SignalInfo& signalAt(int index) const;
    ChunkDamage damageAt(const SignalInfo& signal, std::int64_t t0, std::int64_t n, std::string what) const;
    // Checks one chunk row (n, t0, blob length and checksum); returns what is wrong, or empty.
    std::string checkChunk(std::int64_t t0, std::int64_t n, const void* blob, std::size_t bytes, bool hasCrc,
                           std::int64_t crc) const;

    Database m_db;
    SessionSummary m_summary;
    std::vector<SignalInfo> m_signals;
};

} // namespace posicast::storage
