// Opening session databases: new files get the schema; foreign, newer and damaged files are refused
// with a message naming the file, and are left byte for byte as they were.
#include "core/storage/database.hpp"
#include "core/storage/session_store.hpp"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <sqlite3.h>

using posicast::storage::Database;
using posicast::storage::DatabaseError;

namespace {
QByteArray contents(const QString& path)
{
    QFile f(path);
    f.open(QIODevice::ReadOnly);
    return f.readAll();
}
void writeFile(const QString& path, const QByteArray& data)
{
    QFile f(path);
    f.open(QIODevice::WriteOnly);
    f.write(data);
}
// Descriptors this process has open (Linux): a refused file must keep none.
qsizetype openDescriptors()
{
    return QDir(QStringLiteral("/proc/self/fd")).entryList(QDir::Files | QDir::System).size();
}
void rawSql(const QString& path, const char* sql)
{
    sqlite3* db = nullptr;
    sqlite3_open(path.toUtf8().constData(), &db);
    sqlite3_exec(db, sql, nullptr, nullptr, nullptr);
    sqlite3_close(db);
}
// Opening path for writing is refused with a DatabaseError whose message holds each of `expected`, and
// the file is left byte for byte as it was.
void refusedUntouched(const QString& path, const QStringList& expected)
{
    const QByteArray before = contents(path);
    try {
        Database db(path.toStdString());
        QFAIL(qPrintable(path + QStringLiteral(" was opened as a session database")));
    } catch (const DatabaseError& e) {
        for (const QString& text : expected)
            QVERIFY2(QString::fromUtf8(e.what()).contains(text), e.what());
    }
    QCOMPARE(contents(path), before);
}
} // namespace

class TestDatabase : public QObject {
    Q_OBJECT
private slots:
    void createsAndReopens()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath("sessions.posicast").toStdString();
        {
            Database db(path);
            QCOMPARE(db.schemaVersion(), Database::kSchemaVersion);
            QCOMPARE(db.queryInt("PRAGMA application_id"), 0x50534354);
        }
        Database again(path, Database::Mode::ReadOnly);
        QCOMPARE(again.schemaVersion(), Database::kSchemaVersion);
    }
    // Every bind checks SQLite's return code: a parameter the statement does not have is an error, not a
    // silently unbound NULL.
    void bindingAMissingParameterThrows()
    {
        QTemporaryDir dir;
        Database db(dir.filePath("sessions.posicast").toStdString());
        posicast::storage::Statement stmt(db, "SELECT ?1");
        stmt.bind(1, std::int64_t{7});
        for (int bad : {0, 2}) {
            try {
                stmt.bind(bad, 1.5);
                QFAIL("bound a parameter the statement does not have");
            } catch (const DatabaseError& e) {
                const QString message = QString::fromUtf8(e.what());
                QVERIFY2(message.contains(QStringLiteral("binding parameter %1 of \"SELECT ?1\": column index out of range").arg(bad)),
                         qPrintable(message));
            }
        }
        QVERIFY(stmt.step());
        QCOMPARE(stmt.integer(0), std::int64_t{7});
    }
    void refusesTextFileUntouched()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("notes.txt");
        writeFile(path, QByteArray("these are my lab notes, not a database\n").repeated(40));
        refusedUntouched(path, {path});
    }
    void refusesForeignSqlite()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("other.sqlite");
        rawSql(path, "CREATE TABLE x(a); INSERT INTO x VALUES (1);");
        refusedUntouched(path, {QStringLiteral("not a Posicast session database")});
    }
    void refusesNewerSchema()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("future.posicast");
        { Database db(path.toStdString()); }
        rawSql(path, "PRAGMA user_version=99;");
        refusedUntouched(path, {QStringLiteral("newer")});
    }
    void refusesDamagedFileUntouched()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("damaged.posicast");
        {
            Database db(path.toStdString());
            db.exec("PRAGMA journal_mode=DELETE"); // everything in the main file, nothing left in a WAL
            db.exec("CREATE TABLE filler(x BLOB)");
            for (int i = 0; i < 40; ++i)
                db.exec("INSERT INTO filler VALUES (randomblob(3000))");
        }
        QByteArray bytes = contents(path);
        const int pageSize = 4096;
        QVERIFY(bytes.size() > 8 * pageSize);
        // Scribble over b-tree pages in the middle of the file, as a bad disk block or a stray write would.
        for (int page = 3; page < 6; ++page)
            for (int i = 0; i < 64; ++i)
                bytes[page * pageSize + i] = static_cast<char>(0xA5 ^ i);
        writeFile(path, bytes);
        const qsizetype descriptors = openDescriptors();
        refusedUntouched(path, {QStringLiteral("damaged"), path});
        QCOMPARE(openDescriptors(), descriptors);   // the read-only connection that found the damage is closed
        QVERIFY(!QFile::exists(path + "-wal"));
    }
    void refusesTruncatedFileUntouched()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("truncated.posicast");
        {
            Database db(path.toStdString());
            db.exec("PRAGMA journal_mode=DELETE");
            db.exec("CREATE TABLE filler(x BLOB)");
            for (int i = 0; i < 20; ++i)
                db.exec("INSERT INTO filler VALUES (randomblob(3000))");
        }
        const QByteArray cut = contents(path).left(5 * 4096); // a copy that stopped half-way
        writeFile(path, cut);
        QVERIFY_THROWS_EXCEPTION(DatabaseError, Database(path.toStdString()));
        QCOMPARE(contents(path), cut);
    }
    void migratesSchemaOneToTheLatest()
    {
        // A library written by schema 1: the identity and a meta table, no sessions yet.
        QTemporaryDir dir;
        const QString path = dir.filePath("old.posicast");
        rawSql(path, "PRAGMA application_id=1347634004; CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);"
                     "INSERT INTO meta VALUES ('owner', 'lab 2'); PRAGMA user_version=1;");
        {
            Database db(path.toStdString());
            QCOMPARE(db.schemaVersion(), 3); // 1 -> 2 (sessions) -> 3 (a checksum per chunk)
            QCOMPARE(db.queryInt("SELECT count(*) FROM meta"), 1);
            QVERIFY(db.hasChunkChecksums());
        }
        posicast::storage::SessionStore store(path.toStdString());
        QCOMPARE(store.list().size(), 0u);
    }
};

QTEST_GUILESS_MAIN(TestDatabase)
#include "tst_database.moc"
