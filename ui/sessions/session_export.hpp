#pragma once
// Export of a recorded session from a window: CSV or MAT by the file's suffix, all or nothing
// (storage::exportCsv / exportMat write through AtomicFile).

#include "core/storage/session_reader.hpp"

#include <QString>

class QWidget;

namespace posicast::ui {

// The file dialog's filter: "CSV (*.csv);;MATLAB (*.mat)".
QString sessionExportFilter();
// Writes the session to path (.mat: MATLAB level 5, anything else CSV). Returns the error, empty on success.
QString exportSession(const storage::SessionReader& session, const QString& path);
// Asks for a file (suggesting suggestedName) and exports; a failure is a message box. Returns the path
// written, empty if cancelled or failed.
QString exportSessionInteractively(QWidget* parent, const storage::SessionReader& session, const QString& suggestedName);

} // namespace posicast::ui
