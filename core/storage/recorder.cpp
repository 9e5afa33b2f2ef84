#include "core/storage/recorder.hpp"

#include "core/storage/checksum.hpp"
#include "core/control/number_text.hpp"
#include "core/storage/sample_codec.hpp"
#include "core/storage/session_reader.hpp"

#include <QCoreApplication>
#include <QDateTime>

#include <algorithm>
#include <cmath>
#include <limits>

namespace posicast::storage {

std::string utcNow()
{
    return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs).toStdString();
}

Recorder::Recorder(const std::string& databasePath, const SessionInfo& info, const engine::FrameLayout& layout,
                   engine::SpscQueue<engine::Frame>& frames, RecorderOptions options)
    : m_db(std::make_unique<Database>(databasePath)), m_frames(frames), m_options(options),
      m_channelCount(layout.channels.size())
{
    if (layout.sampleRateHz <= 0.0 || !std::isfinite(layout.sampleRateHz))
        throw std::invalid_argument("recorder: the sample rate must be positive, got "
                                    + control::numberText(layout.sampleRateHz) + " Hz");
    if (m_channelCount > engine::kMaxFrameChannels)
        throw std::invalid_argument("recorder: a frame has at most 32 channels, the layout has "
                                    + control::numberText(m_channelCount));
    if (options.commitInterval.count() <= 0 || options.commitInterval > std::chrono::milliseconds(250))
        throw std::invalid_argument("recorder: the commit interval must be in (0, 250] ms, got "
                                    + control::numberText(options.commitInterval.count()) + " ms");
    if (options.chunkSamples == 0 || options.chunkSamples > static_cast<std::size_t>(kMaxChunkSamples))
        throw std::invalid_argument("recorder: a chunk holds 1 to " + control::numberText(kMaxChunkSamples)
                                    + " samples, got " + control::numberText(options.chunkSamples));
    if (options.commitBytes < 4096 || options.commitBytes > (std::size_t(64) << 20))
        throw std::invalid_argument("recorder: the commit size must be in [4096, 67108864] bytes, got "
                                    + control::numberText(options.commitBytes));
    if (options.maxFileBytes > 0) {
        const int pageSize = m_db->queryInt("PRAGMA page_size");
        m_db->exec("PRAGMA max_page_count=" + control::numberText(std::max<std::int64_t>(1, options.maxFileBytes / pageSize)));
    }

    Transaction transaction(*m_db);
    Statement(*m_db, "INSERT INTO session(name, started_utc, rig, rig_params, experiment, app_version, "
                     "sample_rate_hz, notes) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)")
        .bind(1, info.name).bind(2, utcNow()).bind(3, info.rig).bind(4, info.rigParamsJson)
        .bind(5, info.experimentJson).bind(6, info.appVersion).bind(7, layout.sampleRateHz).bind(8, info.notes)
        .run();
    m_sessionId = m_db->lastInsertId();
    Statement tag(*m_db, "INSERT OR IGNORE INTO tag(session, name) VALUES (?1, ?2)");
    for (const std::string& t : info.tags)
        tag.bind(1, m_sessionId).bind(2, t).run();
    Statement signal(*m_db, "INSERT INTO signal(session, position, name, unit, label, rate_hz) "
                            "VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
    for (std::size_t i = 0; i <= m_channelCount; ++i) {
        const bool flags = i == m_channelCount;
        const engine::ChannelInfo channel = flags ? engine::ChannelInfo{kFlagsSignal, "", "frame flags"}
                                                  : layout.channels[i];
        signal.bind(1, m_sessionId).bind(2, static_cast<std::int64_t>(i)).bind(3, channel.name)
            .bind(4, channel.unit).bind(5, channel.label).bind(6, layout.sampleRateHz).run();
        m_signalIds.push_back(m_db->lastInsertId());
    }
    transaction.commit();

    m_open.resize(m_channelCount + 1);
    for (auto& values : m_open)
        values.reserve(options.chunkSamples);
}

Recorder::~Recorder()
{
    stop();
}

void Recorder::start()
{
    if (m_thread.joinable() || m_ended)
        return;
    m_thread = std::thread([this] { run(); });
}

void Recorder::stop()
{
    m_stopRequested.store(true, std::memory_order_release);
    if (m_thread.joinable())
        m_thread.join();
    if (!m_ended && !m_failed.load())
        finish();   // never started, or already joined: whatever is queued still belongs to the session
    m_ended = true;
}

void Recorder::addEvent(const Event& event)
{
    const std::lock_guard lock(m_eventMutex);
    m_events.push_back(event);
}

void Recorder::setDetails(const SessionDetails& details)
{
    const std::lock_guard lock(m_eventMutex);
    m_details = details;
}

void Recorder::setEndReason(const std::string& reason)
{
    const std::lock_guard lock(m_eventMutex);
    m_endReason = reason;
}

std::string Recorder::errorMessage() const
{
    const std::lock_guard lock(m_errorMutex);
    return m_error;
}

void Recorder::run()
{
    using Clock = std::chrono::steady_clock;
    auto nextCommit = Clock::now() + m_options.commitInterval;
    engine::Frame frame;
    while (!m_stopRequested.load(std::memory_order_acquire)) {
        bool took = false;
        while (m_frames.pop(frame)) {
            take(frame);
            took = true;
            if (m_bytesInBatch >= m_options.commitBytes || Clock::now() >= nextCommit)
                break;
        }
        if (m_bytesInBatch >= m_options.commitBytes || Clock::now() >= nextCommit) {
            commitBatch();
            if (m_failed.load()) {
                discardUntilStopped();
                return;
            }
            nextCommit = Clock::now() + m_options.commitInterval;
        }
        if (!took)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    finish();
    m_ended = true;
}

void Recorder::finish()
{
    engine::Frame frame;
    while (m_frames.pop(frame))
        take(frame);
    commitBatch();
    if (m_failed.load())
        return;
    std::optional<std::string> reason;
    {
        const std::lock_guard lock(m_eventMutex);
        reason = m_endReason;
    }
    writeEnd(reason ? &*reason : nullptr, true);
}

void Recorder::discardUntilStopped()
{
    // After a write error the queue is still drained, so that a producer that waits for its consumers
    // (a headless run) is never held up by a recording that has stopped.
    engine::Frame frame;
    while (!m_stopRequested.load(std::memory_order_acquire)) {
        bool took = false;
        while (m_frames.pop(frame)) {
            took = true;
            ++m_framesLost;
        }
        if (!took)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    while (m_frames.pop(frame))
        ++m_framesLost;
}

void Recorder::take(const engine::Frame& frame)
{
    const auto tick = static_cast<std::int64_t>(frame.tick);
    // Samples of a chunk are on consecutive ticks: a gap (frames dropped upstream) starts a new chunk.
    if (tick != m_nextTick || m_open.front().size() >= m_options.chunkSamples)
        closeChunks();
    if (m_open.front().empty())
        m_openT0 = tick;
    const std::size_t present = std::min<std::size_t>(frame.channelCount, m_channelCount);
    for (std::size_t c = 0; c < m_channelCount; ++c)
        m_open[c].push_back(c < present ? frame.values[c] : std::numeric_limits<double>::quiet_NaN());
    m_open[m_channelCount].push_back(static_cast<double>(frame.flags));
    m_nextTick = tick + 1;
    if (m_firstTick < 0)
        m_firstTick = tick;
    m_lastTick = tick;
    ++m_framesInBatch;
    m_bytesInBatch += (m_channelCount + 1) * sizeof(double);
}

void Recorder::closeChunks()
{
    if (m_open.front().empty())
        return;
    for (std::size_t s = 0; s < m_open.size(); ++s) {
        m_ready.push_back({s, m_openT0, std::move(m_open[s])});
        m_open[s].clear();
        m_open[s].reserve(m_options.chunkSamples);
    }
}

void Recorder::commitBatch()
{
    closeChunks();
    std::vector<Event> events;
    std::optional<SessionDetails> details;
    {
        const std::lock_guard lock(m_eventMutex);
        events.swap(m_events);
        details.swap(m_details);
    }
    if (m_ready.empty() && events.empty() && !details)
        return;
    try {
        Transaction transaction(*m_db);
        Statement chunk(*m_db, "INSERT INTO chunk(signal, t0, n, min, max) VALUES (?1, ?2, ?3, ?4, ?5)");
        Statement samples(*m_db, "INSERT INTO chunk_samples(signal, t0, samples, crc) VALUES (?1, ?2, ?3, ?4)");
        for (const Chunk& c : m_ready) {
            double lo = std::numeric_limits<double>::infinity();
            double hi = -lo;
            for (const double v : c.values) {
                if (std::isnan(v))
                    continue;
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
            const std::int64_t id = m_signalIds[c.signal];
            chunk.bind(1, id).bind(2, c.t0).bind(3, static_cast<std::int64_t>(c.values.size()));
            if (lo <= hi)
                chunk.bind(4, lo).bind(5, hi);
            else
                chunk.bindNull(4).bindNull(5);
            chunk.run();
            encodeSamples(c.values.data(), c.values.size(), m_blob);
            const auto crc = static_cast<std::int64_t>(chunkChecksum(c.t0, m_blob.data(), m_blob.size()));
            samples.bind(1, id).bind(2, c.t0).bindBlob(3, m_blob.data(), m_blob.size()).bind(4, crc).run();
        }
        Statement event(*m_db, "INSERT INTO event(session, tick, kind, payload) VALUES (?1, ?2, ?3, ?4)");
        for (const Event& e : events)
            event.bind(1, m_sessionId).bind(2, e.tick).bind(3, e.kind).bind(4, e.payloadJson).run();
        if (details) {
            Statement(*m_db, "UPDATE session SET name = ?2, notes = ?3 WHERE id = ?1")
                .bind(1, m_sessionId).bind(2, details->name).bind(3, details->notes).run();
            replaceTags(*m_db, m_sessionId, details->tags);
        }
        if (m_framesInBatch > 0) {
            Statement(*m_db, "UPDATE session SET first_tick = coalesce(first_tick, ?2), last_tick = ?3, "
                             "frame_count = frame_count + ?4 WHERE id = ?1")
                .bind(1, m_sessionId).bind(2, m_firstTick).bind(3, m_lastTick)
                .bind(4, static_cast<std::int64_t>(m_framesInBatch)).run();
        }
        transaction.commit();
    } catch (const DatabaseError& e) {
        failWith(e.what());
        return;
    }
    m_framesCommitted.fetch_add(m_framesInBatch);
    m_batches.fetch_add(1);
    m_framesInBatch = 0;
    m_bytesInBatch = 0;
    m_ready.clear();
}

void Recorder::writeEnd(const std::string* reason, bool failOnError)
{
    try {
        Statement end(*m_db, "UPDATE session SET ended_utc = ?2, end_reason = ?3 WHERE id = ?1");
        end.bind(1, m_sessionId).bind(2, utcNow());
        if (reason)
            end.bind(3, *reason);
        else
            end.bindNull(3);
        end.run();
    } catch (const DatabaseError& e) {
        if (failOnError)
            failWith(e.what());
    }
}

void Recorder::failWith(const std::string& reason)
{
    const std::uint64_t kept = m_framesCommitted.load();
    const std::string message =
        QCoreApplication::translate("posicast::storage",
                                    "Recording stopped: %1. The session keeps the %2 frames written before the error.")
            .arg(QString::fromStdString(reason)).arg(kept).toStdString();
    {
        const std::lock_guard lock(m_errorMutex);
        m_error = message;
    }
    m_failed.store(true);
    m_ready.clear();
    m_framesLost += m_framesInBatch;
    m_framesInBatch = 0;
    m_bytesInBatch = 0;
    // Best effort: the end and its reason (a full disk may refuse even this; then it reads as interrupted).
    writeEnd(&message, false);
    if (m_onError)
        m_onError(message);
}

} // namespace posicast::storage
