#include "ui/qft/nichols_chart.hpp"

#include "ui/workbench/locale_number.hpp"

#include <QContextMenuEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

namespace posicast::ui::qft {

using namespace posicast::qft;

namespace {
// Bounds repeat every 360 deg: a phase shown in the chart's window -360..0
double wrapped(double phaseDeg) { return phaseDeg - 360.0 * std::floor(phaseDeg / 360.0) - 360.0; }
constexpr double kLegendWidth = 118.0;
QString markerText(double omegaRadPerSec) { return localeNumber(omegaRadPerSec, 'g', 3); }
constexpr double kMargin = 46.0;
const double kMValuesDb[] = {-12.0, -6.0, -3.0, -1.0, 0.25, 1.0, 3.0, 6.0};
} // namespace

NicholsChart::NicholsChart(QWidget* parent) : QWidget(parent)
{
    setMinimumSize(420, 320);
    setMouseTracking(false);
    setAutoFillBackground(true);
    QPalette pal = palette();
    pal.setColor(QPalette::Window, Qt::white);
    setPalette(pal);
    // |T| = M contours: the edges of |L/(1+L)| <= M for a one-point template (P = P0).
    const FrequencyTemplate onePoint{1.0, 1.0, {1.0}};
    for (double mDb : kMValuesDb) {
        Specification s;
        s.kind = SpecKind::RobustStability;
        s.fromRadPerSec = s.toRadPerSec = 1.0;
        s.limit = fromDb(mDb);
        m_mCircles.push_back(computeBound(s, onePoint, 1.0, 0));
    }
}

void NicholsChart::setBounds(const std::vector<FrequencyBounds>& bounds)
{
    if (bounds.size() != m_bounds.size())
        m_visible.assign(bounds.size(), true);
    m_bounds = bounds;
    update();
}

void NicholsChart::setLoop(const std::vector<LoopPoint>& dense, const std::vector<LoopPoint>& markers)
{
    m_loop = dense;
    m_markers = markers;
    update();
}

void NicholsChart::setTemplates(const std::vector<std::vector<LoopPoint>>& sampled,
                                const std::vector<std::vector<LoopPoint>>& measured)
{
    m_templates = sampled;
    m_measuredTemplates = measured;
    update();
}

void NicholsChart::setShowTemplates(bool show)
{
    m_showTemplates = show;
    update();
}

void NicholsChart::setShowMCircles(bool show)
{
    m_showMCircles = show;
    update();
}

void NicholsChart::setFrequencyVisible(std::size_t index, bool visible)
{
    if (index < m_visible.size()) {
        m_visible[index] = visible;
        update();
    }
}

bool NicholsChart::frequencyVisible(std::size_t index) const { return index < m_visible.size() && m_visible[index]; }

void NicholsChart::setGainRangeDb(double lowDb, double highDb)
{
    if (highDb - lowDb < 5.0)
        return;
    m_lowDb = lowDb;
    m_highDb = highDb;
    update();
}

QColor NicholsChart::frequencyColour(std::size_t index)
{
    // Tableau's qualitative ten, darkened where they were too light for text (orange, olive, cyan), and
    // two more; repeats after twelve.
    static const QColor palette[] = {
        QColor(31, 119, 180),  QColor(214, 39, 40),  QColor(44, 140, 44),  QColor(148, 103, 189),
        QColor(200, 100, 0),   QColor(15, 130, 140), QColor(140, 86, 75),  QColor(210, 60, 170),
        QColor(110, 110, 110), QColor(120, 120, 0),  QColor(25, 40, 120),  QColor(100, 150, 40),
    };
    return palette[index % std::size(palette)];
}

QRectF NicholsChart::plotRect() const
{
    return QRectF(kMargin + 8, 12, width() - kMargin - 20 - kLegendWidth, height() - kMargin - 12);
}

QPointF NicholsChart::toPixel(double phaseDeg, double gainDb) const
{
    const QRectF r = plotRect();
    return {r.left() + (phaseDeg + 360.0) / 360.0 * r.width(), r.bottom() - (gainDb - m_lowDb) / (m_highDb - m_lowDb) * r.height()};
}

double NicholsChart::phaseAt(double x) const
{
    const QRectF r = plotRect();
    return -360.0 + (x - r.left()) / r.width() * 360.0;
}

double NicholsChart::gainAt(double y) const
{
    const QRectF r = plotRect();
    return m_lowDb + (r.bottom() - y) / r.height() * (m_highDb - m_lowDb);
}

QRectF NicholsChart::legendRect(std::size_t index) const
{
    const QRectF r = plotRect();
    return QRectF(r.right() + 12, r.top() + 22 + 18.0 * static_cast<double>(index), kLegendWidth - 8, 16);
}

void NicholsChart::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    drawGrid(p);
    p.save();
    p.setClipRect(plotRect());
    if (m_showMCircles)
        drawMCircles(p);
    for (std::size_t i = 0; i < m_bounds.size(); ++i)
        if (frequencyVisible(i))
            drawBound(p, m_bounds[i].combined, QPen(frequencyColour(i), 2));
    // the critical point (-180 deg, 0 dB)
    const QPointF c = toPixel(-180.0, 0.0);
    p.setPen(QPen(Qt::red, 2));
    p.drawLine(c + QPointF(-6, -6), c + QPointF(6, 6));
    p.drawLine(c + QPointF(-6, 6), c + QPointF(6, -6));
    drawLoop(p);
    p.restore();
    drawLegend(p);
}

