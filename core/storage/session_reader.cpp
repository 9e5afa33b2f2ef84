#include "core/storage/session_reader.hpp"

#include "core/storage/checksum.hpp"
#include "core/control/number_text.hpp"
#include "core/storage/sample_codec.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace posicast::storage {

namespace {
std::string seconds(double s)
{
    std::ostringstream text;
    text.precision(6);
    text << s;
    return text.str();
}
} // namespace

std::string describe(const ChunkDamage& d)
{
    return "signal '" + d.signal + "', ticks " + control::numberText(d.firstTick) + "-" + control::numberText(d.lastTick) + " ("
           + seconds(d.fromS) + "-" + seconds(d.toS) + " s): " + d.what;
}

DamagedChunk::DamagedChunk(const std::string& databasePath, std::int64_t sessionId, ChunkDamage damage)
    : DatabaseError("session database '" + databasePath + "' is damaged: session " + control::numberText(sessionId) + ", "
                    + describe(damage)),
      m_damage(std::move(damage))
{
}

SessionReader::SessionReader(const std::string& databasePath, std::int64_t sessionId, Database::Mode mode)
    : m_db(databasePath, mode == Database::Mode::ReadWrite ? Database::Mode::ReadOnly : mode)
{
    if (m_db.schemaVersion() < 2)
        throw DatabaseError("'" + databasePath + "' holds no sessions yet (schema "
                            + control::numberText(m_db.schemaVersion()) + ")");
    m_summary = readSummary(m_db, sessionId);
    Statement rows(m_db, "SELECT id, position, name, unit, label, rate_hz FROM signal WHERE session = ?1 "
                         "ORDER BY position");
    rows.bind(1, sessionId);
    while (rows.step()) {
        const std::int64_t position = rows.integer(1);
        if (position != static_cast<std::int64_t>(m_signals.size()))
            m_db.fail("session " + control::numberText(sessionId) + ": signal '" + rows.text(2) + "' is at position "
                      + control::numberText(position) + ", expected " + control::numberText(m_signals.size()) + " (damaged)");
        m_signals.push_back({rows.integer(0), static_cast<int>(position), rows.text(2), rows.text(3), rows.text(4),
                             rows.real(5)});
    }
    // A recording writes its signals with its session, in one transaction: a session without them lost
    // its rows, and every reader would have nothing to read its frames from.
    if (m_signals.empty())
        m_db.fail("session " + control::numberText(sessionId) + " has no signals, its " + control::numberText(m_summary.frameCount)
                  + " frames cannot be read (damaged)");
}

int SessionReader::signalIndex(const std::string& name) const
{
    for (std::size_t i = 0; i < m_signals.size(); ++i)
        if (m_signals[i].name == name)
            return static_cast<int>(i);
    return -1;
}

std::int64_t SessionReader::firstTick() const
{
    return m_summary.firstTick.value_or(0);
}

std::int64_t SessionReader::endTick() const
{
    // readSummary keeps the ticks in [0, kMaxTick], so the + 1 cannot overflow.
    return m_summary.lastTick ? *m_summary.lastTick + 1 : firstTick();
}

const SignalInfo& SessionReader::signalAt(int index) const
{
    if (index < 0 || static_cast<std::size_t>(index) >= m_signals.size())
        throw std::invalid_argument("session " + control::numberText(m_summary.id) + " has no signal number "
                                    + control::numberText(index));
    return m_signals[static_cast<std::size_t>(index)];
}

ChunkDamage SessionReader::damageAt(const SignalInfo& signal, std::int64_t t0, std::int64_t n, std::string what) const
{
    ChunkDamage d;
    d.signal = signal.name;
    d.firstTick = t0;
    d.lastTick = n > 0 && t0 <= kMaxTick && n <= kMaxChunkSamples ? t0 + n - 1 : t0;
    // In doubles: a damaged t0 may be any int64 (INT64_MAX + 1 or INT64_MIN - first would overflow).
    const double rate = m_summary.sampleRateHz;
    const double first = static_cast<double>(firstTick());
    d.fromS = (static_cast<double>(d.firstTick) - first) / rate;
    d.toS = (static_cast<double>(d.lastTick) + 1.0 - first) / rate;
    d.what = std::move(what);
    return d;
}

std::string SessionReader::checkChunk(std::int64_t t0, std::int64_t n, const void* blob, std::size_t bytes,
                                      bool hasCrc, std::int64_t crc) const
{
    if (n < 1 || n > kMaxChunkSamples)
        return "a chunk of " + control::numberText(n) + " samples (outside [1, " + control::numberText(kMaxChunkSamples) + "])";
    if (t0 < firstTick() || t0 > endTick() - n)
        return "a chunk outside the session's ticks [" + control::numberText(firstTick()) + ", "
               + control::numberText(endTick() - 1) + "]";
    if (bytes != static_cast<std::size_t>(n) * sizeof(double))
        return control::numberText(bytes) + " bytes for " + control::numberText(n) + " samples";
    if (hasCrc && static_cast<std::int64_t>(chunkChecksum(t0, blob, bytes)) != crc)
        return "checksum mismatch";
    return {};
}

