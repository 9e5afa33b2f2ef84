// Damaged libraries, full and read-only disks, from the command line: a session that lost its signal rows
// is refused by every reader (no crash, no temporary file left); `sessions verify` runs SQLite's integrity
// check beside the chunk checksums and tells a damaged library from a damaged session; a refused or failed
// write leaves no side file and the library readable (a full disk made with a file size limit, an
// immutable file, a read-only mount); an empty --db is refused wherever --db is taken. Every library is
// built and damaged here, with SQL or by editing its bytes, as another program or a bad disk would.
#include "tests/common/processes.hpp"
#include "tests/storage/library_tools.hpp"
#include "tests/storage/recording_fixture.hpp"

#include <signal.h>
#include <sys/resource.h>

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QProcess>
#include <QProcessEnvironment>
#include <QScopeGuard>
#include <QTemporaryDir>
#include <QTest>

#include <functional>

using namespace posicast;
using namespace posicast::storage;
using posicast::test::CliResult;
using posicast::test::runCli;
namespace fx = posicast::storage::testing;

namespace {
// One line on stderr (the message), nothing else.
bool oneLine(const QString& err)
{
    return err.trimmed().count(QLatin1Char('\n')) == 0 && !err.trimmed().isEmpty();
}

QString describe(const QStringList& args, const CliResult& r)
{
    return args.join(QLatin1Char(' ')) + QStringLiteral(": exit %1\nstdout: %2\nstderr: %3").arg(r.exitCode).arg(r.out, r.err);
}

// Runs posicast-cli as runCli does, with `environment`, and in the child, before it starts, `prepare` (e.g. a
// file size limit: what a full disk does to every write that would grow a file).
CliResult runCliWith(const QStringList& args, const QProcessEnvironment& environment,
                     const std::function<void()>& prepare = {})
{
    QProcess p;
    p.setProcessEnvironment(environment);
    if (prepare)
        p.setChildProcessModifier(prepare);
    p.start(QStringLiteral(POSICAST_CLI_PATH), args);
    p.waitForFinished(120000);
    return {p.exitStatus() == QProcess::CrashExit ? 128 + SIGSEGV : p.exitCode(),
            QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}

// A disk with `bytes` left for every file: a write that would grow a file past it fails with EFBIG, as one
// on a full disk fails with ENOSPC (SIGXFSZ ignored, so the write fails instead of killing the process).
std::function<void()> diskFullAbove(rlim_t bytes)
{
    return [bytes] {
        ::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{bytes, bytes};
        ::setrlimit(RLIMIT_FSIZE, &limit);
    };
}

// Two sessions of 3000 frames (1 kHz) in one library, checkpointed and closed (no -wal, no -shm).
struct TwoSessions {
    TwoSessions() : lib(3000, fx::armSession("first"))
    {
        second = fx::recordFrames(lib.path.toStdString(), fx::armSession("second"), 3000);
    }
    fx::RecordedLibrary lib;
    std::int64_t second = 0;
};

// The library's page size and the root page of `table` (sqlite_schema), as SQLite's file format gives them.
std::pair<int, int> rootPage(const QString& path, const char* table)
{
    sqlite3* db = nullptr;
    sqlite3_open_v2(path.toUtf8().constData(), &db, SQLITE_OPEN_READONLY, nullptr);
    sqlite3_stmt* stmt = nullptr;
    sqlite3_prepare_v2(db, "SELECT (SELECT page_size FROM pragma_page_size), rootpage FROM sqlite_schema WHERE name = ?1",
                       -1, &stmt, nullptr);
    sqlite3_bind_text(stmt, 1, table, -1, SQLITE_STATIC);
    std::pair<int, int> r{0, 0};
    if (sqlite3_step(stmt) == SQLITE_ROW)
        r = {sqlite3_column_int(stmt, 0), sqlite3_column_int(stmt, 1)};
    sqlite3_finalize(stmt);
    sqlite3_close(db);
    return r;
}

// Sets one byte of the file to `value` (the library closed: every page in the file itself).
void setByte(const QString& path, qint64 offset, char value)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadWrite));
    QVERIFY(f.seek(offset));
    QCOMPARE(f.write(&value, 1), qint64(1));
}
} // namespace

