// A session library that detects damage: the checksum per chunk (CRC-32 against its check value), a
// flipped byte inside a stored sample blob (which SQLite's integrity_check does not see) reported by
// verify() and by replay with the chunk's time range, the schema check at open (a missing table, a newer
// version, a version reset to 0 over a full schema), integers out of range refused before arithmetic,
// reads that never create or change a file (every file in the folder checked by hash), old libraries
// (schema 2, no checksums) still read and migrate, a fast recording into a nearly full disk keeping
// what fits, a session without signals refused, SQLite's integrity check seeing a damaged page, an empty
// path refused.
#include "core/storage/calibration_session.hpp"
#include "core/storage/checksum.hpp"
#include "core/storage/recorder.hpp"
#include "core/storage/sample_codec.hpp"
#include "core/storage/session_store.hpp"
#include "core/storage/session_reader.hpp"
#include "tests/common/error_message.hpp"
#include "tests/storage/library_tools.hpp"
#include "tests/storage/recording_fixture.hpp"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <atomic>
#include <limits>

using namespace posicast;
using namespace posicast::storage;
namespace fx = posicast::storage::testing;

namespace {
constexpr std::size_t kAcc = 4; // fx::layout(): the acceleration channel, signal "acc"

// The sessions recorded here (in chunks of 1024 samples, the recorder's default).
SessionInfo session() { return fx::armSession("damage"); }

// The bytes of the chunk of signal `channel` starting at t0 as the recorder stores them.
QByteArray chunkBytes(std::size_t channel, std::uint64_t t0, std::size_t n)
{
    std::vector<double> values;
    for (std::uint64_t t = t0; t < t0 + n; ++t)
        values.push_back(fx::value(t, channel));
    std::string bytes;
    encodeSamples(values.data(), values.size(), bytes);
    return QByteArray::fromStdString(bytes);
}

using posicast::test::messageOf;
} // namespace

class TestLibraryDamage : public QObject {
    Q_OBJECT
private slots:
    void crc32HasItsCheckValue()
    {
        // The CRC-32 (IEEE) check value of "123456789" (Koopman's catalogue; zlib's crc32 gives the same).
        QCOMPARE(crc32("123456789", 9), 0xCBF43926u);
        QCOMPARE(crc32("", 0), 0u);
        // The chunk checksum covers the tick too: the same samples at another tick differ.
        const QByteArray b = chunkBytes(kAcc, 0, 16);
        QVERIFY(chunkChecksum(0, b.data(), std::size_t(b.size())) != chunkChecksum(1024, b.data(), std::size_t(b.size())));
    }

    void aFlippedByteInAChunkIsReportedWithItsTimeRange()
    {
        const fx::RecordedLibrary lib(5000, session());

        // Flip one byte of the stored samples of signal "acc", ticks 2048..3071, in the file itself.
        QFile file(lib.path);
        QVERIFY(file.open(QIODevice::ReadWrite));
        QByteArray raw = file.readAll();
        const qsizetype at = raw.indexOf(chunkBytes(kAcc, 2048, 1024).left(48));
        QVERIFY(at > 0);
        QCOMPARE(raw.indexOf(chunkBytes(kAcc, 2048, 1024).left(48), at + 1), qsizetype(-1));
        raw[at + 21] = static_cast<char>(raw[at + 21] ^ 0x10);
        QVERIFY(file.seek(0));
        QCOMPARE(file.write(raw), raw.size());
        file.close();

        SessionReader reader(lib.path.toStdString(), lib.session);
        {
            // SQLite's own check sees nothing wrong: only the checksum does.
            Statement check(reader.database(), "PRAGMA integrity_check");
            QVERIFY(check.step());
            QCOMPARE(check.text(0), std::string("ok"));
        }
        const VerifyReport report = reader.verify();
        QCOMPARE(report.damage.size(), std::size_t(1));
        const ChunkDamage& d = report.damage.front();
        QCOMPARE(d.signal, std::string("acc"));
        QCOMPARE(d.firstTick, std::int64_t(2048));
        QCOMPARE(d.lastTick, std::int64_t(3071));
        QCOMPARE(d.fromS, 2.048); // tick / 1000 Hz
        QCOMPARE(d.toS, 3.072);
        QCOMPARE(d.what, std::string("checksum mismatch"));
        QCOMPARE(report.unchecked, std::uint64_t(0));
        QCOMPARE(report.chunks, std::uint64_t(5 * (fx::kChannels + 1))); // 5 chunks (1024 x 4 + 904) per signal

        // Replay: the damaged range is refused with its time range, the rest reads.
        const QString message = messageOf([&] { (void)reader.samples(int(kAcc), 0, reader.endTick()); });
        QVERIFY2(message.contains(QStringLiteral("ticks 2048-3071 (2.048-3.072 s)")), qPrintable(message));
        QVERIFY2(message.contains(QStringLiteral("checksum mismatch")), qPrintable(message));
        QCOMPARE(reader.samples(int(kAcc), 0, 2048).values.size(), std::size_t(2048));
        QCOMPARE(reader.samples(int(kAcc) + 1, 0, reader.endTick()).values.size(), std::size_t(5000));
        const QString zoomed = messageOf([&] { (void)reader.overview(int(kAcc), 2000, 2100, 50); });
        QVERIFY2(zoomed.contains(QStringLiteral("2.048-3.072 s")), qPrintable(zoomed));
    }

