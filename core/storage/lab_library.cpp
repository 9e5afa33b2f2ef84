#include "core/storage/lab_library.hpp"

#include "core/storage/recorder.hpp"
#include "core/storage/sample_codec.hpp"
#include "core/storage/session_metrics.hpp"
#include "core/control/number_text.hpp"

#include <QDateTime>
#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSettings>
#include <QStandardPaths>
#include <QUuid>

#include <libpq-fe.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string_view>
#include <thread>

namespace posicast::storage {

namespace {

// Schema 1 of the lab library (docs/lab-library.md). Every row carries its bench (the role that wrote
// it): row-level security compares it with the role (schema 2: the login), and the composite foreign keys make a child row's
// bench that of its session, so a bench cannot add signals, chunks or events to another bench's session.
constexpr const char* kLabSchema1 = R"sql(
CREATE TABLE posicast.session(
    id bigint GENERATED ALWAYS AS IDENTITY PRIMARY KEY,
    uid uuid NOT NULL UNIQUE,
    bench text NOT NULL DEFAULT current_user,
    user_name text NOT NULL,
    local_id bigint NOT NULL,
    name text NOT NULL DEFAULT '',
    started_utc text NOT NULL,
    started timestamptz NOT NULL,
    ended_utc text,
    end_reason text,
    rig text NOT NULL,
    rig_params text NOT NULL DEFAULT '{}',
    experiment text NOT NULL DEFAULT '{}',
    method text NOT NULL DEFAULT '',
    app_version text NOT NULL,
    sample_rate_hz double precision NOT NULL,
    notes text NOT NULL DEFAULT '',
    first_tick bigint,
    last_tick bigint,
    frame_count bigint NOT NULL DEFAULT 0,
    published timestamptz NOT NULL DEFAULT now(),
    UNIQUE(id, bench)
);
CREATE INDEX session_by_started ON posicast.session(started DESC);
CREATE INDEX session_by_rig ON posicast.session(lower(rig));
CREATE INDEX session_by_bench ON posicast.session(lower(bench));
CREATE INDEX session_by_user ON posicast.session(lower(user_name));
CREATE INDEX session_by_method ON posicast.session(lower(method));
CREATE TABLE posicast.tag(
    session bigint NOT NULL,
    bench text NOT NULL DEFAULT current_user,
    name text NOT NULL,
    PRIMARY KEY(session, name),
    FOREIGN KEY(session, bench) REFERENCES posicast.session(id, bench) ON DELETE CASCADE
);
CREATE INDEX tag_by_name ON posicast.tag(lower(name));
CREATE TABLE posicast.signal(
    id bigint GENERATED ALWAYS AS IDENTITY PRIMARY KEY,
    session bigint NOT NULL,
    bench text NOT NULL DEFAULT current_user,
    position integer NOT NULL,
    name text NOT NULL,
    unit text NOT NULL,
    label text NOT NULL,
    rate_hz double precision NOT NULL,
    UNIQUE(session, position),
    UNIQUE(id, bench),
    FOREIGN KEY(session, bench) REFERENCES posicast.session(id, bench) ON DELETE CASCADE
);
CREATE TABLE posicast.chunk(
    signal bigint NOT NULL,
    bench text NOT NULL DEFAULT current_user,
    t0 bigint NOT NULL,
    n integer NOT NULL CHECK (n > 0),
    min double precision,
    max double precision,
    samples bytea NOT NULL CHECK (length(samples) = 8 * n),
    PRIMARY KEY(signal, t0),
    FOREIGN KEY(signal, bench) REFERENCES posicast.signal(id, bench) ON DELETE CASCADE
);
CREATE TABLE posicast.event(
    id bigint GENERATED ALWAYS AS IDENTITY PRIMARY KEY,
    session bigint NOT NULL,
    bench text NOT NULL DEFAULT current_user,
    tick bigint NOT NULL,
    kind text NOT NULL,
    payload text NOT NULL DEFAULT '{}',
    FOREIGN KEY(session, bench) REFERENCES posicast.session(id, bench) ON DELETE CASCADE
);
CREATE INDEX event_by_session ON posicast.event(session, tick);
CREATE TABLE posicast.metric(
    session bigint NOT NULL,
    bench text NOT NULL DEFAULT current_user,
    name text NOT NULL,
    value double precision,
    PRIMARY KEY(session, name),
    FOREIGN KEY(session, bench) REFERENCES posicast.session(id, bench) ON DELETE CASCADE
);
DO $$
DECLARE t text;
BEGIN
    IF NOT EXISTS (SELECT FROM pg_roles WHERE rolname = 'posicast_bench') THEN
        CREATE ROLE posicast_bench NOLOGIN;
    END IF;
    IF NOT EXISTS (SELECT FROM pg_roles WHERE rolname = 'posicast_reader') THEN
        CREATE ROLE posicast_reader NOLOGIN;
    END IF;
    FOREACH t IN ARRAY ARRAY['session', 'tag', 'signal', 'chunk', 'event', 'metric'] LOOP
        EXECUTE format('ALTER TABLE posicast.%I ENABLE ROW LEVEL SECURITY', t);
        EXECUTE format('CREATE POLICY read_all ON posicast.%I FOR SELECT USING (true)', t);
        EXECUTE format('CREATE POLICY write_own ON posicast.%I FOR ALL TO posicast_bench '
                       'USING (bench = current_user) WITH CHECK (bench = current_user)', t);
        EXECUTE format('GRANT SELECT ON posicast.%I TO posicast_bench, posicast_reader', t);
        EXECUTE format('GRANT INSERT, UPDATE, DELETE ON posicast.%I TO posicast_bench', t);
    END LOOP;
END $$;
GRANT USAGE ON SCHEMA posicast TO posicast_bench, posicast_reader;
GRANT SELECT ON posicast.meta TO posicast_bench, posicast_reader;
)sql";

// Schema 2: rows bound to the login. Schema 1 compared the bench with current_user, which SET ROLE
// changes: a bench could become the group posicast_bench and write rows every bench could then change.
// Now a row is the login's (session_user, which no bench can change), and a connection writes only while
// it is that login itself.
constexpr const char* kLabSchema2 = R"sql(
DO $$
DECLARE t text;
BEGIN
    FOREACH t IN ARRAY ARRAY['session', 'tag', 'signal', 'chunk', 'event', 'metric'] LOOP
        EXECUTE format('ALTER TABLE posicast.%I ALTER COLUMN bench SET DEFAULT session_user', t);
        EXECUTE format('DROP POLICY write_own ON posicast.%I', t);
        EXECUTE format('CREATE POLICY write_own ON posicast.%I FOR ALL TO posicast_bench '
                       'USING (bench = session_user AND current_user = session_user) '
                       'WITH CHECK (bench = session_user AND current_user = session_user)', t);
    END LOOP;
END $$;
)sql";

