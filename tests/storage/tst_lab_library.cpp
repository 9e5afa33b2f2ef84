// The lab library on a PostgreSQL cluster of the test's own (tests/common/postgres_cluster.hpp): publish,
// re-publish without duplicates, a publishing CLI killed with SIGKILL and resumed, two benches publishing
// at once, a bench unable to change another bench's session, searches, an unreachable server, and every
// session read back from the server equal, frame for frame, to the local one and to the fixture's values.
#include "core/storage/lab_library.hpp"
#include "core/storage/lab_publisher.hpp"
#include "core/storage/recorder.hpp"
#include "core/storage/session_reader.hpp"
#include "tests/common/postgres_cluster.hpp"
#include "tests/common/processes.hpp"
#include "tests/storage/recording_fixture.hpp"

#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTest>

#include <libpq-fe.h>

#include <cmath>
#include <cstring>
#include <map>
#include <thread>

using namespace posicast;
using namespace posicast::storage;
namespace fx = posicast::storage::testing;

namespace {

struct Recording {
    QString name;
    std::string rig = "flexible-arm";
    std::string shaper = "ZVD";
    std::vector<std::string> tags;
    std::uint64_t frames = 3000;
    std::uint64_t gapFrom = 0, gapTo = 0;   // ticks [gapFrom, gapTo) dropped
    bool interrupted = false;
};

// Records a session of fixture frames (values known per tick) with two events; returns its id. program: the
// reference program's kind its description records (none if empty).
std::int64_t record(const QString& library, const Recording& r, const std::string& program = {})
{
    engine::SpscQueue<engine::Frame> queue(8192);
    SessionInfo info;
    info.name = r.name.toStdString();
    info.rig = r.rig;
    info.rigParamsJson = R"({"source":"builtin:arm"})";
    info.experimentJson = R"({"shaper":")" + r.shaper + R"(","seed":7)"
                          + (program.empty() ? std::string() : R"(,"program":{"kind":")" + program + R"("})") + "}";
    info.appVersion = "test";
    info.tags = r.tags;
    info.notes = "notes of " + info.name;
    Recorder recorder(library.toStdString(), info, fx::layout(1000.0), queue,
                      {.commitInterval = std::chrono::milliseconds(50), .chunkSamples = 500, .maxFileBytes = 0});
    recorder.start();
    recorder.addEvent({10, event_kind::kShaperToggled, R"({"on":true})"});
    recorder.addEvent({1200, event_kind::kNote, R"({"text":"à la fin"})"});
    for (std::uint64_t t = 0; t < r.frames; ++t) {
        if (t >= r.gapFrom && t < r.gapTo)
            continue;
        while (!queue.push(fx::frame(t)))
            std::this_thread::yield();
    }
    recorder.stop();
    if (r.interrupted) {
        Database db(library.toStdString());
        Statement(db, "UPDATE session SET ended_utc = NULL WHERE id = ?1").bind(1, recorder.sessionId()).run();
    }
    return recorder.sessionId();
}

// A search with these fields set.
LabQuery where(std::initializer_list<std::pair<std::string LabQuery::*, std::string>> fields)
{
    LabQuery q;
    for (const auto& [field, value] : fields)
        q.*field = value;
    return q;
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Everything a session holds, compared between two libraries; the samples also against the fixture.
void expectSameSession(const QString& localPath, std::int64_t localId, const std::string& copyPath, std::int64_t copyId)
{
    const SessionReader a(localPath.toStdString(), localId);
    const SessionReader b(copyPath, copyId);
    const SessionSummary& s = a.summary();
    const SessionSummary& t = b.summary();
    QCOMPARE(t.name, s.name);
    QCOMPARE(t.startedUtc, s.startedUtc);
    QCOMPARE(t.endedUtc, s.endedUtc);
    QCOMPARE(t.endReason, s.endReason);
    QCOMPARE(t.rig, s.rig);
    QCOMPARE(t.rigParamsJson, s.rigParamsJson);
    QCOMPARE(t.experimentJson, s.experimentJson);
    QCOMPARE(t.appVersion, s.appVersion);
    QCOMPARE(t.sampleRateHz, s.sampleRateHz);
    QCOMPARE(t.notes, s.notes);
    QCOMPARE(t.tags, s.tags);
    QCOMPARE(t.firstTick, s.firstTick);
    QCOMPARE(t.lastTick, s.lastTick);
    QCOMPARE(t.frameCount, s.frameCount);
    QCOMPARE(b.signalList().size(), a.signalList().size());
    for (std::size_t k = 0; k < a.signalList().size(); ++k) {
        const SignalInfo& x = a.signalList()[k];
        const SignalInfo& y = b.signalList()[k];
        QCOMPARE(y.name, x.name);
        QCOMPARE(y.unit, x.unit);
        QCOMPARE(y.label, x.label);
        QCOMPARE(y.rateHz, x.rateHz);
        QCOMPARE(y.position, x.position);
        const Series p = a.samples(static_cast<int>(k), a.firstTick(), a.endTick());
        const Series q = b.samples(static_cast<int>(k), b.firstTick(), b.endTick());
        QCOMPARE(q.ticks, p.ticks);
        QVERIFY2(sameBits(q.values, p.values), x.name.c_str());
        QCOMPARE(static_cast<std::int64_t>(p.ticks.size()), s.frameCount);
        // The fixture says what every sample is.
        for (std::size_t i = 0; i < q.ticks.size(); i += 97) {
            const auto tick = static_cast<std::uint64_t>(q.ticks[i]);
            const double expected = k < fx::kChannels ? fx::value(tick, k) : static_cast<double>(fx::flags(tick));
            QCOMPARE(q.values[i], expected);
        }
    }
    const std::vector<Event> e = a.events(), f = b.events();
    QCOMPARE(f.size(), e.size());
    for (std::size_t i = 0; i < e.size(); ++i) {
        QCOMPARE(f[i].tick, e[i].tick);
        QCOMPARE(f[i].kind, e[i].kind);
        QCOMPARE(f[i].payloadJson, e[i].payloadJson);
    }
}

std::int64_t countOf(LabLibrary& lab, const std::string& sql)
{
    PGresult* r = PQexec(lab.handle(), sql.c_str());
    const std::int64_t n = PQresultStatus(r) == PGRES_TUPLES_OK ? std::stoll(PQgetvalue(r, 0, 0)) : -1;
    PQclear(r);
    return n;
}

// Rows of every table of the lab library, as one string to compare before and after.
std::string census(LabLibrary& admin)
{
    std::string all;
    for (const char* table : {"session", "tag", "signal", "chunk", "event", "metric"})
        all += std::string(table) + "=" + std::to_string(countOf(admin, std::string("SELECT count(*) FROM posicast.") + table)) + " ";
    return all;
}

// Runs sql as the connection's role; returns the rows it changed, or -1 with the server's error.
int changedRows(LabLibrary& lab, const std::string& sql, std::string* error = nullptr)
{
    PGresult* r = PQexec(lab.handle(), sql.c_str());
    int n = -1;
    if (PQresultStatus(r) == PGRES_COMMAND_OK)
        n = std::atoi(PQcmdTuples(r));
    else if (error)
        *error = PQresultErrorMessage(r);
    PQclear(r);
    return n;
}

} // namespace

class TestLabLibrary : public QObject {
    Q_OBJECT
private:
    test::PostgresCluster m_cluster;
    QTemporaryDir m_dir;
    QString m_benchA, m_benchB, m_benchC;   // the local libraries of three benches
    std::string m_cache;
    std::unique_ptr<LabLibrary> m_admin;
    std::int64_t m_pendulum2 = 0;           // its id in bench B's library

