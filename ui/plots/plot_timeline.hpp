#pragma once
// The time view shared by every live plot, so that they stay synchronised: the window length, whether the
// view follows the newest frame (live) or stays where the user paused, zoomed or panned it, and the
// crosshair's tick. The rig keeps running meanwhile; going live again jumps to the newest frame.

#include <QObject>

#include <cstdint>
#include <optional>

namespace posicast::ui {

class PlotTimeline : public QObject {
    Q_OBJECT
public:
    explicit PlotTimeline(QObject* parent = nullptr);

    static constexpr double kMinWindowS = 0.05;
    static constexpr double kMaxWindowS = 120.0;

    void setSampleRate(double hz);
    double sampleRateHz() const { return m_rateHz; }

    // The longest view zoom allows [s] (kMaxWindowS by default; a replay allows its whole session).
    void setMaximumWindowSeconds(double seconds);
    double maximumWindowSeconds() const { return m_maxWindowS; }

    // What the time axis calls tick 0 [s]: labels read tick / rate - offset (a comparison aligned at a step).
    void setTimeOffsetSeconds(double seconds);
    double timeOffsetSeconds() const { return m_offsetS; }
    double secondsAt(double tick) const { return tick / m_rateHz - m_offsetS; }

    // The window the live view shows [s]; zoom changes the paused view only.
    void setWindowSeconds(double seconds);
    double windowSeconds() const { return m_windowS; }

    bool isLive() const { return m_live; }

    // The newest tick there is (the plots' right edge when live).
    void setNewestTick(std::uint64_t tick) { m_newestTick = tick; }
    std::uint64_t newestTick() const { return m_newestTick; }

    // Visible ticks [begin, end).
    std::uint64_t viewBegin() const;
    std::uint64_t viewEnd() const;
    double ticksToSeconds(double ticks) const { return ticks / m_rateHz; }

    std::optional<std::uint64_t> cursorTick() const { return m_cursor; }

public slots:
    void pause();
    void goLive();
    void setLive(bool live) { live ? goLive() : pause(); }
    // Zoom the view by factor (< 1 zooms in) around anchorTick; pauses the view.
    void zoom(double factor, std::uint64_t anchorTick);
    // Move the view by deltaTicks (negative: back in time); pauses the view.
    void pan(double deltaTicks);
    void setCursorTick(std::uint64_t tick);
    void clearCursor();
    // A new run: back to live, no crosshair.
    void restart();

signals:
    void viewChanged();      // window, live state or position changed
    void liveChanged(bool live);
    void cursorChanged();

private:
    std::uint64_t windowTicks() const;

    double m_rateHz = 1000.0;
    double m_maxWindowS = kMaxWindowS;
    double m_offsetS = 0.0;
    double m_windowS = 10.0;
    bool m_live = true;
    std::uint64_t m_newestTick = 0;
    double m_pausedEnd = 0.0;        // [ticks] right edge of the paused view
    double m_pausedSpan = 10000.0;   // [ticks] width of the paused view
    std::optional<std::uint64_t> m_cursor;
};

} // namespace posicast::ui
