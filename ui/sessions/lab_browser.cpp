#include "ui/sessions/lab_browser.hpp"

#include "ui/sessions/session_export.hpp"
#include "ui/sessions/compare_window.hpp"
#include "ui/sessions/replay_window.hpp"
#include "ui/sessions/session_table.hpp"
#include "ui/workbench/locale_number.hpp"

#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace posicast::ui {

namespace {
enum Column { kName, kStarted, kBench, kUser, kRig, kMethod, kDuration, kStatus, kTags, kRmsAcc };

double metricValue(const storage::LabSession& s, const char* name)
{
    for (const auto& [n, v] : s.metrics)
        if (n == name)
            return v;
    return std::nan("");
}
} // namespace

LabBrowser::LabBrowser(const QString& serverUrl, const QString& localLibrary, QWidget* parent)
    : QWidget(parent), m_localLibrary(localLibrary), m_cachePath(QString::fromStdString(storage::defaultLabCachePath()))
{
    setWindowTitle(tr("Lab library"));
    auto* layout = new QVBoxLayout(this);

    const storage::LabServerSettings settings = storage::labServerSettings();
    m_server = new QLineEdit(!serverUrl.isEmpty() ? serverUrl
                             : settings.isSet()   ? QString::fromStdString(settings.url())
                                                  : QString());
    m_server->setPlaceholderText(tr("postgresql://bench1@labserver/posicast"));
    m_server->setToolTip(tr("A PostgreSQL URL or connection string. The password comes from ~/.pgpass or PGPASSWORD; "
                            "Posicast never stores it."));
    auto* connectButton = new QPushButton(tr("Connect"));
    connect(connectButton, &QPushButton::clicked, this, &LabBrowser::reconnect);
    m_state = new QLabel;
    m_state->setWordWrap(true);
    auto* serverRow = new QHBoxLayout;
    serverRow->addWidget(new QLabel(tr("Server")));
    serverRow->addWidget(m_server, 1);
    serverRow->addWidget(connectButton);

    auto* filters = new QGridLayout;
    const std::pair<const char*, QString> fields[] = {
        {"search", tr("Search")}, {"rig", tr("Rig")}, {"bench", tr("Bench")}, {"user", tr("User")},
        {"tag", tr("Tag")}, {"method", tr("Method")}, {"since", tr("From (UTC)")}, {"until", tr("Before (UTC)")}};
    int column = 0;
    for (const auto& [key, label] : fields) {
        auto* edit = new QLineEdit;
        edit->setClearButtonEnabled(true);
        if (std::string_view(key) == "since" || std::string_view(key) == "until")
            edit->setPlaceholderText(tr("YYYY-MM-DD"));
        connect(edit, &QLineEdit::editingFinished, this, &LabBrowser::search);
        m_filters.emplace_back(key, edit);
        filters->addWidget(new QLabel(label), 0, column);
        filters->addWidget(edit, 1, column++);
    }

    m_table = new SessionTable({tr("Name"), tr("Started (UTC)"), tr("Bench"), tr("User"), tr("Rig"), tr("Method"),
                                tr("Duration [s]"), tr("Status"), tr("Tags"), tr("RMS acc")});
    connect(m_table, &QTableWidget::itemSelectionChanged, this, &LabBrowser::showDetails);
    connect(m_table, &QTableWidget::cellDoubleClicked, this, &LabBrowser::replaySelected);

    m_info = new QLabel;
    m_info->setWordWrap(true);
    m_info->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_info->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    m_info->setMinimumWidth(360);
    m_replay = new QPushButton(tr("Replay"));
    m_compare = new QPushButton(tr("Compare two"));
    m_compare->setToolTip(tr("Select two sessions to compare them"));
    m_export = new QPushButton(tr("Export…"));
    m_publish = new QPushButton(tr("Publish this bench's sessions"));
    m_publish->setToolTip(tr("Uploads every local session not yet on the server, in the background"));
    connect(m_replay, &QPushButton::clicked, this, &LabBrowser::replaySelected);
    connect(m_compare, &QPushButton::clicked, this, &LabBrowser::compareSelected);
    connect(m_export, &QPushButton::clicked, this, &LabBrowser::exportSelected);
    connect(m_publish, &QPushButton::clicked, this, &LabBrowser::publishLocalSessions);
    m_page = new QLabel;
    m_previous = new QPushButton(tr("Previous"));
    m_next = new QPushButton(tr("Next"));
    m_previous->setToolTip(tr("The newer sessions of the search"));
    m_next->setToolTip(tr("The older sessions of the search"));
    connect(m_previous, &QPushButton::clicked, this, &LabBrowser::previousPage);
    connect(m_next, &QPushButton::clicked, this, &LabBrowser::nextPage);
    auto* buttons = new QHBoxLayout;
    for (QPushButton* b : {m_replay, m_compare, m_export})
        buttons->addWidget(b);
    buttons->addSpacing(24);
    buttons->addWidget(m_previous);
    buttons->addWidget(m_page);
    buttons->addWidget(m_next);
    buttons->addStretch(1);
    buttons->addWidget(m_publish);

    auto* splitter = new QSplitter;
    splitter->addWidget(m_table);
    splitter->addWidget(m_info);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 1);
    layout->addLayout(serverRow);
    layout->addWidget(m_state);
    layout->addLayout(filters);
    layout->addWidget(splitter, 1);
    layout->addLayout(buttons);
    resize(1400, 640);
    if (!m_server->text().isEmpty())
        reconnect();
    else
        showState(tr("No lab server set: enter its URL and connect."), true);
    showDetails();
}