    QString local(const char* name) const { return m_dir.filePath(QString::fromLatin1(name)); }

    // bench_a become the group posicast_bench (SET ROLE) writes nothing: not a row of its own, not one
    // as the group, and it changes none of its own rows.
    void expectGroupWritesRefused(LabLibrary& a)
    {
        const std::string before = census(*m_admin);
        QCOMPARE(changedRows(a, "SET ROLE posicast_bench"), 0);
        QCOMPARE(a.role(), std::string("bench_a"));
        for (const char* bench : {"DEFAULT", "'posicast_bench'", "'bench_a'"}) {
            std::string error;
            QCOMPARE(changedRows(a, std::string("INSERT INTO posicast.session(uid, bench, user_name, local_id, started_utc, "
                                                "started, rig, app_version, sample_rate_hz) VALUES (gen_random_uuid(), ")
                                        + bench + ", 'mallory', 1, 'x', now(), 'arm', 'x', 1)", &error), -1);
            QVERIFY2(error.find("row-level security") != std::string::npos, error.c_str());
        }
        QCOMPARE(changedRows(a, "UPDATE posicast.session SET name = 'the group''s' WHERE bench = 'bench_a'"), 0);
        QCOMPARE(changedRows(a, "UPDATE posicast.metric SET value = 0 WHERE bench = 'bench_a'"), 0);
        QCOMPARE(changedRows(a, "DELETE FROM posicast.tag WHERE bench = 'bench_a'"), 0);
        QCOMPARE(changedRows(a, "DELETE FROM posicast.session WHERE bench = 'bench_a'"), 0);
        QCOMPARE(changedRows(a, "RESET ROLE"), 0);
        QCOMPARE(census(*m_admin), before);
    }

private slots:
    void initTestCase()
    {
        POSICAST_START_POSTGRES(m_cluster);
        QString error;
        const test::CliResult init = test::runCli({QStringLiteral("lab"), QStringLiteral("init"), QStringLiteral("--server"),
                                                   QString::fromStdString(m_cluster.url(QStringLiteral("admin")))});
        QVERIFY2(init.exitCode == 0, qPrintable(init.err));
        QVERIFY2(init.out.contains(QLatin1String("schema 3 (was 0)")), qPrintable(init.out));
        m_admin = std::make_unique<LabLibrary>(m_cluster.url(QStringLiteral("admin")));
        for (const char* bench : {"bench_a", "bench_b", "bench_c"})
            QVERIFY2(m_cluster.addBench(QString::fromLatin1(bench), &error), qPrintable(error));
        m_benchA = local("bench-a.posicast");
        m_benchB = local("bench-b.posicast");
        m_benchC = local("bench-c.posicast");
        m_cache = local("cache.posicast").toStdString();
    }

    void initAgainChangesNothing()
    {
        const std::string before = census(*m_admin);
        const test::CliResult init = test::runCli({QStringLiteral("lab"), QStringLiteral("init"), QStringLiteral("--server"),
                                                   QString::fromStdString(m_cluster.url(QStringLiteral("admin")))});
        QVERIFY2(init.exitCode == 0, qPrintable(init.err));
        QVERIFY2(init.out.contains(QLatin1String("up to date (schema 3)")), qPrintable(init.out));
        QCOMPARE(m_admin->schemaVersion(), LabLibrary::kSchemaVersion);
        QCOMPARE(census(*m_admin), before);
    }

    void publishedSessionReadsBackFrameForFrame()
    {
        const std::int64_t id = record(m_benchA, {QStringLiteral("arm steps"), "flexible-arm", "ZVD", {"lab1", "steps"},
                                                  5000, 2100, 2350, false});
        const int localVersion = Database(m_benchA.toStdString()).schemaVersion();
        LabLibrary lab(m_cluster.url(QStringLiteral("bench_a")));
        QCOMPARE(lab.role(), std::string("bench_a"));
        const auto results = publishSessions(m_benchA.toStdString(), lab, {id}, {"alice"});
        QCOMPARE(results.size(), std::size_t(1));
        QVERIFY(!results[0].outcome.alreadyThere);
        QCOMPARE(results[0].outcome.frames, std::int64_t(5000 - 250));

        const LabSession s = lab.get(results[0].outcome.serverId);
        QCOMPARE(s.bench, std::string("bench_a"));
        QCOMPARE(s.user, std::string("alice"));
        QCOMPARE(s.method, std::string("zvd"));
        QVERIFY(s.ownBench);
        QCOMPARE(s.metrics.size(), std::size_t(5));
        expectSameSession(m_benchA, id, m_cache, lab.fetch(s.summary.id, m_cache));

        // The marks are tables of their own: the library's schema version is what it was, so a Posicast
        // that knows nothing of publishing still opens it, and the file is sound.
        Database db(m_benchA.toStdString());
        QCOMPARE(db.schemaVersion(), localVersion);
        QCOMPARE(Statement(db, "PRAGMA integrity_check").step(), true);
        PublicationLog log(db);
        QCOMPARE(log.publishedAs(id, lab.labId()), std::optional<std::int64_t>(s.summary.id));
    }

    void interruptedSessionKeepsItsMissingEnd()
    {
        const std::int64_t id = record(m_benchA, {QStringLiteral("cut off"), "flexible-arm", "EI", {}, 1700, 0, 0, true});
        LabLibrary lab(m_cluster.url(QStringLiteral("bench_a")));
        const auto results = publishSessions(m_benchA.toStdString(), lab, {id}, {"alice"});
        const LabSession s = lab.get(results.at(0).outcome.serverId);
        QVERIFY(s.summary.interrupted());
        expectSameSession(m_benchA, id, m_cache, lab.fetch(s.summary.id, m_cache));
    }

