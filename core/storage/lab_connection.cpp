#include "core/storage/lab_connection.hpp"

#include <libpq-fe.h>

#include <arpa/inet.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace posicast::storage {

namespace {

bool startsWith(const std::string& s, const char* prefix)
{
    return s.rfind(prefix, 0) == 0;
}

bool contains(const std::string& s, const char* part)
{
    return s.find(part) != std::string::npos;
}

bool isUri(const std::string& url)
{
    return startsWith(url, "postgresql://") || startsWith(url, "postgres://");
}

// libpq takes a string that is neither a URI nor holds '=' for a database name alone.
bool isConnectionString(const std::string& url)
{
    return isUri(url) || url.find('=') != std::string::npos;
}

std::string trimmed(std::string s)
{
    while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
        s.pop_back();
    return s;
}

std::vector<std::string> commaList(const std::string& s)
{
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = s.find(',', start);
        parts.push_back(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos)
            return parts;
        start = comma + 1;
    }
}

// A password's characters in a connection string, and how they are written there.
struct Secret {
    std::size_t begin, end;
    bool percentEncoded;   // in a URI; else a key=value value with backslash escapes
};

std::vector<Secret> secretsIn(const std::string& url)
{
    std::vector<Secret> secrets;
    if (isUri(url)) {
        const std::size_t start = url.find("://") + 3;
        const std::size_t authorityEnd = std::min(url.find('/', start), url.find('?', start));
        const std::size_t at = url.rfind('@', authorityEnd == std::string::npos ? std::string::npos : authorityEnd - 1);
        if (at != std::string::npos && at >= start) {
            const std::size_t colon = url.find(':', start);
            if (colon < at)
                secrets.push_back({colon + 1, at, true});
        }
        const std::size_t query = url.find('?', start);
        for (std::size_t k = query == std::string::npos ? url.size() : query + 1; k < url.size();) {
            const std::size_t amp = std::min(url.find('&', k), url.size());
            const std::size_t eq = url.find('=', k);
            if (eq < amp && url.compare(k, eq - k, "password") == 0)
                secrets.push_back({eq + 1, amp, true});
            k = amp + 1;
        }
        return secrets;
    }
    // keyword = value, a value either quoted ('...', with \' and \\) or running to the next space.
    const auto space = [&](std::size_t p) { return p < url.size() && std::isspace(static_cast<unsigned char>(url[p])); };
    std::size_t p = 0;
    while (p < url.size()) {
        while (space(p))
            ++p;
        const std::size_t keyStart = p;
        while (p < url.size() && url[p] != '=' && !space(p))
            ++p;
        const std::string key = url.substr(keyStart, p - keyStart);
        while (space(p))
            ++p;
        if (p >= url.size() || url[p] != '=')
            continue;   // not a keyword: go on to the next word
        ++p;
        while (space(p))
            ++p;
        const bool quoted = p < url.size() && url[p] == '\'';
        if (quoted)
            ++p;
        const std::size_t valueStart = p;
        while (p < url.size() && (quoted ? url[p] != '\'' : !space(p)))
            p += url[p] == '\\' ? 2 : 1;
        p = std::min(p, url.size());
        if (key == "password")
            secrets.push_back({valueStart, p, false});
        if (quoted && p < url.size())
            ++p;
    }
    return secrets;
}

// The password as libpq reads it from how it is written.
std::string decoded(const std::string& written, bool percentEncoded)
{
    std::string s;
    for (std::size_t i = 0; i < written.size(); ++i) {
        if (percentEncoded && written[i] == '%' && i + 2 < written.size()
            && std::isxdigit(static_cast<unsigned char>(written[i + 1]))
            && std::isxdigit(static_cast<unsigned char>(written[i + 2]))) {
            s.push_back(static_cast<char>(std::stoi(written.substr(i + 1, 2), nullptr, 16)));
            i += 2;
        } else if (!percentEncoded && written[i] == '\\' && i + 1 < written.size()) {
            s.push_back(written[++i]);
        } else {
            s.push_back(written[i]);
        }
    }
    return s;
}

void replaceAll(std::string& text, const std::string& what, const std::string& with)
{
    if (what.empty())
        return;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + with.size()))
        text.replace(at, what.size(), with);
}