class TestDamagedLibraries : public QObject {
    Q_OBJECT
private slots:
    // A session whose signal rows were deleted (foreign keys off, as another program may run SQL): its
    // frames cannot be read. Before, `export --format csv` dereferenced the first of no signals (rc 139)
    // and left its empty temporary file, and verify said "0 chunks ok" of 3000 frames.
    void aSessionWithoutSignalsIsRefusedByEveryReader()
    {
        const TwoSessions two;
        const QString& path = two.lib.path;
        fx::sqlOnFile(path, "PRAGMA foreign_keys=OFF; DELETE FROM signal WHERE session = 2");
        const QString id = QString::number(two.second);
        const auto before = fx::snapshot(two.lib.dir.path());
        const QString out = two.lib.dir.filePath(QStringLiteral("s2"));
        const QList<QStringList> readers{{"sessions", "export", id, "--format", "csv", "--out", out + ".csv", "--db", path},
                                         {"sessions", "export", id, "--format", "mat", "--out", out + ".mat", "--db", path},
                                         {"sessions", "show", id, "--db", path},
                                         {"sessions", "show", id, "--json", "--db", path},
                                         {"sessions", "whatif", id, "--shaper", "zv", "--db", path},
                                         {"identify", "--session", id, "--db", path}};
        for (const QStringList& args : readers) {
            const CliResult r = runCliWith(args, QProcessEnvironment::systemEnvironment());
            QVERIFY2(r.exitCode == 1, qPrintable(describe(args, r)));
            QVERIFY2(r.err.contains(QStringLiteral("session 2 has no signals, its 3000 frames cannot be read (damaged)")),
                     qPrintable(describe(args, r)));
            QVERIFY2(oneLine(r.err), qPrintable(describe(args, r)));
            QCOMPARE(fx::snapshot(two.lib.dir.path()), before); // no export, no temporary file, no side file
        }
        // verify: the other session is intact, this one damaged; the library's references broken too
        // (chunks of signals that are not there).
        const CliResult r = runCli({"sessions", "verify", "--db", path});
        QVERIFY2(r.exitCode == 1, qPrintable(r.out + r.err));
        QVERIFY2(r.out.contains(QStringLiteral("Session 1: 42 chunks ok")), qPrintable(r.out)); // 3 chunks (1024, 1024, 952) x 14 signals
        QVERIFY2(r.out.contains(QStringLiteral("Session 2: DAMAGED\n  session database '%1': session 2 has no signals").arg(path)),
                 qPrintable(r.out));
        QVERIFY2(r.out.contains(QStringLiteral("Library %1: DAMAGED\n  42 rows of table 'chunk' refer to rows of 'signal' that are not there")
                                    .arg(path)),
                 qPrintable(r.out));
        QCOMPARE(fx::snapshot(two.lib.dir.path()), before);
    }

    // A session's structure that verify checks beside the chunks: a signal whose chunks are gone (its
    // samples do not cover the frames) and a frame count the chunks do not hold.
    void verifyChecksEachSessionsStructure_data()
    {
        QTest::addColumn<QString>("damage");
        QTest::addColumn<QString>("expected");
        QTest::newRow("a signal's chunks deleted")
            << "PRAGMA foreign_keys=ON; DELETE FROM chunk WHERE signal = (SELECT id FROM signal WHERE session = 2 AND name = 'y')"
            << "signal 'y' holds 0 samples, the session 3000 frames";
        QTest::newRow("more frames than the chunks hold")
            << "UPDATE session SET frame_count = 3001, last_tick = 3000 WHERE id = 2"
            << "signal 'r' holds 3000 samples, the session 3001 frames";
        // Before, verify listed the sessions through their summaries and stopped at this one, reporting none.
        QTest::newRow("a summary out of range") << "UPDATE session SET frame_count = -1 WHERE id = 2"
                                                << "session database '%1': session 2 has frame_count = -1, outside [0, 3000] (damaged)";
    }
    void verifyChecksEachSessionsStructure()
    {
        QFETCH(QString, damage);
        QFETCH(QString, expected);
        const TwoSessions two;
        fx::sqlOnFile(two.lib.path, damage.toUtf8().constData());
        QFile(two.lib.path + QStringLiteral("-wal")).remove();
        QFile(two.lib.path + QStringLiteral("-shm")).remove();
        const CliResult r = runCli({"sessions", "verify", "--db", two.lib.path});
        QVERIFY2(r.exitCode == 1, qPrintable(r.out + r.err));
        QVERIFY2(r.out.contains(QStringLiteral("Library %1: ok").arg(two.lib.path)), qPrintable(r.out));
        QVERIFY2(r.out.contains(QStringLiteral("Session 1: 42 chunks ok")), qPrintable(r.out));
        QVERIFY2(r.out.contains(QStringLiteral("Session 2: DAMAGED\n  ") + QString(expected).replace(QLatin1String("%1"), two.lib.path)), qPrintable(r.out));
        const QString csv = two.lib.dir.filePath(QStringLiteral("s2.csv"));
        const CliResult e = runCli({"sessions", "export", "2", "--format", "csv", "--out", csv, "--db", two.lib.path});
        QVERIFY2(e.exitCode == 1 && oneLine(e.err) && e.err.contains(QStringLiteral("damaged")), qPrintable(e.err));
        QVERIFY(!QFile::exists(csv));
    }