    void republishingChangesNothing()
    {
        LabLibrary lab(m_cluster.url(QStringLiteral("bench_a")));
        const std::string before = census(*m_admin);
        const auto all = SessionStore(m_benchA.toStdString()).list();
        std::vector<std::int64_t> ids;
        for (const auto& s : all)
            ids.push_back(s.id);
        QCOMPARE(ids.size(), std::size_t(2));
        QVERIFY(unpublishedSessions(m_benchA.toStdString(), lab).empty());
        for (const auto& r : publishSessions(m_benchA.toStdString(), lab, ids, {"alice"}))
            QVERIFY(r.outcome.alreadyThere);
        QCOMPARE(census(*m_admin), before);

        // Even with the local marks lost the session's uid is the same: still no duplicate.
        {
            Database db(m_benchA.toStdString());
            db.exec("DELETE FROM lab_publication");
        }
        QCOMPARE(unpublishedSessions(m_benchA.toStdString(), lab).size(), std::size_t(2));
        const test::CliResult cli = test::runCli({QStringLiteral("sessions"), QStringLiteral("publish"), QStringLiteral("--all"),
                                                  QStringLiteral("--server"), QString::fromStdString(m_cluster.url(QStringLiteral("bench_a"))),
                                                  QStringLiteral("--db"), m_benchA, QStringLiteral("--json")});
        QVERIFY2(cli.exitCode == 0, qPrintable(cli.err));
        QVERIFY2(cli.out.count(QLatin1String("\"alreadyThere\":true")) == 2, qPrintable(cli.out));
        QCOMPARE(census(*m_admin), before);
        QVERIFY(unpublishedSessions(m_benchA.toStdString(), lab).empty());
    }

    void twoBenchesPublishAtOnce()
    {
        const std::int64_t a = record(m_benchA, {QStringLiteral("arm again"), "flexible-arm", "ZV", {"lab2"}, 20000, 0, 0, false});
        const std::int64_t b1 = record(m_benchB, {QStringLiteral("pendulum 1"), "pendulum", "EI", {"lab2"}, 20000, 0, 0, false});
        const std::int64_t b2 = m_pendulum2 = record(m_benchB, {QStringLiteral("pendulum 2"), "pendulum", "ZVD", {}, 15000, 700, 900, false});
        std::vector<PublishResult> fromA, fromB;
        std::string errorA, errorB;
        const auto publishAll = [this](const QString& library, const char* role, const char* user,
                                       std::vector<PublishResult>& results, std::string& error) {
            try {
                LabLibrary lab(m_cluster.url(QString::fromLatin1(role)));
                results = publishSessions(library.toStdString(), lab, unpublishedSessions(library.toStdString(), lab), {user});
            } catch (const std::exception& e) {
                error = e.what();
            }
        };
        std::thread benchA(publishAll, m_benchA, "bench_a", "alice", std::ref(fromA), std::ref(errorA));
        std::thread benchB(publishAll, m_benchB, "bench_b", "bob", std::ref(fromB), std::ref(errorB));
        benchA.join();
        benchB.join();
        QVERIFY2(errorA.empty(), errorA.c_str());
        QVERIFY2(errorB.empty(), errorB.c_str());
        QCOMPARE(fromA.size(), std::size_t(1));
        QCOMPARE(fromB.size(), std::size_t(2));

        LabLibrary lab(m_cluster.url(QStringLiteral("bench_b")));
        QCOMPARE(lab.list(where({{&LabQuery::bench, "bench_a"}})).size(), std::size_t(3));
        QCOMPARE(lab.list(where({{&LabQuery::bench, "BENCH_B"}})).size(), std::size_t(2));
        expectSameSession(m_benchA, a, m_cache, lab.fetch(fromA[0].outcome.serverId, m_cache));
        expectSameSession(m_benchB, b1, m_cache, lab.fetch(fromB[0].outcome.serverId, m_cache));
        expectSameSession(m_benchB, b2, m_cache, lab.fetch(fromB[1].outcome.serverId, m_cache));
        QVERIFY(!lab.get(fromA[0].outcome.serverId).ownBench);
        QVERIFY(lab.get(fromB[0].outcome.serverId).ownBench);
    }

    void benchCannotChangeAnotherBenchsSession()
    {
        LabLibrary b(m_cluster.url(QStringLiteral("bench_b")));
        const auto ofA = b.list(where({{&LabQuery::bench, "bench_a"}}));
        QVERIFY(!ofA.empty());
        const std::string id = std::to_string(ofA.front().summary.id);
        const std::string before = census(*m_admin);
        const LabSession original = b.get(ofA.front().summary.id);

        // Updates and deletes see no row of another bench.
        QCOMPARE(changedRows(b, "UPDATE posicast.session SET name = 'mine now' WHERE id = " + id), 0);
        QCOMPARE(changedRows(b, "UPDATE posicast.session SET bench = 'bench_b' WHERE id = " + id), 0);
        QCOMPARE(changedRows(b, "DELETE FROM posicast.session WHERE id = " + id), 0);
        QCOMPARE(changedRows(b, "DELETE FROM posicast.chunk WHERE signal IN (SELECT id FROM posicast.signal WHERE session = " + id + ")"), 0);
        QCOMPARE(changedRows(b, "UPDATE posicast.event SET payload = '{}' WHERE session = " + id), 0);
        // Rows added to its session are refused: as the other bench (policy) or as one's own (foreign key).
        std::string error;
        QCOMPARE(changedRows(b, "INSERT INTO posicast.tag(session, bench, name) VALUES (" + id + ", 'bench_a', 'x')", &error), -1);
        QVERIFY2(error.find("row-level security") != std::string::npos, error.c_str());
        QCOMPARE(changedRows(b, "INSERT INTO posicast.tag(session, name) VALUES (" + id + ", 'x')", &error), -1);
        QVERIFY2(error.find("foreign key") != std::string::npos, error.c_str());
        QCOMPARE(changedRows(b, "INSERT INTO posicast.chunk(signal, t0, n, samples) SELECT id, 999999, 1, "
                                "'\\x0000000000000000'::bytea FROM posicast.signal WHERE session = " + id + " LIMIT 1", &error), -1);
        QCOMPARE(changedRows(b, "INSERT INTO posicast.session(uid, bench, user_name, local_id, started_utc, started, rig, "
                                "app_version, sample_rate_hz) VALUES (gen_random_uuid(), 'bench_a', 'mallory', 1, 'x', now(), "
                                "'arm', 'x', 1)", &error), -1);
        // The publisher refuses too: it connects as its own role.
        QCOMPARE(census(*m_admin), before);
        const LabSession after = b.get(ofA.front().summary.id);
        QCOMPARE(after.summary.name, original.summary.name);
        QCOMPARE(after.bench, std::string("bench_a"));
    }

