#pragma once
// The UI's memory of a run: the last `capacity` frames, one ring buffer per channel plus ticks and flags.
// Appending is O(channels) and never allocates; the plots read a channel as at most two contiguous runs
// (oldest first), which is what the decimation wants.

#include "core/engine/frame.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace posicast::ui {

class SampleHistory {
public:
    // capacity: how many frames are kept (>= 1); channelCount: how many values of each frame.
    SampleHistory(std::size_t capacity, std::size_t channelCount);

    // Forget everything and keep channelCount channels from now on (a new run, a new rig).
    void reset(std::size_t channelCount);

    void append(const engine::Frame& frame) noexcept;

    std::size_t capacity() const { return m_capacity; }
    std::size_t channelCount() const { return m_channelCount; }
    std::size_t size() const { return m_size; }
    bool empty() const { return m_size == 0; }
    std::uint64_t firstTick() const;   // precondition: !empty()
    std::uint64_t lastTick() const;    // precondition: !empty()

    // Stored data as (at most) two contiguous runs, the older one first.
    template <typename T>
    struct Runs {
        std::span<const T> older;
        std::span<const T> newer;
        std::size_t size() const { return older.size() + newer.size(); }
        const T& operator[](std::size_t i) const { return i < older.size() ? older[i] : newer[i - older.size()]; }
    };
    Runs<std::uint64_t> ticks() const;
    Runs<std::uint32_t> flags() const;                // Frame::flags of each stored frame
    Runs<double> channel(std::size_t index) const;   // index < channelCount()

    // Position (0 = oldest) of the first stored sample at or after tick; size() when there is none.
    std::size_t firstIndexFrom(std::uint64_t tick) const;
    // Position (0 = oldest) of the stored sample nearest to tick, or -1 when empty.
    long nearestIndex(std::uint64_t tick) const;

private:
    template <typename T>
    Runs<T> runsOf(const T* base) const;

    std::size_t m_capacity;
    std::size_t m_channelCount = 0;
    std::size_t m_size = 0;
    std::size_t m_next = 0;               // slot the next frame goes to
    std::vector<std::uint64_t> m_ticks;   // m_capacity slots
    std::vector<std::uint32_t> m_flags;   // m_capacity slots
    std::vector<double> m_values;         // channel-major: channel c occupies [c * m_capacity, (c+1) * m_capacity)
};

} // namespace posicast::ui
