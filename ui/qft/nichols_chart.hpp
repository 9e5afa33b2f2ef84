#pragma once
// The Nichols chart of the QFT designer: open-loop phase -360..0 deg against gain [dB], the bounds of each
// design frequency in its own colour (closed bounds as closed curves), the nominal loop L0 with markers at
// the design frequencies, the family's templates around them, the critical point, optional closed-loop |T| contours (M-circles) and a legend
// that toggles the frequencies. Dragging reports the motion; the window decides what it edits.

#include "core/qft/analysis.hpp"

#include <QColor>
#include <QWidget>

#include <vector>

namespace posicast::ui::qft {

class NicholsChart : public QWidget {
    Q_OBJECT
public:
    explicit NicholsChart(QWidget* parent = nullptr);

    void setBounds(const std::vector<posicast::qft::FrequencyBounds>& bounds);
    void setLoop(const std::vector<posicast::qft::LoopPoint>& dense, const std::vector<posicast::qft::LoopPoint>& markers);
    // The family's loops L_i = P_i G at each design frequency: the sampled plants (dots, when shown) and
    // the measured ones (hollow squares, always: they are data the user brought).
    void setTemplates(const std::vector<std::vector<posicast::qft::LoopPoint>>& sampled,
                      const std::vector<std::vector<posicast::qft::LoopPoint>>& measured = {});
    const std::vector<std::vector<posicast::qft::LoopPoint>>& measuredTemplates() const { return m_measuredTemplates; }
    void setShowTemplates(bool show);
    void setShowMCircles(bool show);
    bool showMCircles() const { return m_showMCircles; }
    void setFrequencyVisible(std::size_t index, bool visible);
    bool frequencyVisible(std::size_t index) const;
    void setGainRangeDb(double lowDb, double highDb);

    // A qualitative palette in frequency order: neighbours differ in hue, and every colour is dark
    // enough to read as text on white (contrast at least 3:1).
    static QColor frequencyColour(std::size_t index);

    // Where the L0 markers' frequency labels go: beside their markers, clear of every marker and of each
    // other (a label that finds no free place is left out; the legend names every frequency).
    std::vector<QRectF> markerLabelRects() const;

    // chart coordinates <-> widget pixels
    QPointF toPixel(double phaseDeg, double gainDb) const;
    double phaseAt(double x) const;
    double gainAt(double y) const;

    // The frequency [rad/s] of the dense L0 point nearest to a widget position (0 without a loop).
    double nearestLoopFrequency(QPointF pixel) const;

    QSize sizeHint() const override { return {760, 560}; }

signals:
    // The mouse was dragged by deltaDb vertically and deltaPhaseDeg horizontally (chart units).
    void dragged(double deltaDb, double deltaPhaseDeg);
    void dragFinished();
    // Right click: the window offers to add an element at omega (the nearest point of L0) there.
    void elementMenuRequested(QPoint globalPosition, double omegaRadPerSec);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    QRectF plotRect() const;
    QRectF legendRect(std::size_t index) const;
    void drawGrid(QPainter& p) const;
    void drawMCircles(QPainter& p) const;
    void drawBound(QPainter& p, const posicast::qft::Bound& bound, const QPen& pen) const;
    void drawLoop(QPainter& p) const;
    void drawLegend(QPainter& p) const;

    std::vector<posicast::qft::FrequencyBounds> m_bounds;
    std::vector<bool> m_visible;
    std::vector<posicast::qft::LoopPoint> m_loop;
    std::vector<posicast::qft::LoopPoint> m_markers;
    std::vector<posicast::qft::Bound> m_mCircles;  // |T| = M contours, from one-point robust-stability bounds
    bool m_showMCircles = false;
    std::vector<std::vector<posicast::qft::LoopPoint>> m_templates;
    std::vector<std::vector<posicast::qft::LoopPoint>> m_measuredTemplates;
    bool m_showTemplates = false;
    double m_lowDb = -60.0;
    double m_highDb = 60.0;
    bool m_dragging = false;
    QPointF m_lastChartPoint;  // (phase, dB) at the previous mouse event
};

} // namespace posicast::ui::qft