Series SessionReader::samples(int index, std::int64_t fromTick, std::int64_t toTick) const
{
    const SignalInfo& s = signalAt(index);
    Series series;
    // A chunk overlaps [from, to) when t0 < to and t0 + n > from; chunks never overlap each other, so the
    // one that starts before `from` is the last one with t0 <= from.
    const std::string crcColumn = m_db.hasChunkChecksums() ? "d.crc" : "NULL";
    Statement rows(m_db, ("SELECT c.t0, c.n, d.samples, " + crcColumn + " FROM chunk c JOIN chunk_samples d "
                          "ON d.signal = c.signal AND d.t0 = c.t0 "
                          "WHERE c.signal = ?1 AND c.t0 < ?3 AND c.t0 >= "
                          "coalesce((SELECT max(t0) FROM chunk WHERE signal = ?1 AND t0 <= ?2), ?2) "
                          "ORDER BY c.t0").c_str());
    rows.bind(1, s.id).bind(2, fromTick).bind(3, toTick);
    std::vector<double> chunk;
    while (rows.step()) {
        const std::int64_t t0 = rows.integer(0);
        const std::int64_t n = rows.integer(1);
        const std::string wrong = checkChunk(t0, n, rows.blob(2), rows.bytes(2), !rows.isNull(3), rows.integer(3));
        if (!wrong.empty())
            throw DamagedChunk(m_db.path(), m_summary.id, damageAt(s, t0, n, wrong));
        chunk.clear();
        decodeSamples(rows.blob(2), static_cast<std::size_t>(n), chunk);
        const std::int64_t lo = std::max(fromTick, t0);
        const std::int64_t hi = std::min(toTick, t0 + n);
        for (std::int64_t t = lo; t < hi; ++t) {
            series.ticks.push_back(t);
            series.values.push_back(chunk[static_cast<std::size_t>(t - t0)]);
        }
    }
    return series;
}

std::int64_t SessionReader::nextChunkTick(int index, std::int64_t tick) const
{
    const SignalInfo& s = signalAt(index);
    Statement next(m_db, "SELECT min(t0) FROM chunk WHERE signal = ?1 AND t0 >= ?2");
    next.bind(1, s.id).bind(2, tick);
    if (!next.step() || next.isNull(0))
        return endTick();
    return std::clamp(next.integer(0), tick, std::max(tick, endTick()));
}

Envelope SessionReader::overview(int index, std::int64_t fromTick, std::int64_t toTick, int pixels) const
{
    const SignalInfo& s = signalAt(index);
    if (pixels <= 0 || toTick <= fromTick)
        throw std::invalid_argument("overview needs a positive width and a non-empty tick range, got "
                                    + control::numberText(pixels) + " pixels over ["
                                    + control::numberText(fromTick) + ", " + control::numberText(toTick) + ")");
    Envelope e;
    e.fromTick = fromTick;
    e.ticksPerPixel = (static_cast<double>(toTick) - static_cast<double>(fromTick)) / pixels;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    e.min.assign(static_cast<std::size_t>(pixels), nan);
    e.max.assign(static_cast<std::size_t>(pixels), nan);
    const auto pixelOf = [&](std::int64_t tick) {
        const double px = std::floor((static_cast<double>(tick) - static_cast<double>(fromTick)) / e.ticksPerPixel);
        return static_cast<int>(std::clamp(px, 0.0, static_cast<double>(pixels - 1)));
    };
    const auto merge = [&](int px, double lo, double hi) {
        auto& mn = e.min[static_cast<std::size_t>(px)];
        auto& mx = e.max[static_cast<std::size_t>(px)];
        if (std::isnan(mn) || lo < mn)
            mn = lo;
        if (std::isnan(mx) || hi > mx)
            mx = hi;
    };

    Statement rows(m_db, "SELECT t0, n, min, max FROM chunk WHERE signal = ?1 AND t0 < ?3 AND t0 >= "
                         "coalesce((SELECT max(t0) FROM chunk WHERE signal = ?1 AND t0 <= ?2), ?2) ORDER BY t0");
    rows.bind(1, s.id).bind(2, fromTick).bind(3, toTick);
    const std::string crcColumn = m_db.hasChunkChecksums() ? "crc" : "NULL";
    Statement data(m_db, ("SELECT samples, " + crcColumn + " FROM chunk_samples WHERE signal = ?1 AND t0 = ?2").c_str());
    std::vector<double> chunk;
    while (rows.step()) {
        const std::int64_t t0 = rows.integer(0);
        const std::int64_t n = rows.integer(1);
        if (n < 1 || n > kMaxChunkSamples || t0 < firstTick() || t0 > endTick() - n)
            throw DamagedChunk(m_db.path(), m_summary.id,
                               damageAt(s, t0, n, checkChunk(t0, n, nullptr, 0, false, 0)));
        if (rows.isNull(2))
            continue; // every sample NaN: nothing to draw
        const std::int64_t last = t0 + n - 1;
        if (t0 >= fromTick && last < toTick && pixelOf(t0) == pixelOf(last)) {
            merge(pixelOf(t0), rows.real(2), rows.real(3));
            continue;
        }
        data.bind(1, s.id).bind(2, t0);
        const std::string wrong = data.step() ? checkChunk(t0, n, data.blob(0), data.bytes(0), !data.isNull(1), data.integer(1))
                                              : std::string("its samples are missing");
        if (!wrong.empty())
            throw DamagedChunk(m_db.path(), m_summary.id, damageAt(s, t0, n, wrong));
        chunk.clear();
        decodeSamples(data.blob(0), static_cast<std::size_t>(n), chunk);
        data.reset();
        for (std::int64_t t = std::max(t0, fromTick); t <= std::min(last, toTick - 1); ++t) {
            const double v = chunk[static_cast<std::size_t>(t - t0)];
            if (!std::isnan(v))
                merge(pixelOf(t), v, v);
        }
    }
    return e;
}