bool strictMode(const std::string& mode)
{
    return mode == "require" || mode == "verify-ca" || mode == "verify-full";
}

std::string environmentValue(const LabEnvironment& env, const char* name)
{
    const char* value = env ? env(name) : std::getenv(name);
    return value ? value : "";
}

} // namespace

bool isLocalHost(const std::string& host)
{
    if (startsWith(host, "/") || startsWith(host, "@"))
        return true;
    std::string lower = host;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
    if (lower == "localhost")
        return true;
    std::string address = lower;
    if (address.size() > 2 && address.front() == '[' && address.back() == ']')
        address = address.substr(1, address.size() - 2);
    in_addr v4{};
    if (inet_pton(AF_INET, address.c_str(), &v4) == 1)
        return (ntohl(v4.s_addr) >> 24) == 127;
    in6_addr v6{};
    if (inet_pton(AF_INET6, address.c_str(), &v6) == 1) {
        if (std::memcmp(&v6, &in6addr_loopback, sizeof v6) == 0)
            return true;
        // ::ffff:127.x.x.x
        static const unsigned char mapped[12] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0xff, 0xff};
        return std::memcmp(v6.s6_addr, mapped, sizeof mapped) == 0 && v6.s6_addr[12] == 127;
    }
    return false;
}

LabSslMode labSslMode(const std::string& url, const LabEnvironment& env)
{
    std::string sslmode, host, hostaddr;
    if (isConnectionString(url)) {
        char* error = nullptr;
        PQconninfoOption* options = PQconninfoParse(url.c_str(), &error);
        if (!options) {
            const std::string message = error ? trimmed(error) : "out of memory";
            PQfreemem(error);
            throw LabError("the lab server's address is not a connection string or URL libpq reads: "
                           + redactSecrets(message, url));
        }
        for (const PQconninfoOption* o = options; o->keyword; ++o) {
            if (!o->val)
                continue;
            if (std::strcmp(o->keyword, "sslmode") == 0)
                sslmode = o->val;
            else if (std::strcmp(o->keyword, "host") == 0)
                host = o->val;
            else if (std::strcmp(o->keyword, "hostaddr") == 0)
                hostaddr = o->val;
        }
        PQconninfoFree(options);
    }
    if (!sslmode.empty())
        return {sslmode, "the connection string", false};
    if (const std::string fromEnvironment = environmentValue(env, "PGSSLMODE"); !fromEnvironment.empty())
        return {fromEnvironment, "PGSSLMODE", false};
    if (host.empty())
        host = environmentValue(env, "PGHOST");
    if (hostaddr.empty())
        hostaddr = environmentValue(env, "PGHOSTADDR");
    const std::vector<std::string> hosts = commaList(host), addresses = commaList(hostaddr);
    for (std::size_t i = 0; i < std::max(hosts.size(), addresses.size()); ++i) {
        const std::string address = i < addresses.size() && !addresses[i].empty() ? addresses[i]
                                    : i < hosts.size()                             ? hosts[i]
                                                                                   : std::string();
        if (!address.empty() && !isLocalHost(address))
            return {"verify-full", "the default for a server on the network", true};
    }
    return {"prefer", "libpq's default for a server on this machine", false};
}

std::string redactedUrl(const std::string& url)
{
    std::string redacted = url;
    std::vector<Secret> secrets = secretsIn(url);
    std::sort(secrets.begin(), secrets.end(), [](const Secret& a, const Secret& b) { return a.begin > b.begin; });
    for (const Secret& s : secrets)
        redacted.replace(s.begin, s.end - s.begin, "***");
    return redacted;
}

std::string redactSecrets(std::string text, const std::string& url)
{
    if (url.empty())
        return text;
    replaceAll(text, url, redactedUrl(url));
    for (const Secret& s : secretsIn(url)) {
        const std::string written = url.substr(s.begin, s.end - s.begin);
        replaceAll(text, written, "***");
        replaceAll(text, decoded(written, s.percentEncoded), "***");
    }
    return text;
}

std::string describeConnection(const pg_conn* conn)
{
    const auto orEmpty = [](const char* s) { return std::string(s ? s : ""); };
    return orEmpty(PQuser(conn)) + "@" + orEmpty(PQhost(conn)) + ":" + orEmpty(PQport(conn)) + "/" + orEmpty(PQdb(conn))
           + (PQsslInUse(const_cast<pg_conn*>(conn)) == 1 ? " (TLS)" : "");
}