LabBrowser::~LabBrowser() = default;

QLineEdit* LabBrowser::filter(const char* name) const
{
    for (const auto& [key, edit] : m_filters)
        if (std::string_view(key) == name)
            return edit;
    return nullptr;
}

QString LabBrowser::stateText() const
{
    return m_state->text();
}

void LabBrowser::showState(const QString& text, bool problem)
{
    m_state->setText(text);
    m_state->setStyleSheet(problem ? QStringLiteral("color: #aa5a00") : QString());
}

void LabBrowser::setRecordingSession(qint64 id)
{
    m_recording = id;
    if (m_publisher)
        m_publisher->setRecordingSession(id);
}

QString LabBrowser::pageText() const
{
    return m_page->text();
}

void LabBrowser::nextPage()
{
    if (m_offset + m_pageSize >= m_total)
        return;
    m_offset += m_pageSize;
    reload();
}

void LabBrowser::previousPage()
{
    if (m_offset == 0)
        return;
    m_offset = std::max<std::int64_t>(0, m_offset - m_pageSize);
    reload();
}

void LabBrowser::search()
{
    m_offset = 0;
    reload();
}

bool LabBrowser::reconnect()
{
    m_lab.reset();
    m_offset = 0;
    try {
        m_lab = std::make_unique<storage::LabLibrary>(m_server->text().toStdString());
        m_lab->requireSchema();
        showState(tr("Connected to %1 as bench '%2'%3")
                      .arg(QString::fromStdString(m_lab->serverDescription()), QString::fromStdString(m_lab->role()),
                           m_lab->encrypted() ? QString() : tr(" (not encrypted: the server offers no TLS)")),
                  false);
    } catch (const storage::LabUnreachable& e) {
        m_lab.reset();
        showState(tr("Lab server unreachable: %1").arg(QString::fromUtf8(e.what())), true);
    } catch (const std::exception& e) {
        m_lab.reset();
        showState(QString::fromUtf8(e.what()), true);
    }
    reload();
    return m_lab != nullptr;
}

void LabBrowser::reload()
{
    m_sessions.clear();
    m_total = 0;
    if (m_lab) {
        try {
            storage::LabQuery q = storage::labQuery(
                [this](const char* field) { return filter(field)->text().trimmed().toStdString(); });
            q.limit = m_pageSize;
            q.offset = m_offset;
            m_total = m_lab->count(q);
            m_sessions = m_lab->list(q);
        } catch (const storage::LabUnreachable& e) {
            m_lab.reset();
            showState(tr("Lab server unreachable: %1").arg(QString::fromUtf8(e.what())), true);
        } catch (const std::exception& e) {
            showState(QString::fromUtf8(e.what()), true);
        }
    }
    m_table->setRowCount(static_cast<int>(m_sessions.size()));
    for (int row = 0; row < static_cast<int>(m_sessions.size()); ++row) {
        const storage::LabSession& l = m_sessions[static_cast<std::size_t>(row)];
        const storage::SessionSummary& s = l.summary;
        const double rms = metricValue(l, "rms_acceleration");
        const QStringList cells = {QString::fromStdString(s.name), QString::fromStdString(s.startedUtc).left(19),
                                   QString::fromStdString(l.bench), QString::fromStdString(l.user),
                                   QString::fromStdString(s.rig), QString::fromStdString(l.method),
                                   localeNumber(s.durationS(), 'f', 1), SessionTable::statusText(s),
                                   SessionTable::listText(s.tags),
                                   std::isfinite(rms) ? localeNumber(rms, 'g', 4) : QStringLiteral("-")};
        const std::vector<QTableWidgetItem*> items = m_table->setSessionRow(row, cells, s.id);
        for (QTableWidgetItem* item : items)
            if (!l.ownBench)
                item->setToolTip(tr("Published by bench '%1': read-only here").arg(QString::fromStdString(l.bench)));
        if (l.ownBench) {
            QFont bold = items[kBench]->font();
            bold.setBold(true);
            items[kBench]->setFont(bold);
        }
    }
    m_table->resizeColumnsToContents();
    const auto shown = static_cast<std::int64_t>(m_sessions.size());
    m_page->setText(shown == m_total ? tr("%n session(s)", nullptr, static_cast<int>(m_total))
                                     : tr("Sessions %1–%2 of %3").arg(shown ? m_offset + 1 : m_offset).arg(m_offset + shown).arg(m_total));
    m_previous->setEnabled(m_offset > 0);
    m_next->setEnabled(m_offset + shown < m_total);
    m_previous->setVisible(shown < m_total);
    m_next->setVisible(shown < m_total);
    showDetails();
}

