#pragma once
// The settings and standard paths of a GUI test: QStandardPaths' test mode (~/.qttest, never the user's
// own folders), an organization of its own, and the settings emptied, so that neither a user's settings
// nor an earlier run leak in. The application name stays the executable's (QTest's QApplication takes it
// from argv[0]: tst_ui_main_window, ...), so each test executable has a settings file of its own.
// Header-only; call it from initTestCase().

#include <QCoreApplication>
#include <QSettings>
#include <QStandardPaths>

namespace posicast::test {

inline void useOwnSettings()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("posicast-tests"));
    QSettings().clear();
}

} // namespace posicast::test