    // A damaged schema: reading, opening the store and starting a recording are all refused, naming the
    // damage, and leave the file and its folder as they were (no -wal or -shm left beside it).
    void aDamagedSchemaIsRefusedUnchanged_data()
    {
        QTest::addColumn<QString>("damage");
        QTest::addColumn<QString>("readError");
        QTest::addColumn<QString>("writeError");
        QTest::newRow("no event table") << "DROP TABLE event" << "no table 'event'" << "no table 'event'";
        QTest::newRow("newer schema") << "PRAGMA journal_mode=WAL; PRAGMA user_version=99" << "newer Posicast (schema 99"
                                      << "schema 99";
    }
    void aDamagedSchemaIsRefusedUnchanged()
    {
        QFETCH(QString, damage);
        QFETCH(QString, readError);
        QFETCH(QString, writeError);
        const fx::RecordedLibrary lib(100, session());
        fx::sqlOnFile(lib.path, damage.toUtf8().constData());
        const auto before = fx::snapshot(lib.dir.path());
        const QString read = messageOf([&] { SessionReader(lib.path.toStdString(), lib.session); });
        QVERIFY2(read.contains(readError), qPrintable(read));
        const QString store = messageOf([&] { SessionStore(lib.path.toStdString()); });
        QVERIFY2(store.contains(writeError), qPrintable(store));
        engine::SpscQueue<engine::Frame> queue(16);
        const QString recording = messageOf([&] { Recorder(lib.path.toStdString(), SessionInfo{}, fx::layout(), queue); });
        QVERIFY2(recording.contains(writeError), qPrintable(recording));
        QCOMPARE(fx::snapshot(lib.dir.path()), before);
    }

    void aVersionResetOverAFullSchemaMigrates()
    {
        const fx::RecordedLibrary lib(100, session());
        fx::sqlOnFile(lib.path, "PRAGMA user_version=0");
        const QString write = messageOf([&] { SessionStore store(lib.path.toStdString()); });
        QVERIFY2(write.isEmpty(), qPrintable(write)); // not "table meta already exists"
        SessionReader reader(lib.path.toStdString(), lib.session);
        QCOMPARE(reader.database().schemaVersion(), Database::kSchemaVersion);
        QVERIFY(reader.verify().ok());
    }

