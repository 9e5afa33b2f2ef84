#include "core/storage/lab_publisher.hpp"

#include "core/storage/recorder.hpp"
#include "core/control/number_text.hpp"

#include <QUuid>

#include <cstdlib>

#include <pwd.h>
#include <unistd.h>

namespace posicast::storage {

namespace {
constexpr const char* kVersionKey = "lab_publication_version";

// Version 1 of the marks: a uid per session, and per session and server the id it has there.
constexpr const char* kMarks1 = R"sql(
CREATE TABLE lab_uid(
    session INTEGER PRIMARY KEY REFERENCES session(id) ON DELETE CASCADE,
    uid TEXT NOT NULL UNIQUE
);
CREATE TABLE lab_publication(
    session INTEGER NOT NULL REFERENCES session(id) ON DELETE CASCADE,
    lab TEXT NOT NULL,                  -- the server's lab id (LabLibrary::labId)
    server_id INTEGER NOT NULL,
    published_utc TEXT NOT NULL,
    PRIMARY KEY(session, lab)
) WITHOUT ROWID;
)sql";
} // namespace

PublicationLog::PublicationLog(Database& db) : m_db(db)
{
    const auto readVersion = [this] {
        Statement read(m_db, "SELECT value FROM meta WHERE key = ?1");
        read.bind(1, std::string_view(kVersionKey));
        const int version = read.step() ? std::stoi(read.text(0)) : 0;
        if (version > kVersion)
            throw DatabaseError("session database '" + m_db.path() + "' has publication marks of version "
                                + control::numberText(version) + "; this Posicast knows up to " + control::numberText(kVersion));
        return version;
    };
    if (readVersion() == kVersion)
        return;
    // Several publishers of one library at once: the write transaction lets one make the marks; the
    // others, reading the version again inside theirs, find them made.
    Transaction transaction(m_db);
    const int version = readVersion();
    if (version == kVersion)
        return;
    if (version < 1)
        m_db.exec(kMarks1);
    Statement(m_db, "INSERT OR REPLACE INTO meta(key, value) VALUES (?1, ?2)")
        .bind(1, std::string_view(kVersionKey)).bind(2, control::numberText(kVersion)).run();
    transaction.commit();
}

std::string PublicationLog::uidFor(std::int64_t session)
{
    // The first publisher to store one wins; every other, at the same moment or later, reads that one.
    Statement(m_db, "INSERT OR IGNORE INTO lab_uid(session, uid) VALUES (?1, ?2)")
        .bind(1, session).bind(2, QUuid::createUuid().toString(QUuid::WithoutBraces).toStdString()).run();
    Statement known(m_db, "SELECT uid FROM lab_uid WHERE session = ?1");
    known.bind(1, session);
    known.step();
    return known.text(0);
}

void PublicationLog::markPublished(std::int64_t session, const std::string& labId, std::int64_t serverId)
{
    Statement(m_db, "INSERT OR REPLACE INTO lab_publication(session, lab, server_id, published_utc) "
                    "VALUES (?1, ?2, ?3, ?4)")
        .bind(1, session).bind(2, labId).bind(3, serverId).bind(4, utcNow()).run();
}

std::optional<std::int64_t> PublicationLog::publishedAs(std::int64_t session, const std::string& labId) const
{
    Statement row(m_db, "SELECT server_id FROM lab_publication WHERE session = ?1 AND lab = ?2");
    row.bind(1, session).bind(2, labId);
    if (!row.step())
        return std::nullopt;
    return row.integer(0);
}

std::vector<std::int64_t> PublicationLog::unpublished(const std::string& labId) const
{
    Statement rows(m_db, "SELECT id FROM session WHERE NOT EXISTS (SELECT 1 FROM lab_publication p "
                         "WHERE p.session = session.id AND p.lab = ?1) ORDER BY started_utc, id");
    rows.bind(1, labId);
    std::vector<std::int64_t> ids;
    while (rows.step())
        ids.push_back(rows.integer(0));
    return ids;
}