// Schema 3: every session's content key, made by the server from what a session cannot change once
// recorded (its start to the millisecond, rig, parameters, experiment, version, rate, ticks and frames), for
// the rows published before too. A copy of a local library, a restored backup or lost marks publish a
// session under another uid; its content key finds it.
std::string contentKey(const std::array<std::string, 9>& operands)
{
    std::string key = "md5(";
    for (std::size_t i = 0; i < operands.size(); ++i)
        key += (i ? " || E'\\x1f' || " : "") + operands[i];
    return key + ")";
}

std::string labSchema3()
{
    return "ALTER TABLE posicast.session ADD COLUMN content_key text GENERATED ALWAYS AS ("
           + contentKey({"started_utc", "rig", "rig_params", "experiment", "app_version", "sample_rate_hz::text",
                         "coalesce(first_tick::text, '')", "coalesce(last_tick::text, '')", "frame_count::text"})
           + ") STORED; CREATE INDEX session_by_content ON posicast.session(content_key);";
}

// The same key from the values publish sends ($1 to $9, as text).
const std::string kContentKeyOfParams = contentKey({"$1::text", "$2::text", "$3::text", "$4::text", "$5::text",
                                                    "$6::double precision::text", "coalesce($7::bigint::text, '')",
                                                    "coalesce($8::bigint::text, '')", "$9::bigint::text"});

constexpr const char* kSummaryColumns =
    "SELECT s.id, s.name, s.started_utc, s.ended_utc, s.end_reason, s.rig, s.rig_params, s.experiment, "
    "s.app_version, s.sample_rate_hz, s.notes, s.first_tick, s.last_tick, s.frame_count, s.uid, s.bench, "
    "s.user_name, s.method, to_char(s.published AT TIME ZONE 'UTC', 'YYYY-MM-DD\"T\"HH24:MI:SS.MS\"Z\"'), "
    "s.bench = session_user, "
    "(SELECT coalesce(string_agg(t.name, E'\\n' ORDER BY t.name), '') FROM posicast.tag t WHERE t.session = s.id), "
    "(SELECT coalesce(string_agg(m.name || '=' || coalesce(m.value::text, 'NaN'), E'\\n' ORDER BY m.name), '') "
    " FROM posicast.metric m WHERE m.session = s.id) "
    "FROM posicast.session s ";

struct ResultDeleter {
    void operator()(PGresult* r) const { PQclear(r); }
};
using Result = std::unique_ptr<PGresult, ResultDeleter>;

std::string text(const PGresult* r, int row, int column)
{
    return std::string(PQgetvalue(r, row, column), static_cast<std::size_t>(PQgetlength(r, row, column)));
}

std::string connectionError(PGconn* conn)
{
    std::string message = conn ? PQerrorMessage(conn) : "out of memory";
    while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
        message.pop_back();
    return message;
}

// A setting of the connection (lock_timeout), or "" inside a failed transaction, where nothing runs.
std::string settingNow(PGconn* conn, const char* name)
{
    if (PQtransactionStatus(conn) != PQTRANS_IDLE)
        return {};
    const Result r(PQexecParams(conn, "SELECT current_setting($1)", 1, nullptr, &name, nullptr, nullptr, 0));
    return PQresultStatus(r.get()) == PGRES_TUPLES_OK ? text(r.get(), 0, 0) : std::string();
}

// What a failed statement says: a lost connection or a timeout are states to retry (LabUnreachable),
// anything else the server's error.
[[noreturn]] void throwStatementError(PGconn* conn, const PGresult* r)
{
    if (PQstatus(conn) == CONNECTION_BAD)
        throw LabUnreachable("lab server: the connection was lost: " + connectionError(conn));
    const char* state = r ? PQresultErrorField(r, PG_DIAG_SQLSTATE) : nullptr;
    const std::string sqlstate = state ? state : "";
    const auto value = [conn](const char* setting) {
        const std::string v = settingNow(conn, setting);
        return std::string(setting) + (v.empty() ? "" : " " + v);
    };
    if (sqlstate == "55P03")   // lock_not_available
        throw LabUnreachable("the lab server: another connection holds a lock on the lab library's tables and did "
                             "not release it within the lock timeout (" + value("lock_timeout")
                             + "); nothing was changed: try again later (the server's administrator sees who holds "
                               "it in pg_locks)");
    if (sqlstate == "57014")   // query_canceled: statement_timeout, or an administrator's pg_cancel_backend
        throw LabUnreachable("the lab server cancelled the statement: it ran past the statement timeout ("
                             + value("statement_timeout") + ") or was cancelled by its administrator; nothing was "
                             "changed: try again later");
    throw LabError("lab server: " + connectionError(conn));
}

// A parameter in text form, or NULL.
using Param = std::optional<std::string>;

Result run(PGconn* conn, const std::string& sql, const std::vector<Param>& params = {})
{
    std::vector<const char*> values;
    for (const Param& p : params)
        values.push_back(p ? p->c_str() : nullptr);
    // Without parameters the simple protocol, which also runs scripts of several statements.
    Result r(params.empty() ? PQexec(conn, sql.c_str())
                            : PQexecParams(conn, sql.c_str(), static_cast<int>(values.size()), nullptr, values.data(),
                                           nullptr, nullptr, 0));
    const ExecStatusType status = r ? PQresultStatus(r.get()) : PGRES_FATAL_ERROR;
    if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK)
        throwStatementError(conn, r.get());
    return r;
}

