#include "core/storage/session_store.hpp"

#include "core/storage/session_reader.hpp"
#include "core/control/number_text.hpp"

#include <QDir>
#include <QSettings>
#include <QStandardPaths>

namespace posicast::storage {

namespace {
constexpr const char* kSummaryColumns =
    "SELECT id, name, started_utc, ended_utc, end_reason, rig, rig_params, experiment, app_version, "
    "sample_rate_hz, notes, first_tick, last_tick, frame_count FROM session ";

// An integer column of the session table, refused (as damage) outside [lo, hi] before any arithmetic.
std::int64_t checkedInteger(const Database& db, std::int64_t session, const char* column, std::int64_t value,
                            std::int64_t lo, std::int64_t hi)
{
    if (value < lo || value > hi)
        db.fail("session " + control::numberText(session) + " has " + column + " = " + control::numberText(value)
                + ", outside [" + control::numberText(lo) + ", " + control::numberText(hi) + "] (damaged)");
    return value;
}

SessionSummary summaryFromRow(const Database& db, const Statement& row)
{
    SessionSummary s;
    s.id = row.integer(0);
    s.name = row.text(1);
    s.startedUtc = row.text(2);
    if (!row.isNull(3))
        s.endedUtc = row.text(3);
    if (!row.isNull(4))
        s.endReason = row.text(4);
    s.rig = row.text(5);
    s.rigParamsJson = row.text(6);
    s.experimentJson = row.text(7);
    s.appVersion = row.text(8);
    s.sampleRateHz = row.real(9);
    if (!(s.sampleRateHz > 0.0 && s.sampleRateHz <= kMaxSampleRateHz))
        db.fail("session " + control::numberText(s.id) + " has sample_rate_hz = " + control::numberText(s.sampleRateHz)
                + ", outside (0, " + control::numberText(kMaxSampleRateHz) + "] (damaged)");
    s.notes = row.text(10);
    if (row.isNull(11) != row.isNull(12))
        db.fail("session " + control::numberText(s.id) + " has only one of first_tick and last_tick (damaged)");
    if (!row.isNull(11)) {
        s.firstTick = checkedInteger(db, s.id, "first_tick", row.integer(11), 0, kMaxTick);
        s.lastTick = checkedInteger(db, s.id, "last_tick", row.integer(12), *s.firstTick, kMaxTick);
    }
    const std::int64_t span = s.firstTick ? *s.lastTick - *s.firstTick + 1 : 0;
    s.frameCount = checkedInteger(db, s.id, "frame_count", row.integer(13), 0, span);
    Statement tags(db, "SELECT name FROM tag WHERE session = ?1 ORDER BY name");
    tags.bind(1, s.id);
    while (tags.step())
        s.tags.push_back(tags.text(0));
    return s;
}

constexpr const char* kSettingsKey = "storage/databasePath";
} // namespace

double SessionSummary::durationS() const
{
    if (!firstTick || !lastTick || sampleRateHz <= 0.0)
        return 0.0;
    return (static_cast<double>(*lastTick) - static_cast<double>(*firstTick)) / sampleRateHz;
}

SessionSummary readSummary(const Database& db, std::int64_t id)
{
    Statement row(db, (std::string(kSummaryColumns) + "WHERE id = ?1").c_str());
    row.bind(1, id);
    if (!row.step())
        throw NoSuchSession("there is no session " + control::numberText(id) + " in '" + db.path() + "'");
    return summaryFromRow(db, row);
}

SessionStore::SessionStore(const std::string& path, Database::Mode mode) : m_db(path, mode) {}

std::vector<SessionSummary> SessionStore::list(const std::string& search) const
{
    if (m_db.schemaVersion() < 2)
        return {}; // a new library, read-only: no session table yet
    Statement rows(m_db, (std::string(kSummaryColumns)
                          + "WHERE ?1 = '' OR instr(lower(name || ' ' || rig || ' ' || notes), lower(?1)) > 0 "
                            "OR EXISTS (SELECT 1 FROM tag WHERE tag.session = session.id "
                            "AND instr(lower(tag.name), lower(?1)) > 0) "
                            "ORDER BY started_utc DESC, id DESC").c_str());
    rows.bind(1, search);
    std::vector<SessionSummary> all;
    while (rows.step())
        all.push_back(summaryFromRow(m_db, rows));
    return all;
}

SessionSummary SessionStore::get(std::int64_t id) const
{
    return readSummary(m_db, id);
}

void SessionStore::requireSession(std::int64_t id) const
{
    Statement exists(m_db, "SELECT 1 FROM session WHERE id = ?1");
    exists.bind(1, id);
    if (!exists.step())
        throw NoSuchSession("there is no session " + control::numberText(id) + " in '" + m_db.path() + "'");
}

void SessionStore::rename(std::int64_t id, const std::string& name)
{
    requireSession(id);
    Statement(m_db, "UPDATE session SET name = ?2 WHERE id = ?1").bind(1, id).bind(2, name).run();
}

void SessionStore::setNotes(std::int64_t id, const std::string& notes)
{
    requireSession(id);
    Statement(m_db, "UPDATE session SET notes = ?2 WHERE id = ?1").bind(1, id).bind(2, notes).run();
}

void SessionStore::setTags(std::int64_t id, const std::vector<std::string>& tags)
{
    requireSession(id);
    Transaction transaction(m_db);
    replaceTags(m_db, id, tags);
    transaction.commit();
}

void replaceTags(const Database& db, std::int64_t session, const std::vector<std::string>& tags)
{
    Statement(db, "DELETE FROM tag WHERE session = ?1").bind(1, session).run();
    Statement insert(db, "INSERT OR IGNORE INTO tag(session, name) VALUES (?1, ?2)");
    for (const std::string& tag : tags)
        if (!tag.empty())
            insert.bind(1, session).bind(2, tag).run();
}

void SessionStore::addEvent(std::int64_t id, const Event& event)
{
    requireSession(id);
    Statement(m_db, "INSERT INTO event(session, tick, kind, payload) VALUES (?1, ?2, ?3, ?4)")
        .bind(1, id).bind(2, event.tick).bind(3, event.kind).bind(4, event.payloadJson).run();
}

void SessionStore::remove(std::int64_t id)
{
    requireSession(id);
    Transaction transaction(m_db);
    Statement(m_db, "DELETE FROM session WHERE id = ?1").bind(1, id).run(); // cascades (foreign_keys=ON)
    transaction.commit();
}

std::string defaultDatabasePath()
{
    const QString configured = QSettings().value(QLatin1String(kSettingsKey)).toString();
    if (!configured.isEmpty())
        return configured.toStdString();
    const QString folder = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    QDir().mkpath(folder);
    return QDir(folder).filePath(QStringLiteral("sessions.posicast")).toStdString();
}

void setDefaultDatabasePath(const std::string& path)
{
    QSettings settings;
    if (path.empty())
        settings.remove(QLatin1String(kSettingsKey));
    else
        settings.setValue(QLatin1String(kSettingsKey), QString::fromStdString(path));
}

} // namespace posicast::storage