    // A b-tree page whose header disagrees with its content (the count of fragmented bytes of the session
    // table's page): reads do not need it and read right, SQLite's integrity check sees it. Before, verify
    // said every chunk was ok and exited 0, and delete and run --record refused it in two lines.
    void aDamagedPageIsTheLibrarysDamage()
    {
        const TwoSessions two;
        const QString& path = two.lib.path;
        const auto [pageSize, root] = rootPage(path, "session");
        QVERIFY(pageSize > 0 && root > 1);
        setByte(path, qint64(root - 1) * pageSize + 7, 9); // byte 7 of a b-tree page header: fragmented free bytes
        const auto before = fx::snapshot(two.lib.dir.path());

        CliResult r = runCli({"sessions", "verify", "--db", path});
        QVERIFY2(r.exitCode == 1, qPrintable(r.out + r.err));
        QVERIFY2(r.out.startsWith(QStringLiteral("Library %1: DAMAGED\n  ").arg(path)), qPrintable(r.out));
        QVERIFY2(r.out.contains(QStringLiteral("page %1").arg(root)), qPrintable(r.out));
        QVERIFY2(r.out.contains(QStringLiteral("Session 1: 42 chunks ok")), qPrintable(r.out)); // the sessions themselves are intact
        QVERIFY2(r.out.contains(QStringLiteral("Session 2: 42 chunks ok")), qPrintable(r.out));
        r = runCli({"sessions", "verify", "2", "--json", "--db", path});
        QCOMPARE(r.exitCode, 1);
        const QJsonObject report = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(report.value(QLatin1String("ok")).toBool(true), false);
        QCOMPARE(report.value(QLatin1String("library")).toObject().value(QLatin1String("ok")).toBool(true), false);
        QCOMPARE(report.value(QLatin1String("sessions")).toArray().first().toObject().value(QLatin1String("ok")).toBool(), true);

        // Writes refuse it, in one line, and change nothing.
        for (const QStringList& args : QList<QStringList>{{"sessions", "delete", "1", "--db", path},
                                                          {"run", "--rig", "arm", "--duration", "0.2", "--record", "--db", path}}) {
            r = runCli(args);
            QVERIFY2(r.exitCode == 1, qPrintable(describe(args, r)));
            QVERIFY2(r.err.contains(QStringLiteral("is damaged (")) && r.err.contains(QStringLiteral("it was not changed")),
                     qPrintable(describe(args, r)));
            QVERIFY2(oneLine(r.err), qPrintable(describe(args, r)));
        }
        QCOMPARE(fx::snapshot(two.lib.dir.path()), before);
        // Reads check what they read (pages met, checksums, ranges), not the whole file: what does not need
        // the damaged header still reads, for a copy out of a library that verify calls damaged.
        r = runCli({"sessions", "list", "--db", path});
        QVERIFY2(r.exitCode == 0 && r.out.contains(QStringLiteral("   2  ")), qPrintable(r.out + r.err));
        const QString csv = two.lib.dir.filePath(QStringLiteral("s1.csv"));
        r = runCli({"sessions", "export", "1", "--format", "csv", "--out", csv, "--db", path});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QFile exported(csv);
        QVERIFY(exported.open(QIODevice::ReadOnly));
        QCOMPARE(exported.readAll().count('\n'), 3001); // the header and 3000 frames
    }

