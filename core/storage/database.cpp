#include "core/storage/database.hpp"

#include "core/control/status.hpp"
#include "core/control/number_text.hpp"

#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <limits>

namespace posicast::storage {

namespace {
// Schema 2: sessions with their signals, samples in chunks, events and tags (docs/storage.md).
constexpr const char* kSchema2 = R"sql(
CREATE TABLE IF NOT EXISTS session(
    id INTEGER PRIMARY KEY,
    name TEXT NOT NULL DEFAULT '',
    started_utc TEXT NOT NULL,          -- ISO 8601
    ended_utc TEXT,                     -- NULL: the end was never written (interrupted)
    end_reason TEXT,                    -- NULL for a normal end, else why the recording stopped
    rig TEXT NOT NULL,
    rig_params TEXT NOT NULL DEFAULT '{}',   -- JSON
    experiment TEXT NOT NULL DEFAULT '{}',   -- JSON
    app_version TEXT NOT NULL,
    sample_rate_hz REAL NOT NULL,
    notes TEXT NOT NULL DEFAULT '',
    first_tick INTEGER,                 -- updated with every committed batch
    last_tick INTEGER,
    frame_count INTEGER NOT NULL DEFAULT 0
);
CREATE TABLE IF NOT EXISTS tag(
    session INTEGER NOT NULL REFERENCES session(id) ON DELETE CASCADE,
    name TEXT NOT NULL,
    PRIMARY KEY(session, name)
) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS signal(
    id INTEGER PRIMARY KEY,
    session INTEGER NOT NULL REFERENCES session(id) ON DELETE CASCADE,
    position INTEGER NOT NULL,          -- index in the frame; the flags signal comes last
    name TEXT NOT NULL,
    unit TEXT NOT NULL,
    label TEXT NOT NULL,
    rate_hz REAL NOT NULL,
    UNIQUE(session, position)
);
CREATE TABLE IF NOT EXISTS chunk(                      -- the summary of a chunk: what an overview reads
    signal INTEGER NOT NULL REFERENCES signal(id) ON DELETE CASCADE,
    t0 INTEGER NOT NULL,                -- tick of the first sample; samples are on consecutive ticks
    n INTEGER NOT NULL,
    min REAL,                           -- NULL when every sample is NaN
    max REAL,
    PRIMARY KEY(signal, t0)
) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS chunk_samples(              -- apart from chunk, so that a zoomed-out overview never reads them
    signal INTEGER NOT NULL,
    t0 INTEGER NOT NULL,
    samples BLOB NOT NULL,              -- n little-endian IEEE-754 doubles
    PRIMARY KEY(signal, t0),
    FOREIGN KEY(signal, t0) REFERENCES chunk(signal, t0) ON DELETE CASCADE
);
CREATE TABLE IF NOT EXISTS event(
    id INTEGER PRIMARY KEY,
    session INTEGER NOT NULL REFERENCES session(id) ON DELETE CASCADE,
    tick INTEGER NOT NULL,
    kind TEXT NOT NULL,
    payload TEXT NOT NULL DEFAULT '{}'  -- JSON
);
CREATE INDEX IF NOT EXISTS event_by_session ON event(session, tick);
)sql";

// Schema 3: a checksum per stored chunk (chunkChecksum; NULL for chunks recorded before schema 3).
constexpr const char* kSchema3 = "ALTER TABLE chunk_samples ADD COLUMN crc INTEGER";

bool isDamage(int code)
{
    const int primary = code & 0xff;
    return primary == SQLITE_CORRUPT || primary == SQLITE_NOTADB;
}

// The tables every schema version must hold (checked at open, so a library missing one is refused
// before it is read or written).
struct RequiredTable {
    int sinceVersion;
    const char* name;
};
constexpr RequiredTable kRequiredTables[] = {{1, "meta"},   {2, "session"}, {2, "tag"},  {2, "signal"},
                                             {2, "chunk"}, {2, "chunk_samples"}, {2, "event"}};

// What the first 100 bytes of an SQLite file say (https://sqlite.org/fileformat2.html §1.3), read before
// SQLite opens it, so that a file to be refused is never touched by SQLite (which would leave side files).
struct FileHeader {
    bool sqlite = false;
    bool wal = false;                 // read/write versions 2: WAL mode
    std::uint32_t applicationId = 0;  // offset 68, big-endian
    std::int64_t userVersion = 0;     // offset 60, big-endian, signed
};

std::uint32_t bigEndian32(const unsigned char* p)
{
    return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | std::uint32_t(p[3]);
}

FileHeader readHeader(const std::string& path)
{
    FileHeader header;
    std::ifstream in(path, std::ios::binary);
    std::array<unsigned char, 100> bytes{};
    in.read(reinterpret_cast<char*>(bytes.data()), bytes.size());
    if (in.gcount() != static_cast<std::streamsize>(bytes.size()))
        return header;
    static constexpr char kMagic[] = "SQLite format 3";
    header.sqlite = std::memcmp(bytes.data(), kMagic, sizeof kMagic) == 0;
    header.wal = bytes[18] == 2 || bytes[19] == 2;
    header.userVersion = static_cast<std::int32_t>(bigEndian32(bytes.data() + 60));
    header.applicationId = bigEndian32(bytes.data() + 68);
    return header;
}

// An SQLite URI for a read-only connection; immutable: no locks, no side files (a snapshot).
std::string readOnlyUri(const std::string& path, bool immutable)
{
    std::string uri = "file:";
    static constexpr char kHex[] = "0123456789ABCDEF";
    for (const char c : path) {
        const auto u = static_cast<unsigned char>(c);
        if (std::isalnum(u) != 0 || c == '/' || c == '.' || c == '_' || c == '-' || c == '~') {
            uri += c;
        } else {
            uri += '%';
            uri += kHex[u >> 4];
            uri += kHex[u & 0xfu];
        }
    }
    uri += immutable ? "?mode=ro&immutable=1" : "?mode=ro";
    return uri;
}

std::filesystem::path folderOf(const std::filesystem::path& file)
{
    return file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
}

bool folderWritable(const std::filesystem::path& file)
{
    return ::access(folderOf(file).c_str(), W_OK) == 0;
}

// The size of a file, or -1 when there is none.
std::int64_t sizeOf(const std::string& path)
{
    struct stat s {};
    return ::stat(path.c_str(), &s) == 0 ? static_cast<std::int64_t>(s.st_size) : -1;
}

// A wal-index that a connection maps is at least one region of 32 KiB (SQLite's unix VFS grows the -shm
// file to a whole region before it uses it); a smaller one is what a failed start left, e.g. on a full disk.
constexpr std::int64_t kWalIndexRegion = 32768;

// Whether the -wal and -shm beside a library hold nothing to read: no -wal, or an empty one whose -shm no
// connection can be using. Such a library reads as its file alone (an immutable snapshot).
bool walHoldsNothing(const std::string& path)
{
    const std::int64_t wal = sizeOf(path + "-wal");
    return wal < 0 || (wal == 0 && sizeOf(path + "-shm") < kWalIndexRegion);
}

// One line: SQLite's integrity_check joins its findings with newlines.
std::string oneLine(std::string text)
{
    std::replace(text.begin(), text.end(), '\n', ' ');
    return text;
}
} // namespace

