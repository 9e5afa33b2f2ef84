#include "ui/plots/time_plot.hpp"

#include "ui/workbench/locale_number.hpp"
#include "ui/plots/plot_timeline.hpp"
#include "ui/plots/sample_history.hpp"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <optional>

namespace posicast::ui {

namespace {

// A 1-2-5 step that puts about `wanted` grid lines over `range`.
double niceStep(double range, int wanted)
{
    if (!(range > 0.0))
        return 1.0;
    const double raw = range / std::max(1, wanted);
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    const double fraction = raw / magnitude;
    const double nice = fraction < 1.5 ? 1.0 : fraction < 3.5 ? 2.0 : fraction < 7.5 ? 5.0 : 10.0;
    return nice * magnitude;
}

int decimalsFor(double step)
{
    return std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 6);
}

} // namespace

TimePlot::TimePlot(const SampleHistory* history, PlotTimeline* timeline, QWidget* parent)
    : QWidget(parent), m_history(history), m_timeline(timeline)
{
    setFocusPolicy(Qt::StrongFocus);   // the keyboard zooms and pans too
    setMouseTracking(true);            // the crosshair follows the mouse without a button held
    setAttribute(Qt::WA_OpaquePaintEvent);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    connect(m_timeline, &PlotTimeline::cursorChanged, this, qOverload<>(&QWidget::update));
    connect(m_timeline, &PlotTimeline::viewChanged, this, qOverload<>(&QWidget::update));
}

void TimePlot::setTitle(const QString& title)
{
    m_title = title;
    setAccessibleName(title);
    update();
}

void TimePlot::setSeries(std::vector<PlotSeries> series)
{
    m_series = std::move(series);
    m_columns.resize(m_series.size());
    update();
}

void TimePlot::setShading(std::uint32_t flag, const QColor& colour, const QString& name)
{
    m_shadeFlag = flag;
    m_shadeColour = colour;
    m_shadeName = name;
    update();
}

void TimePlot::drawShading(QPainter& painter, const QRect& area, std::uint64_t begin, std::uint64_t end)
{
    // One rectangle per run of consecutive flagged frames in view.
    const auto ticks = m_history->ticks();
    const auto flags = m_history->flags();
    const double xScale = area.width() / static_cast<double>(end - begin);
    auto xOf = [&](std::uint64_t t) { return area.left() + static_cast<double>(t - begin) * xScale; };
    std::optional<std::uint64_t> runStart;
    std::uint64_t previous = begin;
    for (std::size_t i = 0; i < ticks.size(); ++i) {
        const std::uint64_t t = ticks[i];
        if (t < begin || t >= end)
            continue;
        const bool on = (flags[i] & m_shadeFlag) != 0;
        if (on && !runStart)
            runStart = t;
        else if (!on && runStart) {
            painter.fillRect(QRectF(QPointF(xOf(*runStart), area.top()), QPointF(xOf(t), area.bottom())), m_shadeColour);
            runStart.reset();
        }
        previous = t;
    }
    if (runStart)
        painter.fillRect(QRectF(QPointF(xOf(*runStart), area.top()), QPointF(xOf(previous + 1), area.bottom())),
                         m_shadeColour);
}

void TimePlot::drawEvents(QPainter& painter, const QRect& area, std::uint64_t begin, std::uint64_t end)
{
    const double xScale = area.width() / static_cast<double>(end - begin);
    const QFontMetrics fm(font());
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, false);
    int labelRight = area.left() - 1;   // labels that would overlap the previous one go one line lower
    int line = 0;
    for (const PlotEvent& e : *m_events) {
        if (e.tick < begin || e.tick >= end)
            continue;
        const int x = static_cast<int>(std::round(area.left() + static_cast<double>(e.tick - begin) * xScale));
        painter.setPen(QPen(e.colour, 0, Qt::DashDotLine));
        painter.drawLine(x, area.top(), x, area.bottom());
        const int w = fm.horizontalAdvance(e.label) + 6;
        line = x + 2 <= labelRight ? (line + 1) % 3 : 0;
        QRect box(x + 2, area.top() + 2 + line * fm.height(), w, fm.height());
        if (box.right() > area.right())
            box.moveRight(x - 2);
        QColor bg = palette().color(QPalette::Base);
        bg.setAlpha(200);
        painter.fillRect(box, bg);
        painter.setPen(e.colour);
        painter.drawText(box, Qt::AlignCenter, e.label);
        labelRight = std::max(labelRight, box.right());
    }
    painter.restore();
}