    // Not a library at all: refused as a whole, on stderr, one line; no session is blamed.
    void verifyRefusesAFileThatIsNoLibrary()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("notes.txt"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QByteArray(4096, 'x'));
        f.close();
        for (const QStringList& args : QList<QStringList>{{"sessions", "verify", "2", "--db", path}, {"sessions", "verify", "--db", path}}) {
            const CliResult r = runCli(args);
            QVERIFY2(r.exitCode == 1, qPrintable(describe(args, r)));
            QVERIFY2(r.out.isEmpty(), qPrintable(describe(args, r)));
            QVERIFY2(r.err.contains(QStringLiteral("is not a Posicast session library")) && oneLine(r.err), qPrintable(describe(args, r)));
        }
    }

    // --db '' read as "not given" and recorded into the default library. Refused naming the option, by
    // every command that takes --db, before anything runs; the default library is not created.
    void anEmptyDbIsRefused_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("run --record") << QStringList{"run", "--rig", "arm", "--duration", "0.1", "--record", "--db", ""};
        QTest::newRow("calibrate --record") << QStringList{"calibrate", "--rig", "arm", "--record", "--db", ""};
        QTest::newRow("sessions list") << QStringList{"sessions", "list", "--db", ""};
        QTest::newRow("sessions show") << QStringList{"sessions", "show", "1", "--db", ""};
        QTest::newRow("sessions export") << QStringList{"sessions", "export", "1", "--out", "x.csv", "--db", ""};
        QTest::newRow("sessions delete") << QStringList{"sessions", "delete", "1", "--db", ""};
        QTest::newRow("sessions verify") << QStringList{"sessions", "verify", "--db", ""};
        QTest::newRow("sessions whatif") << QStringList{"sessions", "whatif", "1", "--shaper", "zv", "--db", ""};
        QTest::newRow("identify --session") << QStringList{"identify", "--session", "1", "--db", ""};
        QTest::newRow("sessions publish") << QStringList{"sessions", "publish", "1", "--server", "postgresql:///none", "--db", ""};
    }
    void anEmptyDbIsRefused()
    {
        QFETCH(QStringList, args);
        QTemporaryDir home; // the default library would be created under it
        QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
        environment.insert(QStringLiteral("HOME"), home.path());
        environment.insert(QStringLiteral("XDG_DATA_HOME"), home.filePath(QStringLiteral("data")));
        environment.insert(QStringLiteral("XDG_CONFIG_HOME"), home.filePath(QStringLiteral("config")));
        const CliResult r = runCliWith(args, environment);
        const QString problem = posicast::test::usageErrorProblem(r, QStringLiteral("--db: an empty path names no session library"));
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        QDirIterator files(home.path(), {QStringLiteral("*.posicast*")}, QDir::Files | QDir::Hidden, QDirIterator::Subdirectories);
        QVERIFY2(!files.hasNext(), qPrintable(files.hasNext() ? files.next() : QString()));
    }

    // A full disk (every file limited to what it holds): a refused delete leaves no -wal or -shm and the
    // library reads as before; a new library that cannot be written is not left behind, empty. Before, the
    // delete left an empty -wal and a 3-byte -shm, and every read after it failed with "disk I/O error".
    void aFullDiskLeavesNoSideFileAndTheLibraryReadable()
    {
        const TwoSessions two;
        const QString& path = two.lib.path;
        const auto before = fx::snapshot(two.lib.dir.path());
        const QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
        const rlim_t room = 16384; // below one wal-index region (32 KiB): the WAL cannot start
        CliResult r = runCliWith({"sessions", "delete", "2", "--db", path}, environment, diskFullAbove(room));
        QVERIFY2(r.exitCode == 1 && oneLine(r.err), qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("File too large")), qPrintable(r.err)); // what the system said
        QCOMPARE(fx::snapshot(two.lib.dir.path()), before);
        r = runCli({"sessions", "list", "--db", path});
        QVERIFY2(r.exitCode == 0 && r.out.contains(QStringLiteral("   2  ")), qPrintable(r.out + r.err));
        r = runCli({"sessions", "verify", "--db", path});
        QVERIFY2(r.exitCode == 0, qPrintable(r.out + r.err));

        // A new library on the full disk: not left behind (before: an empty file).
        const QString fresh = two.lib.dir.filePath(QStringLiteral("new.posicast"));
        r = runCliWith({"run", "--rig", "arm", "--duration", "0.2", "--record", "--db", fresh}, environment, diskFullAbove(room));
        QVERIFY2(r.exitCode == 1 && oneLine(r.err), qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("new.posicast")), qPrintable(r.err));
        QCOMPARE(fx::snapshot(two.lib.dir.path()), before); // no new.posicast, empty or not, no side file
    }

    // An immutable library (chattr +i): writes are refused before the WAL starts, so nothing is left
    // beside it; reads work. Before, a refused delete or recording left -wal and -shm.
    void anImmutableLibraryIsRefusedWithoutSideFiles()
    {
        const TwoSessions two;
        const QString& path = two.lib.path;
        QProcess chattr;
        chattr.start(QStringLiteral("chattr"), {QStringLiteral("+i"), path});
        if (!chattr.waitForFinished(10000) || chattr.exitStatus() != QProcess::NormalExit || chattr.exitCode() != 0)
            QSKIP("cannot make a file immutable here (chattr +i needs CAP_LINUX_IMMUTABLE and a filesystem that has it)");
        const auto mutableAgain = qScopeGuard([&] { QProcess::execute(QStringLiteral("chattr"), {QStringLiteral("-i"), path}); });
        const auto before = fx::snapshot(two.lib.dir.path());
        for (const QStringList& args : QList<QStringList>{{"sessions", "delete", "1", "--db", path},
                                                          {"run", "--rig", "arm", "--duration", "0.2", "--record", "--db", path}}) {
            const CliResult r = runCli(args);
            QVERIFY2(r.exitCode == 1 && oneLine(r.err), qPrintable(describe(args, r)));
            QVERIFY2(r.err.contains(QStringLiteral("cannot write the session library '%1': the file cannot be written (Operation not permitted)").arg(path)),
                     qPrintable(describe(args, r)));
            QCOMPARE(fx::snapshot(two.lib.dir.path()), before);
        }
        const CliResult r = runCli({"sessions", "list", "--db", path});
        QVERIFY2(r.exitCode == 0 && r.out.contains(QStringLiteral("   2  ")), qPrintable(r.out + r.err));
    }

    // A library on a read-only mount: a write says so (before: "unable to open database file"), a new
    // library there too; reads work.
    void aReadOnlyMountSaysSo()
    {
        const TwoSessions two;
        const QString cli = QStringLiteral(POSICAST_CLI_PATH);
        const QString commands = QStringLiteral("'%2' sessions delete 1 --db '%3'; echo \"delete=$?\"; "
                                                "'%2' run --rig arm --duration 0.2 --record --db '%1/new.posicast' >/dev/null; "
                                                "echo \"new=$?\"; '%2' sessions list --db '%3'; echo \"list=$?\"; ls -a '%1'")
                                     .arg(two.lib.dir.path(), cli, two.lib.path);
        QProcess p;
        const fx::ReadOnlyMount mount = fx::runOnReadOnlyMount(p, two.lib.dir.path(), commands);
        if (mount == fx::ReadOnlyMount::Unavailable)
            QSKIP("cannot mount a read-only folder here (unshare -m needs CAP_SYS_ADMIN)");
        QVERIFY2(mount == fx::ReadOnlyMount::Done, "the bind mount is not read-only");
        const QString out = QString::fromUtf8(p.readAllStandardOutput());
        const QString err = QString::fromUtf8(p.readAllStandardError());
        QVERIFY2(out.contains(QStringLiteral("delete=1")) && out.contains(QStringLiteral("new=1")) && out.contains(QStringLiteral("list=0")),
                 qPrintable(out + err));
        QVERIFY2(err.contains(QStringLiteral("cannot write the session library '%1': the file cannot be written (Read-only file system)")
                                  .arg(two.lib.path)),
                 qPrintable(err));
        QVERIFY2(err.contains(QStringLiteral("cannot create the session library '%1/new.posicast': the folder '%1' cannot be written (Read-only file system)")
                                  .arg(two.lib.dir.path())),
                 qPrintable(err));
        QCOMPARE(err.trimmed().count(QLatin1Char('\n')), 1); // one line each
        QVERIFY2(!out.contains(QStringLiteral("-wal")) && !out.contains(QStringLiteral("-shm")), qPrintable(out));
    }
};

QTEST_GUILESS_MAIN(TestDamagedLibraries)
#include "tst_damaged_libraries.moc"