std::optional<std::string> optionalText(const PGresult* r, int row, int column)
{
    if (PQgetisnull(r, row, column))
        return std::nullopt;
    return text(r, row, column);
}

std::int64_t integer(const PGresult* r, int row, int column)
{
    return std::stoll(text(r, row, column));
}

std::string number(double v)
{
    if (std::isnan(v))
        return "NaN";
    if (std::isinf(v))
        return v > 0 ? "Infinity" : "-Infinity";
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
}

Param optionalTick(const std::optional<std::int64_t>& t)
{
    return t ? Param{control::numberText(*t)} : Param{};
}

std::vector<std::string> splitLines(const std::string& s)
{
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (start < s.size()) {
        const std::size_t end = s.find('\n', start);
        parts.push_back(s.substr(start, end == std::string::npos ? std::string::npos : end - start));
        if (end == std::string::npos)
            break;
        start = end + 1;
    }
    return parts;
}

LabSession sessionFromRow(const PGresult* r, int row)
{
    LabSession l;
    SessionSummary& s = l.summary;
    s.id = integer(r, row, 0);
    s.name = text(r, row, 1);
    s.startedUtc = text(r, row, 2);
    s.endedUtc = optionalText(r, row, 3);
    s.endReason = optionalText(r, row, 4);
    s.rig = text(r, row, 5);
    s.rigParamsJson = text(r, row, 6);
    s.experimentJson = text(r, row, 7);
    s.appVersion = text(r, row, 8);
    s.sampleRateHz = std::stod(text(r, row, 9));
    s.notes = text(r, row, 10);
    if (!PQgetisnull(r, row, 11))
        s.firstTick = integer(r, row, 11);
    if (!PQgetisnull(r, row, 12))
        s.lastTick = integer(r, row, 12);
    s.frameCount = integer(r, row, 13);
    l.uid = text(r, row, 14);
    l.bench = text(r, row, 15);
    l.user = text(r, row, 16);
    l.method = text(r, row, 17);
    l.publishedUtc = text(r, row, 18);
    l.ownBench = text(r, row, 19) == "t";
    s.tags = splitLines(text(r, row, 20));
    for (const std::string& m : splitLines(text(r, row, 21))) {
        const std::size_t eq = m.rfind('=');
        l.metrics.emplace_back(m.substr(0, eq), std::strtod(m.c_str() + eq + 1, nullptr));
    }
    return l;
}

// PostgreSQL's binary COPY format: a header, per row the field count and each field as a big-endian
// length and value (-1 for NULL), a trailer of -1.
class BinaryCopy {
public:
    BinaryCopy() { m_bytes.append("PGCOPY\n\377\r\n\0", 11).append(8, '\0'); }
    void row(std::int16_t fields) { put16(fields); }
    void int64(std::int64_t v)
    {
        put32(8);
        put64(static_cast<std::uint64_t>(v));
    }
    void int32(std::int32_t v)
    {
        put32(4);
        put32(static_cast<std::uint32_t>(v));
    }
    void float8(std::optional<double> v)
    {
        if (!v) {
            put32(0xffffffffu);
            return;
        }
        put32(8);
        put64(std::bit_cast<std::uint64_t>(*v));
    }
    void bytes(const std::string& data)
    {
        put32(static_cast<std::uint32_t>(data.size()));
        m_bytes.append(data);
    }
    void finish() { put16(-1); }
    std::string& data() { return m_bytes; }

private:
    void put16(std::int16_t v)
    {
        const auto u = static_cast<std::uint16_t>(v);
        m_bytes.push_back(static_cast<char>(u >> 8));
        m_bytes.push_back(static_cast<char>(u & 0xff));
    }
    void put32(std::uint32_t v)
    {
        for (int b = 3; b >= 0; --b)
            m_bytes.push_back(static_cast<char>((v >> (8 * b)) & 0xff));
    }
    void put64(std::uint64_t v)
    {
        for (int b = 7; b >= 0; --b)
            m_bytes.push_back(static_cast<char>((v >> (8 * b)) & 0xff));
    }
    std::string m_bytes;
};

// An open transaction, rolled back unless committed (also when the program dies: the server drops it).
class PgTransaction {
public:
    explicit PgTransaction(PGconn* conn) : m_conn(conn) { run(m_conn, "BEGIN"); }
    ~PgTransaction()
    {
        if (m_open)
            PQclear(PQexec(m_conn, "ROLLBACK"));
    }
    void commit()
    {
        run(m_conn, "COMMIT");
        m_open = false;
    }

private:
    PGconn* m_conn;
    bool m_open = true;
};

std::string methodOf(const std::string& experimentJson)
{
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(experimentJson));
    const QString method = doc.object().value(QLatin1String("shaper")).toString();
    return method.toLower().toStdString();
}

// Well-formed UTF-8 (no overlong forms, no surrogates, nothing past U+10FFFF) without NUL: what a text
// column of the server takes.
bool isUtf8Text(std::string_view s)
{
    for (std::size_t i = 0; i < s.size();) {
        const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
        const unsigned char c = byte(i);
        if (c == 0)
            return false;
        if (c < 0x80) {
            ++i;
            continue;
        }
        const int more = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC2 ? 1 : -1;
        if (more < 0 || c > 0xF4 || i + static_cast<std::size_t>(more) >= s.size())
            return false;
        std::uint32_t code = c & (0x3F >> more);
        for (int k = 1; k <= more; ++k) {
            if ((byte(i + k) & 0xC0) != 0x80)
                return false;
            code = (code << 6) | (byte(i + k) & 0x3F);
        }
        static constexpr std::uint32_t kLeast[] = {0, 0x80, 0x800, 0x10000};
        if (code < kLeast[more] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF))
            return false;
        i += static_cast<std::size_t>(more) + 1;
    }
    return true;
}