void NicholsChart::drawGrid(QPainter& p) const
{
    const QRectF r = plotRect();
    p.setPen(QPen(QColor(225, 225, 225), 1));
    for (int ph = -360; ph <= 0; ph += 45)
        p.drawLine(toPixel(ph, m_lowDb), toPixel(ph, m_highDb));
    const double step = (m_highDb - m_lowDb) > 120 ? 20.0 : 10.0;
    for (double g = std::ceil(m_lowDb / step) * step; g <= m_highDb; g += step)
        p.drawLine(toPixel(-360, g), toPixel(0, g));
    p.setPen(QPen(Qt::black, 1));
    p.drawRect(r);
    const QFontMetrics fm(font());
    for (int ph = -360; ph <= 0; ph += 45) {
        const QString t = localeNumber(ph);
        p.drawText(QPointF(toPixel(ph, m_lowDb).x() - fm.horizontalAdvance(t) / 2.0, r.bottom() + fm.height()), t);
    }
    for (double g = std::ceil(m_lowDb / step) * step; g <= m_highDb; g += step) {
        const QString t = localeNumber(g);
        p.drawText(QPointF(r.left() - fm.horizontalAdvance(t) - 4, toPixel(-360, g).y() + fm.ascent() / 2.0), t);
    }
    p.drawText(QRectF(r.left(), r.bottom() + fm.height() + 2, r.width(), fm.height() + 4), Qt::AlignHCenter,
               tr("open-loop phase [deg]"));
    p.save();
    p.translate(12, r.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-r.height() / 2, -fm.height(), r.height(), fm.height() + 4), Qt::AlignHCenter, tr("open-loop gain [dB]"));
    p.restore();
}

void NicholsChart::drawMCircles(QPainter& p) const
{
    const QPen pen(QColor(150, 150, 190), 1, Qt::DotLine);
    for (std::size_t m = 0; m < m_mCircles.size(); ++m) {
        drawBound(p, m_mCircles[m], pen);
        p.setPen(pen.color());
        // label a closed contour (M > 1) at its top on -180 deg, an open one (M < 1) at -60 deg where the
        // open contours lie apart
        const bool closed = kMValuesDb[m] > 0.0;
        const std::size_t at = closed ? 180 : 300;  // indices on the 1-degree grid from -360 deg
        double top = -std::numeric_limits<double>::infinity();
        for (const GainInterval& i : m_mCircles[m].allowed[at])
            for (double edge : {i.loDb, i.hiDb})
                if (std::isfinite(edge))
                    top = std::max(top, edge);
        if (std::isfinite(top))
            p.drawText(toPixel(m_mCircles[m].phasesDeg[at], top) + QPointF(3, -3), QStringLiteral("%1 dB").arg(kMValuesDb[m]));
    }
}

