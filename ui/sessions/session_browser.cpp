#include "ui/sessions/session_browser.hpp"

#include "core/storage/calibration_session.hpp"
#include "core/storage/session_reader.hpp"
#include "ui/sessions/compare_window.hpp"
#include "ui/sessions/replay_window.hpp"
#include "ui/sessions/session_table.hpp"
#include "ui/workbench/locale_number.hpp"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>

namespace posicast::ui {

namespace {
constexpr int kCalibrationRole = Qt::UserRole + 1;   // on the name cell: the session is a calibration

QString excitationKindText(ident::ExcitationKind kind)
{
    switch (kind) {
    case ident::ExcitationKind::Sweep: return SessionBrowser::tr("sine sweep");
    case ident::ExcitationKind::Multisine: return SessionBrowser::tr("multisine");
    case ident::ExcitationKind::Pulses: return SessionBrowser::tr("pulse train");
    }
    return {};
}

// What the details say of a calibration's excitation (read from its events).
QString calibrationText(const QString& libraryPath, const storage::SessionSummary& s)
{
    try {
        const storage::SessionReader reader(libraryPath.toStdString(), s.id);
        const std::optional<ident::ExcitationSettings> e = storage::recordedExcitation(s, reader.events());
        if (!e)
            return SessionBrowser::tr("Calibration, recorded without its excitation (an older version): Calibrate "
                                      "identifies it over the band set there.");
        return SessionBrowser::tr("Calibration: %1, %2 to %3 Hz, %4 s, amplitude %5")
            .arg(excitationKindText(e->kind), localeNumber(e->fromHz, 'g', 3), localeNumber(e->toHz, 'g', 3),
                 localeNumber(e->durationS, 'f', 0), localeNumber(e->amplitude, 'g', 3));
    } catch (const std::exception& e) {
        return SessionBrowser::tr("Calibration: %1").arg(QString::fromUtf8(e.what()));
    }
}
} // namespace

SessionBrowser::SessionBrowser(const QString& databasePath, QWidget* parent) : QWidget(parent), m_path(databasePath)
{
    setWindowTitle(tr("Sessions — %1").arg(databasePath));
    auto* layout = new QVBoxLayout(this);
    try {
        m_store = std::make_unique<storage::SessionStore>(databasePath.toStdString());
    } catch (const std::exception& e) {
        m_error = tr("Cannot open the session library: %1").arg(QString::fromUtf8(e.what()));
        auto* label = new QLabel(m_error);
        label->setWordWrap(true);
        layout->addWidget(label);
        return;
    }
    m_search = new QLineEdit;
    m_search->setPlaceholderText(tr("Search name, rig, notes, tags"));
    m_search->setClearButtonEnabled(true);
    connect(m_search, &QLineEdit::textChanged, this, &SessionBrowser::reload);

    m_table = new SessionTable({tr("Name"), tr("Started (UTC)"), tr("Rig"), tr("Duration [s]"), tr("Status"), tr("Kind"),
                                tr("Tags")});
    m_table->horizontalHeader()->setStretchLastSection(true);
    connect(m_table, &QTableWidget::itemSelectionChanged, this, &SessionBrowser::showDetails);
    connect(m_table, &QTableWidget::cellDoubleClicked, this, &SessionBrowser::replaySelected);
    m_table->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(m_table, &QWidget::customContextMenuRequested, this, &SessionBrowser::showContextMenu);

    m_name = new QLineEdit;
    m_tags = new QLineEdit;
    m_tags->setPlaceholderText(tr("comma separated"));
    m_notes = new QPlainTextEdit;
    m_info = new QLabel;
    m_info->setWordWrap(true);
    m_info->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_save = new QPushButton(tr("Save"));
    m_delete = new QPushButton(tr("Delete…"));
    m_replay = new QPushButton(tr("Replay"));
    m_compare = new QPushButton(tr("Compare two"));
    m_compare->setToolTip(tr("Select two sessions to compare them"));
    m_calibrate = new QPushButton(tr("Open in Calibrate"));
    m_calibrate->setObjectName(QStringLiteral("openInCalibrate"));
    connect(m_save, &QPushButton::clicked, this, &SessionBrowser::saveDetails);
    connect(m_delete, &QPushButton::clicked, this, &SessionBrowser::deleteSelected);
    connect(m_replay, &QPushButton::clicked, this, &SessionBrowser::replaySelected);
    connect(m_compare, &QPushButton::clicked, this, &SessionBrowser::compareSelected);
    connect(m_calibrate, &QPushButton::clicked, this, &SessionBrowser::calibrateSelected);

    auto* form = new QFormLayout;
    form->addRow(tr("Name"), m_name);
    form->addRow(tr("Tags"), m_tags);
    form->addRow(tr("Notes"), m_notes);
    auto* buttons = new QHBoxLayout;
    for (QPushButton* b : {m_save, m_delete, m_replay, m_compare, m_calibrate})
        buttons->addWidget(b);
    auto* details = new QWidget;
    auto* detailsLayout = new QVBoxLayout(details);
    detailsLayout->addLayout(form);
    detailsLayout->addWidget(m_info);
    detailsLayout->addLayout(buttons);

    auto* left = new QWidget;
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->addWidget(m_search);
    leftLayout->addWidget(m_table);
    auto* splitter = new QSplitter;
    splitter->addWidget(left);
    splitter->addWidget(details);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);
    layout->addWidget(splitter);
    connect(this, &SessionBrowser::replayRequested, this, [this](qint64 id) { ReplayWindow::open(m_path, id); });
    connect(this, &SessionBrowser::compareRequested, this, [this](qint64 a, qint64 b) { CompareWindow::open(m_path, a, b); });
    resize(1000, 520);
    reload();
}