    void integersOutOfRangeAreRefusedBeforeArithmetic_data()
    {
        QTest::addColumn<QString>("change");
        QTest::addColumn<QString>("expected");
        QTest::newRow("last_tick INT64_MAX") << "UPDATE session SET last_tick = 9223372036854775807"
                                             << "last_tick = 9223372036854775807";
        QTest::newRow("first_tick negative") << "UPDATE session SET first_tick = -9223372036854775808"
                                             << "first_tick = -9223372036854775808";
        QTest::newRow("last before first") << "UPDATE session SET first_tick = 50, last_tick = 10"
                                           << "last_tick = 10, outside [50";
        QTest::newRow("frame_count -1") << "UPDATE session SET frame_count = -1" << "frame_count = -1";
        QTest::newRow("frame_count beyond the ticks") << "UPDATE session SET frame_count = 101" << "frame_count = 101";
        QTest::newRow("sample rate 0") << "UPDATE session SET sample_rate_hz = 0" << "sample_rate_hz";
    }
    void integersOutOfRangeAreRefusedBeforeArithmetic()
    {
        QFETCH(QString, change);
        QFETCH(QString, expected);
        const fx::RecordedLibrary lib(100, session());
        fx::sqlOnFile(lib.path, change.toUtf8().constData());
        const QString read = messageOf([&] { SessionReader(lib.path.toStdString(), lib.session); });
        QVERIFY2(read.contains(expected), qPrintable(read));
        QVERIFY2(read.contains(QStringLiteral("damaged")), qPrintable(read));
    }

    void aChunkOutOfRangeIsDamageNotArithmetic()
    {
        const fx::RecordedLibrary lib(2000, session());
        fx::sqlOnFile(lib.path, "UPDATE chunk SET n = 9223372036854775807 WHERE t0 = 1024 AND signal = "
                  "(SELECT id FROM signal WHERE name = 'y')");
        SessionReader reader(lib.path.toStdString(), lib.session);
        const VerifyReport report = reader.verify();
        QCOMPARE(report.damage.size(), std::size_t(1));
        QCOMPARE(report.damage.front().signal, std::string("y"));
        QCOMPARE(report.damage.front().firstTick, std::int64_t(1024));
        QVERIFY(QString::fromStdString(report.damage.front().what).contains(QStringLiteral("9223372036854775807 samples")));
        QVERIFY(!messageOf([&] { (void)reader.samples(reader.signalIndex("y"), 0, 2000); }).isEmpty());
    }

    // A session whose signal rows are gone (foreign keys off): the reader refuses it, so no reader meets a
    // session with nothing to read its frames from (the CSV export dereferenced the first of no signals).
    void aSessionWithoutSignalsIsRefused()
    {
        const fx::RecordedLibrary lib(3000, session());
        fx::sqlOnFile(lib.path, "PRAGMA foreign_keys=OFF; DELETE FROM signal");
        const QString read = messageOf([&] { SessionReader(lib.path.toStdString(), lib.session); });
        QVERIFY2(read.contains(QStringLiteral("session 1 has no signals, its 3000 frames cannot be read (damaged)")), qPrintable(read));
        // The library as a whole: the chunks refer to signals that are not there.
        const Database db(lib.path.toStdString(), Database::Mode::ReadOnly);
        const std::vector<std::string> problems = db.integrityProblems();
        QCOMPARE(problems.size(), std::size_t(1));
        QCOMPARE(problems.front(), std::string("42 rows of table 'chunk' refer to rows of 'signal' that are not there")); // 3 chunks x 14 signals
    }

    // SQLite's integrity check on the whole file: a page header that disagrees with its page (byte 7, the
    // count of fragmented bytes, of the session table's only page), which no read needs; one line per finding.
    void integrityProblemsSeeADamagedPage()
    {
        const fx::RecordedLibrary lib(3000, session());
        QCOMPARE(Database(lib.path.toStdString(), Database::Mode::ReadOnly).integrityProblems(), std::vector<std::string>{});
        int pageSize = 0;
        int root = 0;
        {
            const Database db(lib.path.toStdString(), Database::Mode::ReadOnly);
            pageSize = db.queryInt("PRAGMA page_size");
            root = db.queryInt("SELECT rootpage FROM sqlite_schema WHERE name = 'session'");
        }
        QFile file(lib.path);
        QVERIFY(file.open(QIODevice::ReadWrite));
        QVERIFY(file.seek(qint64(root - 1) * pageSize + 7));
        QCOMPARE(file.write("\x09", 1), qint64(1));
        file.close();
        const std::vector<std::string> problems = Database(lib.path.toStdString(), Database::Mode::ReadOnly).integrityProblems();
        QVERIFY(!problems.empty());
        for (const std::string& p : problems)
            QVERIFY2(p.find('\n') == std::string::npos && p.find("***") == std::string::npos, p.c_str());
        QVERIFY2(problems.front().find("page " + std::to_string(root)) != std::string::npos, problems.front().c_str());
        SessionReader reader(lib.path.toStdString(), lib.session); // a read that does not need the damage works
        QVERIFY(reader.verify().ok());
        // A write is refused, in one line.
        const QString write = messageOf([&] { SessionStore(lib.path.toStdString()); });
        QVERIFY2(write.contains(QStringLiteral("is damaged (")) && !write.contains(QLatin1Char('\n')), qPrintable(write));
    }

