#include "ui/sessions/recording_details_bar.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QToolButton>

namespace posicast::ui {

RecordingDetailsBar::RecordingDetailsBar(Workbench* workbench, QWidget* parent) : QFrame(parent), m_workbench(workbench)
{
    setObjectName(QStringLiteral("recordingDetailsBar"));
    setFrameShape(QFrame::StyledPanel);
    setStyleSheet(QStringLiteral("#recordingDetailsBar { background: #fdecea; }"));
    m_title = new QLabel(this);
    m_name = new QLineEdit(this);
    m_name->setObjectName(QStringLiteral("recordingName"));
    m_name->setToolTip(tr("The session's name in the library (empty: rig, method, date and time)"));
    m_tags = new QLineEdit(this);
    m_tags->setObjectName(QStringLiteral("recordingTags"));
    m_tags->setPlaceholderText(tr("comma separated"));
    m_tags->setToolTip(tr("Tags to find the session by; they stay for the next recording"));
    m_notes = new QLineEdit(this);
    m_notes->setObjectName(QStringLiteral("recordingNotes"));
    m_notes->setPlaceholderText(tr("what is being tried"));
    m_close = new QToolButton(this);
    m_close->setText(QStringLiteral("✕"));
    m_close->setToolTip(tr("Hide until the next recording (Sessions > Name the recording (Ctrl+Shift+N) shows it again)"));
    m_close->setAutoRaise(true);
    connect(m_close, &QToolButton::clicked, this, [this] {
        m_closed = true;
        hide();
    });
    for (QLineEdit* edit : {m_name, m_tags, m_notes})
        connect(edit, &QLineEdit::editingFinished, this, &RecordingDetailsBar::sendDetails);

    auto* nameLabel = new QLabel(tr("Name:"), this);
    nameLabel->setBuddy(m_name);
    auto* tagsLabel = new QLabel(tr("Tags:"), this);
    tagsLabel->setBuddy(m_tags);
    auto* notesLabel = new QLabel(tr("Notes:"), this);
    notesLabel->setBuddy(m_notes);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(6, 2, 2, 2);
    layout->addWidget(m_title);
    layout->addWidget(nameLabel);
    layout->addWidget(m_name, 3);
    layout->addWidget(tagsLabel);
    layout->addWidget(m_tags, 2);
    layout->addWidget(notesLabel);
    layout->addWidget(m_notes, 4);
    layout->addWidget(m_close);

    connect(workbench, &Workbench::recordNextRunChanged, this, &RecordingDetailsBar::follow);
    connect(workbench, &Workbench::recordingChanged, this, &RecordingDetailsBar::follow);
    connect(workbench, &Workbench::recordingDetailsChanged, this, &RecordingDetailsBar::follow);
    follow();
}

QStringList RecordingDetailsBar::parseTags(const QString& text)
{
    QStringList tags;
    for (const QString& t : text.split(QLatin1Char(','), Qt::SkipEmptyParts))
        if (!t.trimmed().isEmpty())
            tags << t.trimmed();
    return tags;
}

void RecordingDetailsBar::ask()
{
    m_closed = false;
    follow();
    show();
    m_name->setFocus(Qt::ShortcutFocusReason);
    m_name->selectAll();
}

void RecordingDetailsBar::follow()
{
    const storage::Recorder* recorder = m_workbench->recorder();
    const bool recording = recorder != nullptr;
    if (recording && !m_wasRecording)
        m_closed = false;   // each recording asks again
    m_wasRecording = recording;
    const bool chosen = m_workbench->recordNextRun() || m_workbench->recordEveryRun();
    if (recording)
        m_title->setText(tr("<b style='color:#c62828'>● REC</b> session %1").arg(recorder->sessionId()));
    else
        m_title->setText(tr("Next recording"));
    const Workbench::RecordingDetails d = m_workbench->recordingDetails();
    // An edit under way (typed, not yet sent) is not overwritten.
    if (!m_name->isModified())
        m_name->setText(d.name);
    if (!m_tags->isModified())
        m_tags->setText(d.tags.join(QStringLiteral(", ")));
    if (!m_notes->isModified())
        m_notes->setText(d.notes);
    m_name->setPlaceholderText(recording ? QString() : tr("rig, method, date and time"));
    setVisible((recording || chosen) && !m_closed);
}

void RecordingDetailsBar::sendDetails()
{
    m_workbench->setRecordingDetails({m_name->text().trimmed(), m_notes->text(), parseTags(m_tags->text())});
    for (QLineEdit* edit : {m_name, m_tags, m_notes})
        edit->setModified(false);
    if (m_workbench->recorder())
        m_name->setText(m_workbench->recordingDetails().name);   // an emptied name is the session's default again
}

} // namespace posicast::ui