SessionBrowser::~SessionBrowser() = default;

void SessionBrowser::reload()
{
    if (!m_store)
        return;
    const QList<qint64> keep = selectedSessions();
    std::vector<storage::SessionSummary> sessions;
    try {
        sessions = m_store->list(m_search->text().toStdString());
    } catch (const std::exception& e) {
        m_info->setText(QString::fromUtf8(e.what()));
    }
    m_table->setRowCount(static_cast<int>(sessions.size()));
    for (int row = 0; row < static_cast<int>(sessions.size()); ++row) {
        const storage::SessionSummary& s = sessions[static_cast<std::size_t>(row)];
        const bool calibration = storage::isCalibration(s);
        const QStringList cells = {QString::fromStdString(s.name), QString::fromStdString(s.startedUtc).left(19),
                                   QString::fromStdString(s.rig), localeNumber(s.durationS(), 'f', 1),
                                   SessionTable::statusText(s), calibration ? tr("calibration") : QString(),
                                   SessionTable::listText(s.tags)};
        for (QTableWidgetItem* item : m_table->setSessionRow(row, cells, s.id)) {
            item->setData(kCalibrationRole, calibration);
            if (s.interrupted() || s.endReason)
                item->setForeground(QColor(170, 90, 0));
        }
    }
    m_table->resizeColumnsToContents();
    selectSessions(keep);
    showDetails();
}

void SessionBrowser::setSearch(const QString& text)
{
    if (m_search)
        m_search->setText(text);
}

void SessionBrowser::selectSessions(const QList<qint64>& ids)
{
    if (!m_table)
        return;
    m_table->clearSelection();
    for (int row = 0; row < m_table->rowCount(); ++row)
        if (ids.contains(m_table->sessionId(row)))
            m_table->selectionModel()->select(m_table->model()->index(row, 0),
                                              QItemSelectionModel::Select | QItemSelectionModel::Rows);
}

QList<qint64> SessionBrowser::selectedSessions() const
{
    QList<qint64> ids;
    if (!m_table)
        return ids;
    for (const qint64 id : m_table->selectedSessionIds())
        ids << id;
    std::sort(ids.begin(), ids.end());
    return ids;
}

