#pragma once
// The session library: a searchable list of recorded sessions (newest first, interrupted ones marked,
// calibrations marked with their excitation), the selected session's name, tags and notes to edit, delete
// with confirmation, replay one session or compare two (select both). Replay and Compare open their own
// windows and are also signalled; "Open in Calibrate" (a calibration only) is signalled for the main window,
// which shows it in Tools ▸ Calibrate. The same actions are in the list's context menu.
//
// Usage: (new SessionBrowser(databasePath))->show(); storage::defaultDatabasePath() gives the default.
// A file that is not a Posicast library (or newer, or damaged) shows the reason and is not touched.

#include "core/storage/session_store.hpp"
#include "ui/sessions/session_table.hpp"

#include <QWidget>

#include <memory>

class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;

namespace posicast::ui {

class SessionBrowser : public QWidget {
    Q_OBJECT
public:
    explicit SessionBrowser(const QString& databasePath, QWidget* parent = nullptr);
    ~SessionBrowser() override;

    bool isValid() const { return m_store != nullptr; }
    QString errorText() const { return m_error; }

    void reload();
    void setSearch(const QString& text);
    // Selects the rows of these sessions (the details show the first).
    void selectSessions(const QList<qint64>& ids);
    QList<qint64> selectedSessions() const;
    QTableWidget* table() const { return m_table; }
    QString libraryPath() const { return m_path; }
    QPushButton* openInCalibrateButton() const { return m_calibrate; }

    // The detail editors, for the selected session.
    QLineEdit* nameEdit() const { return m_name; }
    QLineEdit* tagsEdit() const { return m_tags; }
    QPlainTextEdit* notesEdit() const { return m_notes; }

public slots:
    void saveDetails();
    void deleteSelected();   // asks first
    void replaySelected();
    void compareSelected();
    void calibrateSelected();   // one calibration selected: calibrateRequested

signals:
    void replayRequested(qint64 sessionId);
    void compareRequested(qint64 sessionA, qint64 sessionB);
    void calibrateRequested(qint64 sessionId);

private:
    void showDetails();
    void showContextMenu(const QPoint& position);
    bool selectedIsCalibration() const;

    QString m_path;
    std::unique_ptr<storage::SessionStore> m_store;
    QString m_error;
    QLineEdit* m_search = nullptr;
    SessionTable* m_table = nullptr;
    QLineEdit* m_name = nullptr;
    QLineEdit* m_tags = nullptr;
    QPlainTextEdit* m_notes = nullptr;
    QLabel* m_info = nullptr;
    QPushButton* m_save = nullptr;
    QPushButton* m_delete = nullptr;
    QPushButton* m_replay = nullptr;
    QPushButton* m_compare = nullptr;
    QPushButton* m_calibrate = nullptr;
};

} // namespace posicast::ui