void TimePlot::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    paintPlot(painter, rect());
}

QRect TimePlot::plotArea(const QRect& rect) const
{
    const QFontMetrics fm(font());
    const int left = fm.horizontalAdvance(QStringLiteral("-0.0000")) + 10;
    const int top = fm.height() + 6;       // the title and legend line
    const int bottom = fm.height() + 4;    // the time labels
    return rect.adjusted(left, top, -8, -bottom);
}

void TimePlot::paintPlot(QPainter& painter, const QRect& rect)
{
    const QPalette pal = palette();
    painter.fillRect(rect, pal.color(QPalette::Base));
    const QRect area = plotArea(rect);
    m_lastArea = area;
    m_pointsDrawn = 0;
    if (area.width() < 4 || area.height() < 4)
        return;

    const std::uint64_t begin = m_timeline->viewBegin();
    const std::uint64_t end = std::max(m_timeline->viewEnd(), begin + 2);
    m_lastBegin = begin;
    m_lastEnd = end;
    const TickWindow window{begin, end};

    // Decimate every visible series to the columns (device pixels, so HiDPI stays sharp).
    const auto width = static_cast<std::size_t>(std::max(1.0, std::round(area.width() * painter.device()->devicePixelRatioF())));
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    const bool haveData = m_history && !m_history->empty();
    for (std::size_t s = 0; s < m_series.size(); ++s) {
        const int ch = m_series[s].channel;
        std::vector<PixelColumn>& cols = m_columns[s];
        cols.assign(width, PixelColumn{});
        if (!haveData || ch < 0 || static_cast<std::size_t>(ch) >= m_history->channelCount())
            continue;
        const auto ticks = m_history->ticks();
        const auto values = m_history->channel(static_cast<std::size_t>(ch));
        accumulateMinMax(ticks.older, values.older, window, cols);
        accumulateMinMax(ticks.newer, values.newer, window, cols);
        for (const PixelColumn& c : cols)
            if (c.count > 0) {
                lo = std::min(lo, c.min);
                hi = std::max(hi, c.max);
            }
    }
    if (!(lo <= hi)) {
        lo = -1.0;
        hi = 1.0;
    }
    // A margin, so that a flat line (an estimate at rest) never hides under the frame.
    const double pad = hi - lo < 1e-9 * std::max(1.0, std::abs(hi)) ? std::max(1e-3, std::abs(hi) * 0.1)
                                                                     : 0.05 * (hi - lo);
    lo -= pad;
    hi += pad;
    // Snap the range to the grid step so it does not twitch on every refresh.
    const int wantedY = std::max(2, area.height() / 32);
    const double yStep = niceStep(hi - lo, wantedY);
    m_yMin = std::floor(lo / yStep) * yStep;
    m_yMax = std::ceil(hi / yStep) * yStep;
    if (m_yMax - m_yMin < yStep) m_yMax = m_yMin + yStep;
    const double yScale = area.height() / (m_yMax - m_yMin);
    auto yOf = [&](double v) { return area.bottom() + 1 - (v - m_yMin) * yScale; };

    if (m_shadeFlag != 0 && haveData)
        drawShading(painter, area, begin, end);

    // Grid and axes.
    const QColor gridColor = pal.color(QPalette::Mid);
    const QColor textColor = pal.color(QPalette::Text);
    const QFontMetrics fm(painter.font());
    painter.setRenderHint(QPainter::Antialiasing, false);
    painter.setPen(QPen(gridColor, 0, Qt::DotLine));
    painter.setFont(font());
    const int yDecimals = decimalsFor(yStep);
    m_readoutDecimals = yDecimals + 2;
    for (double v = m_yMin; v <= m_yMax + yStep * 0.5; v += yStep) {
        const int y = static_cast<int>(std::round(yOf(v)));
        painter.setPen(QPen(gridColor, 0, Qt::DotLine));
        painter.drawLine(area.left(), y, area.right(), y);
        painter.setPen(textColor);
        const QString label = localeNumber(std::abs(v) < yStep * 1e-6 ? 0.0 : v, 'f', yDecimals);
        painter.drawText(QRect(rect.left(), y - fm.height() / 2, area.left() - rect.left() - 4, fm.height()),
                         Qt::AlignRight | Qt::AlignVCenter, label);
    }
    const double rate = m_timeline->sampleRateHz();
    const double t0 = static_cast<double>(begin) / rate;
    const double t1 = static_cast<double>(end) / rate;
    const double xScale = area.width() / (t1 - t0);
    const double tStep = niceStep(t1 - t0, std::max(2, area.width() / 90));
    const int tDecimals = decimalsFor(tStep);
    // The time axis' unit at its right end, below the axis, clear of the value labels; a tick label that
    // would run into it is left out.
    const QString timeUnit = tr("t [s]");
    const QRect unitRect(area.right() - fm.horizontalAdvance(timeUnit), area.bottom() + 2,
                         fm.horizontalAdvance(timeUnit), fm.height());
    for (double t = std::ceil(t0 / tStep) * tStep; t <= t1; t += tStep) {
        const int x = static_cast<int>(std::round(area.left() + (t - t0) * xScale));
        painter.setPen(QPen(gridColor, 0, Qt::DotLine));
        painter.drawLine(x, area.top(), x, area.bottom());
        const QString label = localeNumber(t, 'f', tDecimals);
        const int half = fm.horizontalAdvance(label) / 2 + 3;
        const QRect labelRect(x - half, area.bottom() + 2, 2 * half, fm.height());
        if (labelRect.intersects(unitRect))
            continue;
        painter.setPen(textColor);
        painter.drawText(labelRect, Qt::AlignHCenter | Qt::AlignTop, label);
    }
    painter.setPen(QPen(pal.color(QPalette::Dark), 0));
    painter.drawRect(area.adjusted(0, 0, -1, -1));
    painter.setPen(textColor);
    painter.drawText(unitRect, Qt::AlignRight | Qt::AlignTop, timeUnit);

    // Title and legend on one line above the plot.
    QFont bold = font();
    bold.setBold(true);
    painter.setFont(bold);
    const QString title = m_unit.isEmpty() ? m_title : tr("%1 [%2]").arg(m_title, m_unit);
    int x = area.left();
    painter.drawText(QPoint(x, rect.top() + fm.ascent() + 2), title);
    x += QFontMetrics(bold).horizontalAdvance(title) + 16;
    painter.setFont(font());
    if (m_shadeFlag != 0) {
        painter.fillRect(QRect(x, rect.top() + 3, 22, fm.height() - 2), m_shadeColour.darker(110));
        painter.setPen(textColor);
        painter.drawText(QPoint(x + 26, rect.top() + fm.ascent() + 2), m_shadeName);
        x += 26 + fm.horizontalAdvance(m_shadeName) + 14;
    }
    for (const PlotSeries& s : m_series) {
        if (s.channel < 0)
            continue;
        const int y = rect.top() + fm.height() / 2 + 2;
        painter.setPen(QPen(s.color, 2, s.style));
        painter.drawLine(x, y, x + 22, y);
        painter.setPen(textColor);
        painter.drawText(QPoint(x + 26, rect.top() + fm.ascent() + 2), s.name);
        x += 26 + fm.horizontalAdvance(s.name) + 14;
    }

    // The curves, clipped to the plot area.
    painter.save();
    painter.setClipRect(area);
    for (std::size_t s = 0; s < m_series.size(); ++s) {
        const PlotSeries& series = m_series[s];
        if (series.channel < 0 || !haveData)
            continue;
        // One pixel wide (two on HiDPI): the raster engine draws antialiased hairlines on a fast path,
        // ten times faster than a 1.6 px pen (bench/ui/bench_plot_refresh).
        QPen pen(series.color, 1.0, series.style);
        pen.setCapStyle(Qt::FlatCap);
        painter.setPen(pen);
        if (!m_decimate) {
            drawAllSamples(painter, series.channel, area, begin, end);
            continue;
        }
        // Where the series fills most columns, a column is a vertical stroke a pixel wide: drawn aliased
        // (a fraction of the antialiased cost, bench/ui/bench_plot_refresh) it looks the same; sparse
        // series (zoomed in) keep antialiasing for their slopes.
        std::size_t filled = 0;
        for (const PixelColumn& c : m_columns[s])
            filled += c.count > 0 ? 1 : 0;
        painter.setRenderHint(QPainter::Antialiasing, filled * 2 < width);
        m_polyline.clear();
        const double columnWidth = static_cast<double>(area.width()) / static_cast<double>(width);
        const auto flush = [&] {   // a gap: what was gathered is drawn, the next point starts a new line
            if (m_polyline.size() > 1)
                painter.drawPolyline(m_polyline.data(), static_cast<int>(m_polyline.size()));
            m_pointsDrawn += m_polyline.size();
            m_polyline.clear();
        };
        for (std::size_t p = 0; p < width; ++p) {
            const PixelColumn& c = m_columns[s][p];
            if (c.count == 0) {
                if (c.skipped > 0 && !m_polyline.empty())
                    flush();
                continue;
            }
            const double px = area.left() + (static_cast<double>(p) + 0.5) * columnWidth;
            m_polyline.emplace_back(px, yOf(c.first));
            if (c.count > 1) {
                // Down to the minimum and up to the maximum in the order that makes the shortest path.
                const bool fallingFirst = c.first >= c.last;
                m_polyline.emplace_back(px, yOf(fallingFirst ? c.max : c.min));
                m_polyline.emplace_back(px, yOf(fallingFirst ? c.min : c.max));
                m_polyline.emplace_back(px, yOf(c.last));
            }
            if (c.skipped > 0)
                flush();
        }
        if (m_polyline.size() == 1)   // a lone sample between gaps: a dot
            m_polyline.push_back(m_polyline.back() + QPointF(0.5, 0.0));
        flush();
    }
    painter.restore();
    if (m_events && haveData)
        drawEvents(painter, area, begin, end);

    // Crosshair and its readout.
    const auto cursor = m_timeline->cursorTick();
    if (cursor && *cursor >= begin && *cursor < end) {
        const double cx = area.left() + (static_cast<double>(*cursor) / rate - t0) * xScale;
        painter.setRenderHint(QPainter::Antialiasing, false);
        painter.setPen(QPen(textColor, 0, Qt::DashLine));
        painter.drawLine(QPointF(cx, area.top()), QPointF(cx, area.bottom()));
        const QString text = readoutText();
        if (!text.isEmpty()) {
            const QStringList lines = text.split(QLatin1Char('\n'));
            int w = 0;
            for (const QString& l : lines)
                w = std::max(w, fm.horizontalAdvance(l));
            const int h = fm.height() * static_cast<int>(lines.size()) + 6;
            QRect box(static_cast<int>(cx) + 8, area.top() + 4, w + 10, h);
            if (box.right() > area.right())
                box.moveRight(static_cast<int>(cx) - 8);
            QColor bg = pal.color(QPalette::ToolTipBase);
            bg.setAlpha(230);
            painter.fillRect(box, bg);
            painter.setPen(pal.color(QPalette::ToolTipText));
            painter.drawRect(box.adjusted(0, 0, -1, -1));
            painter.drawText(box.adjusted(5, 3, -5, -3), Qt::AlignLeft | Qt::AlignTop, text);
        }
    }
    if (!haveData) {
        painter.setPen(pal.color(QPalette::PlaceholderText));
        painter.drawText(area, Qt::AlignCenter, tr("No data yet: connect a rig and start it."));
    }
}

