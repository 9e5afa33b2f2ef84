#pragma once
// The live plots of a run, one above the other on a shared time axis: position (reference, shaped
// reference, measured; payload for the pendulum), acceleration (measured and desired, in g) and the
// convergence of the estimates (A and B; T and K1: seed 000, Figs. 3-6). Frames go into one SampleHistory;
// refresh() repaints on the caller's timer, never per sample.

#include "core/engine/frame.hpp"
#include "ui/plots/sample_history.hpp"
#include "ui/plots/time_plot.hpp"

#include <QWidget>

#include <vector>

class QComboBox;
class QToolButton;

namespace posicast::ui {

class PlotTimeline;

// A moment of the run marked on every plot (emergency stop, fault, method change, new controller).
struct PlotEvent {
    std::uint64_t tick = 0;
    QString label;
    QColor colour;
};

class LivePlots : public QWidget {
    Q_OBJECT
public:
    explicit LivePlots(QWidget* parent = nullptr);

    // What to plot of a rig beyond the pipeline's own channels.
    struct RigTraits {
        bool separateOutput = false;        // its output (channel "out", the pendulum's payload) is not y
        bool desiredAcceleration = true;    // seed 000 Eq. 19 applies (the arm and its reference model)
        // Tripped, it measures no more: a serial rig is sent no COMMAND after STOP and answers none, so
        // every frame after its trip (the emergency stop's too) holds the last measurement, not a new one.
        bool tripEndsMeasurement = false;
    };
    // A new run on a rig with this layout: clears the history and binds the series to its channels.
    void startRun(const engine::FrameLayout& layout, RigTraits traits);
    void startRun(const engine::FrameLayout& layout) { startRun(layout, RigTraits{}); }
    // A frame the rig did not measure (kRigFault without the emergency stop: the link is gone; with it too
    // on a rig whose trip ends its measurements) keeps its reference and estimates, but its measured
    // channels are stored as NaN: a gap, not flat data.
    void append(const engine::Frame& frame) noexcept;
    // Marks a moment of the run on every plot (cleared by startRun).
    void addEvent(std::uint64_t tick, const QString& label, const QColor& colour);
    const std::vector<PlotEvent>& events() const { return m_events; }
    // The T, K1 plot: only while a delayed-input (ZV) shaper runs, where T and K1 mean something.
    void setDelayedInputShown(bool shown);
    // Repaint with what has arrived (the caller's refresh timer).
    void refresh();

    PlotTimeline* timeline() const { return m_timeline; }
    const SampleHistory& history() const { return m_history; }
    const std::vector<TimePlot*>& plots() const { return m_plots; }

    // How long the history reaches back [s]: the longest window plus room to pan back while paused.
    static constexpr double kHistorySeconds = 120.0;

public slots:
    void setWindowSeconds(double seconds);

private:
    SampleHistory m_history;
    std::vector<PlotEvent> m_events;
    std::uint32_t m_measuredChannels = 0;   // bit c: channel c is a measurement of the rig
    bool m_tripEndsMeasurement = false;     // of the running rig (RigTraits)
    PlotTimeline* m_timeline;
    std::vector<TimePlot*> m_plots;
    QComboBox* m_window;
    QToolButton* m_live;
};

} // namespace posicast::ui
