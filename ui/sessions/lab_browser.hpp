#pragma once
// The lab library: sessions of every bench on the lab's PostgreSQL server, searchable by text, rig, bench,
// user, tag, shaper method and date, with the bench and user of each. Replay, Compare and Export work as in
// the local browser, on a copy fetched into the lab cache; sessions of other benches are read-only (this
// window edits nothing on the server). "Publish" runs the background publisher for this bench's local
// library; an unreachable server shows as a state and publishing tries again later. The list is a page
// of the search (1000 sessions, newest first) with the total shown and Previous/Next to the others.
//
// Usage: (new LabBrowser(serverUrl, localLibraryPath))->show(); an empty URL takes the lab settings.

#include "core/storage/lab_library.hpp"
#include "core/storage/lab_publisher.hpp"
#include "ui/sessions/session_table.hpp"

#include <QWidget>

#include <memory>
#include <vector>

class QLabel;
class QLineEdit;
class QPushButton;

namespace posicast::ui {

class LabBrowser : public QWidget {
    Q_OBJECT
public:
    LabBrowser(const QString& serverUrl, const QString& localLibrary, QWidget* parent = nullptr);
    ~LabBrowser() override;

    // Connects (again) to the server in the URL field and lists; false (with the state shown) if unreachable.
    bool reconnect();
    void reload();
    bool isConnected() const { return m_lab != nullptr; }
    QString stateText() const;
    QTableWidget* table() const { return m_table; }
    QLineEdit* filter(const char* name) const;   // a field of storage::labQuery ("search", "rig", ..., "since", "until")
    void selectRows(const QList<int>& rows);
    // Where fetched sessions are copied (default: storage::defaultLabCachePath()).
    void setCachePath(const QString& path) { m_cachePath = path; }
    // The session being recorded, left alone by the publisher.
    void setRecordingSession(qint64 id);
    // Paging: sessions per page (default 1000), the line that says which ones are shown.
    void setPageSize(int sessions) { m_pageSize = sessions; }
    QString pageText() const;
    void nextPage();
    void previousPage();

public slots:
    void replaySelected();
    void compareSelected();
    void exportSelected();
    void publishLocalSessions();

private:
    void search();   // a filter changed: its first page
    void showDetails();
    void showState(const QString& text, bool problem);
    qint64 fetch(qint64 serverId);   // the id in the cache, 0 after a failure (shown)

    QString m_localLibrary;
    QString m_cachePath;
    std::unique_ptr<storage::LabLibrary> m_lab;
    std::unique_ptr<storage::LabPublisher> m_publisher;
    qint64 m_recording = 0;
    std::vector<storage::LabSession> m_sessions;
    int m_pageSize = 1000;
    std::int64_t m_offset = 0;
    std::int64_t m_total = 0;
    QLabel* m_page = nullptr;
    QPushButton* m_previous = nullptr;
    QPushButton* m_next = nullptr;
    QLineEdit* m_server = nullptr;
    std::vector<std::pair<const char*, QLineEdit*>> m_filters;
    SessionTable* m_table = nullptr;
    QLabel* m_state = nullptr;
    QLabel* m_info = nullptr;
    QPushButton* m_replay = nullptr;
    QPushButton* m_compare = nullptr;
    QPushButton* m_export = nullptr;
    QPushButton* m_publish = nullptr;
};

} // namespace posicast::ui
