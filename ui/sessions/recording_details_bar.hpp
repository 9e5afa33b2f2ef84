#pragma once
// The name, tags and notes of a recording, asked for without a dialog: a strip above the plots that shows
// while a recording is chosen for the next run and while one runs. Edits are sent as they are finished
// (Enter or leaving a field) and go to the session at once while it records; the rig is never held up.
// Afterwards the session browser edits the same fields.

#include "ui/workbench/workbench.hpp"

#include <QFrame>

class QLabel;
class QLineEdit;
class QToolButton;

namespace posicast::ui {

class RecordingDetailsBar : public QFrame {
    Q_OBJECT
public:
    explicit RecordingDetailsBar(Workbench* workbench, QWidget* parent = nullptr);

    QLineEdit* nameEdit() const { return m_name; }
    QLineEdit* tagsEdit() const { return m_tags; }
    QLineEdit* notesEdit() const { return m_notes; }

    // Tags as typed: comma separated, each trimmed, empty ones left out.
    static QStringList parseTags(const QString& text);

public slots:
    // Shows the strip (even when it was closed) and puts the cursor in the name.
    void ask();
    // Follows the workbench: shown while a recording is chosen or runs (unless closed), with its details.
    void follow();

private:
    void sendDetails();

    Workbench* m_workbench;
    QLabel* m_title;
    QLineEdit* m_name;
    QLineEdit* m_tags;
    QLineEdit* m_notes;
    QToolButton* m_close;
    bool m_closed = false;       // closed by the operator: stays hidden until the next recording starts
    bool m_wasRecording = false;
};

} // namespace posicast::ui