    void searchesByRigBenchUserTagDateAndMethod()
    {
        LabLibrary lab(m_cluster.url(QStringLiteral("bench_c")));
        // Published so far: bench_a (alice) arm steps ZVD [lab1, steps], cut off EI, arm again ZV [lab2];
        // bench_b (bob) pendulum 1 EI [lab2], pendulum 2 ZVD.
        QCOMPARE(lab.list().size(), std::size_t(5));
        QCOMPARE(lab.list(where({{&LabQuery::rig, "pendulum"}})).size(), std::size_t(2));
        QCOMPARE(lab.list(where({{&LabQuery::rig, "flexible-arm"}, {&LabQuery::bench, "bench_a"}})).size(), std::size_t(3));
        QCOMPARE(lab.list(where({{&LabQuery::user, "Alice"}})).size(), std::size_t(3));
        QCOMPARE(lab.list(where({{&LabQuery::user, "bob"}, {&LabQuery::method, "zvd"}})).size(), std::size_t(1));
        QCOMPARE(lab.list(where({{&LabQuery::tag, "lab2"}})).size(), std::size_t(2));
        QCOMPARE(lab.list(where({{&LabQuery::tag, "lab"}})).size(), std::size_t(0));      // a tag matches whole
        QCOMPARE(lab.list(where({{&LabQuery::text, "lab"}})).size(), std::size_t(3));     // the text search inside tags too
        QCOMPARE(lab.list(where({{&LabQuery::method, "EI"}})).size(), std::size_t(2));
        const QDate today = QDate::currentDate();
        const auto date = [](QDate d) { return d.toString(Qt::ISODate).toStdString(); };
        QCOMPARE(lab.list(where({{&LabQuery::fromUtc, date(today.addDays(-1))}})).size(), std::size_t(5));
        QCOMPARE(lab.list(where({{&LabQuery::fromUtc, date(today.addDays(1))}})).size(), std::size_t(0));
        QCOMPARE(lab.list(where({{&LabQuery::toUtc, date(today.addDays(-1))}})).size(), std::size_t(0));
        const auto sessions = lab.list();
        for (std::size_t i = 1; i < sessions.size(); ++i)
            QVERIFY(sessions[i - 1].summary.startedUtc >= sessions[i].summary.startedUtc);

        // A date the server could not read is named, as a usage error, before anything is asked of it.
        for (const char* option : {"--since", "--until"}) {
            const test::CliResult bad = test::runCli({QStringLiteral("sessions"), QStringLiteral("list"), QStringLiteral("--server"),
                                                      QString::fromStdString(m_cluster.url(QStringLiteral("bench_c"))),
                                                      QString::fromLatin1(option), QStringLiteral("2026-13-45")});
            const QString named = QString::fromLatin1(option + 2) + QStringLiteral(": '2026-13-45' is not a date or time");
            QVERIFY2(test::usageErrorProblem(bad, named).isEmpty(), qPrintable(test::usageErrorProblem(bad, named)));
        }

        const test::CliResult cli = test::runCli({QStringLiteral("sessions"), QStringLiteral("list"), QStringLiteral("--server"),
                                                  QString::fromStdString(m_cluster.url(QStringLiteral("bench_c"))),
                                                  QStringLiteral("--bench"), QStringLiteral("bench_b"), QStringLiteral("--json")});
        QVERIFY2(cli.exitCode == 0, qPrintable(cli.err));
        QCOMPARE(cli.out.count(QLatin1String("\"bench\":\"bench_b\"")), 2);
        QCOMPARE(cli.out.count(QLatin1String("\"user\":\"bob\"")), 2);
    }

    void exportFromTheServerEqualsTheLocalExport()
    {
        LabLibrary lab(m_cluster.url(QStringLiteral("bench_b")));
        const LabSession s = lab.list(where({{&LabQuery::text, "pendulum 2"}})).at(0);
        const QString server = QString::fromStdString(m_cluster.url(QStringLiteral("bench_b")));
        const QString fromServer = m_dir.filePath(QStringLiteral("server.csv")), fromLocal = m_dir.filePath(QStringLiteral("local.csv"));
        const test::CliResult a = test::runCli({QStringLiteral("sessions"), QStringLiteral("export"), QString::number(s.summary.id),
                                                QStringLiteral("--server"), server, QStringLiteral("--cache"), QString::fromStdString(m_cache),
                                                QStringLiteral("--out"), fromServer});
        QVERIFY2(a.exitCode == 0, qPrintable(a.err));
        const test::CliResult b = test::runCli({QStringLiteral("sessions"), QStringLiteral("export"), QString::number(m_pendulum2),
                                                QStringLiteral("--db"), m_benchB, QStringLiteral("--out"), fromLocal});
        QVERIFY2(b.exitCode == 0, qPrintable(b.err));
        QFile x(fromServer), y(fromLocal);
        QVERIFY(x.open(QIODevice::ReadOnly) && y.open(QIODevice::ReadOnly));
        const QByteArray serverCsv = x.readAll();
        QVERIFY(serverCsv.size() > 100000);
        QVERIFY(serverCsv == y.readAll());
    }

    // The lab cache can be seen and cleared: lab cache status|clear.
    void theLabCacheIsSeenAndCleared()
    {
        const QString cache = m_dir.filePath(QStringLiteral("cache-to-clear.posicast"));
        LabLibrary lab(m_cluster.url(QStringLiteral("bench_b")));
        lab.fetch(lab.list(where({{&LabQuery::text, "pendulum 2"}})).at(0).summary.id, cache.toStdString());
        const auto cacheCli = [&](const char* what) {
            return test::runCli({QStringLiteral("lab"), QStringLiteral("cache"), QString::fromLatin1(what), QStringLiteral("--cache"), cache});
        };
        const test::CliResult status = cacheCli("status");
        QVERIFY2(status.exitCode == 0, qPrintable(status.err));
        const qint64 bytes = QFileInfo(cache).size() + QFileInfo(cache + QStringLiteral("-wal")).size();
        QVERIFY(bytes > 100000);
        QVERIFY2(status.out.contains(QStringLiteral("holds 1 sessions, %1 MB").arg(static_cast<double>(bytes) / 1048576.0, 0, 'f', 1)),
                 qPrintable(status.out));
        const test::CliResult clear = cacheCli("clear");
        QVERIFY2(clear.exitCode == 0, qPrintable(clear.err));
        QVERIFY2(clear.out.contains(QLatin1String("Removed the lab cache")), qPrintable(clear.out));
        QVERIFY(!QFileInfo::exists(cache));
        QVERIFY(cacheCli("status").out.contains(QLatin1String("There is no lab cache")));
        QVERIFY(test::usageErrorProblem(cacheCli("shrink"), QStringLiteral("unknown action 'shrink'")).isEmpty());
    }

