#pragma once
// One live strip chart drawn with QPainter: a few channels of the SampleHistory against time, in the view
// the shared PlotTimeline says. Each refresh decimates every series to the plot's pixel columns (min/max,
// ui/plots/decimation.hpp), so its cost depends on the width, not on how many samples the window holds.
// The mouse and keyboard zoom (wheel, +/-), pan (drag, arrows) and read values (crosshair) on the shared
// timeline; double-click or End returns to live. The y axis fits the visible data of the series that count
// for the scale (the context menu and the legend choose them), or the range the user zoomed it to
// (Shift+wheel); Home or "Fit to visible data" fits it again. The live plots and the replay and comparison
// windows all draw with this one component.

#include "ui/plots/decimation.hpp"

#include <QColor>
#include <QHash>
#include <QStaticText>
#include <QPointF>
#include <QString>
#include <QWidget>

#include <optional>
#include <utility>
#include <vector>

namespace posicast::ui {

class PlotTimeline;
class SampleHistory;

struct PlotSeries {
    QString name;                       // legend and crosshair label
    int channel = -1;                   // index in the frame; -1: this rig does not have it (hidden)
    QColor color;
    Qt::PenStyle style = Qt::SolidLine;
    bool inScale = true;   // counts for the y range fitted to the data (off: it may run off the axis)
    bool visible = true;   // drawn; clicking its legend entry toggles it
};

// A vertical line at a tick (an event: shaper toggled, emergency stop, ...).
struct PlotMarker {
    std::uint64_t tick = 0;
    QColor colour;
    QString label;   // written beside the line at the top of the plot, for people (empty: the line only)
};

class TimePlot : public QWidget {
    Q_OBJECT
public:
    TimePlot(const SampleHistory* history, PlotTimeline* timeline, QWidget* parent = nullptr);

    void setTitle(const QString& title);
    void setUnit(const QString& unit) { m_unit = unit; update(); }
    void setSeries(std::vector<PlotSeries> series);
    const std::vector<PlotSeries>& series() const { return m_series; }
    void setSeriesVisible(std::size_t index, bool visible);
    void setSeriesInScale(std::size_t index, bool inScale);
    void setMarkers(std::vector<PlotMarker> markers);
    const std::vector<PlotMarker>& markers() const { return m_markers; }
    // What the plot says while the history is empty.
    void setPlaceholderText(const QString& text);

    // The y axis: fitted to the visible data (the default), or a fixed range [lo, hi] (hi > lo).
    void fitToVisibleData();
    void setValueRange(double lo, double hi);
    bool isFittedToData() const { return !m_manualRange; }

    // Shade the background where frames carry flag (e.g. kShaperOn), and name it in the legend.
    void setShading(std::uint32_t flag, const QColor& colour, const QString& name);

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
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    QRect plotArea(const QRect& rect) const;      // where the curves go, inside the axes
    double tickAt(double x) const;                // the tick under widget x (last painted area)
    void buildPolyline(const std::vector<PixelColumn>& columns, const QRect& area);
    void drawShading(QPainter& painter, const QRect& area, std::uint64_t begin, std::uint64_t end);
    void drawText(QPainter& painter, const QRect& box, int alignment, const QString& text);
    int textWidth(const QFont& font, const QString& text) const;   // [px], cached per font and text
    const QString& fontKey(const QFont& font) const;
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
    QColor m_shadeOpaque;
    QHash<QString, QStaticText> m_textCache;
    mutable QHash<QString, int> m_widthCache;
    mutable std::vector<std::pair<QFont, QString>> m_fontKeys;   // QFont::key() of the fonts used
    std::vector<PlotMarker> m_markers;
    QString m_placeholder;
    std::optional<std::pair<double, double>> m_manualRange;   // [lo, hi] the user zoomed the y axis to
    std::vector<QRect> m_legendRects;                         // per series, where its legend entry was drawn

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