void SessionBrowser::showDetails()
{
    const QList<qint64> ids = selectedSessions();
    const bool one = ids.size() == 1;
    for (QWidget* w : std::initializer_list<QWidget*>{m_name, m_tags, m_notes, m_save, m_replay})
        w->setEnabled(one);
    m_delete->setEnabled(!ids.isEmpty());
    m_compare->setEnabled(ids.size() == 2);
    m_calibrate->setEnabled(selectedIsCalibration());
    m_calibrate->setToolTip(m_calibrate->isEnabled()
                                ? tr("Show this calibration's modes and shapers in Tools ▸ Calibrate")
                                : tr("Only a calibration (recorded by Tools ▸ Calibrate or posicast-cli calibrate --record) "
                                     "opens in Calibrate: select one"));
    if (!one) {
        m_name->clear();
        m_tags->clear();
        m_notes->clear();
        m_info->setText(ids.isEmpty() ? tr("Select a session.") : tr("%1 sessions selected.").arg(ids.size()));
        return;
    }
    try {
        const storage::SessionSummary s = m_store->get(ids.first());
        m_name->setText(QString::fromStdString(s.name));
        m_tags->setText(SessionTable::listText(s.tags));
        m_notes->setPlainText(QString::fromStdString(s.notes));
        QString info = tr("Session %1, %2 at %3 Hz, %4 frames, app %5\nrig parameters %6\nexperiment %7")
                           .arg(s.id).arg(QString::fromStdString(s.rig)).arg(s.sampleRateHz).arg(s.frameCount)
                           .arg(QString::fromStdString(s.appVersion), QString::fromStdString(s.rigParamsJson),
                                QString::fromStdString(s.experimentJson));
        if (s.interrupted())
            info += QLatin1Char('\n') + tr("Interrupted: the recording ended without writing its end; everything committed is readable.");
        if (s.endReason)
            info += QLatin1Char('\n') + QString::fromStdString(*s.endReason);
        if (storage::isCalibration(s))
            info += QLatin1Char('\n') + calibrationText(m_path, s);
        m_info->setText(info);
    } catch (const std::exception& e) {
        m_info->setText(QString::fromUtf8(e.what()));
    }
}

void SessionBrowser::saveDetails()
{
    const QList<qint64> ids = selectedSessions();
    if (ids.size() != 1)
        return;
    std::vector<std::string> tags;
    for (const QString& t : m_tags->text().split(QLatin1Char(','), Qt::SkipEmptyParts))
        if (!t.trimmed().isEmpty())
            tags.push_back(t.trimmed().toStdString());
    try {
        m_store->rename(ids.first(), m_name->text().trimmed().toStdString());
        m_store->setTags(ids.first(), tags);
        m_store->setNotes(ids.first(), m_notes->toPlainText().toStdString());
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Saving failed"), QString::fromUtf8(e.what()));
    }
    reload();
}

void SessionBrowser::deleteSelected()
{
    const QList<qint64> ids = selectedSessions();
    if (ids.isEmpty())
        return;
    QStringList names;
    for (const qint64 id : ids)
        names << tr("%1 \"%2\"").arg(id).arg(QString::fromStdString(m_store->get(id).name));
    const auto answer = QMessageBox::question(
        this, tr("Delete sessions"),
        tr("Delete with all samples and events? This cannot be undone.\n\n%1").arg(names.join(QLatin1Char('\n'))),
        QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel);
    if (answer != QMessageBox::Yes)
        return;
    try {
        for (const qint64 id : ids)
            m_store->remove(id);
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Deleting failed"), QString::fromUtf8(e.what()));
    }
    reload();
}

void SessionBrowser::replaySelected()
{
    const QList<qint64> ids = selectedSessions();
    if (!ids.isEmpty())
        emit replayRequested(ids.first());
}

void SessionBrowser::compareSelected()
{
    const QList<qint64> ids = selectedSessions();
    if (ids.size() == 2)
        emit compareRequested(ids[0], ids[1]);
}

bool SessionBrowser::selectedIsCalibration() const
{
    const QList<QModelIndex> rows = m_table->selectionModel()->selectedRows();
    return rows.size() == 1 && m_table->item(rows.first().row(), 0)->data(kCalibrationRole).toBool();
}

void SessionBrowser::calibrateSelected()
{
    if (selectedIsCalibration())
        emit calibrateRequested(selectedSessions().first());
}

void SessionBrowser::showContextMenu(const QPoint& position)
{
    const int row = m_table->rowAt(position.y());
    if (row < 0)
        return;
    if (!m_table->selectionModel()->isRowSelected(row, QModelIndex()))
        selectSessions({m_table->sessionId(row)});
    QMenu menu(this);
    // The buttons' actions, enabled as they are.
    for (QPushButton* button : {m_replay, m_calibrate, m_compare, m_delete}) {
        QAction* action = menu.addAction(button->text());
        connect(action, &QAction::triggered, button, &QPushButton::click);
        action->setEnabled(button->isEnabled());
        action->setToolTip(button->toolTip());
    }
    menu.setToolTipsVisible(true);
    menu.exec(m_table->viewport()->mapToGlobal(position));
}

} // namespace posicast::ui