Database::Database(const std::string& path, Mode mode) : m_path(path)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path file(path);
    if (path.empty())
        throw DatabaseError("an empty path names no session library; give the library's file");
    if (fs::is_directory(file, ec))
        throw DatabaseError("'" + path + "' is a folder, not a session library; give the library's file, e.g. '"
                            + (file / "sessions.posicast").string() + "'");
    const bool exists = fs::exists(file, ec);
    if (!exists) {
        if (mode != Mode::ReadWrite)
            throw NoSuchLibrary("there is no session library at '" + path + "'");
        const fs::path folder = folderOf(file);
        if (!fs::is_directory(folder, ec))
            throw DatabaseError("cannot create the session library '" + path + "': the folder '" + folder.string()
                                + "' does not exist");
        if (!folderWritable(file)) {
            const std::string why = std::strerror(errno);
            throw DatabaseError("cannot create the session library '" + path + "': the folder '" + folder.string()
                                + "' cannot be written (" + why + ")");
        }
        openToWrite(true);
        return;
    }
    const bool empty = fs::file_size(file, ec) == 0 && !ec;
    if (empty) {
        if (mode != Mode::ReadWrite)
            throw DatabaseError("'" + path + "' is an empty file and holds no sessions");
        openToWrite(false);
        return;
    }
    const FileHeader header = readHeader(path);
    if (!header.sqlite)
        throw DatabaseError("'" + path + "' is not a Posicast session library (not an SQLite file); it was not changed");
    if (header.applicationId != 0 && header.applicationId != static_cast<std::uint32_t>(kApplicationId))
        throw DatabaseError("'" + path + "' is an SQLite database but not a Posicast session database");
    if (header.applicationId == static_cast<std::uint32_t>(kApplicationId) && header.userVersion > kSchemaVersion)
        throw DatabaseError("'" + path + "' was written by a newer Posicast (schema " + control::numberText(header.userVersion)
                            + ", this version reads up to " + control::numberText(kSchemaVersion) + ")");
    // Every check runs on a read-only connection first; only a file that passes them is reopened to write.
    open(Mode::ReadOnly);
    try {
        if (mode == Mode::ReadWrite)
            checkIntegrity(); // before anything is written: never add to a file whose b-trees are broken
        if (mode == Mode::ReadWrite) {
            close();
            openToWrite(false);
        } else if (mode == Mode::ReadOnlyLive && !fs::exists(path + "-wal", ec) && folderWritable(file)) {
            close();
            open(mode);
        }
    } catch (...) {
        close(); // a refused file keeps no connection: the destructor does not run for a throwing constructor
        throw;
    }
}

