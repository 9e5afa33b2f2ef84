#pragma once
// The list both session browsers show (the local library's and the lab's): one row a session, every cell
// carrying its session's id, rows selected whole and several at once, nothing edited in place; and the
// words both use of a session.

#include "core/storage/session_store.hpp"

#include <QTableWidget>

#include <string>
#include <vector>

namespace posicast::ui {

class SessionTable : public QTableWidget {
    Q_OBJECT
public:
    explicit SessionTable(const QStringList& columnTitles, QWidget* parent = nullptr);

    // Row `row` shows cells (one a column), each carrying sessionId; the items, for the caller to mark.
    std::vector<QTableWidgetItem*> setSessionRow(int row, const QStringList& cells, qint64 sessionId);
    qint64 sessionId(int row) const;
    // The selected rows' sessions, in the order they were selected.
    std::vector<qint64> selectedSessionIds() const;

    // How a session ended, in a word or two: "complete", "interrupted", "stopped on error".
    static QString statusText(const storage::SessionSummary& session);
    // Tags (or any names) as "a, b, c".
    static QString listText(const std::vector<std::string>& items);
};

} // namespace posicast::ui
