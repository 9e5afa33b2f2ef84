#pragma once
// One Posicast session database: an SQLite file marked with Posicast's application id and a schema
// version. Opening refuses, with a clear message and without writing (no side files either), a file that
// is not Posicast's, that comes from a newer schema, that lacks a table, or that is damaged. Only a
// read-write open creates a library; a read never does.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace posicast::storage {

class DatabaseError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// There is no library at the path a read was given (a read never creates one).
class NoSuchLibrary : public DatabaseError {
public:
    using DatabaseError::DatabaseError;
};

// The library is fine but holds no session with the id asked for.
class NoSuchSession : public DatabaseError {
public:
    using DatabaseError::DatabaseError;
};

class Database {
public:
    static constexpr int kApplicationId = 0x50534354; // "PSCT", stored in the SQLite header
    static constexpr int kSchemaVersion = 3;

    // ReadWrite creates, checks (PRAGMA quick_check) and migrates; the checks run on a read-only
    // connection first, so a refused file is never opened for writing. A file or folder that cannot be
    // written is refused before the WAL starts; what a failed open or write created beside the library
    // (an empty -wal, a stunted -shm, a new library it could not finish) is removed when it closes.
    // ReadOnly never creates or changes a file, side files included: a missing file is refused
    // (NoSuchLibrary); while no writer has the library open (no -wal file beside it, or an empty one
    // without a usable -shm), or when its folder cannot be written (a read-only filesystem), the file is
    // read as an immutable snapshot.
    // ReadOnlyLive follows a recorder that writes while it reads (windows that stay open); it shares the
    // -wal/-shm side files with writers, as SQLite needs, and may leave them behind.
    enum class Mode { ReadWrite, ReadOnly, ReadOnlyLive };

    // Opens the database at path (not empty). Throws DatabaseError naming the file and the reason.
    explicit Database(const std::string& path, Mode mode = Mode::ReadWrite);
    ~Database();
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;

    const std::string& path() const { return m_path; }
    int schemaVersion() const;
    sqlite3* handle() const { return m_db; }
    // Whether this library stores a checksum per chunk (schema 3 on); older libraries read without.
    bool hasChunkChecksums() const { return m_hasChunkChecksums; }

    void exec(const std::string& sql);          // throws DatabaseError with SQLite's message
    int queryInt(const std::string& sql) const; // first column of the first row
    std::int64_t lastInsertId() const;

    // Throws DatabaseError naming the file, on one line; SQLITE_CORRUPT and SQLITE_NOTADB are reported as
    // damage, an I/O error with what the system said (e.g. "No space left on device").
    [[noreturn]] void fail(const std::string& what, int sqliteCode = 0) const;

    // The whole file checked (PRAGMA integrity_check, every page and index, then foreign_key_check): at
    // most `most` findings, one line each; empty when the library is sound. Reads all of the file.
    std::vector<std::string> integrityProblems(int most = 20) const;

private:
    void open(Mode mode);
    // ReadWrite: opens (creating when `creating`) and removes again what a failed open created.
    void openToWrite(bool creating);
    void removeLeftovers() const;
    void checkIdentity();
    void checkTables();
    void checkIntegrity();
    void migrate();
    void close();

    std::string m_path;
    sqlite3* m_db = nullptr;
    bool m_hasChunkChecksums = false;
    bool m_writing = false;           // a ReadWrite connection: close() removes what it left (removeLeftovers)
    struct Created {
        bool file = false, wal = false, shm = false; // what was not there before this connection opened
    } m_created;
};

// A prepared statement bound to one Database; every failure throws DatabaseError through it.
class Statement {
public:
    Statement(const Database& db, const char* sql);
    ~Statement();
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;

    // Binding: index from 1, as in SQLite. Chainable. A bad index, a value too big or a busy statement
    // throws DatabaseError naming the parameter and the statement.
    Statement& bind(int index, std::int64_t value);
    Statement& bind(int index, double value);
    Statement& bind(int index, std::string_view text);
    Statement& bindNull(int index);
    Statement& bindBlob(int index, const void* data, std::size_t bytes);

    bool step();      // true while there is a row
    void run();       // steps once and resets: for statements without results
    void reset();

    std::int64_t integer(int column) const;
    double real(int column) const;
    std::string text(int column) const;
    bool isNull(int column) const;
    const void* blob(int column) const;
    std::size_t bytes(int column) const;

private:
    Statement& checked(int sqliteCode, int index);   // throws DatabaseError unless SQLITE_OK

    const Database& m_db;
    sqlite3_stmt* m_stmt = nullptr;
};

// Runs BEGIN IMMEDIATE; commit() or the destructor's rollback ends it.
class Transaction {
public:
    explicit Transaction(Database& db);
    ~Transaction();
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    void commit();

private:
    Database& m_db;
    bool m_open = true;
};

} // namespace posicast::storage