    // The CLI killed with SIGKILL while it uploads: the local library passes integrity_check, the server
    // holds nothing of the session; publishing again puts all of it there.
    void killedPublisherLeavesBothConsistentAndResumes()
    {
        const std::int64_t id = record(m_benchC, {QStringLiteral("long run"), "flexible-arm", "ZVD", {}, 300000, 0, 0, false});
        const QString server = QString::fromStdString(m_cluster.url(QStringLiteral("bench_c")));
        const std::string before = census(*m_admin);
        QProcess cli;
        cli.start(QStringLiteral(POSICAST_CLI_PATH), {QStringLiteral("sessions"), QStringLiteral("publish"), QStringLiteral("--all"),
                                                      QStringLiteral("--server"), server, QStringLiteral("--db"), m_benchC});
        QVERIFY(cli.waitForStarted());
        cli.setReadChannel(QProcess::StandardError);
        QByteArray progress;
        // Killed once a fifth of the session is on its way (at least one batch of chunks is in the open
        // transaction), well before the end.
        long long done = 0;
        while (done < 60000) {
            QVERIFY2(cli.waitForReadyRead(30000), "the publisher reported no progress");
            progress += cli.readAllStandardError();
            const QList<QByteArray> lines = progress.split('\n');
            for (const QByteArray& line : lines)
                if (line.contains(" of "))
                    done = std::max(done, line.mid(line.indexOf(':') + 2).split(' ').value(0).toLongLong());
        }
        cli.kill();
        QVERIFY(cli.waitForFinished());
        QVERIFY2(done < 300000, progress.constData());

        {
            Database db(m_benchC.toStdString(), Database::Mode::ReadOnly);
            Statement check(db, "PRAGMA integrity_check");
            QVERIFY(check.step());
            QCOMPARE(check.text(0), std::string("ok"));
        }
        // The server rolls the dead connection's transaction back.
        QTRY_COMPARE_WITH_TIMEOUT(countOf(*m_admin, "SELECT count(*) FROM pg_stat_activity WHERE usename = 'bench_c'"),
                                  std::int64_t(0), 20000);
        // Killed before its commit (the usual case) the server holds nothing of it; on a machine so loaded
        // that the publisher got to its commit before the kill, it holds all of it.
        const std::int64_t held = countOf(*m_admin, "SELECT count(*) FROM posicast.session WHERE bench = 'bench_c'");
        QVERIFY(held == 0 || held == 1);
        if (held == 0) {
            QCOMPARE(census(*m_admin), before);
        } else {
            LabLibrary lab(m_cluster.url(QStringLiteral("bench_c")));
            const auto whole = lab.list(where({{&LabQuery::bench, "bench_c"}}));
            expectSameSession(m_benchC, id, m_cache, lab.fetch(whole.at(0).summary.id, m_cache));
        }

        const test::CliResult again = test::runCli({QStringLiteral("sessions"), QStringLiteral("publish"), QStringLiteral("--all"),
                                                    QStringLiteral("--server"), server, QStringLiteral("--db"), m_benchC,
                                                    QStringLiteral("--user"), QStringLiteral("carol"), QStringLiteral("--json")}, 300000);
        QVERIFY2(again.exitCode == 0, qPrintable(again.err));
        LabLibrary lab(m_cluster.url(QStringLiteral("bench_c")));
        const auto ofC = lab.list(where({{&LabQuery::bench, "bench_c"}}));
        QCOMPARE(ofC.size(), std::size_t(1));
        QCOMPARE(ofC[0].user, std::string("carol"));
        expectSameSession(m_benchC, id, m_cache, lab.fetch(ofC[0].summary.id, m_cache));
    }

    // A session whose name is not UTF-8 (the server refuses such text) is named with why, and the sessions
    // after it are published all the same; the command exits 1. Corrected, it goes up with the next run.
    void aSessionThatCannotBePublishedDoesNotBlockTheRest()
    {
        const QString library = local("bench-d.posicast");
        const std::int64_t bad = record(library, {QStringLiteral("to be spoilt"), "pendulum", "ZV", {}, 1500, 0, 0, false});
        const std::int64_t good = record(library, {QStringLiteral("good after bad"), "pendulum", "ZV", {}, 1500, 0, 0, false});
        Database(library.toStdString()).exec("UPDATE session SET name = CAST(x'41ff42' AS TEXT) WHERE id = " + std::to_string(bad));
        const QStringList publish = {QStringLiteral("sessions"), QStringLiteral("publish"), QStringLiteral("--all"),
                                     QStringLiteral("--server"), QString::fromStdString(m_cluster.url(QStringLiteral("bench_c"))),
                                     QStringLiteral("--db"), library, QStringLiteral("--json")};
        const test::CliResult first = test::runCli(publish);
        QCOMPARE(first.exitCode, 1);
        QVERIFY2(first.err.contains(QStringLiteral("Session %1 was not published: session %1: its name is not valid UTF-8").arg(bad)),
                 qPrintable(first.err));
        const QJsonObject report = QJsonDocument::fromJson(first.out.toUtf8()).object();
        QCOMPARE(report.value(QLatin1String("published")).toArray().size(), 1);
        QCOMPARE(report.value(QLatin1String("published")).toArray().at(0).toObject().value(QLatin1String("local")).toInteger(), good);
        QCOMPARE(report.value(QLatin1String("failed")).toArray().at(0).toObject().value(QLatin1String("local")).toInteger(), bad);
        LabLibrary lab(m_cluster.url(QStringLiteral("bench_c")));
        QCOMPARE(lab.list(where({{&LabQuery::text, "good after bad"}})).size(), std::size_t(1));

        SessionStore(library.toStdString()).rename(bad, "corrected");
        const test::CliResult again = test::runCli(publish);
        QVERIFY2(again.exitCode == 0, qPrintable(again.err));
        QCOMPARE(lab.list(where({{&LabQuery::text, "corrected"}})).size(), std::size_t(1));
        QCOMPARE(lab.list(where({{&LabQuery::text, "good after bad"}})).size(), std::size_t(1));
    }

    // 1500 sessions: the default page says it holds 1000 of them and where the next starts; pages of 400
    // hold every one once, newest first.
    void fifteenHundredSessionsPageInFull()
    {
        LabLibrary c(m_cluster.url(QStringLiteral("bench_c")));
        QCOMPARE(changedRows(c, "INSERT INTO posicast.session(uid, user_name, local_id, name, started_utc, started, rig, app_version, "
                                "sample_rate_hz) SELECT gen_random_uuid(), 'pager', g, 'page ' || g, 'x', "
                                "now() - g * interval '1 minute', 'pager-rig', 'x', 1000 FROM generate_series(1, 1500) g"), 1500);
        const QString server = QString::fromStdString(m_cluster.url(QStringLiteral("bench_c")));
        const auto page = [&](const QStringList& extra) {
            return test::runCli(QStringList{QStringLiteral("sessions"), QStringLiteral("list"), QStringLiteral("--server"), server,
                                            QStringLiteral("--rig"), QStringLiteral("pager-rig")} + extra);
        };
        const test::CliResult text = page({});
        QVERIFY2(text.exitCode == 0, qPrintable(text.err));
        QCOMPARE(text.out.count(QLatin1String("pager-rig")), 1000);
        QVERIFY2(text.err.contains(QLatin1String("Sessions 1 to 1000 of 1500; the next ones: --offset 1000")), qPrintable(text.err));

        std::vector<qint64> ids;
        QString lastStarted;
        for (int offset = 0; offset < 1600; offset += 400) {
            const test::CliResult r = page({QStringLiteral("--limit"), QStringLiteral("400"), QStringLiteral("--offset"),
                                            QString::number(offset), QStringLiteral("--json")});
            QVERIFY2(r.exitCode == 0, qPrintable(r.err));
            const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
            QCOMPARE(o.value(QLatin1String("total")).toInteger(), 1500);
            const QJsonArray sessions = o.value(QLatin1String("sessions")).toArray();
            QCOMPARE(sessions.size(), offset < 1200 ? 400 : 300);
            for (const QJsonValue& v : sessions) {
                ids.push_back(v.toObject().value(QLatin1String("id")).toInteger());
                // local_id g was started g minutes ago: newest first is g = 1, 2, ...
                QCOMPARE(v.toObject().value(QLatin1String("name")).toString(), QStringLiteral("page %1").arg(ids.size()));
            }
        }
        std::sort(ids.begin(), ids.end());
        QCOMPARE(std::unique(ids.begin(), ids.end()) - ids.begin(), 1500);
        QVERIFY(!test::usageErrorProblem(page({QStringLiteral("--limit"), QStringLiteral("0")}), QStringLiteral("--limit: 0")).size());
        QCOMPARE(changedRows(c, "DELETE FROM posicast.session WHERE rig = 'pager-rig'"), 1500);
    }

