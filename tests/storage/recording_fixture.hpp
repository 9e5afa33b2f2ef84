#pragma once
// A deterministic rig for the storage tests: every channel's value is a known function of the tick, so a
// test can say exactly what each recorded sample must be; and its frames recorded into a library.

#include "core/engine/frame.hpp"
#include "core/storage/recorder.hpp"

#include <QString>
#include <QTemporaryDir>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace posicast::storage::testing {

inline constexpr std::size_t kChannels = 13; // the pipeline's 12 named channels and one rig channel

inline engine::FrameLayout layout(double rateHz = 1000.0)
{
    namespace ch = engine::channel;
    engine::FrameLayout l;
    l.sampleRateHz = rateHz;
    l.channels = {{ch::kReference, "rad", "reference"}, {ch::kShapedReference, "rad", "shaped reference"},
                  {ch::kCommand, "V", "command"},       {ch::kPosition, "rad", "shaft angle"},
                  {ch::kAcceleration, "g", "tip acceleration"}, {ch::kDesiredAcceleration, "g", "desired acceleration"},
                  {ch::kEstimateA, "", "A"},            {ch::kEstimateB, "s", "B"},
                  {ch::kNaturalFrequency, "rad/s", "natural frequency"}, {ch::kDamping, "", "damping"},
                  {ch::kDelay, "s", "delay"},           {ch::kGainK1, "", "K1"},
                  {"motor_current", "A", "motor current"}};
    return l;
}

inline double value(std::uint64_t tick, std::size_t channel)
{
    return std::sin(0.001 * static_cast<double>(tick) * static_cast<double>(channel + 1))
           + 0.5 * static_cast<double>(channel);
}

inline std::uint32_t flags(std::uint64_t tick)
{
    return (tick / 1000) % 2 == 0 ? engine::kShaperOn : (engine::kShaperOn | engine::kEstimatesFrozen);
}

inline engine::Frame frame(std::uint64_t tick)
{
    engine::Frame f;
    f.tick = tick;
    f.flags = flags(tick);
    f.channelCount = kChannels;
    for (std::size_t c = 0; c < kChannels; ++c)
        f.values[c] = value(tick, c);
    return f;
}

// A session of the fixture's rig, recorded as the flexible arm, named `name`.
inline SessionInfo armSession(std::string name)
{
    SessionInfo info;
    info.name = std::move(name);
    info.rig = "flexible-arm";
    return info;
}

// Records frames first .. first + count - 1 as session `info`, with `events`, into the library at path
// (created if missing). The recorder is never started: stop() takes every queued frame at once, so the
// chunks are exactly the recorder's chunkSamples (1024) long whatever the machine's load, which the tests
// of chunk damage count on. It has stopped (its WAL checkpointed) when this returns. The session's id.
inline std::int64_t recordFrames(const std::string& path, const SessionInfo& info, std::uint64_t count,
                                 const std::vector<Event>& events = {}, std::uint64_t first = 0)
{
    engine::SpscQueue<engine::Frame> queue(std::max<std::uint64_t>(count, 1));   // room for every frame
    Recorder recorder(path, info, layout(), queue);
    for (const Event& e : events)
        recorder.addEvent(e);
    for (std::uint64_t t = first; t < first + count; ++t)
        queue.push(frame(t));
    recorder.stop();
    return recorder.sessionId();
}

// A library in a temporary folder of its own, holding one session: frames 0 .. frames - 1 as `info`.
struct RecordedLibrary {
    RecordedLibrary(std::uint64_t frames, const SessionInfo& info, const char* fileName = "lib.posicast")
        : path(dir.filePath(QLatin1String(fileName))), session(recordFrames(path.toStdString(), info, frames))
    {
    }
    QTemporaryDir dir;
    QString path;           // the library file
    std::int64_t session;   // the id of the recorded session
};

} // namespace posicast::storage::testing
