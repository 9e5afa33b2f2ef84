#pragma once
// What the storage tests do to a library file from outside, as another program (or a bad disk) would:
// run SQL on it with a connection of their own, and hash files to prove they were not changed.

#include <sqlite3.h>

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QMap>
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

} // namespace posicast::storage::testing