void TimePlot::drawAllSamples(QPainter& painter, int channel, const QRect& area, std::uint64_t begin,
                              std::uint64_t end)
{
    const double rate = m_timeline->sampleRateHz();
    const double t0 = static_cast<double>(begin) / rate;
    const double xScale = area.width() / (static_cast<double>(end - begin) / rate);
    const double yScale = area.height() / (m_yMax - m_yMin);
    const auto ticks = m_history->ticks();
    const auto values = m_history->channel(static_cast<std::size_t>(channel));
    m_polyline.clear();
    for (std::size_t i = 0; i < ticks.size(); ++i) {
        const std::uint64_t t = ticks[i];
        if (t < begin || t >= end || !std::isfinite(values[i]))
            continue;
        m_polyline.emplace_back(area.left() + (static_cast<double>(t) / rate - t0) * xScale,
                                area.bottom() + 1 - (values[i] - m_yMin) * yScale);
    }
    painter.drawPolyline(m_polyline.data(), static_cast<int>(m_polyline.size()));
    m_pointsDrawn += m_polyline.size();
}

QString TimePlot::readoutText() const
{
    const auto cursor = m_timeline->cursorTick();
    if (!cursor || !m_history || m_history->empty())
        return {};
    const long i = m_history->nearestIndex(*cursor);
    const auto index = static_cast<std::size_t>(i);
    const std::uint64_t tick = m_history->ticks()[index];
    QStringList lines;
    lines << tr("t = %1 s").arg(localeNumber(static_cast<double>(tick) / m_timeline->sampleRateHz(), 'f', 3));
    for (const PlotSeries& s : m_series) {
        if (s.channel < 0 || static_cast<std::size_t>(s.channel) >= m_history->channelCount())
            continue;
        double v = m_history->channel(static_cast<std::size_t>(s.channel))[index];
        if (std::abs(v) < 0.5 * std::pow(10.0, -m_readoutDecimals))
            v = 0.0;   // no "-0.00"

        lines << tr("%1 = %2").arg(s.name, std::isfinite(v) ? localeNumber(v, 'f', m_readoutDecimals) : tr("n/a"));
    }
    return lines.join(QLatin1Char('\n'));
}

