#pragma once
// Replay of one recorded session with the live view's plots (TimePlot: the same zoom, pan, crosshair,
// decimation and per-axis fitting): every recorded channel, grouped into plots by what it is (position
// with the payload, acceleration, command, estimates, the rig's own channels), chosen in the Channels list;
// the view ends at the playhead and follows it like the live view follows the newest frame. A slider to
// scrub (a click jumps there), play/pause at a chosen speed, events marked on every plot and listed
// (double-click one to jump to it), the zero-phase filter drawn over the raw acceleration, export to CSV
// or MAT, and the session's description as a summary.
//
// Usage: ReplayWindow::open(databasePath, sessionId); it opens its own read-only connection. A
// file it cannot read (not Posicast's, newer, damaged, no such session) shows the reason instead.

#include "core/storage/session_reader.hpp"
#include "ui/plots/sample_history.hpp"

#include <QElapsedTimer>
#include <QPointF>
#include <QWidget>

#include <memory>
#include <vector>

class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSlider;
class QTimer;

namespace posicast::ui {

class FilterControls;
class PlotTimeline;
class TimePlot;

class ReplayWindow : public QWidget {
    Q_OBJECT
public:
    ReplayWindow(const QString& databasePath, qint64 sessionId, QWidget* parent = nullptr);
    ~ReplayWindow() override;

    // A replay in a window of its own, shown, deleted when closed.
    static ReplayWindow* open(const QString& databasePath, qint64 sessionId);

    bool isValid() const { return m_reader != nullptr; }
    QString errorText() const { return m_error; }

    double durationS() const;
    double playheadS() const { return m_playheadS; }
    void seek(double seconds);          // clamped to the session; the view follows the playhead again
    void setPlaying(bool playing);
    bool isPlaying() const;
    void setSpeed(double factor);       // 1 = real time
    void setWindowS(double seconds);    // how much history the plots show; <= 0: the whole session
    FilterControls* filterControls() const { return m_filter; }
    QSlider* slider() const { return m_slider; }
    PlotTimeline* timeline() const { return m_timeline; }
    const std::vector<TimePlot*>& plots() const { return m_plots; }

    // The plot that draws a channel ("y", "out", "acc", ...), nullptr if none does.
    TimePlot* plotOf(const QString& channel) const;
    // Show or hide a channel (as its box in the Channels list does).
    void setChannelShown(const QString& channel, bool shown);
    // The samples of a channel in the view as loaded for the plots (before their pixel decimation): every
    // sample for windows up to a few minutes, the stored min/max overview beyond. filtered: the zero-phase
    // filtered trace (empty while the filter is off or for a channel it does not apply to).
    QList<QPointF> shownPoints(const QString& channel, bool filtered = false) const;
    int eventMarkersShown() const { return m_markersShown; }
    QString summaryHtml() const;

    // Writes the whole session to path (.mat: MATLAB, else CSV). Returns the error, empty on success.
    QString exportTo(const QString& path) const;

private:
    struct Group;
    void buildUi();
    void buildPlots();
    void advance();
    void refresh();              // load what the view needs, then repaint
    void loadRange(std::int64_t from, std::int64_t to);   // session-relative ticks [from, to)
    void applySeries();          // bind every plot's series (raw and filtered) to the history's channels
    void updatePlotVisibility();

    std::unique_ptr<storage::SessionReader> m_reader;
    QString m_error;
    double m_playheadS = 0.0;
    double m_speed = 1.0;
    double m_windowS = 10.0;
    int m_markersShown = 0;

    // The loaded part of the session: channel i of the history is signal i; the filtered traces follow.
    SampleHistory m_history;
    std::vector<int> m_filteredSignals;        // signal indices the filter applies to (unit g)
    std::int64_t m_loadedFrom = 0;
    std::int64_t m_loadedTo = 0;
    bool m_loadedFromOverview = false;
    bool m_loadedFiltered = false;
    bool m_loading = false;
    QString m_loadStatus;

    PlotTimeline* m_timeline = nullptr;
    std::vector<TimePlot*> m_plots;
    std::vector<Group> m_groups;
    QSlider* m_slider = nullptr;
    QPushButton* m_play = nullptr;
    QPushButton* m_export = nullptr;
    QComboBox* m_speedBox = nullptr;
    QComboBox* m_windowBox = nullptr;
    QLabel* m_time = nullptr;
    QLabel* m_status = nullptr;
    QLabel* m_summary = nullptr;
    QListWidget* m_channels = nullptr;
    QListWidget* m_events = nullptr;
    FilterControls* m_filter = nullptr;
    QTimer* m_timer = nullptr;
    QElapsedTimer m_clock; // since the last advance
};

// A one-line description of an event for people ("shaper on", "method ZVD", ...).
QString describeEvent(const storage::Event& event);

} // namespace posicast::ui
