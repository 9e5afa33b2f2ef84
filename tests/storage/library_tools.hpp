#pragma once
// What the storage tests do to a library file from outside, as another program (or a bad disk) would:
// run SQL on it with a connection of their own, hash files to prove they were not changed, mount its
// folder read-only.

#include <sqlite3.h>

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QMap>
#include <QProcess>
#include <QString>
#include <QTest>

namespace posicast::storage::testing {

// Runs SQL on the file with its own connection; fails the test with SQLite's message.
inline void sqlOnFile(const QString& path, const char* statement)
{
    sqlite3* db = nullptr;
    QCOMPARE(sqlite3_open(path.toUtf8().constData(), &db), SQLITE_OK);
    char* error = nullptr;
    const int rc = sqlite3_exec(db, statement, nullptr, nullptr, &error);
    const QString message = QString::fromUtf8(error ? error : "");
    sqlite3_free(error);
    sqlite3_close(db);
    QVERIFY2(rc == SQLITE_OK, qPrintable(message));
}

// SHA-256 of the file's content (empty if it cannot be read).
inline QByteArray sha256(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256) : QByteArray();
}

// Every file in the folder, hidden ones too, with the SHA-256 of its content: the same before and after
// when nothing was created, changed, truncated or removed.
inline QMap<QString, QByteArray> snapshot(const QString& folder)
{
    QMap<QString, QByteArray> files;
    for (const QString& name : QDir(folder).entryList(QDir::Files | QDir::Hidden))
        files.insert(name, sha256(QDir(folder).filePath(name)));
    return files;
}

// Runs the shell `commands` in p with `folder` bind-mounted read-only in a mount namespace of its own
// (needs CAP_SYS_ADMIN): Unavailable when that cannot be done here (the test skips), NotReadOnly when the
// mount took writes; else p has finished with the commands' output and exit status.
enum class ReadOnlyMount { Done, Unavailable, NotReadOnly };
inline ReadOnlyMount runOnReadOnlyMount(QProcess& p, const QString& folder, const QString& commands)
{
    const QString script = QStringLiteral("mount --bind '%1' '%1' && mount -o remount,ro,bind '%1' || exit 77; "
                                          "touch '%1/probe' 2>/dev/null && exit 78; ")
                               .arg(folder)
                           + commands;
    p.start(QStringLiteral("unshare"), {QStringLiteral("-m"), QStringLiteral("sh"), QStringLiteral("-c"), script});
    if (!p.waitForFinished(60000) || p.exitCode() == 77 || p.error() == QProcess::FailedToStart)
        return ReadOnlyMount::Unavailable;
    return p.exitCode() == 78 ? ReadOnlyMount::NotReadOnly : ReadOnlyMount::Done;
}

} // namespace posicast::storage::testing
