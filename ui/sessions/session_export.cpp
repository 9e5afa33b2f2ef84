#include "ui/sessions/session_export.hpp"

#include "core/storage/export.hpp"

#include <QCoreApplication>
#include <QFileDialog>
#include <QMessageBox>

namespace posicast::ui {


QString sessionExportFilter()
{
    return QCoreApplication::translate("posicast::ui::SessionExport", "CSV (*.csv);;MATLAB (*.mat)");
}

QString exportSession(const storage::SessionReader& session, const QString& path)
{
    try {
        if (path.endsWith(QLatin1String(".mat"), Qt::CaseInsensitive))
            storage::exportMat(session, path.toStdString());
        else
            storage::exportCsv(session, path.toStdString());
    } catch (const std::exception& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

QString exportSessionInteractively(QWidget* parent, const storage::SessionReader& session, const QString& suggestedName)
{
    QString selectedFilter;
    QString path = QFileDialog::getSaveFileName(parent, QCoreApplication::translate("posicast::ui::SessionExport", "Export session"), suggestedName, sessionExportFilter(),
                                                &selectedFilter);
    if (path.isEmpty())
        return {};
    if (!path.contains(QLatin1Char('.')))
        path += selectedFilter.contains(QLatin1String("*.mat")) ? QStringLiteral(".mat") : QStringLiteral(".csv");
    const QString error = exportSession(session, path);
    if (!error.isEmpty()) {
        QMessageBox::warning(parent, QCoreApplication::translate("posicast::ui::SessionExport", "Export failed"), error);
        return {};
    }
    return path;
}

} // namespace posicast::ui
