#include "ui/sessions/session_table.hpp"

#include <QHeaderView>

namespace posicast::ui {

SessionTable::SessionTable(const QStringList& columnTitles, QWidget* parent)
    : QTableWidget(0, static_cast<int>(columnTitles.size()), parent)
{
    setHorizontalHeaderLabels(columnTitles);
    setSelectionBehavior(QAbstractItemView::SelectRows);
    setSelectionMode(QAbstractItemView::ExtendedSelection);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    verticalHeader()->hide();
}

std::vector<QTableWidgetItem*> SessionTable::setSessionRow(int row, const QStringList& cells, qint64 sessionId)
{
    std::vector<QTableWidgetItem*> items;
    for (int column = 0; column < cells.size(); ++column) {
        auto* item = new QTableWidgetItem(cells[column]);
        item->setData(Qt::UserRole, sessionId);
        setItem(row, column, item);
        items.push_back(item);
    }
    return items;
}

qint64 SessionTable::sessionId(int row) const { return item(row, 0)->data(Qt::UserRole).toLongLong(); }

std::vector<qint64> SessionTable::selectedSessionIds() const
{
    std::vector<qint64> ids;
    for (const QModelIndex& index : selectionModel()->selectedRows())
        ids.push_back(sessionId(index.row()));
    return ids;
}

QString SessionTable::statusText(const storage::SessionSummary& session)
{
    if (session.endReason)
        return tr("stopped on error");
    return session.interrupted() ? tr("interrupted") : tr("complete");
}

QString SessionTable::listText(const std::vector<std::string>& items)
{
    QStringList list;
    for (const std::string& item : items)
        list << QString::fromStdString(item);
    return list.join(QStringLiteral(", "));
}

} // namespace posicast::ui