void NicholsChart::drawBound(QPainter& p, const Bound& bound, const QPen& pen) const
{
    // Each phase contributes its finite edges; edges of neighbouring phases with the same count are joined
    // index by index, and where the count changes the edges are closed by a vertical connector, so a closed
    // bound comes out as a closed curve.
    p.setPen(pen);
    QVector<QLineF> lines;   // drawn in one call: one stroke setup instead of one per segment
    std::vector<double> previous;
    double previousPhase = 0.0;
    bool anyEmpty = false;
    for (std::size_t k = 0; k < bound.phasesDeg.size(); ++k) {
        std::vector<double> edges;
        for (const GainInterval& i : bound.allowed[k]) {
            if (std::isfinite(i.loDb))
                edges.push_back(i.loDb);
            if (std::isfinite(i.hiDb))
                edges.push_back(i.hiDb);
        }
        anyEmpty = anyEmpty || bound.allowed[k].empty();
        const double phase = bound.phasesDeg[k];
        if (k > 0 && edges.size() == previous.size()) {
            for (std::size_t e = 0; e < edges.size(); ++e)
                lines.append(QLineF(toPixel(previousPhase, previous[e]), toPixel(phase, edges[e])));
        } else if (k > 0) {
            const std::vector<double>& more = edges.size() > previous.size() ? edges : previous;
            const double at = edges.size() > previous.size() ? phase : previousPhase;
            for (std::size_t e = 0; e + 1 < more.size(); e += 2)
                lines.append(QLineF(toPixel(at, more[e]), toPixel(at, more[e + 1])));
        }
        previous = std::move(edges);
        previousPhase = phase;
    }
    p.drawLines(lines);
    if (anyEmpty) {  // phases where no gain is allowed: a hatched band across the chart
        QColor fill = pen.color();
        fill.setAlpha(40);
        for (std::size_t k = 0; k < bound.phasesDeg.size(); ++k)
            if (bound.allowed[k].empty()) {
                const double half = k + 1 < bound.phasesDeg.size() ? (bound.phasesDeg[k + 1] - bound.phasesDeg[k]) / 2 : 0.5;
                p.fillRect(QRectF(toPixel(bound.phasesDeg[k] - half, m_highDb), toPixel(bound.phasesDeg[k] + half, m_lowDb)),
                           QBrush(fill, Qt::BDiagPattern));
            }
    }
}

