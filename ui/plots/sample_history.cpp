#include "ui/plots/sample_history.hpp"

#include "core/control/number_text.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace posicast::ui {

SampleHistory::SampleHistory(std::size_t capacity, std::size_t channelCount)
    : m_capacity(capacity), m_ticks(capacity), m_flags(capacity)
{
    if (capacity == 0)
        throw std::invalid_argument("a sample history needs a capacity of at least 1 frame");
    reset(channelCount);
}

void SampleHistory::reset(std::size_t channelCount)
{
    if (channelCount > engine::kMaxFrameChannels)
        throw std::invalid_argument("a sample history holds at most 32 channels, not "
                                    + control::numberText(channelCount));
    m_channelCount = channelCount;
    m_values.assign(m_capacity * channelCount, 0.0);
    m_size = 0;
    m_next = 0;
}

void SampleHistory::append(const engine::Frame& frame) noexcept
{
    m_ticks[m_next] = frame.tick;
    m_flags[m_next] = frame.flags;
    const std::size_t present = std::min<std::size_t>(frame.channelCount, m_channelCount);
    for (std::size_t c = 0; c < m_channelCount; ++c)
        m_values[c * m_capacity + m_next] = c < present ? frame.values[c] : 0.0;
    m_next = m_next + 1 == m_capacity ? 0 : m_next + 1;
    m_size = std::min(m_size + 1, m_capacity);
}

std::uint64_t SampleHistory::firstTick() const { return ticks()[0]; }

std::uint64_t SampleHistory::lastTick() const { return m_ticks[m_next == 0 ? m_capacity - 1 : m_next - 1]; }

template <typename T>
SampleHistory::Runs<T> SampleHistory::runsOf(const T* base) const
{
    if (m_size < m_capacity)
        return {std::span<const T>(base, m_size), {}};
    // Full: the oldest sample sits where the next one will be written.
    return {std::span<const T>(base + m_next, m_capacity - m_next), std::span<const T>(base, m_next)};
}

SampleHistory::Runs<std::uint64_t> SampleHistory::ticks() const { return runsOf(m_ticks.data()); }

SampleHistory::Runs<std::uint32_t> SampleHistory::flags() const { return runsOf(m_flags.data()); }

SampleHistory::Runs<double> SampleHistory::channel(std::size_t index) const
{
    return runsOf(m_values.data() + index * m_capacity);
}

std::size_t SampleHistory::firstIndexFrom(std::uint64_t tick) const
{
    const Runs<std::uint64_t> t = ticks();
    // Binary search over the logical (oldest-first) order of the two runs (ticks ascend).
    std::size_t lo = 0;
    std::size_t hi = t.size();
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (t[mid] < tick)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

long SampleHistory::nearestIndex(std::uint64_t tick) const
{
    if (m_size == 0)
        return -1;
    const Runs<std::uint64_t> t = ticks();
    const std::size_t lo = firstIndexFrom(tick);
    if (lo == t.size())
        return static_cast<long>(lo - 1);
    if (lo > 0 && tick - t[lo - 1] < t[lo] - tick)
        return static_cast<long>(lo - 1);
    return static_cast<long>(lo);
}

} // namespace posicast::ui
