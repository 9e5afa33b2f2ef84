#pragma once
// One live strip chart drawn with QPainter: a few channels of the SampleHistory against time, in the view
// the shared PlotTimeline says. Each refresh decimates every series to the plot's pixel columns (min/max,
// ui/plots/decimation.hpp), so its cost depends on the width, not on how many samples the window holds.
// The mouse and keyboard zoom (wheel, +/-), pan (drag, arrows) and read values (crosshair) on the shared
// timeline; double-click or End returns to live.

#include "ui/plots/decimation.hpp"

#include <QColor>
#include <QPointF>
#include <QString>
#include <QWidget>

#include <cstdint>
#include <vector>

namespace posicast::ui {

class PlotTimeline;
class SampleHistory;

struct PlotSeries {
    QString name;                       // legend and crosshair label
    int channel = -1;                   // index in the frame; -1: this rig does not have it (hidden)
    QColor color;
    Qt::PenStyle style = Qt::SolidLine;
};

// A moment of the run marked on every plot (emergency stop, fault, method change, new controller).
struct PlotEvent {
    std::uint64_t tick = 0;
    QString label;
    QColor colour;
};

class TimePlot : public QWidget {
    Q_OBJECT
public:
    TimePlot(const SampleHistory* history, PlotTimeline* timeline, QWidget* parent = nullptr);

    void setTitle(const QString& title);
    void setUnit(const QString& unit) { m_unit = unit; update(); }
    void setSeries(std::vector<PlotSeries> series);
    const std::vector<PlotSeries>& series() const { return m_series; }

    // Shade the background where frames carry flag (e.g. kShaperOn), and name it in the legend.
    void setShading(std::uint32_t flag, const QColor& colour, const QString& name);

    // The events to mark (a vertical line with its label); owned by the caller, may be null.
    void setEvents(const std::vector<PlotEvent>* events) { m_events = events; update(); }

    // Off only for the benchmark's baseline: draw every sample as it is.
    void setDecimation(bool on) { m_decimate = on; }

    // Draws the plot into rect of any paint device (the widget, an image in tests and benchmarks).
    void paintPlot(QPainter& painter, const QRect& rect);

    // What the last paint drew: points handed to the painter, and the y range shown.
    std::size_t pointsDrawn() const { return m_pointsDrawn; }
    double shownMin() const { return m_yMin; }
    double shownMax() const { return m_yMax; }
    // The crosshair's readout ("t = ... s, name = value ..."), empty without a crosshair.
    QString readoutText() const;

    QSize sizeHint() const override { return {640, 170}; }
    QSize minimumSizeHint() const override { return {240, 90}; }

protected:
    void paintEvent(QPaintEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    QRect plotArea(const QRect& rect) const;      // where the curves go, inside the axes
    double tickAt(double x) const;                // the tick under widget x (last painted area)
    void buildPolyline(const std::vector<PixelColumn>& columns, const QRect& area);
    void drawEvents(QPainter& painter, const QRect& area, std::uint64_t begin, std::uint64_t end);
    void drawShading(QPainter& painter, const QRect& area, std::uint64_t begin, std::uint64_t end);
    void drawAllSamples(QPainter& painter, int channel, const QRect& area, std::uint64_t begin, std::uint64_t end);

    const SampleHistory* m_history;
    PlotTimeline* m_timeline;
    QString m_title;
    QString m_unit;
    std::vector<PlotSeries> m_series;
    bool m_decimate = true;
    std::uint32_t m_shadeFlag = 0;
    QColor m_shadeColour;
    QString m_shadeName;
    const std::vector<PlotEvent>* m_events = nullptr;

    // Scratch buffers reused by every paint, so a refresh does not allocate once they have grown.
    std::vector<std::vector<PixelColumn>> m_columns;
    std::vector<QPointF> m_polyline;

    QRect m_lastArea;
    std::uint64_t m_lastBegin = 0;
    std::uint64_t m_lastEnd = 1;
    std::size_t m_pointsDrawn = 0;
    double m_yMin = 0.0;
    double m_yMax = 1.0;
    int m_readoutDecimals = 3;   // two more than the y axis' labels
    bool m_dragging = false;
    double m_dragStartX = 0.0;
};

} // namespace posicast::ui