    // Ten publishers of one library at once (a fresh one: its marks are made by whichever comes first): all
    // exit 0, and the server holds each session once.
    void tenPublishersOfOneLibraryAtOnce()
    {
        const QString library = local("racers.posicast");
        for (const char* name : {"racer 1", "racer 2"})
            record(library, {QString::fromLatin1(name), "flexible-arm", "ZV", {}, 20000, 0, 0, false});
        std::vector<std::unique_ptr<QProcess>> publishers;
        for (int i = 0; i < 10; ++i) {
            publishers.push_back(std::make_unique<QProcess>());
            publishers.back()->start(QStringLiteral(POSICAST_CLI_PATH),
                                     {QStringLiteral("sessions"), QStringLiteral("publish"), QStringLiteral("--all"),
                                      QStringLiteral("--server"), QString::fromStdString(m_cluster.url(QStringLiteral("bench_c"))),
                                      QStringLiteral("--db"), library});
        }
        for (auto& p : publishers) {
            QVERIFY(p->waitForFinished(240000));
            QVERIFY2(p->exitStatus() == QProcess::NormalExit && p->exitCode() == 0, p->readAllStandardError().constData());
        }
        LabLibrary lab(m_cluster.url(QStringLiteral("bench_c")));
        QCOMPARE(lab.list(where({{&LabQuery::text, "racer 1"}})).size(), std::size_t(1));
        QCOMPARE(lab.list(where({{&LabQuery::text, "racer 2"}})).size(), std::size_t(1));
        // A session one racer left to another is marked by that one or, where the race ended otherwise on a
        // loaded machine, by the next run (docs/lab-library.md): it marks every session and adds no copy.
        QProcess again;
        again.start(QStringLiteral(POSICAST_CLI_PATH),
                    {QStringLiteral("sessions"), QStringLiteral("publish"), QStringLiteral("--all"), QStringLiteral("--server"),
                     QString::fromStdString(m_cluster.url(QStringLiteral("bench_c"))), QStringLiteral("--db"), library});
        QVERIFY(again.waitForFinished(240000));
        QVERIFY2(again.exitStatus() == QProcess::NormalExit && again.exitCode() == 0, again.readAllStandardError().constData());
        QVERIFY(unpublishedSessions(library.toStdString(), lab).empty());
        QCOMPARE(lab.list(where({{&LabQuery::text, "racer 1"}})).size(), std::size_t(1));
        QCOMPARE(lab.list(where({{&LabQuery::text, "racer 2"}})).size(), std::size_t(1));

        // A publisher finding another one at this very session (the lock publishing takes on its content
        // key) leaves it to that one: exit 0, not marked; the next run publishes it.
        const std::int64_t third = record(library, {QStringLiteral("racer 3"), "flexible-arm", "ZV", {}, 2000, 0, 0, false});
        const std::string key = lab.contentKey(SessionReader(library.toStdString(), third));
        lab.exec("SELECT pg_advisory_lock(1347634005, hashtext('" + key + "'))");
        const QStringList publish = {QStringLiteral("sessions"), QStringLiteral("publish"), QStringLiteral("--all"),
                                     QStringLiteral("--server"), QString::fromStdString(m_cluster.url(QStringLiteral("bench_c"))),
                                     QStringLiteral("--db"), library};
        const test::CliResult meanwhile = test::runCli(publish);
        QVERIFY2(meanwhile.exitCode == 0, qPrintable(meanwhile.err));
        QVERIFY2(meanwhile.out.contains(QStringLiteral("Session %1 is being published").arg(third)), qPrintable(meanwhile.out));
        QVERIFY(lab.list(where({{&LabQuery::text, "racer 3"}})).empty());
        QCOMPARE(unpublishedSessions(library.toStdString(), lab), std::vector<std::int64_t>{third});
        lab.exec("SELECT pg_advisory_unlock(1347634005, hashtext('" + key + "'))");
        const test::CliResult after = test::runCli(publish);
        QVERIFY2(after.exitCode == 0, qPrintable(after.err));
        QCOMPARE(lab.list(where({{&LabQuery::text, "racer 3"}})).size(), std::size_t(1));
        QVERIFY(unpublishedSessions(library.toStdString(), lab).empty());
    }

    // SET ROLE (or PGOPTIONS' role) cannot make a bench write as the group; lab status names the login.
    void aBenchCannotWriteAsTheGroup()
    {
        LabLibrary a(m_cluster.url(QStringLiteral("bench_a")));
        expectGroupWritesRefused(a);
        qputenv("PGOPTIONS", "-c role=posicast_bench");
        const test::CliResult status = test::runCli({QStringLiteral("lab"), QStringLiteral("status"), QStringLiteral("--server"),
                                                     QString::fromStdString(m_cluster.url(QStringLiteral("bench_a")))});
        qunsetenv("PGOPTIONS");
        QVERIFY2(status.exitCode == 0, qPrintable(status.err));
        QVERIFY2(status.out.contains(QLatin1String("this bench publishes as 'bench_a' (the role it logged in as)")), qPrintable(status.out));
    }

