#pragma once
// Opening a connection to the lab server (libpq): the TLS it asks for, the timeouts every connection
// keeps, passwords kept out of every message, and a failed connection told apart by its cause (the server
// not reached, TLS not as asked, the login refused).
//
// TLS as the user chooses and never weaker: the sslmode of the connection string (`lab config --sslmode`
// puts it there), else libpq's PGSSLMODE, else verify-full for a server on the network (any host that is
// not a Unix socket or a loopback address); a local server keeps libpq's default, prefer. Under require,
// verify-ca and verify-full libpq sends no password to a server that has not proved itself: the
// connection ends at its refusal of TLS or of the certificate.

#include "core/storage/database.hpp"

#include <functional>
#include <string>

struct pg_conn;

namespace posicast::storage {

// An error the server reported, or a library the server does not hold (not initialised, newer schema).
class LabError : public DatabaseError {
public:
    using DatabaseError::DatabaseError;
};

// The server could not be reached, or it was too busy (a lock held past lock_timeout): a state to show
// and retry, not a failure.
class LabUnreachable : public LabError {
public:
    using LabError::LabError;
};

// Publishing or fetching stopped because the caller's progress callback asked to.
class LabCancelled : public LabError {
public:
    using LabError::LabError;
};

// The server was reached and the connection cannot be made as it is: the login refused (password, role,
// database, pg_hba.conf) or TLS not met as the sslmode asks. Trying again changes nothing.
class LabRefused : public LabError {
public:
    using LabError::LabError;
};

// The sslmode a connection uses and who chose it.
struct LabSslMode {
    std::string mode;     // disable, allow, prefer, require, verify-ca or verify-full
    std::string source;   // for people: "the connection string", "PGSSLMODE", "the default for ..."
    bool passed = false;  // Posicast passes it to libpq (no one else named one)
};

// Reads an environment variable (nullptr: not set); getenv when empty.
using LabEnvironment = std::function<const char*(const char* name)>;

// A Unix-socket folder (an absolute path, or '@' and a name), localhost, 127.0.0.0/8 or ::1.
bool isLocalHost(const std::string& host);

// The sslmode a connection to url uses (see above). The hosts are the URL's (hostaddr where it gives
// one), else PGHOSTADDR or PGHOST, else libpq's default Unix socket. Throws LabError for a url libpq cannot
// parse (its message without the url's password).
LabSslMode labSslMode(const std::string& url, const LabEnvironment& env = {});

// url with every password in it ("user:password@" of a URI, password= in a URI's query or a key=value
// string) written as ***.
std::string redactedUrl(const std::string& url);
// text with url, and each password url holds, redacted.
std::string redactSecrets(std::string text, const std::string& url);

// The timeouts every connection of Posicast keeps, unless the server or the role already set one
// (ALTER ROLE ... SET, PGOPTIONS): waiting for a lock another connection holds ends after
// kLockTimeout, a statement after kStatementTimeout (the fetch of a session's samples, which can take
// long on a slow network, is exempt from the latter).
inline constexpr const char* kLockTimeout = "10s";
inline constexpr const char* kStatementTimeout = "120s";

// Connects (connect_timeout 5 s unless url says otherwise) and sets the timeouts. Throws LabUnreachable,
// LabRefused or LabError naming the server as "user@host:port/db", never url's password.
pg_conn* openLabConnection(const std::string& url);

// "user@host:port/db", and " (TLS)" when encrypted.
std::string describeConnection(const pg_conn* conn);

} // namespace posicast::storage