double TimePlot::tickAt(double x) const
{
    const double fraction = m_lastArea.width() > 0 ? (x - m_lastArea.left()) / m_lastArea.width() : 1.0;
    return static_cast<double>(m_lastBegin) + std::clamp(fraction, 0.0, 1.0) * static_cast<double>(m_lastEnd - m_lastBegin);
}

void TimePlot::mouseMoveEvent(QMouseEvent* event)
{
    const double x = event->position().x();
    if (m_dragging) {
        const double ticksPerPixel = static_cast<double>(m_lastEnd - m_lastBegin) / std::max(1, m_lastArea.width());
        m_timeline->pan(-(x - m_dragStartX) * ticksPerPixel);
        m_dragStartX = x;
    }
    if (m_lastArea.contains(event->position().toPoint()))
        m_timeline->setCursorTick(static_cast<std::uint64_t>(std::llround(tickAt(x))));
    else
        m_timeline->clearCursor();
}

void TimePlot::mousePressEvent(QMouseEvent* event)
{
    if (event->button() == Qt::LeftButton) {
        m_dragging = true;
        m_dragStartX = event->position().x();
        setCursor(Qt::ClosedHandCursor);
    }
}

void TimePlot::mouseReleaseEvent(QMouseEvent* event)
{
    if (event->button() == Qt::LeftButton) {
        m_dragging = false;
        unsetCursor();
    }
}

void TimePlot::mouseDoubleClickEvent(QMouseEvent*) { m_timeline->goLive(); }

void TimePlot::wheelEvent(QWheelEvent* event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0.0)
        return;
    m_timeline->zoom(std::pow(0.8, steps), static_cast<std::uint64_t>(std::llround(tickAt(event->position().x()))));
    event->accept();
}

void TimePlot::keyPressEvent(QKeyEvent* event)
{
    const double span = static_cast<double>(m_lastEnd - m_lastBegin);
    const auto centre = static_cast<std::uint64_t>((m_lastBegin + m_lastEnd) / 2);
    switch (event->key()) {
    case Qt::Key_Left: m_timeline->pan(-0.1 * span); break;
    case Qt::Key_Right: m_timeline->pan(0.1 * span); break;
    case Qt::Key_Plus:
    case Qt::Key_Equal: m_timeline->zoom(0.8, centre); break;
    case Qt::Key_Minus: m_timeline->zoom(1.25, centre); break;
    case Qt::Key_End: m_timeline->goLive(); break;
    default: QWidget::keyPressEvent(event); return;
    }
    event->accept();
}

void TimePlot::leaveEvent(QEvent*) { m_timeline->clearCursor(); }

} // namespace posicast::ui
