#include "ui/plots/plot_timeline.hpp"

#include <algorithm>
#include <cmath>

namespace posicast::ui {

PlotTimeline::PlotTimeline(QObject* parent) : QObject(parent) {}

void PlotTimeline::setSampleRate(double hz)
{
    if (hz > 0.0 && hz != m_rateHz) {
        m_rateHz = hz;
        emit viewChanged();
    }
}

void PlotTimeline::setMaximumWindowSeconds(double seconds)
{
    m_maxWindowS = std::max(seconds, kMinWindowS);
    if (m_windowS > m_maxWindowS)
        setWindowSeconds(m_maxWindowS);
}

void PlotTimeline::setTimeOffsetSeconds(double seconds)
{
    if (seconds == m_offsetS)
        return;
    m_offsetS = seconds;
    emit viewChanged();
}

void PlotTimeline::setWindowSeconds(double seconds)
{
    seconds = std::clamp(seconds, kMinWindowS, m_maxWindowS);
    if (seconds == m_windowS)
        return;
    m_windowS = seconds;
    if (!m_live) {
        // Keep the right edge, show the new length.
        m_pausedSpan = seconds * m_rateHz;
    }
    emit viewChanged();
}

std::uint64_t PlotTimeline::windowTicks() const
{
    return std::max<std::uint64_t>(2, static_cast<std::uint64_t>(std::llround(m_windowS * m_rateHz)));
}

std::uint64_t PlotTimeline::viewEnd() const
{
    if (m_live)   // a run younger than the window fills it from the left
        return std::max(m_newestTick + 1, windowTicks());
    return std::max<std::uint64_t>(2, static_cast<std::uint64_t>(std::llround(std::max(m_pausedEnd, 2.0))));
}

std::uint64_t PlotTimeline::viewBegin() const
{
    const std::uint64_t end = viewEnd();
    const std::uint64_t span = m_live ? windowTicks()
                                      : std::max<std::uint64_t>(2, static_cast<std::uint64_t>(std::llround(m_pausedSpan)));
    return end > span ? end - span : 0;
}

void PlotTimeline::pause()
{
    if (!m_live)
        return;
    m_pausedEnd = static_cast<double>(viewEnd());
    m_pausedSpan = static_cast<double>(viewEnd() - viewBegin());
    m_live = false;
    emit liveChanged(false);
    emit viewChanged();
}

void PlotTimeline::goLive()
{
    if (m_live)
        return;
    m_live = true;
    emit liveChanged(true);
    emit viewChanged();
}

void PlotTimeline::zoom(double factor, std::uint64_t anchorTick)
{
    pause();
    const double minSpan = std::max(2.0, kMinWindowS * m_rateHz);
    const double maxSpan = m_maxWindowS * m_rateHz;
    const double newSpan = std::clamp(m_pausedSpan * factor, minSpan, maxSpan);
    const double anchor = static_cast<double>(anchorTick);
    const double begin = m_pausedEnd - m_pausedSpan;
    const double fraction = m_pausedSpan > 0.0 ? (anchor - begin) / m_pausedSpan : 1.0;
    m_pausedEnd = anchor + (1.0 - fraction) * newSpan;
    m_pausedSpan = newSpan;
    emit viewChanged();
}

void PlotTimeline::pan(double deltaTicks)
{
    pause();
    // Never past the newest frame, never before tick 0.
    const double newest = static_cast<double>(m_newestTick + 1);
    m_pausedEnd = std::clamp(m_pausedEnd + deltaTicks, std::min(m_pausedSpan, newest), newest);
    emit viewChanged();
}

void PlotTimeline::setCursorTick(std::uint64_t tick)
{
    if (m_cursor == tick)
        return;
    m_cursor = tick;
    emit cursorChanged();
}

void PlotTimeline::clearCursor()
{
    if (!m_cursor)
        return;
    m_cursor.reset();
    emit cursorChanged();
}

void PlotTimeline::restart()
{
    m_newestTick = 0;
    m_cursor.reset();
    const bool wasLive = m_live;
    m_live = true;
    if (!wasLive)
        emit liveChanged(true);
    emit viewChanged();
}

} // namespace posicast::ui
