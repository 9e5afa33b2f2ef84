#pragma once
// The lab library: sessions of several benches on one PostgreSQL server (libpq), with the session model of
// the local SQLite library (sessions, signals, chunked binary samples, events, tags) plus the bench and
// user of every session and its metrics. Each bench is a database role; row-level security lets every
// role read everything and change only the rows it owns (docs/lab-library.md has the server-side SQL).
//
// The server is named by a libpq connection string or URI ("postgresql://bench3@labserver/posicast",
// "host=/run/postgresql dbname=posicast"); the TLS it asks for, the timeouts and the errors of a failed
// connection are lab_connection.hpp's. Passwords come from ~/.pgpass (PGPASSFILE) or PGPASSWORD, as libpq
// reads them; no message holds one.

#include "core/storage/database.hpp"
#include "core/storage/lab_connection.hpp"
#include "core/storage/session_reader.hpp"
#include "core/storage/session_store.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

struct pg_conn;

namespace posicast::storage {

// Where the lab server is, as the settings keep it (no password: libpq reads ~/.pgpass or PGPASSWORD).
struct LabServerSettings {
    std::string host;       // name, address or a Unix-socket folder
    int port = 5432;
    std::string database = "posicast";
    std::string user;       // the bench's role
    std::string sslmode;    // empty: PGSSLMODE, else the default (lab_connection.hpp)
    std::string sslrootcert; // the CA's certificate the server's is checked against (empty: libpq's default)
    std::string url() const; // a libpq connection string
    bool isSet() const { return !host.empty(); }
};
LabServerSettings labServerSettings();            // QSettings "lab/..."
void setLabServerSettings(const LabServerSettings& settings);

// One session of the lab library.
struct LabSession {
    SessionSummary summary;   // summary.id is the server's id
    std::string uid;          // stable across benches and re-publishing
    std::string bench;        // the database role that published it
    std::string user;         // who recorded it at the bench
    std::string method;       // the shaper recorded in the experiment ("" if none)
    std::string publishedUtc;
    std::vector<std::pair<std::string, double>> metrics; // name, value (NaN where it does not apply)
    bool ownBench = false;    // published by the role this connection uses: writable
};

// A search of the browser; empty fields do not filter. Text fields match ignoring case.
struct LabQuery {
    std::string text;         // in name, notes or a tag (substring)
    std::string rig, bench, user, tag, method;   // exact
    std::string fromUtc, toUtc;                  // started in [from, to) (ISO 8601, a date is midnight UTC)
    int limit = 1000;          // a page: at most limit sessions, newest first, after skipping offset of them
    std::int64_t offset = 0;
};

// A search from named fields ("search", "rig", "bench", "user", "tag", "method", "since", "until"), as the
// CLI's options and the browser's filters name them. Throws std::invalid_argument naming a since or until
// that is not an ISO 8601 date or time.
LabQuery labQuery(const std::function<std::string(const char* field)>& value);

// Who publishes: the bench is the connection's role, the user is stored with every session.
struct Publisher {
    std::string user;
};

// Called while copying: frames done of total; returning false cancels (nothing is kept on the server).
using LabProgress = std::function<bool(std::int64_t framesDone, std::int64_t framesTotal)>;

struct PublishOutcome {
    std::int64_t serverId = 0;
    bool alreadyThere = false;   // the server held this session before: nothing was changed
    bool byAnother = false;      // another connection was publishing it at that moment: its copy stands
                                 // (serverId 0; whoever finishes it, or the next run, marks it)
    std::int64_t frames = 0;
};

class LabLibrary {
public:
    static constexpr int kSchemaVersion = 3;

    // Connects (openLabConnection). Throws LabUnreachable, LabRefused or LabError. Does not need the schema.
    explicit LabLibrary(const std::string& url);
    ~LabLibrary();
    LabLibrary(const LabLibrary&) = delete;
    LabLibrary& operator=(const LabLibrary&) = delete;

    // Creates or migrates the schema and the role posicast_bench (lab init). Returns the version before.
    int initialise();
    int schemaVersion() const;   // 0: no lab library on this database
    // Throws LabError unless the schema is there and not newer than this program reads.
    void requireSchema() const;
    std::string labId() const;   // a uuid made by initialise(): tells servers apart in the local marks
    std::string role() const;    // the bench this connection publishes as: the role it logged in as
    bool encrypted() const;      // TLS in use
    std::string serverDescription() const; // "user@host:port/db (TLS)" for people

    std::vector<LabSession> list(const LabQuery& query = {}) const;   // one page of the search
    std::int64_t count(const LabQuery& query = {}) const;             // all the search takes (limit and offset aside)
    std::vector<std::pair<std::string, std::int64_t>> sessionsPerBench() const;   // bench, sessions; by bench
    LabSession get(std::int64_t serverId) const;   // throws NoSuchSession
    std::optional<std::int64_t> findByUid(const std::string& uid) const;
    // What the server makes of a session to know it again under any uid (schema 3's content_key).
    std::string contentKey(const SessionReader& local) const;

    // Uploads one local session in one transaction under uid: the server holds all of it or none of it.
    // A session already there (same uid) is left as it is.
    PublishOutcome publish(const SessionReader& local, const std::string& uid, const Publisher& publisher,
                           const LabProgress& progress = {});

    // Copies a server session into a local SQLite library (a cache: the browser, replay, export and what
    // if read it with SessionReader). Returns its id there; a session copied before is not copied again.
    std::int64_t fetch(std::int64_t serverId, const std::string& cachePath, const LabProgress& progress = {}) const;

    pg_conn* handle() const { return m_conn; }
    void exec(const std::string& sql) const;   // throws LabError with the server's message

private:
    pg_conn* m_conn = nullptr;
};

// The cache the GUI and CLI fetch lab sessions into (QStandardPaths::CacheLocation).
std::string defaultLabCachePath();

} // namespace posicast::storage