    void anEmptyPathIsRefused()
    {
        for (const Database::Mode mode : {Database::Mode::ReadWrite, Database::Mode::ReadOnly, Database::Mode::ReadOnlyLive}) {
            const QString message = messageOf([&] { Database("", mode); });
            QVERIFY2(message.contains(QStringLiteral("an empty path names no session library")), qPrintable(message));
        }
    }

    // A chunk at the ends of int64 (found by fuzz_session_structure): reported with its range in seconds,
    // computed without overflow (INT64_MAX + 1 wrapped to a negative end before).
    void aChunkAtTheEndsOfInt64IsReported_data()
    {
        QTest::addColumn<qint64>("t0");
        QTest::addColumn<qint64>("lastTick"); // the chunk's 976 samples (2000 = 1024 + 976) added only to a tick at most 2^53
        QTest::newRow("INT64_MAX") << std::numeric_limits<qint64>::max() << std::numeric_limits<qint64>::max();
        QTest::newRow("INT64_MIN") << std::numeric_limits<qint64>::min() << std::numeric_limits<qint64>::min() + 975;
    }
    void aChunkAtTheEndsOfInt64IsReported()
    {
        QFETCH(qint64, t0);
        QFETCH(qint64, lastTick);
        const fx::RecordedLibrary lib(2000, session());
        fx::sqlOnFile(lib.path, QStringLiteral("UPDATE chunk SET t0 = %1 WHERE t0 = 1024 AND signal = "
                                               "(SELECT id FROM signal WHERE name = 'y'); DELETE FROM chunk_samples WHERE t0 = 1024 "
                                               "AND signal = (SELECT id FROM signal WHERE name = 'y')").arg(t0).toUtf8().constData());
        const VerifyReport report = SessionReader(lib.path.toStdString(), lib.session).verify();
        QCOMPARE(report.damage.size(), std::size_t(1));
        const ChunkDamage& d = report.damage.front();
        QCOMPARE(d.firstTick, std::int64_t(t0));
        QCOMPARE(d.lastTick, std::int64_t(lastTick));
        QCOMPARE(d.fromS, static_cast<double>(t0) / 1000.0); // the session starts at tick 0, 1 kHz
        QCOMPARE(d.toS, (static_cast<double>(lastTick) + 1.0) / 1000.0);
    }

    // A recorded response whose output lost a chunk: refused as damage, not handed on as two records of
    // different lengths (which identification refused as a usage error).
    void aResponseWithAMissingChunkIsDamage()
    {
        const fx::RecordedLibrary lib(3000, session());
        fx::sqlOnFile(lib.path, "PRAGMA foreign_keys=ON; DELETE FROM chunk WHERE t0 = 1024 AND signal = "
                                "(SELECT id FROM signal WHERE name = 'acc')");
        const QString message = messageOf([&] { (void)readRecordedResponse(lib.path.toStdString(), lib.session, "r_shaped", "acc"); });
        QVERIFY2(message.contains(QStringLiteral("signal 'r_shaped' holds 3000 samples, 'acc' 1976 (damaged)")), qPrintable(message));
    }