void LabBrowser::selectRows(const QList<int>& rows)
{
    m_table->clearSelection();
    for (const int row : rows)
        m_table->selectionModel()->select(m_table->model()->index(row, 0),
                                          QItemSelectionModel::Select | QItemSelectionModel::Rows);
}

void LabBrowser::showDetails()
{
    const std::vector<qint64> ids = m_table->selectedSessionIds();
    m_replay->setEnabled(ids.size() == 1);
    m_export->setEnabled(ids.size() == 1);
    m_compare->setEnabled(ids.size() == 2);
    m_publish->setEnabled(!m_localLibrary.isEmpty());
    if (ids.size() != 1) {
        m_info->setText(ids.empty() ? tr("Select a session.") : tr("%1 sessions selected.").arg(ids.size()));
        return;
    }
    for (const storage::LabSession& l : m_sessions) {
        if (l.summary.id != ids.front())
            continue;
        const storage::SessionSummary& s = l.summary;
        QString info = tr("Session %1 of bench '%2', recorded by %3\nstarted %4, published %5\n%6 at %7 Hz, %8 frames, "
                          "shaper %9")
                           .arg(s.id).arg(QString::fromStdString(l.bench), QString::fromStdString(l.user),
                                          QString::fromStdString(s.startedUtc), QString::fromStdString(l.publishedUtc),
                                          QString::fromStdString(s.rig))
                           .arg(s.sampleRateHz).arg(s.frameCount).arg(QString::fromStdString(l.method.empty() ? "-" : l.method));
        for (const auto& [name, value] : l.metrics)
            if (std::isfinite(value))
                info += QStringLiteral("\n%1 = %2").arg(QString::fromStdString(name)).arg(value, 0, 'g', 4);
        if (!s.notes.empty())
            info += QLatin1Char('\n') + QString::fromStdString(s.notes);
        info += QLatin1Char('\n') + (l.ownBench ? tr("Published by this bench.") : tr("Read-only: published by another bench."));
        m_info->setText(info);
    }
}

qint64 LabBrowser::fetch(qint64 serverId)
{
    if (!m_lab)
        return 0;
    try {
        showState(tr("Fetching session %1…").arg(serverId), false);
        const qint64 id = m_lab->fetch(serverId, m_cachePath.toStdString());
        showState(tr("Connected to %1 as bench '%2'").arg(QString::fromStdString(m_lab->serverDescription()),
                                                          QString::fromStdString(m_lab->role())),
                  false);
        return id;
    } catch (const std::exception& e) {
        showState(tr("Fetching session %1 failed: %2").arg(serverId).arg(QString::fromUtf8(e.what())), true);
        return 0;
    }
}

void LabBrowser::replaySelected()
{
    const std::vector<qint64> ids = m_table->selectedSessionIds();
    if (ids.size() != 1)
        return;
    if (const qint64 cached = fetch(ids.front()))
        ReplayWindow::open(m_cachePath, cached);
}

void LabBrowser::compareSelected()
{
    const std::vector<qint64> ids = m_table->selectedSessionIds();
    if (ids.size() != 2)
        return;
    const qint64 a = fetch(ids[0]);
    const qint64 b = a ? fetch(ids[1]) : 0;
    if (a && b)
        CompareWindow::open(m_cachePath, a, b);
}

void LabBrowser::exportSelected()
{
    const std::vector<qint64> ids = m_table->selectedSessionIds();
    if (ids.size() != 1)
        return;
    const qint64 cached = fetch(ids.front());
    if (!cached)
        return;
    try {
        const storage::SessionReader reader(m_cachePath.toStdString(), cached);
        exportSessionInteractively(this, reader, QString::fromStdString(reader.summary().name));
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Export failed"), QString::fromUtf8(e.what()));
    }
}

void LabBrowser::publishLocalSessions()
{
    if (m_localLibrary.isEmpty())
        return;
    if (!m_publisher) {
        const std::string url = m_server->text().toStdString();
        m_publisher = std::make_unique<storage::LabPublisher>(m_localLibrary.toStdString(), url,
                                                              storage::Publisher{storage::currentUserName()});
        m_publisher->setRecordingSession(m_recording);
        connect(m_publisher.get(), &storage::LabPublisher::stateChanged, this,
                [this](storage::LabPublisher::State state, const QString& message) {
                    const bool problem = state == storage::LabPublisher::State::Unreachable
                                         || state == storage::LabPublisher::State::Failed;
                    showState(message, problem);
                    if (state == storage::LabPublisher::State::Idle) {
                        if (!m_lab)
                            reconnect();
                        else
                            reload();
                    }
                });
        connect(m_publisher.get(), &storage::LabPublisher::progress, this, [this](qint64 id, qint64 done, qint64 total) {
            showState(tr("Publishing local session %1: %2 of %3 frames").arg(id).arg(done).arg(total), false);
        });
        m_publisher->start();
        return;
    }
    m_publisher->publishNow();
}

} // namespace posicast::ui
