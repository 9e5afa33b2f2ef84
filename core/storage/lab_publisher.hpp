#pragma once
// Publishing local sessions to the lab library. The local library remembers, per session, a stable uid
// (the session's name on every server) and on which lab servers it is published. These marks are two
// tables of their own with their own version in the meta table, not a new schema version: a Posicast that
// does not know them still opens the library.
//
// publishSessions is what `posicast-cli sessions publish` runs; LabPublisher runs it in the background for
// the workbench: it never touches the session being recorded, shows an unreachable server as a state and
// tries again later. Each session goes up in one transaction, so a publisher killed at any moment leaves the
// server with the whole session or none of it, and the next run publishes what is left.

#include "core/storage/lab_library.hpp"

#include <QObject>
#include <QString>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace posicast::storage {

class PublicationLog {
public:
    static constexpr int kVersion = 1;   // meta "lab_publication_version"

    // Creates or migrates the marks (in one transaction). db must be open read-write.
    explicit PublicationLog(Database& db);

    // The session's uid, made and stored the first time it is asked for.
    std::string uidFor(std::int64_t session);
    void markPublished(std::int64_t session, const std::string& labId, std::int64_t serverId);
    std::optional<std::int64_t> publishedAs(std::int64_t session, const std::string& labId) const;
    // Sessions not yet marked as published on labId, oldest first.
    std::vector<std::int64_t> unpublished(const std::string& labId) const;

private:
    Database& m_db;
};

struct PublishResult {
    std::int64_t localId = 0;
    PublishOutcome outcome;
    std::string error;   // why this session was not published; empty when it is on the server
};

// Called with the session being published and its frames done of total; returning false cancels.
using PublishProgress = std::function<bool(std::int64_t localId, std::int64_t framesDone, std::int64_t framesTotal)>;

// Publishes these sessions of the local library (in this order) and marks each one published. A session
// already on the server is only marked. A session that cannot be published (text that is not UTF-8, a
// damaged session, the server refusing it) is left out with its error in its result, and the rest go on.
// Throws LabUnreachable (the server gone or too busy: the rest would fail the same way), LabCancelled, or
// an error of the server or the local library before the first session; sessions published before stay
// published and marked.
std::vector<PublishResult> publishSessions(const std::string& localPath, LabLibrary& lab,
                                           const std::vector<std::int64_t>& sessions, const Publisher& publisher,
                                           const PublishProgress& progress = {});
// The sessions publishSessions(--all) takes: every one not yet marked on this server.
std::vector<std::int64_t> unpublishedSessions(const std::string& localPath, const LabLibrary& lab);

// The login name of the person at this bench (USER, LOGNAME, USERNAME, else the account's name).
std::string currentUserName();

// The background publisher: a thread that publishes what is unpublished now, after publishNow(), and
// every retryInterval after a failure (an unreachable server).
class LabPublisher : public QObject {
    Q_OBJECT
public:
    enum class State { Idle, Publishing, Unreachable, Failed };
    Q_ENUM(State)

    LabPublisher(std::string localPath, std::string serverUrl, Publisher publisher, QObject* parent = nullptr);
    ~LabPublisher() override;   // stops: a session halfway is rolled back on the server

    void setRetryIntervalMs(int ms) { m_retryMs = ms; }
    void start();
    void publishNow();
    // The session being recorded (0: none); it is skipped until it is finished.
    void setRecordingSession(std::int64_t id) { m_recording.store(id); }
    State state() const { return m_state.load(); }

signals:
    void stateChanged(posicast::storage::LabPublisher::State state, const QString& message);
    void progress(qint64 localId, qint64 framesDone, qint64 framesTotal);
    void published(qint64 localId, qint64 serverId, bool alreadyThere);

private:
    void run();
    void setState(State state, const QString& message);

    std::string m_localPath;
    std::string m_serverUrl;
    Publisher m_publisher;
    std::atomic<int> m_retryMs{60000};
    std::atomic<std::int64_t> m_recording{0};
    std::atomic<State> m_state{State::Idle};
    std::mutex m_mutex;
    std::condition_variable m_wake;
    bool m_requested = true;
    bool m_stop = false;
    std::thread m_thread;
};

} // namespace posicast::storage