    void readsNeverCreateALibrary()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath(QStringLiteral("typo.posicast")).toStdString();
        const QString read = messageOf([&] { SessionReader(path, 1); });
        QVERIFY2(read.contains(QStringLiteral("there is no session library at")), qPrintable(read));
        const QString list = messageOf([&] { SessionStore(path, Database::Mode::ReadOnly); });
        QVERIFY(!list.isEmpty());
        QVERIFY(fx::snapshot(dir.path()).isEmpty());
        const QString folder = messageOf([&] { SessionReader(dir.path().toStdString(), 1); });
        QVERIFY2(folder.contains(QStringLiteral("is a folder")), qPrintable(folder));
    }

    void aValidLibraryIsReadWithoutSideFiles()
    {
        const fx::RecordedLibrary lib(3000, session());
        const auto before = fx::snapshot(lib.dir.path());
        {
            SessionReader reader(lib.path.toStdString(), lib.session);
            QCOMPARE(reader.samples(0, 0, 3000).values.size(), std::size_t(3000));
            QVERIFY(reader.verify().ok());
            QCOMPARE(fx::snapshot(lib.dir.path()), before);
        }
        QCOMPARE(fx::snapshot(lib.dir.path()), before);
    }

    void aSchema2LibraryReadsAndMigrates()
    {
        const fx::RecordedLibrary lib(1500, session(), "old.posicast");
        // What a library of schema 2 looks like: no checksum column.
        fx::sqlOnFile(lib.path, "ALTER TABLE chunk_samples DROP COLUMN crc; PRAGMA user_version=2");
        {
            SessionReader reader(lib.path.toStdString(), lib.session);
            QVERIFY(!reader.database().hasChunkChecksums());
            QCOMPARE(reader.samples(3, 0, 1500).values[1499], fx::value(1499, 3));
            const VerifyReport report = reader.verify();
            QVERIFY(report.ok());
            QCOMPARE(report.unchecked, report.chunks);
        }
        const std::int64_t next = fx::recordFrames(lib.path.toStdString(), session(), 100); // migrates to 3
        SessionReader reader(lib.path.toStdString(), next);
        QCOMPARE(reader.database().schemaVersion(), 3);
        QVERIFY(reader.database().hasChunkChecksums());
        QCOMPARE(reader.verify().unchecked, std::uint64_t(0));
        QCOMPARE(SessionReader(lib.path.toStdString(), lib.session).verify().unchecked, std::uint64_t(2 * (fx::kChannels + 1)));
    }

    void aFastRecordingIntoANearlyFullDiskKeepsWhatFits()
    {
        // As a headless run: the producer never drops (it waits for room), faster than real time.
        QTemporaryDir dir;
        const std::string path = dir.filePath(QStringLiteral("small.posicast")).toStdString();
        engine::SpscQueue<engine::Frame> queue(1 << 14);
        RecorderOptions options;
        options.maxFileBytes = 3 << 20; // a disk with 3 MB left
        Recorder recorder(path, SessionInfo{}, fx::layout(), queue, options);
        std::atomic<int> calls{0};
        recorder.setErrorCallback([&](const std::string&) { calls.fetch_add(1); });
        recorder.start();
        const std::uint64_t pushed = 400000; // 44.8 MB of samples: far more than fits
        for (std::uint64_t t = 0; t < pushed; ++t)
            while (!queue.push(fx::frame(t)))
                std::this_thread::yield();
        recorder.stop();
        QCOMPARE(calls.load(), 1);
        // 3 MB hold about 3e6 / (14 signals x 8 B) = 26 800 frames; with commits of 256 KiB all but the
        // last one or two of them are kept (a 200 ms batch alone held more than the disk).
        QVERIFY2(recorder.framesCommitted() >= 15000, qPrintable(QString::number(recorder.framesCommitted())));
        QCOMPARE(recorder.framesCommitted() + recorder.framesLost(), pushed);
        SessionReader reader(path, recorder.sessionId());
        QCOMPARE(static_cast<std::uint64_t>(reader.summary().frameCount), recorder.framesCommitted());
        QVERIFY(reader.verify().ok());
    }
};

QTEST_GUILESS_MAIN(TestLibraryDamage)
#include "tst_library_damage.moc"