void Database::open(Mode mode)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    int flags = SQLITE_OPEN_READONLY | SQLITE_OPEN_URI;
    std::string name = readOnlyUri(m_path, false);
    if (mode == Mode::ReadWrite) {
        flags = SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
        name = m_path;
    } else if (mode == Mode::ReadOnly && (walHoldsNothing(m_path) || !folderWritable(fs::path(m_path)))) {
        // No writer has it open (a writer always has the -wal file and a wal-index), or none can: read a
        // snapshot. An empty -wal beside a stunted -shm (a write that failed on a full disk) holds nothing.
        name = readOnlyUri(m_path, true);
    }
    if (sqlite3_open_v2(name.c_str(), &m_db, flags, nullptr) != SQLITE_OK) {
        const std::string reason = m_db ? sqlite3_errmsg(m_db) : "out of memory";
        close();
        throw DatabaseError("cannot open session database '" + m_path + "': " + reason);
    }
    sqlite3_extended_result_codes(m_db, 1);
    sqlite3_busy_timeout(m_db, 2000);
    try {
        // SQLite opens a file it may not write read-only instead: refused before the first read, which would
        // start the WAL and leave -wal and -shm beside a library that cannot take a write anyway.
        if (mode == Mode::ReadWrite && sqlite3_db_readonly(m_db, "main") == 1) {
            const int error = ::access(m_path.c_str(), W_OK) == 0 ? 0 : errno;
            throw DatabaseError("cannot write the session library '" + m_path + "': the file cannot be written ("
                                + (error ? std::strerror(error) : "read-only") + "); it was not changed");
        }
        checkIdentity();
        if (mode == Mode::ReadWrite) {
            exec("PRAGMA journal_mode=WAL");
            // In WAL mode NORMAL loses nothing committed when the process dies; only a power cut may
            // lose the last transactions, and it never corrupts the file.
            exec("PRAGMA synchronous=NORMAL");
            exec("PRAGMA foreign_keys=ON");
            migrate();
        }
        checkTables();
    } catch (...) {
        close();
        throw;
    }
}

void Database::openToWrite(bool creating)
{
    // What is beside the library before this connection starts its WAL: what it adds and a failure leaves
    // behind is removed again (removeLeftovers).
    m_writing = true;
    m_created = {creating, sizeOf(m_path + "-wal") < 0, sizeOf(m_path + "-shm") < 0};
    try {
        open(Mode::ReadWrite);
    } catch (...) {
        if (m_created.file) {
            // A library this open created and could not finish (a full disk): nothing of it is kept.
            std::remove((m_path + "-wal").c_str());
            std::remove((m_path + "-shm").c_str());
            std::remove((m_path + "-journal").c_str());
            std::remove(m_path.c_str());
        }
        m_writing = false;
        throw;
    }
}

void Database::close()
{
    sqlite3_close(m_db);
    m_db = nullptr;
    if (m_writing)
        removeLeftovers();
    m_writing = false;
}

void Database::removeLeftovers() const
{
    // SQLite removes -wal and -shm when its last connection closes; after a start of the WAL that failed
    // (a full disk: an empty -wal, a -shm of a few bytes) it cannot, and a later read would fail on them.
    // Only files this connection added, and only while they hold nothing: an empty -wal and a -shm no
    // connection can map (below one region). A -wal with frames is kept: it may hold committed data.
    const std::int64_t wal = sizeOf(m_path + "-wal");
    const std::int64_t shm = sizeOf(m_path + "-shm");
    if (wal > 0 || shm >= kWalIndexRegion)
        return;
    if (m_created.wal && wal == 0)
        std::remove((m_path + "-wal").c_str());
    if (m_created.shm && shm >= 0)
        std::remove((m_path + "-shm").c_str());
}

Database::~Database()
{
    close();
}