// Throws LabError naming the first text of the session that the server would refuse, before any of it is sent.
void requireUtf8Text(const SessionReader& local, const Publisher& publisher)
{
    const SessionSummary& s = local.summary();
    const auto check = [&s](const std::string& value, const std::string& what) {
        if (!isUtf8Text(value))
            throw LabError("session " + control::numberText(s.id) + ": " + what + " is not valid UTF-8 text (the lab "
                           "server keeps only UTF-8, without NUL); nothing of the session was sent: correct it in the "
                           "local library (the session browser renames and edits notes and tags) and publish again");
    };
    check(s.name, "its name");
    check(s.notes, "its notes");
    for (std::size_t k = 0; k < s.tags.size(); ++k)
        check(s.tags[k], "its tag " + control::numberText(static_cast<std::int64_t>(k + 1)));
    check(s.rig, "its rig");
    check(s.rigParamsJson, "its rig's parameters");
    check(s.experimentJson, "its experiment");
    check(s.appVersion, "its application version");
    if (s.endReason)
        check(*s.endReason, "its end reason");
    check(publisher.user, "the user's name");
    for (const SignalInfo& sig : local.signalList())
        for (const std::string* text : {&sig.name, &sig.unit, &sig.label})
            check(*text, "signal " + control::numberText(sig.position) + "'s name, unit or label");
    for (const Event& e : local.events()) {
        check(e.kind, "the kind of its event at tick " + control::numberText(e.tick));
        check(e.payloadJson, "its event at tick " + control::numberText(e.tick));
    }
}

// A date alone ("2026-12-15") means midnight UTC.
std::string asTimestamp(const std::string& utc)
{
    return utc.size() == 10 ? utc + "T00:00:00Z" : utc;
}

constexpr std::int64_t kPublishWindowTicks = 1024;   // ticks per chunk on the server (gaps start a new one)
constexpr std::size_t kCopyBatchBytes = 4 << 20;

void startCopy(PGconn* conn, const char* sql)
{
    const Result r(PQexec(conn, sql));
    if (PQresultStatus(r.get()) != PGRES_COPY_IN)
        throw LabError("lab server: " + connectionError(conn));
}

void putCopy(PGconn* conn, std::string& bytes)
{
    if (PQputCopyData(conn, bytes.data(), static_cast<int>(bytes.size())) != 1)
        throw LabUnreachable("lab server: sending samples failed: " + connectionError(conn));
    bytes.clear();
}

// Leaves a COPY that failed halfway, so that the connection can roll back.
void abortCopy(PGconn* conn)
{
    PQputCopyEnd(conn, "aborted");
    while (PGresult* more = PQgetResult(conn))
        PQclear(more);
}

void endCopy(PGconn* conn)
{
    if (PQputCopyEnd(conn, nullptr) != 1)
        throw LabUnreachable("lab server: sending samples failed: " + connectionError(conn));
    Result r(PQgetResult(conn));
    if (PQresultStatus(r.get()) != PGRES_COMMAND_OK)
        throw LabError("lab server: storing samples failed: " + connectionError(conn));
    while (PGresult* more = PQgetResult(conn))
        PQclear(more);
}

} // namespace

std::string LabServerSettings::url() const
{
    const auto quoted = [](const std::string& v) {
        std::string q = "'";
        for (const char c : v) {
            if (c == '\'' || c == '\\')
                q.push_back('\\');
            q.push_back(c);
        }
        return q + "'";
    };
    std::string url = "host=" + quoted(host) + " port=" + control::numberText(port) + " dbname=" + quoted(database);
    if (!user.empty())
        url += " user=" + quoted(user);
    if (!sslmode.empty())
        url += " sslmode=" + quoted(sslmode);
    if (!sslrootcert.empty())
        url += " sslrootcert=" + quoted(sslrootcert);
    return url;
}

LabServerSettings labServerSettings()
{
    const QSettings settings;
    LabServerSettings s;
    s.host = settings.value(QStringLiteral("lab/host")).toString().toStdString();
    s.port = settings.value(QStringLiteral("lab/port"), 5432).toInt();
    s.database = settings.value(QStringLiteral("lab/database"), QStringLiteral("posicast")).toString().toStdString();
    s.user = settings.value(QStringLiteral("lab/user")).toString().toStdString();
    s.sslmode = settings.value(QStringLiteral("lab/sslmode")).toString().toStdString();
    s.sslrootcert = settings.value(QStringLiteral("lab/sslrootcert")).toString().toStdString();
    return s;
}

void setLabServerSettings(const LabServerSettings& s)
{
    QSettings settings;
    settings.setValue(QStringLiteral("lab/host"), QString::fromStdString(s.host));
    settings.setValue(QStringLiteral("lab/port"), s.port);
    settings.setValue(QStringLiteral("lab/database"), QString::fromStdString(s.database));
    settings.setValue(QStringLiteral("lab/user"), QString::fromStdString(s.user));
    settings.setValue(QStringLiteral("lab/sslmode"), QString::fromStdString(s.sslmode));
    settings.setValue(QStringLiteral("lab/sslrootcert"), QString::fromStdString(s.sslrootcert));
}

LabQuery labQuery(const std::function<std::string(const char* field)>& value)
{
    LabQuery q;
    q.text = value("search");
    q.rig = value("rig");
    q.bench = value("bench");
    q.user = value("user");
    q.tag = value("tag");
    q.method = value("method");
    q.fromUtc = value("since");
    q.toUtc = value("until");
    // The server would refuse a date it cannot read with its own words; say which field instead.
    for (const auto& [field, utc] : {std::pair{"since", q.fromUtc}, std::pair{"until", q.toUtc}}) {
        const QString text = QString::fromStdString(utc);
        const bool valid = utc.empty() || (utc.size() == 10 ? QDate::fromString(text, Qt::ISODate).isValid()
                                                            : QDateTime::fromString(text, Qt::ISODateWithMs).isValid());
        if (!valid)
            throw std::invalid_argument(std::string(field) + ": '" + utc + "' is not a date or time in ISO 8601, UTC "
                                        "(e.g. 2026-12-15 or 2026-12-15T08:30:00Z)");
    }
    return q;
}