std::vector<PublishResult> publishSessions(const std::string& localPath, LabLibrary& lab,
                                           const std::vector<std::int64_t>& sessions, const Publisher& publisher,
                                           const PublishProgress& progress)
{
    const std::string labId = lab.labId();
    SessionStore store(localPath);
    PublicationLog log(store.database());
    std::vector<PublishResult> results;
    for (const std::int64_t id : sessions) {
        PublishResult result{id, {}, {}};
        try {
            const std::string uid = log.uidFor(id);
            const SessionReader reader(localPath, id);
            result.outcome = lab.publish(reader, uid, publisher, [&](std::int64_t done, std::int64_t total) {
                return !progress || progress(id, done, total);
            });
            // Killed here, the next run finds the uid on the server and only writes this mark.
            if (!result.outcome.byAnother)
                log.markPublished(id, labId, result.outcome.serverId);
        } catch (const LabUnreachable&) {
            throw;
        } catch (const LabCancelled&) {
            throw;
        } catch (const std::exception& e) {
            result.error = e.what();
        }
        results.push_back(result);
    }
    return results;
}

std::vector<std::int64_t> unpublishedSessions(const std::string& localPath, const LabLibrary& lab)
{
    SessionStore store(localPath);
    return PublicationLog(store.database()).unpublished(lab.labId());
}

std::string currentUserName()
{
    for (const char* variable : {"USER", "LOGNAME", "USERNAME"})
        if (const char* value = std::getenv(variable); value && *value)
            return value;
    if (const passwd* entry = getpwuid(getuid()); entry && entry->pw_name)
        return entry->pw_name;
    return "unknown";
}

LabPublisher::LabPublisher(std::string localPath, std::string serverUrl, Publisher publisher, QObject* parent)
    : QObject(parent), m_localPath(std::move(localPath)), m_serverUrl(std::move(serverUrl)),
      m_publisher(std::move(publisher))
{
}

LabPublisher::~LabPublisher()
{
    disconnect();   // the thread's last signals (a cancelled session) reach no one
    {
        const std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_all();
    if (m_thread.joinable())
        m_thread.join();
}

void LabPublisher::start()
{
    if (!m_thread.joinable())
        m_thread = std::thread([this] { run(); });
}

void LabPublisher::publishNow()
{
    {
        const std::lock_guard lock(m_mutex);
        m_requested = true;
    }
    m_wake.notify_all();
}

void LabPublisher::setState(State state, const QString& message)
{
    m_state.store(state);
    emit stateChanged(state, message);
}

void LabPublisher::run()
{
    for (;;) {
        {
            std::unique_lock lock(m_mutex);
            const bool retry = m_state.load() == State::Unreachable || m_state.load() == State::Failed;
            m_wake.wait_for(lock, std::chrono::milliseconds(retry ? m_retryMs.load() : 24 * 3600 * 1000),
                            [this] { return m_stop || m_requested; });
            if (m_stop)
                return;
            m_requested = false;
        }
        try {
            LabLibrary lab(m_serverUrl);
            std::vector<std::int64_t> todo = unpublishedSessions(m_localPath, lab);
            std::erase(todo, m_recording.load());
            if (!todo.empty())
                setState(State::Publishing, tr("Publishing %1 sessions to %2").arg(todo.size())
                                                .arg(QString::fromStdString(lab.serverDescription())));
            const auto results = publishSessions(m_localPath, lab, todo, m_publisher, [this](std::int64_t id, std::int64_t done, std::int64_t total) {
                emit progress(id, done, total);
                const std::lock_guard lock(m_mutex);
                return !m_stop;
            });
            const PublishResult* failed = nullptr;
            for (const PublishResult& r : results) {
                if (!r.error.empty())
                    failed = failed ? failed : &r;
                else if (!r.outcome.byAnother)
                    emit published(r.localId, r.outcome.serverId, r.outcome.alreadyThere);
            }
            if (failed)
                setState(State::Failed, tr("Session %1 was not published (the others were): %2")
                                            .arg(failed->localId).arg(QString::fromStdString(failed->error)));
            else
                setState(State::Idle, tr("Every session is published to %1").arg(QString::fromStdString(lab.serverDescription())));
        } catch (const LabUnreachable& e) {
            setState(State::Unreachable, tr("Lab server unreachable, publishing again in %1 s: %2")
                                             .arg(m_retryMs.load() / 1000).arg(QString::fromUtf8(e.what())));
        } catch (const std::exception& e) {
            setState(State::Failed, tr("Publishing stopped: %1").arg(QString::fromUtf8(e.what())));
        }
    }
}

} // namespace posicast::storage