pg_conn* openLabConnection(const std::string& url)
{
    const LabSslMode tls = labSslMode(url);
    // Defaults first: what the URL names overrides them (expand_dbname).
    std::vector<const char*> keywords, values;
    if (environmentValue({}, "PGCONNECT_TIMEOUT").empty()) {
        keywords.push_back("connect_timeout");
        values.push_back("5");
    }
    if (environmentValue({}, "PGAPPNAME").empty()) {
        keywords.push_back("application_name");
        values.push_back("posicast");
    }
    if (tls.passed) {
        keywords.push_back("sslmode");
        values.push_back(tls.mode.c_str());
    }
    keywords.push_back("dbname");
    values.push_back(url.c_str());
    keywords.push_back(nullptr);
    values.push_back(nullptr);
    PGconn* conn = PQconnectdbParams(keywords.data(), values.data(), 1);
    if (!conn)
        throw LabUnreachable("cannot reach the lab server: out of memory");
    if (PQstatus(conn) != CONNECTION_OK) {
        const std::string server = describeConnection(conn);
        const std::string role = PQuser(conn) ? PQuser(conn) : "";
        const std::string database = PQdb(conn) ? PQdb(conn) : "";
        const std::string reason = redactSecrets(trimmed(PQerrorMessage(conn)), url);
        const bool needsPassword = PQconnectionNeedsPassword(conn) == 1;
        const bool usedPassword = PQconnectionUsedPassword(conn) == 1;
        PQfinish(conn);
        const bool serverSaid = contains(reason, "FATAL:");
        if (strictMode(tls.mode) && !serverSaid && (contains(reason, "SSL") || contains(reason, "certificate")))
            throw LabRefused("the lab server " + server + " does not meet sslmode=" + tls.mode + " (" + tls.source
                             + "), so no password was sent to it: " + reason
                             + ". Give the certificate of the server's CA with 'posicast-cli lab config --sslrootcert FILE' "
                               "(or sslrootcert in the URL), or choose the sslmode with 'lab config --sslmode', the URL "
                               "or PGSSLMODE");
        if (needsPassword)
            throw LabRefused("the lab server " + server + " asks role '" + role + "' for a password and none was found "
                             "(~/.pgpass, PGPASSFILE, PGPASSWORD or the URL): " + reason);
        if (contains(reason, "password authentication failed"))
            throw LabRefused("the lab server " + server + " refused the login of role '" + role
                             + "': a wrong password, or no such role: " + reason);
        if (contains(reason, "role \"") && contains(reason, "\" does not exist"))
            throw LabRefused("the lab server " + server + " has no role '" + role + "': " + reason);
        if (contains(reason, "database \"") && contains(reason, "\" does not exist"))
            throw LabRefused("the lab server " + server + " has no database '" + database + "': " + reason);
        if (contains(reason, "no pg_hba.conf entry"))
            throw LabRefused("the lab server " + server + " lets role '" + role + "' log in to database '" + database
                             + "' from here only as its pg_hba.conf says, and it has no line for this: " + reason);
        if (serverSaid || usedPassword)
            throw LabRefused("the lab server " + server + " refused the connection: " + reason);
        throw LabUnreachable("cannot reach the lab server " + server + ": " + reason);
    }
    const auto set = [conn, &url](const char* sql) {
        PGresult* r = PQexec(conn, sql);
        const bool ok = PQresultStatus(r) == PGRES_COMMAND_OK || PQresultStatus(r) == PGRES_TUPLES_OK;
        PQclear(r);
        if (!ok) {
            const std::string reason = redactSecrets(trimmed(PQerrorMessage(conn)), url);
            PQfinish(conn);
            throw LabError("lab server: " + reason);
        }
    };
    set("SET client_min_messages = warning");
    set((std::string("SELECT CASE WHEN current_setting('lock_timeout') = '0' THEN set_config('lock_timeout', '")
         + kLockTimeout + "', false) END, CASE WHEN current_setting('statement_timeout') = '0' "
         "THEN set_config('statement_timeout', '" + kStatementTimeout + "', false) END").c_str());
    return conn;
}

} // namespace posicast::storage