void Database::checkIdentity()
{
    // Reading the schema is the first real read: a file that is not SQLite fails here.
    if (queryInt("SELECT count(*) FROM sqlite_schema") == 0 && queryInt("PRAGMA application_id") == 0)
        return; // new and empty
    const int appId = queryInt("PRAGMA application_id");
    if (appId != kApplicationId)
        throw DatabaseError("'" + m_path + "' is an SQLite database but not a Posicast session database");
    const int version = schemaVersion();
    if (version > kSchemaVersion)
        throw DatabaseError("'" + m_path + "' was written by a newer Posicast (schema " + control::numberText(version)
                            + ", this version reads up to " + control::numberText(kSchemaVersion) + ")");
    if (version < 0)
        throw DatabaseError("'" + m_path + "' has an impossible schema version " + control::numberText(version));
}

void Database::checkTables()
{
    const int version = schemaVersion();
    Statement table(*this, "SELECT 1 FROM sqlite_schema WHERE type = 'table' AND name = ?1");
    for (const RequiredTable& t : kRequiredTables) {
        if (version < t.sinceVersion)
            continue;
        table.bind(1, std::string_view(t.name));
        const bool present = table.step();
        table.reset();
        if (!present)
            throw DatabaseError("session library '" + m_path + "' (schema " + control::numberText(version)
                                + ") has no table '" + t.name
                                + "': it is damaged or was changed by another program; it was not changed");
    }
    m_hasChunkChecksums = false;
    if (version >= 3) {
        Statement column(*this, "SELECT 1 FROM pragma_table_info('chunk_samples') WHERE name = 'crc'");
        if (!column.step())
            throw DatabaseError("session library '" + m_path + "' (schema " + control::numberText(version)
                                + ") has no column 'crc' in table 'chunk_samples': it is damaged or was changed "
                                  "by another program; it was not changed");
        m_hasChunkChecksums = true;
    }
}

void Database::checkIntegrity()
{
    Statement check(*this, "PRAGMA quick_check(1)");
    const std::string verdict = check.step() ? check.text(0) : std::string("no answer");
    if (verdict != "ok")
        throw DatabaseError("session database '" + m_path + "' is damaged (" + oneLine(verdict)
                            + "); it was not changed. Recover it with 'sqlite3 FILE .recover' or open another file");
}

std::vector<std::string> Database::integrityProblems(int most) const
{
    std::vector<std::string> problems;
    Statement check(*this, ("PRAGMA integrity_check(" + control::numberText(std::max(1, most)) + ")").c_str());
    while (check.step()) {
        std::string finding = check.text(0);
        if (finding == "ok")
            continue;
        // "*** in database main ***\nTree 5 page 7: ..." : the heading is not a finding.
        if (const auto heading = finding.find("***\n"); finding.rfind("***", 0) == 0 && heading != std::string::npos)
            finding.erase(0, heading + 4);
        for (std::size_t from = 0; from <= finding.size();) {
            const std::size_t end = std::min(finding.find('\n', from), finding.size());
            if (end > from)
                problems.push_back(finding.substr(from, end - from));
            from = end + 1;
        }
    }
    // Rows that point to rows that are not there (a signal of no session, a chunk of no signal).
    Statement keys(*this, "SELECT \"table\", parent, count(*) FROM pragma_foreign_key_check GROUP BY 1, 2 ORDER BY 1, 2");
    while (keys.step() && problems.size() < static_cast<std::size_t>(std::max(1, most)))
        problems.push_back(control::numberText(keys.integer(2)) + (keys.integer(2) == 1 ? " row" : " rows") + " of table '"
                           + keys.text(0) + (keys.integer(2) == 1 ? "' refers" : "' refer") + " to rows of '" + keys.text(1)
                           + "' that are not there");
    return problems;
}

int Database::schemaVersion() const
{
    return queryInt("PRAGMA user_version");
}

void Database::migrate()
{
    // Each step takes the schema from version i to i + 1; all of them run in one transaction.
    const int version = schemaVersion();
    if (version >= kSchemaVersion)
        return;
    Transaction transaction(*this);
    // The steps tolerate tables that already exist: a file whose version was reset (user_version 0 over
    // a full schema) migrates instead of failing on "table already exists".
    if (version < 1) {
        exec("PRAGMA application_id=" + control::numberText(kApplicationId));
        exec("CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL)");
    }
    if (version < 2)
        exec(kSchema2);
    if (version < 3 && queryInt("SELECT count(*) FROM pragma_table_info('chunk_samples') WHERE name = 'crc'") == 0)
        exec(kSchema3);
    exec("PRAGMA user_version=" + control::numberText(kSchemaVersion));
    transaction.commit();
}