VerifyReport SessionReader::verify() const
{
    VerifyReport report;
    report.sessionId = m_summary.id;
    const std::string crcColumn = m_db.hasChunkChecksums() ? "d.crc" : "NULL";
    Statement rows(m_db, ("SELECT c.t0, c.n, c.min, c.max, d.samples, " + crcColumn + ", d.t0 IS NULL FROM chunk c "
                          "LEFT JOIN chunk_samples d ON d.signal = c.signal AND d.t0 = c.t0 "
                          "WHERE c.signal = ?1 ORDER BY c.t0").c_str());
    std::vector<double> values;
    for (const SignalInfo& s : m_signals) {
        rows.bind(1, s.id);
        const std::size_t damagedBefore = report.damage.size();
        std::int64_t samplesHeld = 0;
        std::int64_t nextT0 = std::numeric_limits<std::int64_t>::min();
        while (rows.step()) {
            ++report.chunks;
            const std::int64_t t0 = rows.integer(0);
            const std::int64_t n = rows.integer(1);
            const bool hasCrc = !rows.isNull(5);
            if (!hasCrc)
                ++report.unchecked;
            std::string wrong = rows.integer(6) != 0 ? std::string("its samples are missing")
                                                     : checkChunk(t0, n, rows.blob(4), rows.bytes(4), hasCrc, rows.integer(5));
            if (wrong.empty() && t0 < nextT0)
                wrong = "it overlaps the chunk before it";
            if (wrong.empty()) {
                values.clear();
                decodeSamples(rows.blob(4), static_cast<std::size_t>(n), values);
                double lo = std::numeric_limits<double>::infinity();
                double hi = -lo;
                for (const double v : values) {
                    if (std::isnan(v))
                        continue;
                    lo = std::min(lo, v);
                    hi = std::max(hi, v);
                }
                const bool allNan = !(lo <= hi);
                const bool summaryRight = allNan ? rows.isNull(2) && rows.isNull(3)
                                                 : !rows.isNull(2) && rows.real(2) == lo && rows.real(3) == hi;
                if (!summaryRight)
                    wrong = "its stored min/max do not match its samples";
            }
            if (!wrong.empty()) {
                report.damage.push_back(damageAt(s, t0, n, wrong));
                continue;
            }
            samplesHeld += n;
            nextT0 = t0 + n;
        }
        rows.reset();
        if (report.damage.size() == damagedBefore && samplesHeld != m_summary.frameCount)
            report.problems.push_back("signal '" + s.name + "' holds " + control::numberText(samplesHeld)
                                      + " samples, the session " + control::numberText(m_summary.frameCount) + " frames");
    }
    return report;
}

std::vector<Event> SessionReader::events(std::int64_t fromTick, std::int64_t toTick) const
{
    Statement rows(m_db, "SELECT tick, kind, payload FROM event WHERE session = ?1 AND tick >= ?2 AND tick < ?3 "
                         "ORDER BY tick, id");
    rows.bind(1, m_summary.id).bind(2, fromTick).bind(3, toTick);
    std::vector<Event> all;
    while (rows.step())
        all.push_back({rows.integer(0), rows.text(1), rows.text(2)});
    return all;
}

std::vector<Event> SessionReader::events() const
{
    return events(std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max());
}

} // namespace posicast::storage
