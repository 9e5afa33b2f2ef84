#pragma once
// A synthetic recording for the storage benchmarks: the 13 channels of the pipeline's frame, each a sine
// of its own frequency, pushed through the SpscQueue into a Recorder as a real-time run does.

#include "core/engine/frame.hpp"
#include "core/engine/spsc_queue.hpp"
#include "core/storage/recorder.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <thread>

namespace posicast::bench {

inline engine::FrameLayout syntheticLayout()
{
    engine::FrameLayout l;
    l.sampleRateHz = 1000.0;
    for (const char* name : {"r", "r_shaped", "u", "y", "acc", "acc_desired", "A", "B", "wn", "zeta", "T", "K1", "i"})
        l.channels.push_back({name, "", name});
    return l;
}

// Channel c at tick t: sin(0.001 t (c + 1)).
inline engine::Frame syntheticFrame(std::uint64_t tick)
{
    engine::Frame f;
    f.tick = tick;
    f.channelCount = 13;
    for (std::size_t c = 0; c < 13; ++c)
        f.values[c] = std::sin(0.001 * static_cast<double>(tick) * static_cast<double>(c + 1));
    return f;
}

// Records `frames` synthetic frames (ticks 0, 1, ...) as a new session in the library at path; its id.
inline std::int64_t recordSyntheticSession(const std::string& path, const storage::SessionInfo& info, std::uint64_t frames,
                                           storage::RecorderOptions options = {})
{
    engine::SpscQueue<engine::Frame> queue(8192);
    storage::Recorder recorder(path, info, syntheticLayout(), queue, options);
    recorder.start();
    for (std::uint64_t t = 0; t < frames; ++t)
        while (!queue.push(syntheticFrame(t)))
            std::this_thread::yield();
    recorder.stop();
    return recorder.sessionId();
}

} // namespace posicast::bench