    // A server at schema 1, whose rules compared the bench with current_user (made again here as schema 1
    // made them, the hole shown), gets the rules bound to the login from `lab init`.
    void initMovesASchemaOneServerToRowsBoundToTheLogin()
    {
        QString error;
        QVERIFY2(m_cluster.exec(R"sql(
            DO $$
            DECLARE t text;
            BEGIN
                FOREACH t IN ARRAY ARRAY['session', 'tag', 'signal', 'chunk', 'event', 'metric'] LOOP
                    EXECUTE format('ALTER TABLE posicast.%I ALTER COLUMN bench SET DEFAULT current_user', t);
                    EXECUTE format('DROP POLICY write_own ON posicast.%I', t);
                    EXECUTE format('CREATE POLICY write_own ON posicast.%I FOR ALL TO posicast_bench '
                                   'USING (bench = current_user) WITH CHECK (bench = current_user)', t);
                END LOOP;
            END $$;
            ALTER TABLE posicast.session DROP COLUMN content_key;
            UPDATE posicast.meta SET value = '1' WHERE key = 'schema_version';)sql", &error), qPrintable(error));
        LabLibrary a(m_cluster.url(QStringLiteral("bench_a")));
        QCOMPARE(changedRows(a, "BEGIN"), 0);
        QCOMPARE(changedRows(a, "SET ROLE posicast_bench"), 0);
        QCOMPARE(changedRows(a, "INSERT INTO posicast.session(uid, user_name, local_id, started_utc, started, rig, app_version, "
                                "sample_rate_hz) VALUES (gen_random_uuid(), 'mallory', 1, 'x', now(), 'arm', 'x', 1)"), 1);
        QCOMPARE(changedRows(a, "ROLLBACK"), 0);

        const test::CliResult init = test::runCli({QStringLiteral("lab"), QStringLiteral("init"), QStringLiteral("--server"),
                                                   QString::fromStdString(m_cluster.url(QStringLiteral("admin")))});
        QVERIFY2(init.exitCode == 0, qPrintable(init.err));
        QVERIFY2(init.out.contains(QLatin1String("schema 3 (was 1)")), qPrintable(init.out));
        QCOMPARE(countOf(*m_admin, "SELECT count(*) FROM pg_policies WHERE schemaname = 'posicast' AND policyname = 'write_own' "
                                   "AND qual ILIKE '%session_user%current_user%' AND with_check ILIKE '%session_user%current_user%'"), std::int64_t(6));
        QCOMPARE(countOf(*m_admin, "SELECT count(*) FROM information_schema.columns WHERE table_schema = 'posicast' "
                                   "AND column_name = 'bench' AND column_default = 'SESSION_USER'"), std::int64_t(6));
        expectGroupWritesRefused(a);
        // Schema 3 gave the sessions published before their content key.
        QCOMPARE(countOf(*m_admin, "SELECT count(*) FROM posicast.session WHERE content_key IS NULL"), std::int64_t(0));
    }

    // A copy of a library made before its first publish (a backup, a second bench's copy) publishes its
    // sessions under other uids; published after the original it adds nothing: the content is there.
    void aCopyMadeBeforePublishingAddsNothing()
    {
        const QString original = local("original.posicast"), copy = local("copy.posicast");
        const std::int64_t id = record(original, {QStringLiteral("copied before"), "flexible-arm", "ZV", {"copy"}, 3000, 0, 0, false});
        Database(original.toStdString()).exec("VACUUM INTO '" + copy.toStdString() + "'");
        LabLibrary a(m_cluster.url(QStringLiteral("bench_a")));
        const auto first = publishSessions(original.toStdString(), a, {id}, {"alice"});
        QVERIFY(first.at(0).error.empty());
        QVERIFY(!first.at(0).outcome.alreadyThere);
        const std::string before = census(*m_admin);

        LabLibrary b(m_cluster.url(QStringLiteral("bench_b")));
        const auto again = publishSessions(copy.toStdString(), b, unpublishedSessions(copy.toStdString(), b), {"bob"});
        QCOMPARE(again.size(), std::size_t(1));
        QVERIFY(again[0].outcome.alreadyThere);
        QCOMPARE(again[0].outcome.serverId, first[0].outcome.serverId);
        QCOMPARE(census(*m_admin), before);
        QVERIFY(unpublishedSessions(copy.toStdString(), b).empty());
        QCOMPARE(a.list(where({{&LabQuery::text, "copied before"}})).size(), std::size_t(1));
    }

    // A wrong password, an unknown role, no password at all and a wrong database each say what is wrong;
    // only a server that is not there reads "when the server is reachable".
    void loginFailuresAreToldApartFromAnUnreachableServer()
    {
        const auto list = [](const std::string& url) {
            return test::runCli({QStringLiteral("sessions"), QStringLiteral("list"), QStringLiteral("--server"), QString::fromStdString(url)});
        };
        const std::map<std::string, std::pair<std::string, const char*>> cases = {
            {"wrong password", {m_cluster.url(QStringLiteral("bench_a")) + " password=Not-The-Pw-4711",
                                "refused the login of role 'bench_a': a wrong password, or no such role"}},
            {"unknown role", {m_cluster.url(QStringLiteral("nobody")) + " password=Not-The-Pw-4711",
                              "refused the login of role 'nobody': a wrong password, or no such role"}},
            {"no password", {m_cluster.url(QStringLiteral("nobody")), "asks role 'nobody' for a password and none was found"}},
            {"wrong database", {m_cluster.url(QStringLiteral("bench_a"), QStringLiteral("nope")), "has no database 'nope'"}},
            {"no server", {"host=" + m_dir.filePath(QStringLiteral("nowhere")).toStdString() + " dbname=posicast user=bench_a",
                           "run the command again when the server is reachable"}}};
        for (const auto& [what, expected] : cases) {
            const test::CliResult r = list(expected.first);
            QVERIFY2(r.exitCode == 1, what.c_str());
            QVERIFY2(r.err.contains(QString::fromUtf8(expected.second)), qPrintable(QString::fromStdString(what) + ": " + r.err));
            QVERIFY2((what == "no server") == r.err.contains(QLatin1String("reachable")), qPrintable(r.err));
            QVERIFY2(!r.err.contains(QLatin1String("Not-The-Pw-4711")), qPrintable(r.err));
        }
    }

    // Passwords in a URL appear in no output of any lab command, when it works and when it fails.
    void noOutputHoldsAUrlsPassword()
    {
        const QString secret = QStringLiteral("bench_a-pw");   // bench_a's password (also in .pgpass)
        const QString socket = m_cluster.folder();
        const QString good = QStringLiteral("postgresql://bench_a:%1@/posicast?host=%2").arg(secret, socket);
        LabLibrary lab(m_cluster.url(QStringLiteral("bench_a")));
        const QString id = QString::number(lab.list(where({{&LabQuery::bench, "bench_a"}})).at(0).summary.id);
        const QString csv = m_dir.filePath(QStringLiteral("secret-test.csv"));
        const QString cache = QString::fromStdString(m_cache);
        const QList<QStringList> succeeding = {
            {QStringLiteral("lab"), QStringLiteral("status"), QStringLiteral("--server"), good},
            {QStringLiteral("lab"), QStringLiteral("status"), QStringLiteral("--server"), good, QStringLiteral("--json")},
            {QStringLiteral("sessions"), QStringLiteral("list"), QStringLiteral("--server"), good, QStringLiteral("--json")},
            {QStringLiteral("sessions"), QStringLiteral("show"), id, QStringLiteral("--server"), good},
            {QStringLiteral("sessions"), QStringLiteral("publish"), QStringLiteral("--all"), QStringLiteral("--server"), good,
             QStringLiteral("--db"), m_benchA},
            {QStringLiteral("sessions"), QStringLiteral("export"), id, QStringLiteral("--server"), good, QStringLiteral("--cache"),
             cache, QStringLiteral("--out"), csv}};
        const QList<QStringList> failing = {
            {QStringLiteral("lab"), QStringLiteral("status"), QStringLiteral("--server"),
             QStringLiteral("postgresql://bench_a:%1@/nope?host=%2").arg(secret, socket)},
            {QStringLiteral("sessions"), QStringLiteral("list"), QStringLiteral("--server"),
             QStringLiteral("postgresql://bench_a:Wrong-%1@/posicast?host=%2").arg(secret, socket)},
            {QStringLiteral("sessions"), QStringLiteral("list"), QStringLiteral("--server"),
             QStringLiteral("postgresql://bench_a:%1@/posicast?host=%2").arg(secret, m_dir.filePath(QStringLiteral("nowhere")))},
            {QStringLiteral("sessions"), QStringLiteral("show"), id, QStringLiteral("--server"),
             QStringLiteral("postgresql://bench_a:%1@/posicast?host=%2&nosuchoption=1").arg(secret, socket)},
            {QStringLiteral("sessions"), QStringLiteral("publish"), QStringLiteral("--all"), QStringLiteral("--db"), m_benchA,
             QStringLiteral("--server"), QStringLiteral("postgresql://bench_a:%1 @/posicast").arg(secret)},
            {QStringLiteral("sessions"), QStringLiteral("export"), id, QStringLiteral("--out"), csv, QStringLiteral("--server"),
             QStringLiteral("host=%1 user=bench_a password='%2'").arg(m_dir.filePath(QStringLiteral("nowhere")), secret)}};
        for (const QStringList& args : succeeding + failing) {
            const test::CliResult r = test::runCli(args);
            QVERIFY2((r.exitCode == 0) == succeeding.contains(args), qPrintable(args.join(QLatin1Char(' ')) + ": " + r.err));
            QVERIFY2(!(r.out + r.err).contains(secret), qPrintable(args.join(QLatin1Char(' ')) + ":\n" + r.out + r.err));
        }
    }

    // A bench holding an ACCESS EXCLUSIVE lock on the sessions (its UPDATE and DELETE rights let it take
    // one) stops no other: their list ends after the lock timeout, saying so.
    void aBenchsLockEndsAnothersListWithinTheLockTimeout()
    {
        LabLibrary b(m_cluster.url(QStringLiteral("bench_b")));
        QCOMPARE(changedRows(b, "BEGIN"), 0);
        QCOMPARE(changedRows(b, "LOCK TABLE posicast.session IN ACCESS EXCLUSIVE MODE"), 0);
        QElapsedTimer clock;
        clock.start();
        const test::CliResult list = test::runCli({QStringLiteral("sessions"), QStringLiteral("list"), QStringLiteral("--server"),
                                                   QString::fromStdString(m_cluster.url(QStringLiteral("bench_a")))}, 45000);
        const qint64 ms = clock.elapsed();
        QCOMPARE(changedRows(b, "ROLLBACK"), 0);
        QVERIFY2(list.exitCode == 1, qPrintable(list.err));
        QVERIFY2(list.err.contains(QLatin1String("did not release it within the lock timeout (lock_timeout 10s)")), qPrintable(list.err));
        // It waited the lock timeout (10 s), and not much more (the CLI's start on a loaded machine).
        QVERIFY2(ms >= 9500 && ms < 30000, qPrintable(QString::number(ms)));
    }

    // The server gone: the background publisher shows it as a state and publishes when it is back; the
    // session being recorded is left alone.
    void unreachableServerIsAStateAndPublishingResumes()
    {
        const std::int64_t done = record(m_benchA, {QStringLiteral("offline 1"), "flexible-arm", "ZV", {}, 2000, 0, 0, false});
        const std::int64_t recording = record(m_benchA, {QStringLiteral("offline 2"), "flexible-arm", "ZV", {}, 2000, 0, 0, true});
        QVERIFY_THROWS_EXCEPTION(LabUnreachable, LabLibrary("host=" + m_dir.filePath(QStringLiteral("nowhere")).toStdString() + " dbname=x"));

        m_admin.reset();
        m_cluster.stop();
        LabPublisher publisher(m_benchA.toStdString(), m_cluster.url(QStringLiteral("bench_a")), {"alice"});
        publisher.setRetryIntervalMs(300);
        publisher.setRecordingSession(recording);
        QSignalSpy published(&publisher, &LabPublisher::published);
        publisher.start();
        QTRY_VERIFY_WITH_TIMEOUT(publisher.state() == LabPublisher::State::Unreachable, 10000);
        QString error;
        QVERIFY2(m_cluster.resume(&error), qPrintable(error));
        QTRY_VERIFY_WITH_TIMEOUT(publisher.state() == LabPublisher::State::Idle, 20000);
        QCOMPARE(published.size(), 1);   // emitted before the state went back to idle
        QCOMPARE(published.at(0).at(0).toLongLong(), done);

        LabLibrary lab(m_cluster.url(QStringLiteral("bench_a")));
        const auto left = unpublishedSessions(m_benchA.toStdString(), lab);
        QCOMPARE(left, std::vector<std::int64_t>{recording});
        expectSameSession(m_benchA, done, m_cache, lab.fetch(published.at(0).at(1).toLongLong(), m_cache));
    }

    // The fixture's r moves every tick: as a sweep it has no steps, so the step metrics stored are null and
    // the acceleration's are kept (the RMS of its acc, sin(0.005 t) + 2, summed here).
    void anExcitationIsPublishedWithoutStepMetrics()
    {
        const std::int64_t id = record(m_benchA, {QStringLiteral("arm sweep"), "flexible-arm", "off", {}, 2000, 0, 0, false}, "sweep");
        LabLibrary lab(m_cluster.url(QStringLiteral("bench_a")));
        const auto results = publishSessions(m_benchA.toStdString(), lab, {id}, {"alice"});
        QCOMPARE(results.size(), std::size_t(1));
        const LabSession s = lab.get(results[0].outcome.serverId);
        double squares = 0.0;
        for (std::uint64_t t = 0; t < 2000; ++t)
            squares += std::pow(std::sin(0.005 * static_cast<double>(t)) + 2.0, 2);
        std::map<std::string, double> metrics(s.metrics.begin(), s.metrics.end());
        QCOMPARE(metrics.size(), std::size_t(5));
        for (const char* step : {"overshoot_percent", "settling_time_s", "residual_rms"})
            QVERIFY2(std::isnan(metrics.at(step)), step);
        QVERIFY(std::abs(metrics.at("rms_acceleration") - std::sqrt(squares / 2000.0)) < 1e-9);
    }

    void cleanupTestCase()
    {
        m_admin.reset();
        m_cluster.stop();
    }
};

QTEST_GUILESS_MAIN(TestLabLibrary)
#include "tst_lab_library.moc"