std::string defaultLabCachePath()
{
    const QString folder = QStandardPaths::writableLocation(QStandardPaths::CacheLocation);
    QDir().mkpath(folder);
    return QDir(folder).filePath(QStringLiteral("lab-cache.posicast")).toStdString();
}

LabLibrary::LabLibrary(const std::string& url) : m_conn(openLabConnection(url))
{
}

LabLibrary::~LabLibrary()
{
    PQfinish(m_conn);
}

void LabLibrary::exec(const std::string& sql) const
{
    run(m_conn, sql);
}

int LabLibrary::schemaVersion() const
{
    const Result exists = run(m_conn, "SELECT to_regclass('posicast.meta') IS NOT NULL");
    if (text(exists.get(), 0, 0) != "t")
        return 0;
    const Result r = run(m_conn, "SELECT value FROM posicast.meta WHERE key = 'schema_version'");
    return PQntuples(r.get()) == 0 ? 0 : std::stoi(text(r.get(), 0, 0));
}

void LabLibrary::requireSchema() const
{
    const int version = schemaVersion();
    if (version == 0)
        throw LabError("the lab server '" + serverDescription()
                       + "' holds no Posicast library yet: run 'posicast-cli lab init --server URL' as its administrator");
    if (version > kSchemaVersion)
        throw LabError("the lab library on '" + serverDescription() + "' has schema " + control::numberText(version)
                       + "; this Posicast reads up to " + control::numberText(kSchemaVersion) + ": update Posicast");
}

int LabLibrary::initialise()
{
    PgTransaction transaction(m_conn);
    // Two administrators running init at once: the second waits and then finds the schema current.
    run(m_conn, "SELECT pg_advisory_xact_lock(1347634004)");
    run(m_conn, "CREATE SCHEMA IF NOT EXISTS posicast");
    run(m_conn, "CREATE TABLE IF NOT EXISTS posicast.meta(key text PRIMARY KEY, value text NOT NULL)");
    const int before = schemaVersion();
    if (before > kSchemaVersion)
        requireSchema();
    // Each step takes the schema from version i to i + 1, all in this transaction.
    if (before < 1) {
        run(m_conn, kLabSchema1);
        run(m_conn, "INSERT INTO posicast.meta(key, value) VALUES ('lab_id', $1)",
            {QUuid::createUuid().toString(QUuid::WithoutBraces).toStdString()});
    }
    if (before < 2)
        run(m_conn, kLabSchema2);
    if (before < 3)
        run(m_conn, labSchema3());
    run(m_conn, "INSERT INTO posicast.meta(key, value) VALUES ('schema_version', $1) "
                "ON CONFLICT (key) DO UPDATE SET value = excluded.value",
        {control::numberText(kSchemaVersion)});
    transaction.commit();
    return before;
}

std::string LabLibrary::labId() const
{
    requireSchema();
    const Result r = run(m_conn, "SELECT value FROM posicast.meta WHERE key = 'lab_id'");
    return text(r.get(), 0, 0);
}

std::string LabLibrary::role() const
{
    const Result r = run(m_conn, "SELECT session_user");
    return text(r.get(), 0, 0);
}

bool LabLibrary::encrypted() const
{
    return PQsslInUse(m_conn) == 1;
}

std::string LabLibrary::serverDescription() const
{
    return describeConnection(m_conn);
}

namespace {

// The sessions a search takes: the condition ($1 to $8) and its parameters.
constexpr const char* kSearchCondition =
    "WHERE ($1::text IS NULL OR strpos(lower(s.name || ' ' || s.notes), lower($1)) > 0 "
    "       OR EXISTS (SELECT 1 FROM posicast.tag t WHERE t.session = s.id AND strpos(lower(t.name), lower($1)) > 0)) "
    "AND ($2::text IS NULL OR lower(s.rig) = lower($2)) "
    "AND ($3::text IS NULL OR lower(s.bench) = lower($3)) "
    "AND ($4::text IS NULL OR lower(s.user_name) = lower($4)) "
    "AND ($5::text IS NULL OR EXISTS (SELECT 1 FROM posicast.tag t WHERE t.session = s.id AND lower(t.name) = lower($5))) "
    "AND ($6::text IS NULL OR lower(s.method) = lower($6)) "
    "AND ($7::timestamptz IS NULL OR s.started >= $7::timestamptz) "
    "AND ($8::timestamptz IS NULL OR s.started < $8::timestamptz) ";

std::vector<Param> searchParams(const LabQuery& q)
{
    const auto orNull = [](const std::string& v) { return v.empty() ? Param{} : Param{v}; };
    return {orNull(q.text), orNull(q.rig), orNull(q.bench), orNull(q.user), orNull(q.tag), orNull(q.method),
            q.fromUtc.empty() ? Param{} : Param{asTimestamp(q.fromUtc)},
            q.toUtc.empty() ? Param{} : Param{asTimestamp(q.toUtc)}};
}

} // namespace

std::vector<LabSession> LabLibrary::list(const LabQuery& q) const
{
    requireSchema();
    std::vector<Param> params = searchParams(q);
    params.push_back(control::numberText(std::max(1, q.limit)));
    params.push_back(control::numberText(std::max<std::int64_t>(0, q.offset)));
    const Result r = run(m_conn, std::string(kSummaryColumns) + kSearchCondition
                                     + "ORDER BY s.started DESC, s.id DESC LIMIT $9 OFFSET $10", params);
    std::vector<LabSession> sessions;
    for (int row = 0; row < PQntuples(r.get()); ++row)
        sessions.push_back(sessionFromRow(r.get(), row));
    return sessions;
}

std::int64_t LabLibrary::count(const LabQuery& q) const
{
    requireSchema();
    const Result r = run(m_conn, std::string("SELECT count(*) FROM posicast.session s ") + kSearchCondition, searchParams(q));
    return integer(r.get(), 0, 0);
}

