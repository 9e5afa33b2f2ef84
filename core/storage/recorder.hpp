#pragma once
// The recorder: a thread with its own SQLite connection that drains frames from its SpscQueue and writes
// them in batches, one transaction per batch (at most every commitInterval, <= 250 ms). A crash or a
// kill loses at most the batch being collected; WAL keeps the file consistent. A session whose end was
// never written reads back as interrupted. A write error (disk full, I/O) stops the recording, keeps
// what was committed and reports a message; the producer is never blocked (the queue is drained and the
// frames thrown away until stop()).

#include "core/engine/frame.hpp"
#include "core/engine/spsc_queue.hpp"
#include "core/storage/database.hpp"
#include "core/storage/session_store.hpp"

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace posicast::storage {

struct RecorderOptions {
    std::chrono::milliseconds commitInterval{200}; // batch length; the most a crash loses (<= 250 ms)
    // A batch is also committed once it holds this many bytes of samples, so that a run faster than
    // real time (one 200 ms batch would hold minutes of it) commits in small steps and a full disk keeps
    // all but the last step. In [4 KiB, 64 MiB].
    std::size_t commitBytes = 256 * 1024;
    std::size_t chunkSamples = 1024;               // the longest chunk [samples per signal], <= kMaxChunkSamples
    std::int64_t maxFileBytes = 0;                 // a quota on the database file; 0 = none
};

class Recorder {
public:
    using ErrorCallback = std::function<void(const std::string& message)>;

    // Opens the database (checked and migrated), writes the session and its signals (one per channel of
    // layout, then "flags"). Throws DatabaseError; nothing runs yet. frames must outlive the recorder.
    Recorder(const std::string& databasePath, const SessionInfo& info, const engine::FrameLayout& layout,
             engine::SpscQueue<engine::Frame>& frames, RecorderOptions options = {});
    ~Recorder(); // stop()
    Recorder(const Recorder&) = delete;
    Recorder& operator=(const Recorder&) = delete;

    // Called on the recorder thread when a write fails, once, with a message for people. Set before start().
    void setErrorCallback(ErrorCallback callback) { m_onError = std::move(callback); }

    void start();
    // Drains what is queued, commits it and writes the session's end. Safe to call twice or after an error.
    void stop();

    // From any thread except the real-time one (takes a mutex): written with the next batch.
    void addEvent(const Event& event);
    // The session's name, notes and tags (all three replaced), from any thread but the real-time one:
    // written with the next batch, or at stop() at the latest.
    void setDetails(const SessionDetails& details);
    // Why the run ended, when not at its planned end (a rig fault, SIGTERM): written as the session's
    // end_reason by stop() (a session without one ended as planned). From any thread but the real-time one.
    void setEndReason(const std::string& reason);

    std::int64_t sessionId() const { return m_sessionId; }
    bool failed() const { return m_failed.load(); }
    std::string errorMessage() const;
    std::uint64_t framesCommitted() const { return m_framesCommitted.load(); }
    std::uint64_t batchesCommitted() const { return m_batches.load(); }
    // Frames lost to a write error: those of the batch that failed and those taken from the queue and
    // thrown away after it (valid after stop()).
    std::uint64_t framesLost() const { return m_framesLost; }

private:
    struct Chunk {
        std::size_t signal;
        std::int64_t t0;
        std::vector<double> values;
    };

    void run();
    void take(const engine::Frame& frame);
    void discardUntilStopped();
    void finish();   // the queue drained into the last batch, committed, and the session's end written
    void closeChunks();
    void commitBatch();
    void writeEnd(const std::string* reason, bool failOnError);   // failOnError: a failed write is failWith()
    void failWith(const std::string& message);

    std::unique_ptr<Database> m_db;
    engine::SpscQueue<engine::Frame>& m_frames;
    RecorderOptions m_options;
    std::int64_t m_sessionId = 0;
    std::vector<std::int64_t> m_signalIds; // channels, then flags
    std::size_t m_channelCount = 0;

    // Recorder thread only.
    std::vector<std::vector<double>> m_open;  // the chunk being filled, per signal
    std::int64_t m_openT0 = 0;
    std::int64_t m_nextTick = -1;
    std::vector<Chunk> m_ready;
    std::uint64_t m_framesInBatch = 0;
    std::size_t m_bytesInBatch = 0;
    std::int64_t m_firstTick = -1;
    std::int64_t m_lastTick = -1;
    std::string m_blob;
    std::uint64_t m_framesLost = 0;

    std::mutex m_eventMutex;   // guards m_events, m_details and m_endReason
    std::vector<Event> m_events;
    std::optional<SessionDetails> m_details;
    std::optional<std::string> m_endReason;

    mutable std::mutex m_errorMutex;
    std::string m_error;
    ErrorCallback m_onError;

    std::thread m_thread;
    std::atomic<bool> m_stopRequested{false};
    std::atomic<bool> m_failed{false};
    std::atomic<std::uint64_t> m_framesCommitted{0};
    std::atomic<std::uint64_t> m_batches{0};
    bool m_ended = false;
};

// Now as ISO 8601 UTC with milliseconds, as the session table stores times.
std::string utcNow();

} // namespace posicast::storage