void NicholsChart::drawLoop(QPainter& p) const
{
    // the loop wrapped into the window, broken where it wraps
    p.setPen(QPen(Qt::black, 2));
    QPolygonF piece;
    for (std::size_t k = 0; k < m_loop.size(); ++k) {
        const double phase = wrapped(m_loop[k].phaseDeg);
        if (k > 0 && std::abs(phase - wrapped(m_loop[k - 1].phaseDeg)) >= 180.0) {
            p.drawPolyline(piece);
            piece.clear();
        }
        piece.append(toPixel(phase, m_loop[k].gainDb));
    }
    p.drawPolyline(piece);
    if (m_showTemplates) {  // L_i = P_i G at each design frequency: the family around its marker
        p.setPen(Qt::NoPen);
        for (std::size_t i = 0; i < m_templates.size(); ++i) {
            if (!frequencyVisible(i))
                continue;
            p.setBrush(frequencyColour(i).lighter(120));
            for (const LoopPoint& l : m_templates[i])
                p.drawEllipse(toPixel(wrapped(l.phaseDeg), l.gainDb), 2.5, 2.5);
        }
    }
    for (std::size_t i = 0; i < m_measuredTemplates.size(); ++i) {
        if (!frequencyVisible(i))
            continue;
        p.setPen(QPen(frequencyColour(i), 1.5));
        p.setBrush(Qt::NoBrush);
        for (const LoopPoint& l : m_measuredTemplates[i])
            p.drawRect(QRectF(toPixel(wrapped(l.phaseDeg), l.gainDb) - QPointF(3.5, 3.5), QSizeF(7, 7)));
    }
    const std::vector<QRectF> labels = markerLabelRects();
    for (std::size_t i = 0; i < m_markers.size(); ++i) {
        const QColor c = frequencyColour(i);
        const QPointF at = toPixel(wrapped(m_markers[i].phaseDeg), m_markers[i].gainDb);
        p.setPen(QPen(Qt::black, 1));
        p.setBrush(c);
        p.drawEllipse(at, 5, 5);
        if (labels[i].isEmpty())
            continue;
        // the label in the marker's colour on a white halo, readable over bounds and grid
        QPainterPath text;
        text.addText(labels[i].left(), labels[i].bottom() - QFontMetricsF(font()).descent(), font(),
                     markerText(m_markers[i].omegaRadPerSec));
        p.setPen(QPen(Qt::white, 3, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        p.setBrush(Qt::NoBrush);
        p.drawPath(text);
        p.setPen(Qt::NoPen);
        p.setBrush(c);
        p.drawPath(text);
    }
    p.setBrush(Qt::NoBrush);
}

std::vector<QRectF> NicholsChart::markerLabelRects() const
{
    const QFontMetricsF fm(font());
    std::vector<QRectF> taken;   // markers first: no label may cover one
    std::vector<QPointF> centres;
    for (const LoopPoint& m : m_markers) {
        centres.push_back(toPixel(wrapped(m.phaseDeg), m.gainDb));
        taken.push_back(QRectF(centres.back() - QPointF(6, 6), QSizeF(12, 12)));
    }
    std::vector<QRectF> out(m_markers.size());
    const QRectF area = plotRect();
    for (std::size_t i = 0; i < m_markers.size(); ++i) {
        if (!frequencyVisible(i) || !area.contains(centres[i]))
            continue;
        const QSizeF size(fm.horizontalAdvance(markerText(m_markers[i].omegaRadPerSec)) + 2, fm.height());
        // right, left, above, below, then the diagonals, at one and two steps from the marker
        for (double distance : {8.0, 20.0}) {
            const QPointF offsets[] = {
                {distance, -size.height() / 2}, {-distance - size.width(), -size.height() / 2},
                {-size.width() / 2, -distance - size.height()}, {-size.width() / 2, distance},
                {distance, -distance - size.height() / 2}, {distance, distance - size.height() / 2},
                {-distance - size.width(), -distance - size.height() / 2}, {-distance - size.width(), distance - size.height() / 2},
            };
            for (const QPointF& offset : offsets) {
                const QRectF candidate(centres[i] + offset, size);
                if (!area.contains(candidate))
                    continue;
                const bool free = std::none_of(taken.begin(), taken.end(),
                                               [&](const QRectF& r) { return r.intersects(candidate); });
                if (free) {
                    out[i] = candidate;
                    taken.push_back(candidate);
                    break;
                }
            }
            if (!out[i].isEmpty())
                break;
        }
    }
    return out;
}

void NicholsChart::drawLegend(QPainter& p) const
{
    const QRectF r = plotRect();
    p.setPen(Qt::black);
    p.drawText(QPointF(r.right() + 12, r.top() + 14), tr("\u03c9 [rad/s]"));
    for (std::size_t i = 0; i < m_bounds.size(); ++i) {
        const QRectF box = legendRect(i);
        const QColor c = frequencyColour(i);
        p.setPen(QPen(c, 3));
        if (frequencyVisible(i))
            p.drawLine(QPointF(box.left(), box.center().y()), QPointF(box.left() + 18, box.center().y()));
        p.setPen(frequencyVisible(i) ? Qt::black : Qt::gray);
        QString label = localeNumber(m_bounds[i].omegaRadPerSec);
        if (m_bounds[i].combined.shape == BoundShape::Empty)
            label += QLatin1Char(' ') + tr("(none)");
        p.drawText(QPointF(box.left() + 24, box.bottom() - 3), label);
    }
}

void NicholsChart::mousePressEvent(QMouseEvent* event)
{
    for (std::size_t i = 0; i < m_bounds.size(); ++i)
        if (legendRect(i).contains(event->position())) {
            setFrequencyVisible(i, !frequencyVisible(i));
            return;
        }
    if (event->button() == Qt::LeftButton && plotRect().contains(event->position())) {
        m_dragging = true;
        m_lastChartPoint = QPointF(phaseAt(event->position().x()), gainAt(event->position().y()));
    }
}

void NicholsChart::mouseMoveEvent(QMouseEvent* event)
{
    if (!m_dragging)
        return;
    const QPointF now(phaseAt(event->position().x()), gainAt(event->position().y()));
    const QPointF delta = now - m_lastChartPoint;
    m_lastChartPoint = now;
    emit dragged(delta.y(), delta.x());
}

void NicholsChart::mouseReleaseEvent(QMouseEvent*)
{
    if (m_dragging) {
        m_dragging = false;
        emit dragFinished();
    }
}

double NicholsChart::nearestLoopFrequency(QPointF pixel) const
{
    double best = 0.0, bestDistance = std::numeric_limits<double>::infinity();
    for (const LoopPoint& l : m_loop) {
        const QPointF d = toPixel(wrapped(l.phaseDeg), l.gainDb) - pixel;
        const double distance = d.x() * d.x() + d.y() * d.y();
        if (distance < bestDistance) {
            bestDistance = distance;
            best = l.omegaRadPerSec;
        }
    }
    return best;
}

void NicholsChart::contextMenuEvent(QContextMenuEvent* event)
{
    const double omega = nearestLoopFrequency(event->pos());
    if (omega > 0.0)
        emit elementMenuRequested(event->globalPos(), omega);
}

void NicholsChart::wheelEvent(QWheelEvent* event)
{
    // zoom the gain axis about the mouse position
    const double at = gainAt(event->position().y());
    const double factor = event->angleDelta().y() > 0 ? 0.85 : 1.0 / 0.85;
    setGainRangeDb(at - (at - m_lowDb) * factor, at + (m_highDb - at) * factor);
}

} // namespace posicast::ui::qft