std::vector<std::pair<std::string, std::int64_t>> LabLibrary::sessionsPerBench() const
{
    requireSchema();
    const Result r = run(m_conn, "SELECT bench, count(*) FROM posicast.session GROUP BY bench ORDER BY bench");
    std::vector<std::pair<std::string, std::int64_t>> benches;
    for (int row = 0; row < PQntuples(r.get()); ++row)
        benches.emplace_back(text(r.get(), row, 0), integer(r.get(), row, 1));
    return benches;
}

LabSession LabLibrary::get(std::int64_t serverId) const
{
    requireSchema();
    const Result r = run(m_conn, std::string(kSummaryColumns) + "WHERE s.id = $1", {control::numberText(serverId)});
    if (PQntuples(r.get()) == 0)
        throw NoSuchSession("there is no session " + control::numberText(serverId) + " on the lab server '"
                            + serverDescription() + "'");
    return sessionFromRow(r.get(), 0);
}

std::optional<std::int64_t> LabLibrary::findByUid(const std::string& uid) const
{
    const Result r = run(m_conn, "SELECT id FROM posicast.session WHERE uid = $1", {uid});
    if (PQntuples(r.get()) == 0)
        return std::nullopt;
    return integer(r.get(), 0, 0);
}

std::string LabLibrary::contentKey(const SessionReader& local) const
{
    const SessionSummary& s = local.summary();
    const Result r = run(m_conn, "SELECT " + kContentKeyOfParams,
                         {s.startedUtc, s.rig, s.rigParamsJson, s.experimentJson, s.appVersion, number(s.sampleRateHz),
                          optionalTick(s.firstTick), optionalTick(s.lastTick), control::numberText(s.frameCount)});
    return text(r.get(), 0, 0);
}

