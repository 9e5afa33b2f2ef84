// libFuzzer harness: the session library's structure. fuzz_session_reader mutates a library's bytes; this
// one keeps the file sound and damages its rows, as another program's SQL could (foreign keys off): a
// valid library of two sessions (written once per process through the schema, chunks checksummed) gets
// fuzzer-chosen rows deleted or duplicated, counts, ticks, positions and ids set to out-of-range integers,
// samples cut, checksums and payloads changed. Then every reader runs on it: the list, each session's
// reader (samples, overview, events), its metrics, verify(), the integrity check, and the CSV and MAT
// exports into a scratch folder. Checked: every failure is a DatabaseError (damage, DamagedChunk among them),
// std::invalid_argument (a request the damaged file makes impossible, e.g. no channel to measure) or the
// MAT format's size limit; no crash, no undefined behaviour, no hang, no temporary file left by an export.
#include "core/storage/checksum.hpp"
#include "core/storage/export.hpp"
#include "core/storage/sample_codec.hpp"
#include "core/storage/session_metrics.hpp"
#include "core/storage/session_reader.hpp"
#include "core/storage/session_store.hpp"

#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

using namespace posicast::storage;
namespace fs = std::filesystem;

namespace {
constexpr std::int64_t kFrames = 600;   // per session, at 1 kHz: chunks of 256, 256 and 88 samples (small: fast)
constexpr std::int64_t kChunk = 256;
constexpr const char* kSignals[] = {"r", "r_shaped", "y", "acc", "flags"};

// A valid library: two sessions of kFrames, each signal a known function of the tick, a step in r.
std::string pristineLibrary(const std::string& path)
{
    {
        Database db(path);
        Transaction transaction(db);
        for (int session = 1; session <= 2; ++session) {
            Statement(db, "INSERT INTO session(id, name, started_utc, ended_utc, rig, experiment, app_version, sample_rate_hz, "
                          "first_tick, last_tick, frame_count) VALUES (?1, 'fuzz', '2026-01-01T00:00:00Z', "
                          "'2026-01-01T00:00:03Z', 'flexible-arm', '{\"program\":{\"kind\":\"steps\"}}', 'fuzz', 1000, 0, ?2, ?3)")
                .bind(1, std::int64_t(session)).bind(2, kFrames - 1).bind(3, kFrames).run();
            Statement(db, "INSERT INTO event(session, tick, kind, payload) VALUES (?1, 0, 'reference_program', "
                          "'{\"program\":\"steps\"}')").bind(1, std::int64_t(session)).run();
            Statement(db, "INSERT INTO tag(session, name) VALUES (?1, 'fuzz')").bind(1, std::int64_t(session)).run();
            for (std::size_t k = 0; k < std::size(kSignals); ++k) {
                Statement(db, "INSERT INTO signal(session, position, name, unit, label, rate_hz) VALUES (?1, ?2, ?3, '', '', 1000)")
                    .bind(1, std::int64_t(session)).bind(2, std::int64_t(k)).bind(3, std::string_view(kSignals[k])).run();
                const std::int64_t signal = db.lastInsertId();
                for (std::int64_t t0 = 0; t0 < kFrames; t0 += kChunk) {
                    std::vector<double> values;
                    for (std::int64_t t = t0; t < std::min(kFrames, t0 + kChunk); ++t)
                        values.push_back(k == 0 ? (t < 100 ? 0.0 : 1.0) : std::sin(0.01 * double(t) * double(k + 1)));
                    std::string bytes;
                    encodeSamples(values.data(), values.size(), bytes);
                    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
                    Statement(db, "INSERT INTO chunk(signal, t0, n, min, max) VALUES (?1, ?2, ?3, ?4, ?5)")
                        .bind(1, signal).bind(2, t0).bind(3, std::int64_t(values.size())).bind(4, *lo).bind(5, *hi).run();
                    Statement(db, "INSERT INTO chunk_samples(signal, t0, samples, crc) VALUES (?1, ?2, ?3, ?4)")
                        .bind(1, signal).bind(2, t0).bindBlob(3, bytes.data(), bytes.size())
                        .bind(4, std::int64_t(chunkChecksum(static_cast<std::uint64_t>(t0), bytes.data(), bytes.size())))
                        .run();
                }
            }
        }
        transaction.commit();
    } // closed: the WAL checkpointed into the file and removed
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The fuzzer's bytes read as a stream of choices.
class Choices {
public:
    Choices(const std::uint8_t* data, std::size_t size) : m_data(data), m_size(size) {}
    bool empty() const { return m_at >= m_size; }
    std::uint8_t byte() { return m_at < m_size ? m_data[m_at++] : 0; }
    // An integer: mostly the edges readers must hold (chunk and tick limits, signs, int64's ends), else 8 raw bytes.
    std::int64_t integer()
    {
        static constexpr std::array<std::int64_t, 20> kEdges{
            0, 1, -1, 2, 87, 88, 255, 256, 257, 599, 600, 601, std::int64_t(1) << 20, (std::int64_t(1) << 20) + 1,
            std::int64_t(1) << 53, (std::int64_t(1) << 53) + 1, std::numeric_limits<std::int64_t>::max(),
            std::numeric_limits<std::int64_t>::min(), 4294967295, 536870912};
        const std::uint8_t pick = byte();
        if (pick < kEdges.size() * 8)
            return kEdges[pick % kEdges.size()];
        std::uint64_t v = 0;
        for (int b = 0; b < 8; ++b)
            v = (v << 8) | byte();
        return static_cast<std::int64_t>(v);
    }
    std::string text()
    {
        const std::size_t n = std::min<std::size_t>(byte() % 48, m_size - std::min(m_at, m_size));
        std::string s(reinterpret_cast<const char*>(m_data + m_at), n);
        m_at += n;
        return s;
    }

private:
    const std::uint8_t* m_data;
    std::size_t m_size;
    std::size_t m_at = 0;
};

// One structural change; SQL errors (a constraint, a row that is not there) simply change nothing.
void damage(sqlite3* db, Choices& in)
{
    // The row an operation works on: the k-th in a stable order.
    static const char* const kStatements[] = {
        "DELETE FROM signal WHERE id = (SELECT id FROM signal ORDER BY id LIMIT 1 OFFSET ?1)",
        "DELETE FROM chunk WHERE (signal, t0) = (SELECT signal, t0 FROM chunk ORDER BY signal, t0 LIMIT 1 OFFSET ?1)",
        "DELETE FROM chunk_samples WHERE (signal, t0) = (SELECT signal, t0 FROM chunk_samples ORDER BY signal, t0 LIMIT 1 OFFSET ?1)",
        "DELETE FROM session WHERE id = (SELECT id FROM session ORDER BY id LIMIT 1 OFFSET ?1)",
        "DELETE FROM event WHERE id = (SELECT id FROM event ORDER BY id LIMIT 1 OFFSET ?1)",
        "INSERT OR IGNORE INTO signal(session, position, name, unit, label, rate_hz) SELECT session, ?2, name, unit, label, "
        "rate_hz FROM signal ORDER BY id LIMIT 1 OFFSET ?1",
        "INSERT OR IGNORE INTO chunk SELECT signal, ?2, n, min, max FROM chunk ORDER BY signal, t0 LIMIT 1 OFFSET ?1",
        "INSERT OR IGNORE INTO chunk_samples SELECT signal, ?2, samples, crc FROM chunk_samples ORDER BY signal, t0 LIMIT 1 OFFSET ?1",
        "INSERT INTO session SELECT ?2, name, started_utc, ended_utc, end_reason, rig, rig_params, experiment, app_version, "
        "sample_rate_hz, notes, first_tick, last_tick, frame_count FROM session ORDER BY id LIMIT 1 OFFSET ?1",
        "UPDATE session SET id = ?2 WHERE id = (SELECT id FROM session ORDER BY id LIMIT 1 OFFSET ?1)",
        "UPDATE session SET first_tick = ?2 WHERE id = (SELECT id FROM session ORDER BY id LIMIT 1 OFFSET ?1)",
        "UPDATE session SET last_tick = ?2 WHERE id = (SELECT id FROM session ORDER BY id LIMIT 1 OFFSET ?1)",
        "UPDATE session SET frame_count = ?2 WHERE id = (SELECT id FROM session ORDER BY id LIMIT 1 OFFSET ?1)",
        "UPDATE session SET sample_rate_hz = ?2 WHERE id = (SELECT id FROM session ORDER BY id LIMIT 1 OFFSET ?1)",
        "UPDATE session SET first_tick = NULL, last_tick = NULL WHERE id = (SELECT id FROM session ORDER BY id LIMIT 1 OFFSET ?1)",
        "UPDATE session SET ended_utc = NULL, end_reason = ?3 WHERE id = (SELECT id FROM session ORDER BY id LIMIT 1 OFFSET ?1)",
        "UPDATE session SET experiment = ?3 WHERE id = (SELECT id FROM session ORDER BY id LIMIT 1 OFFSET ?1)",
        "UPDATE signal SET session = ?2 WHERE id = (SELECT id FROM signal ORDER BY id LIMIT 1 OFFSET ?1)",
        "UPDATE signal SET position = ?2 WHERE id = (SELECT id FROM signal ORDER BY id LIMIT 1 OFFSET ?1)",
        "UPDATE signal SET name = ?3 WHERE id = (SELECT id FROM signal ORDER BY id LIMIT 1 OFFSET ?1)",
        "UPDATE signal SET id = ?2 WHERE id = (SELECT id FROM signal ORDER BY id LIMIT 1 OFFSET ?1)",
        "UPDATE chunk SET t0 = ?2 WHERE (signal, t0) = (SELECT signal, t0 FROM chunk ORDER BY signal, t0 LIMIT 1 OFFSET ?1)",
        "UPDATE chunk SET n = ?2 WHERE (signal, t0) = (SELECT signal, t0 FROM chunk ORDER BY signal, t0 LIMIT 1 OFFSET ?1)",
        "UPDATE chunk SET signal = ?2 WHERE (signal, t0) = (SELECT signal, t0 FROM chunk ORDER BY signal, t0 LIMIT 1 OFFSET ?1)",
        "UPDATE chunk SET min = NULL, max = ?2 WHERE (signal, t0) = (SELECT signal, t0 FROM chunk ORDER BY signal, t0 LIMIT 1 OFFSET ?1)",
        "UPDATE chunk_samples SET samples = substr(samples, 1, ?2) WHERE (signal, t0) = "
        "(SELECT signal, t0 FROM chunk_samples ORDER BY signal, t0 LIMIT 1 OFFSET ?1)",
        "UPDATE chunk_samples SET crc = ?2 WHERE (signal, t0) = (SELECT signal, t0 FROM chunk_samples ORDER BY signal, t0 LIMIT 1 OFFSET ?1)",
        "UPDATE chunk_samples SET crc = NULL WHERE (signal, t0) = (SELECT signal, t0 FROM chunk_samples ORDER BY signal, t0 LIMIT 1 OFFSET ?1)",
        "UPDATE chunk_samples SET samples = ?3 WHERE (signal, t0) = (SELECT signal, t0 FROM chunk_samples ORDER BY signal, t0 LIMIT 1 OFFSET ?1)",
        "UPDATE event SET tick = ?2 WHERE id = (SELECT id FROM event ORDER BY id LIMIT 1 OFFSET ?1)",
        "UPDATE event SET payload = ?3 WHERE id = (SELECT id FROM event ORDER BY id LIMIT 1 OFFSET ?1)",
        "INSERT INTO event(session, tick, kind, payload) SELECT id, ?2, 'reference_program', ?3 FROM session ORDER BY id LIMIT 1 OFFSET ?1",
        "INSERT OR IGNORE INTO tag(session, name) VALUES (?2, ?3)",
        "DROP INDEX IF EXISTS event_by_session",
    };
    const std::uint8_t op = in.byte() % std::size(kStatements);
    const std::int64_t row = in.byte() % 96;
    const std::int64_t value = in.integer();
    const std::string text = in.text();
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v2(db, kStatements[op], -1, &stmt, nullptr) != SQLITE_OK)
        std::abort(); // a statement of this harness is wrong
    sqlite3_bind_int64(stmt, 1, row);
    if (sqlite3_bind_parameter_count(stmt) >= 2) {
        if (std::strstr(kStatements[op], "sample_rate_hz = ?2") != nullptr) // a real, as the column holds
            sqlite3_bind_double(stmt, 2, static_cast<double>(value) / 1024.0);
        else
            sqlite3_bind_int64(stmt, 2, value);
    }
    if (sqlite3_bind_parameter_count(stmt) >= 3)
        sqlite3_bind_text(stmt, 3, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
    sqlite3_step(stmt);
    sqlite3_finalize(stmt);
}

// Runs f; an exception other than the documented ones is a finding.
template <class F>
void reading(F&& f)
{
    try {
        f();
    } catch (const DatabaseError&) {
    } catch (const std::invalid_argument&) {
    } catch (const std::runtime_error& e) {
        if (std::strstr(e.what(), "level-5 MAT-file") == nullptr)
            throw; // not documented: libFuzzer reports the uncaught exception
    }
}

void readSession(const std::string& path, std::int64_t id, const fs::path& scratch)
{
    const SessionReader reader(path, id);
    for (std::size_t k = 0; k < reader.signalList().size(); ++k) {
        const int s = static_cast<int>(k);
        reading([&] { (void)reader.samples(s, reader.firstTick(), reader.endTick()); });
        if (reader.endTick() > reader.firstTick())
            reading([&] { (void)reader.overview(s, reader.firstTick(), reader.endTick(), 64); });
        reading([&] { (void)reader.nextChunkTick(s, reader.firstTick()); });
    }
    reading([&] { (void)reader.events(); });
    reading([&] { (void)reader.verify(); });
    reading([&] { (void)sessionMetrics(reader, MetricsWindow{}); });
    reading([&] { exportCsv(reader, (scratch / "session.csv").string()); });
    reading([&] { exportMat(reader, (scratch / "session.mat").string()); });
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    // One scratch folder per process, removed when the fuzzer exits; in memory where there is /dev/shm (the
    // exports sync what they write, which on a disk would be most of each input's time).
    static const fs::path scratch = [] {
        std::error_code ec;
        const fs::path base = ::access("/dev/shm", W_OK) == 0 ? fs::path("/dev/shm") : fs::temp_directory_path(ec);
        fs::path p = base / ("posicast-fuzz-structure-" + std::to_string(::getpid()));
        fs::create_directories(p);
        static fs::path removeAtExit = p;
        std::atexit([] { std::error_code ec; fs::remove_all(removeAtExit, ec); });
        return p;
    }();
    static const std::string path = (scratch / "lib.posicast").string();
    static const std::string pristine = pristineLibrary(path);

    for (const auto& entry : fs::directory_iterator(scratch))
        fs::remove(entry.path());
    {
        std::ofstream file(path, std::ios::binary | std::ios::trunc);
        file.write(pristine.data(), static_cast<std::streamsize>(pristine.size()));
    }
    Choices in(data, size);
    sqlite3* db = nullptr;
    if (sqlite3_open(path.c_str(), &db) != SQLITE_OK)
        std::abort();
    sqlite3_exec(db, "PRAGMA synchronous=OFF", nullptr, nullptr, nullptr); // a scratch copy: no need to sync it
    for (int changes = 0; changes < 12 && !in.empty(); ++changes)
        damage(db, in);
    sqlite3_close(db); // the WAL checkpointed and removed: the readers read a closed library

    reading([&] {
        SessionStore store(path, Database::Mode::ReadOnly);
        reading([&] { (void)store.database().integrityProblems(8); });
        reading([&] { (void)store.list(); });
        // Every session by its id alone (as verify finds them): one whose summary is damaged is read too.
        std::vector<std::int64_t> ids;
        Statement rows(store.database(), "SELECT id FROM session ORDER BY id");
        while (rows.step())
            ids.push_back(rows.integer(0));
        for (const std::int64_t id : ids)
            reading([&] { readSession(path, id, scratch); });
    });
    // A failed export removes its temporary file (".session.csv.XXXXXX"); a read leaves no side file.
    for (const auto& entry : fs::directory_iterator(scratch)) {
        const std::string name = entry.path().filename().string();
        if (name != "lib.posicast" && name != "session.csv" && name != "session.mat")
            std::abort();
    }
    return 0;
}