void Database::exec(const std::string& sql)
{
    char* error = nullptr;
    const int rc = sqlite3_exec(m_db, sql.c_str(), nullptr, nullptr, &error);
    if (rc != SQLITE_OK) {
        const std::string reason = error ? error : sqlite3_errmsg(m_db);
        sqlite3_free(error);
        fail(reason, rc);
    }
}

int Database::queryInt(const std::string& sql) const
{
    Statement stmt(*this, sql.c_str());
    return stmt.step() ? static_cast<int>(stmt.integer(0)) : 0;
}

std::int64_t Database::lastInsertId() const
{
    return sqlite3_last_insert_rowid(m_db);
}

void Database::fail(const std::string& what, int sqliteCode) const
{
    if (isDamage(sqliteCode))
        throw DatabaseError("session database '" + m_path + "' is damaged or not a database: " + oneLine(what));
    // What the system said when a write failed ("No space left on device"), which SQLite's "disk I/O
    // error" does not name.
    const int system = m_db != nullptr && ((sqliteCode & 0xff) == SQLITE_IOERR || (sqliteCode & 0xff) == SQLITE_FULL
                                           || (sqliteCode & 0xff) == SQLITE_CANTOPEN)
                           ? sqlite3_system_errno(m_db)
                           : 0;
    throw DatabaseError("session database '" + m_path + "': " + oneLine(what)
                        + (system != 0 ? std::string(" (") + std::strerror(system) + ")" : std::string()));
}

Statement::Statement(const Database& db, const char* sql) : m_db(db)
{
    const int rc = sqlite3_prepare_v2(db.handle(), sql, -1, &m_stmt, nullptr);
    if (rc != SQLITE_OK)
        db.fail(sqlite3_errmsg(db.handle()), rc);
}

Statement::~Statement()
{
    sqlite3_finalize(m_stmt);
}

Statement& Statement::checked(int sqliteCode, int index)
{
    if (sqliteCode != SQLITE_OK)
        m_db.fail(control::message("binding parameter ", index, " of \"", sqlite3_sql(m_stmt), "\": ",
                                   sqlite3_errstr(sqliteCode)),
                  sqliteCode);
    return *this;
}

Statement& Statement::bind(int index, std::int64_t value)
{
    return checked(sqlite3_bind_int64(m_stmt, index, value), index);
}

Statement& Statement::bind(int index, double value)
{
    return checked(sqlite3_bind_double(m_stmt, index, value), index);
}

Statement& Statement::bind(int index, std::string_view text)
{
    if (text.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        return checked(SQLITE_TOOBIG, index);
    return checked(sqlite3_bind_text(m_stmt, index, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT), index);
}

Statement& Statement::bindNull(int index)
{
    return checked(sqlite3_bind_null(m_stmt, index), index);
}

Statement& Statement::bindBlob(int index, const void* data, std::size_t bytes)
{
    if (bytes > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        return checked(SQLITE_TOOBIG, index);
    return checked(sqlite3_bind_blob(m_stmt, index, data, static_cast<int>(bytes), SQLITE_STATIC), index);
}

bool Statement::step()
{
    const int rc = sqlite3_step(m_stmt);
    if (rc == SQLITE_ROW)
        return true;
    if (rc == SQLITE_DONE)
        return false;
    const std::string reason = sqlite3_errmsg(m_db.handle());
    sqlite3_reset(m_stmt);
    m_db.fail(reason, rc);
}

void Statement::run()
{
    step();
    reset();
}

void Statement::reset()
{
    sqlite3_reset(m_stmt);
}

std::int64_t Statement::integer(int column) const
{
    return sqlite3_column_int64(m_stmt, column);
}

double Statement::real(int column) const
{
    return sqlite3_column_double(m_stmt, column);
}

std::string Statement::text(int column) const
{
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(m_stmt, column));
    return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(m_stmt, column))) : std::string();
}

bool Statement::isNull(int column) const
{
    return sqlite3_column_type(m_stmt, column) == SQLITE_NULL;
}

const void* Statement::blob(int column) const
{
    return sqlite3_column_blob(m_stmt, column);
}

std::size_t Statement::bytes(int column) const
{
    return static_cast<std::size_t>(sqlite3_column_bytes(m_stmt, column));
}

Transaction::Transaction(Database& db) : m_db(db)
{
    m_db.exec("BEGIN IMMEDIATE");
}

Transaction::~Transaction()
{
    if (m_open)
        sqlite3_exec(m_db.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit()
{
    m_db.exec("COMMIT");
    m_open = false;
}

} // namespace posicast::storage