PublishOutcome LabLibrary::publish(const SessionReader& local, const std::string& uid, const Publisher& publisher,
                                   const LabProgress& progress)
{
    requireSchema();
    const SessionSummary& s = local.summary();
    requireUtf8Text(local, publisher);
    PublishOutcome outcome;
    outcome.frames = s.frameCount;
    const std::string key = contentKey(local);
    // On the server already: under this uid, or under another (a copy of the library published it).
    const auto existing = [&]() -> std::optional<std::int64_t> {
        const Result r = run(m_conn, "SELECT id FROM posicast.session WHERE uid = $1 OR content_key = $2 "
                                     "ORDER BY uid = $1 DESC, id LIMIT 1", {uid, key});
        if (PQntuples(r.get()) == 0)
            return std::nullopt;
        return integer(r.get(), 0, 0);
    };
    if (const auto there = existing()) {
        outcome.serverId = *there;
        outcome.alreadyThere = true;
        return outcome;
    }

    PgTransaction transaction(m_conn);
    // Two publishers of one session at once (of one library, or of a copy): the second would wait for the
    // first's commit on the uid, longer than the lock timeout for a long session, or, with another uid,
    // publish it twice. It leaves the session to the first instead.
    const Result onlyOne = run(m_conn, "SELECT pg_try_advisory_xact_lock(1347634005, hashtext($1))", {key});
    if (text(onlyOne.get(), 0, 0) != "t") {
        outcome.byAnother = true;
        return outcome;
    }
    // One that committed between the look above and the lock.
    if (const auto there = existing()) {
        outcome.serverId = *there;
        outcome.alreadyThere = true;
        return outcome;
    }
    const Result inserted = run(m_conn,
        "INSERT INTO posicast.session(uid, user_name, local_id, name, started_utc, started, ended_utc, end_reason, "
        "rig, rig_params, experiment, method, app_version, sample_rate_hz, notes, first_tick, last_tick, frame_count) "
        "VALUES ($1, $2, $3, $4, $5::text, $5::text::timestamptz, $6, $7, $8, $9, $10, $11, $12, $13, $14, $15, $16, $17) "
        "ON CONFLICT (uid) DO NOTHING RETURNING id",
        {uid, publisher.user, control::numberText(s.id), s.name, s.startedUtc, s.endedUtc, s.endReason, s.rig,
         s.rigParamsJson, s.experimentJson, methodOf(s.experimentJson), s.appVersion, number(s.sampleRateHz), s.notes,
         optionalTick(s.firstTick), optionalTick(s.lastTick), control::numberText(s.frameCount)});
    if (PQntuples(inserted.get()) == 0) {
        // Another publisher of the same session committed while this one started: that copy stands.
        outcome.serverId = findByUid(uid).value_or(0);
        outcome.alreadyThere = true;
        return outcome;
    }
    outcome.serverId = integer(inserted.get(), 0, 0);
    const std::string id = control::numberText(outcome.serverId);

    for (const std::string& tag : s.tags)
        run(m_conn, "INSERT INTO posicast.tag(session, name) VALUES ($1, $2) ON CONFLICT DO NOTHING", {id, tag});
    std::vector<std::int64_t> signalIds;
    for (const SignalInfo& sig : local.signalList()) {
        const Result r = run(m_conn, "INSERT INTO posicast.signal(session, position, name, unit, label, rate_hz) "
                                     "VALUES ($1, $2, $3, $4, $5, $6) RETURNING id",
                             {id, control::numberText(sig.position), sig.name, sig.unit, sig.label, number(sig.rateHz)});
        signalIds.push_back(integer(r.get(), 0, 0));
    }

    // Samples: every signal cut at the same ticks (windows, and gaps where frames were dropped), so a
    // frame is one row of chunks with the same t0 when it is read back. COPY cannot write into a table
    // under row-level security, so the chunks go through a temporary table in batches of about 4 MB.
    run(m_conn, "CREATE TEMP TABLE chunk_upload(signal bigint, t0 bigint, n integer, min double precision, "
                "max double precision, samples bytea) ON COMMIT DROP");
    BinaryCopy copy;
    const auto sendBatch = [&] {
        copy.finish();
        startCopy(m_conn, "COPY chunk_upload FROM STDIN (FORMAT binary)");
        try {
            putCopy(m_conn, copy.data());
            endCopy(m_conn);
        } catch (...) {
            abortCopy(m_conn);
            throw;
        }
        run(m_conn, "INSERT INTO posicast.chunk(signal, t0, n, min, max, samples) SELECT * FROM chunk_upload");
        run(m_conn, "TRUNCATE chunk_upload");
        copy = BinaryCopy();
    };
    std::string blob;
    std::vector<Series> window(signalIds.size());
    std::int64_t framesDone = 0;
    for (std::int64_t from = local.firstTick(); from < local.endTick(); from += kPublishWindowTicks) {
        const std::int64_t to = std::min(local.endTick(), from + kPublishWindowTicks);
        for (std::size_t k = 0; k < signalIds.size(); ++k) {
            window[k] = local.samples(static_cast<int>(k), from, to);
            if (window[k].ticks != window[0].ticks)
                throw LabError("session " + control::numberText(s.id) + ": signal '" + local.signalList()[k].name
                               + "' has other ticks than '" + local.signalList()[0].name + "' in [" + control::numberText(from)
                               + ", " + control::numberText(to) + "); it cannot be published as frames");
        }
        const std::vector<std::int64_t>& ticks = window[0].ticks;
        for (std::size_t begin = 0; begin < ticks.size();) {
            std::size_t end = begin + 1;
            while (end < ticks.size() && ticks[end] == ticks[end - 1] + 1)
                ++end;
            for (std::size_t k = 0; k < signalIds.size(); ++k) {
                const double* values = window[k].values.data() + begin;
                const std::size_t n = end - begin;
                double lo = std::numeric_limits<double>::infinity(), hi = -lo;
                for (std::size_t i = 0; i < n; ++i)
                    if (!std::isnan(values[i])) {
                        lo = std::min(lo, values[i]);
                        hi = std::max(hi, values[i]);
                    }
                encodeSamples(values, n, blob);
                copy.row(6);
                copy.int64(signalIds[k]);
                copy.int64(ticks[begin]);
                copy.int32(static_cast<std::int32_t>(n));
                copy.float8(lo <= hi ? std::optional<double>(lo) : std::nullopt);
                copy.float8(lo <= hi ? std::optional<double>(hi) : std::nullopt);
                copy.bytes(blob);
            }
            framesDone += static_cast<std::int64_t>(end - begin);
            begin = end;
        }
        if (copy.data().size() >= kCopyBatchBytes)
            sendBatch();
        if (progress && !progress(framesDone, s.frameCount))
            throw LabCancelled("publishing session " + control::numberText(s.id) + " was cancelled; the server keeps none of it");
    }
    sendBatch();

    for (const Event& e : local.events())
        run(m_conn, "INSERT INTO posicast.event(session, tick, kind, payload) VALUES ($1, $2, $3, $4)",
            {id, control::numberText(e.tick), e.kind, e.payloadJson});

    // The metrics the browser lists and sorts by: the first step's, in control's metrics API (NaN where a
    // metric does not apply: an excitation has no steps, sessionMetrics decides), and the acceleration's.
    control::ResponseMetrics metrics;
    try {
        metrics = sessionMetrics(local);
    } catch (const std::exception&) {
        // A session without the channels the metrics need keeps them NaN.
    }
    const control::StepMetrics* first = metrics.firstStep();
    const double nan = control::StepMetrics::kNone;
    const std::pair<const char*, double> named[] = {{"overshoot_percent", first ? 100.0 * first->overshoot : nan},
                                                    {"settling_time_s", first ? first->settlingTime : nan},
                                                    {"residual_rms", first ? first->residualRms : nan},
                                                    {"residual_acceleration", metrics.residualAcceleration},
                                                    {"rms_acceleration", metrics.rmsAcceleration}};
    for (const auto& [name, value] : named)
        run(m_conn, "INSERT INTO posicast.metric(session, name, value) VALUES ($1, $2, $3)",
            {id, std::string(name), std::isfinite(value) ? Param{number(value)} : Param{}});
    transaction.commit();
    if (progress)
        progress(s.frameCount, s.frameCount);
    return outcome;
}

std::int64_t LabLibrary::fetch(std::int64_t serverId, const std::string& cachePath, const LabProgress& progress) const
{
    const LabSession lab = get(serverId);
    {
        SessionStore cache(cachePath);
        cache.database().exec("CREATE TABLE IF NOT EXISTS lab_cache(uid TEXT PRIMARY KEY, "
                              "session INTEGER NOT NULL REFERENCES session(id) ON DELETE CASCADE)");
        Statement known(cache.database(), "SELECT session FROM lab_cache WHERE uid = ?1");
        known.bind(1, lab.uid);
        if (known.step())
            return known.integer(0);
    }

    const Result signalRows = run(m_conn, "SELECT id, name, unit, label, rate_hz FROM posicast.signal "
                                          "WHERE session = $1 ORDER BY position", {control::numberText(serverId)});
    const int signalCount = PQntuples(signalRows.get());
    if (signalCount < 1 || text(signalRows.get(), signalCount - 1, 1) != kFlagsSignal)
        throw LabError("session " + control::numberText(serverId) + " on the lab server has no flags signal (damaged)");
    engine::FrameLayout layout;
    layout.sampleRateHz = lab.summary.sampleRateHz;
    for (int k = 0; k + 1 < signalCount; ++k)
        layout.channels.push_back({text(signalRows.get(), k, 1), text(signalRows.get(), k, 2), text(signalRows.get(), k, 3)});
    const auto channels = static_cast<std::size_t>(signalCount - 1);

    SessionInfo info;
    info.name = lab.summary.name;
    info.rig = lab.summary.rig;
    info.rigParamsJson = lab.summary.rigParamsJson;
    info.experimentJson = lab.summary.experimentJson;
    info.appVersion = lab.summary.appVersion;
    info.tags = lab.summary.tags;
    info.notes = lab.summary.notes;
    engine::SpscQueue<engine::Frame> queue(8192);
    Recorder recorder(cachePath, info, layout, queue);
    recorder.start();
    const auto push = [&queue](const engine::Frame& f) {
        while (!queue.push(f))
            std::this_thread::yield();
    };

    // Chunks in tick order, all signals of one t0 together; one row at a time, so that an hour-long
    // session never sits in memory whole. The stream may take longer than the statement timeout on a slow
    // network: it is exempt (in a transaction of its own, which is rolled back: it only reads); the lock
    // timeout holds.
    PgTransaction reading(m_conn);
    run(m_conn, "SET LOCAL statement_timeout = 0");
    const std::string sql = "SELECT s.position, c.t0, c.n, c.samples FROM posicast.chunk c "
                            "JOIN posicast.signal s ON s.id = c.signal WHERE s.session = "
                            + control::numberText(serverId) + " ORDER BY c.t0, s.position";
    if (!PQsendQueryParams(m_conn, sql.c_str(), 0, nullptr, nullptr, nullptr, nullptr, 1) || !PQsetSingleRowMode(m_conn))
        throw LabUnreachable("lab server: " + connectionError(m_conn));
    std::vector<std::vector<double>> group(static_cast<std::size_t>(signalCount));
    std::int64_t groupT0 = -1;
    std::size_t groupSize = 0;
    std::int64_t framesDone = 0;
    std::string failure;
    const auto flushGroup = [&] {
        if (groupT0 < 0)
            return;
        if (groupSize != static_cast<std::size_t>(signalCount))
            throw LabError("session " + control::numberText(serverId) + " on the lab server: the chunk at tick "
                           + control::numberText(groupT0) + " is missing for some signals (damaged)");
        const std::size_t n = group[0].size();
        for (std::size_t i = 0; i < n; ++i) {
            engine::Frame f;
            f.tick = static_cast<std::uint64_t>(groupT0) + i;
            f.channelCount = static_cast<std::uint32_t>(channels);
            for (std::size_t c = 0; c < channels; ++c)
                f.values[c] = group[c][i];
            f.flags = static_cast<std::uint32_t>(group[channels][i]);
            push(f);
        }
        framesDone += static_cast<std::int64_t>(n);
        for (auto& values : group)
            values.clear();
        groupSize = 0;
    };
    const auto readInt = [](const char* p, int bytes) {
        std::uint64_t v = 0;
        for (int b = 0; b < bytes; ++b)
            v = (v << 8) | static_cast<unsigned char>(p[b]);
        return v;
    };
    bool cancelled = false;
    while (PGresult* raw = PQgetResult(m_conn)) {
        const Result r(raw);
        const ExecStatusType status = PQresultStatus(r.get());
        if (status == PGRES_TUPLES_OK)
            continue;
        if (status != PGRES_SINGLE_TUPLE) {
            failure = "lab server: reading samples failed: " + connectionError(m_conn);
            continue;
        }
        if (!failure.empty() || cancelled)
            continue;
        try {
            const auto position = static_cast<std::size_t>(readInt(PQgetvalue(r.get(), 0, 0), 4));
            const auto t0 = static_cast<std::int64_t>(readInt(PQgetvalue(r.get(), 0, 1), 8));
            const auto n = static_cast<std::size_t>(readInt(PQgetvalue(r.get(), 0, 2), 4));
            if (t0 != groupT0) {
                flushGroup();
                groupT0 = t0;
                if (progress && !progress(framesDone, lab.summary.frameCount))
                    cancelled = true;
            }
            if (position >= group.size() || static_cast<std::size_t>(PQgetlength(r.get(), 0, 3)) != n * sizeof(double)
                || (position > 0 && n != group[0].size()))
                throw LabError("session " + control::numberText(serverId) + " on the lab server: a bad chunk at tick "
                               + control::numberText(t0) + " (damaged)");
            decodeSamples(PQgetvalue(r.get(), 0, 3), n, group[position]);
            ++groupSize;
        } catch (const std::exception& e) {
            failure = e.what();
        }
    }
    if (failure.empty() && !cancelled) {
        try {
            flushGroup();
        } catch (const std::exception& e) {
            failure = e.what();
        }
    }
    if (failure.empty() && !cancelled)
        for (const Event& e : [&] {
                 std::vector<Event> events;
                 const Result rows = run(m_conn, "SELECT tick, kind, payload FROM posicast.event WHERE session = $1 "
                                                 "ORDER BY tick, id", {control::numberText(serverId)});
                 for (int row = 0; row < PQntuples(rows.get()); ++row)
                     events.push_back({integer(rows.get(), row, 0), text(rows.get(), row, 1), text(rows.get(), row, 2)});
                 return events;
             }())
            recorder.addEvent(e);
    recorder.stop();
    const std::int64_t cachedId = recorder.sessionId();

    SessionStore cache(cachePath);
    if (!failure.empty() || cancelled || recorder.failed()) {
        cache.remove(cachedId);
        throw LabError(!failure.empty() ? failure
                       : cancelled      ? "fetching session " + control::numberText(serverId) + " was cancelled"
                                        : recorder.errorMessage());
    }
    // The recorder wrote its own times and an end: give the copy the recorded ones.
    Transaction transaction(cache.database());
    Statement times(cache.database(), "UPDATE session SET started_utc = ?2, ended_utc = ?3, end_reason = ?4 WHERE id = ?1");
    times.bind(1, cachedId).bind(2, lab.summary.startedUtc);
    if (lab.summary.endedUtc)
        times.bind(3, *lab.summary.endedUtc);
    else
        times.bindNull(3);
    if (lab.summary.endReason)
        times.bind(4, *lab.summary.endReason);
    else
        times.bindNull(4);
    times.run();
    Statement(cache.database(), "INSERT OR REPLACE INTO lab_cache(uid, session) VALUES (?1, ?2)")
        .bind(1, lab.uid).bind(2, cachedId).run();
    transaction.commit();
    return cachedId;
}

} // namespace posicast::storage
