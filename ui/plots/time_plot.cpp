#include "ui/plots/time_plot.hpp"

#include "ui/plots/plot_timeline.hpp"
#include "ui/plots/sample_history.hpp"
#include "ui/workbench/locale_number.hpp"

#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QStaticText>
#include <QWheelEvent>

#include <algorithm>
#include <array>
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
    m_placeholder = tr("No data yet: connect a rig and start it.");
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

void TimePlot::setSeriesVisible(std::size_t index, bool visible)
{
    if (index < m_series.size() && m_series[index].visible != visible) {
        m_series[index].visible = visible;
        update();
    }
}

void TimePlot::setSeriesInScale(std::size_t index, bool inScale)
{
    if (index < m_series.size() && m_series[index].inScale != inScale) {
        m_series[index].inScale = inScale;
        update();
    }
}

void TimePlot::setMarkers(std::vector<PlotMarker> markers)
{
    m_markers = std::move(markers);
    update();
}

void TimePlot::setPlaceholderText(const QString& text)
{
    m_placeholder = text;
    update();
}

void TimePlot::fitToVisibleData()
{
    m_manualRange.reset();
    update();
}

void TimePlot::setValueRange(double lo, double hi)
{
    if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi))
        return;
    m_manualRange = std::make_pair(lo, hi);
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
    // From the first frame in view, not through the whole history.
    for (std::size_t i = m_history->firstIndexFrom(begin); i < ticks.size(); ++i) {
        const std::uint64_t t = ticks[i];
        if (t >= end)
            break;
        const bool on = (flags[i] & m_shadeFlag) != 0;
        if (on && !runStart)
            runStart = t;
        else if (!on && runStart) {
            painter.fillRect(QRectF(QPointF(xOf(*runStart), area.top()), QPointF(xOf(t), area.bottom())), m_shadeOpaque);
            runStart.reset();
        }
        previous = t;
    }
    if (runStart)
        painter.fillRect(QRectF(QPointF(xOf(*runStart), area.top()), QPointF(xOf(previous + 1), area.bottom())),
                         m_shadeOpaque);
}

void TimePlot::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    paintPlot(painter, rect());
}

QRect TimePlot::plotArea(const QRect& rect) const
{
    const QFontMetrics fm(font());
    const int left = textWidth(font(), QStringLiteral("-0.0000")) + 10;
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
    // The y range: of the visible series that count for the scale, else of every visible one.
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    double loAll = lo;
    double hiAll = hi;
    const bool haveData = m_history && !m_history->empty();
    for (std::size_t s = 0; s < m_series.size(); ++s) {
        const int ch = m_series[s].channel;
        std::vector<PixelColumn>& cols = m_columns[s];
        cols.assign(width, PixelColumn{});
        if (!haveData || !m_series[s].visible || ch < 0 || static_cast<std::size_t>(ch) >= m_history->channelCount())
            continue;
        const auto ticks = m_history->ticks();
        const auto values = m_history->channel(static_cast<std::size_t>(ch));
        accumulateMinMax(ticks.older, values.older, window, cols);
        accumulateMinMax(ticks.newer, values.newer, window, cols);
        for (const PixelColumn& c : cols)
            if (c.count > 0) {
                loAll = std::min(loAll, c.min);
                hiAll = std::max(hiAll, c.max);
                if (m_series[s].inScale) {
                    lo = std::min(lo, c.min);
                    hi = std::max(hi, c.max);
                }
            }
    }
    if (!(lo <= hi)) {
        lo = loAll;
        hi = hiAll;
    }
    if (!(lo <= hi)) {
        lo = -1.0;
        hi = 1.0;
    }
    const int wantedY = std::max(2, area.height() / 32);
    double yStep = 1.0;
    if (m_manualRange) {
        m_yMin = m_manualRange->first;
        m_yMax = m_manualRange->second;
        yStep = niceStep(m_yMax - m_yMin, wantedY);
    } else {
        // A margin, so that a flat line (an estimate at rest) never hides under the frame.
        const double pad = hi - lo < 1e-9 * std::max(1.0, std::abs(hi)) ? std::max(1e-3, std::abs(hi) * 0.1)
                                                                         : 0.05 * (hi - lo);
        lo -= pad;
        hi += pad;
        // Snap the range to the grid step so it does not twitch on every refresh.
        yStep = niceStep(hi - lo, wantedY);
        m_yMin = std::floor(lo / yStep) * yStep;
        m_yMax = std::ceil(hi / yStep) * yStep;
        if (m_yMax - m_yMin < yStep) m_yMax = m_yMin + yStep;
    }
    const double yScale = area.height() / (m_yMax - m_yMin);
    auto yOf = [&](double v) { return area.bottom() + 1 - (v - m_yMin) * yScale; };

    if (m_shadeFlag != 0 && haveData) {
        // The translucent colour blended onto the base once, so the fill is an opaque one (cheaper).
        const QColor base = pal.color(QPalette::Base);
        const float a = m_shadeColour.alphaF();
        m_shadeOpaque = QColor::fromRgbF(a * m_shadeColour.redF() + (1.0f - a) * base.redF(),
                                         a * m_shadeColour.greenF() + (1.0f - a) * base.greenF(),
                                         a * m_shadeColour.blueF() + (1.0f - a) * base.blueF());
        drawShading(painter, area, begin, end);
    }

    // Grid and axes.
    // Solid grid lines, light: a dotted pen goes through the dasher on every refresh.
    QColor gridColor = pal.color(QPalette::Mid);
    gridColor = QColor((gridColor.red() + 2 * pal.color(QPalette::Base).red()) / 3,
                       (gridColor.green() + 2 * pal.color(QPalette::Base).green()) / 3,
                       (gridColor.blue() + 2 * pal.color(QPalette::Base).blue()) / 3);
    const QColor textColor = pal.color(QPalette::Text);
    const QFontMetrics fm(painter.font());
    painter.setRenderHint(QPainter::Antialiasing, false);
    painter.setPen(QPen(gridColor, 0));
    painter.setFont(font());
    const int yDecimals = decimalsFor(yStep);
    m_readoutDecimals = yDecimals + 2;
    for (double v = std::ceil(m_yMin / yStep - 1e-9) * yStep; v <= m_yMax + yStep * 1e-6; v += yStep) {
        const int y = static_cast<int>(std::round(yOf(v)));
        painter.setPen(QPen(gridColor, 0));
        painter.drawLine(area.left(), y, area.right(), y);
        painter.setPen(textColor);
        const QString label = localeNumber(std::abs(v) < yStep * 1e-6 ? 0.0 : v, 'f', yDecimals);
        // Labels at the frame's edges sit inside it, clear of the title and of the time axis' unit.
        const int labelTop = std::clamp(y - fm.height() / 2, area.top(), area.bottom() + 1 - fm.height());
        drawText(painter, QRect(rect.left(), labelTop, area.left() - rect.left() - 4, fm.height()),
                 Qt::AlignRight | Qt::AlignVCenter, label);
    }
    const double t0 = m_timeline->secondsAt(static_cast<double>(begin));
    const double t1 = m_timeline->secondsAt(static_cast<double>(end));
    const double xScale = area.width() / (t1 - t0);
    const double tStep = niceStep(t1 - t0, std::max(2, area.width() / 90));
    const int tDecimals = decimalsFor(tStep);
    const int clear = textWidth(font(), QStringLiteral("000"));   // room for a tick label centred on the edge
    const int unitRight = area.left() - clear;                       // where "t [s]" ends
    for (double t = std::ceil(t0 / tStep) * tStep; t <= t1; t += tStep) {
        const int x = static_cast<int>(std::round(area.left() + (t - t0) * xScale));
        painter.setPen(QPen(gridColor, 0));
        painter.drawLine(x, area.top(), x, area.bottom());
        painter.setPen(textColor);
        const QString label = localeNumber(std::abs(t) < tStep * 1e-6 ? 0.0 : t, 'f', tDecimals);
        if (x - textWidth(font(), label) / 2 < unitRight + 4)
            continue;   // would run into "t [s]"
        drawText(painter, QRect(x - 40, area.bottom() + 2, 80, fm.height()), Qt::AlignHCenter | Qt::AlignTop, label);
    }
    painter.setPen(QPen(pal.color(QPalette::Dark), 0));
    painter.drawRect(area.adjusted(0, 0, -1, -1));
    painter.setPen(textColor);
    // The time axis' unit in the corner under the value labels, clear of the tick labels.
    drawText(painter, QRect(rect.left(), area.bottom() + 2, unitRight - rect.left(), fm.height()),
                     Qt::AlignRight | Qt::AlignTop, tr("t [s]"));

    // Title and legend on one line above the plot.
    QFont bold = font();
    bold.setBold(true);
    painter.setFont(bold);
    const QString title = m_unit.isEmpty() ? m_title : tr("%1 [%2]").arg(m_title, m_unit);
    int x = area.left();
    drawText(painter, QRect(x, rect.top() + 2, 10000, fm.height()), Qt::AlignLeft | Qt::AlignTop, title);
    x += textWidth(bold, title) + 16;
    painter.setFont(font());
    if (m_shadeFlag != 0) {
        painter.fillRect(QRect(x, rect.top() + 3, 22, fm.height() - 2), m_shadeColour.darker(110));
        painter.setPen(textColor);
        drawText(painter, QRect(x + 26, rect.top() + 2, 10000, fm.height()), Qt::AlignLeft | Qt::AlignTop, m_shadeName);
        x += 26 + textWidth(font(), m_shadeName) + 14;
    }
    // Hidden series are greyed (a click shows them again); those outside the scale are in italics.
    m_legendRects.assign(m_series.size(), QRect());
    for (std::size_t i = 0; i < m_series.size(); ++i) {
        const PlotSeries& s = m_series[i];
        if (s.channel < 0)
            continue;
        const int y = rect.top() + fm.height() / 2 + 2;
        const QColor lineColour = s.visible ? s.color : pal.color(QPalette::Mid);
        painter.setPen(QPen(lineColour, 2, s.style));
        painter.drawLine(x, y, x + 22, y);
        QFont entryFont = font();
        entryFont.setItalic(!s.inScale);
        entryFont.setStrikeOut(!s.visible);
        painter.setFont(entryFont);
        painter.setPen(s.visible ? textColor : pal.color(QPalette::PlaceholderText));
        drawText(painter, QRect(x + 26, rect.top() + 2, 10000, fm.height()), Qt::AlignLeft | Qt::AlignTop, s.name);
        const int entryWidth = 26 + textWidth(entryFont, s.name);
        m_legendRects[i] = QRect(x, rect.top(), entryWidth, fm.height() + 4);
        x += entryWidth + 14;
    }
    painter.setFont(font());

    // The curves, clipped to the plot area.
    painter.save();
    painter.setClipRect(area);
    painter.setRenderHint(QPainter::Antialiasing, true);
    for (std::size_t s = 0; s < m_series.size(); ++s) {
        const PlotSeries& series = m_series[s];
        if (series.channel < 0 || !series.visible || !haveData)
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
        m_polyline.clear();
        const double columnWidth = static_cast<double>(area.width()) / static_cast<double>(width);
        // The fewer points the rasteriser gets, the cheaper the refresh: a column whose samples span less
        // than half a pixel is one point, and a flat run (a held reference, an estimate at rest) is one
        // segment, whatever its length (bench/ui/bench_plot_refresh).
        const double flatPx = 0.25;
        const auto push = [this, flatPx](double px, double y) {
            const std::size_t n = m_polyline.size();
            if (n >= 2 && std::abs(m_polyline[n - 1].y() - y) < flatPx && std::abs(m_polyline[n - 2].y() - y) < flatPx)
                m_polyline[n - 1].setX(px);
            else
                m_polyline.emplace_back(px, y);
        };
        const auto flush = [&] {   // a gap (no measurement): what was gathered is drawn, a new line starts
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
            if (c.count == 1 || (c.max - c.min) * yScale < 0.5) {
                push(px, yOf(c.last));
                if (c.skipped > 0)
                    flush();
                continue;
            }
            // Down to the minimum and up to the maximum in the order that makes the shortest path.
            const bool fallingFirst = c.first >= c.last;
            push(px, yOf(c.first));
            push(px, yOf(fallingFirst ? c.max : c.min));
            push(px, yOf(fallingFirst ? c.min : c.max));
            push(px, yOf(c.last));
            if (c.skipped > 0)
                flush();
        }
        flush();
    }

    // Event markers: a dotted line each, in the event's colour, its label beside it at the top; labels that
    // would overlap go one row down (up to kMarkerRows, then the line alone).
    constexpr int kMarkerRows = 3;
    std::array<double, kMarkerRows> rowEnd;
    rowEnd.fill(-1e9);
    painter.setRenderHint(QPainter::Antialiasing, false);
    for (const PlotMarker& m : m_markers) {
        if (m.tick < begin || m.tick >= end)
            continue;
        const double mx = area.left() + (m_timeline->secondsAt(static_cast<double>(m.tick)) - t0) * xScale;
        painter.setPen(QPen(m.colour, 1.5, Qt::DotLine));
        painter.drawLine(QPointF(mx, area.top()), QPointF(mx, area.bottom()));
        if (m.label.isEmpty())
            continue;
        const int labelWidth = textWidth(font(), m.label);
        for (int row = 0; row < kMarkerRows; ++row) {
            if (rowEnd[static_cast<std::size_t>(row)] > mx)
                continue;
            painter.setPen(m.colour.darker(120));
            drawText(painter, QRect(static_cast<int>(mx) + 3, area.top() + 1 + row * fm.height(), labelWidth + 2, fm.height()),
                     Qt::AlignLeft | Qt::AlignTop, m.label);
            rowEnd[static_cast<std::size_t>(row)] = mx + labelWidth + 8;
            break;
        }
    }
    painter.restore();

    // Crosshair and its readout.
    const auto cursor = m_timeline->cursorTick();
    if (cursor && *cursor >= begin && *cursor < end) {
        const double cx = area.left() + (m_timeline->secondsAt(static_cast<double>(*cursor)) - t0) * xScale;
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
        painter.drawText(area, Qt::AlignCenter, m_placeholder);
    }
}

const QString& TimePlot::fontKey(const QFont& font) const
{
    // QFont::key() writes the whole description out each time; a plot uses a handful of fonts.
    for (const auto& [known, key] : m_fontKeys)
        if (known == font)
            return key;
    if (m_fontKeys.size() >= 8)
        m_fontKeys.clear();
    m_fontKeys.emplace_back(font, font.key());
    return m_fontKeys.back().second;
}

int TimePlot::textWidth(const QFont& font, const QString& text) const
{
    // Measuring shapes the text (HarfBuzz) each time: the widths, like the laid-out labels, are kept.
    const QString key = fontKey(font) + QLatin1Char('\n') + text;
    auto it = m_widthCache.constFind(key);
    if (it != m_widthCache.constEnd())
        return *it;
    if (m_widthCache.size() > 512)
        m_widthCache.clear();
    const int width = QFontMetrics(font).horizontalAdvance(text);
    m_widthCache.insert(key, width);
    return width;
}

void TimePlot::drawText(QPainter& painter, const QRect& box, int alignment, const QString& text)
{
    // Laid out once and kept (tick labels repeat as the view scrolls), keyed by font and text.
    const QString key = fontKey(painter.font()) + QLatin1Char('\n') + text;
    auto it = m_textCache.find(key);
    if (it == m_textCache.end()) {
        if (m_textCache.size() > 512)
            m_textCache.clear();
        QStaticText laidOut(text);
        laidOut.setTextFormat(Qt::PlainText);
        laidOut.setPerformanceHint(QStaticText::AggressiveCaching);
        laidOut.prepare(QTransform(), painter.font());
        it = m_textCache.insert(key, laidOut);
    }
    const QSizeF size = it->size();
    double x = box.left();
    if (alignment & Qt::AlignRight)
        x = box.right() + 1 - size.width();
    else if (alignment & Qt::AlignHCenter)
        x = box.left() + (box.width() - size.width()) / 2.0;
    double y = box.top();
    if (alignment & Qt::AlignVCenter)
        y = box.top() + (box.height() - size.height()) / 2.0;
    painter.drawStaticText(QPointF(std::round(x), std::round(y)), *it);
}

void TimePlot::drawAllSamples(QPainter& painter, int channel, const QRect& area, std::uint64_t begin,
                              std::uint64_t end)
{
    const double xScale = area.width() / static_cast<double>(end - begin);
    const double yScale = area.height() / (m_yMax - m_yMin);
    const auto ticks = m_history->ticks();
    const auto values = m_history->channel(static_cast<std::size_t>(channel));
    m_polyline.clear();
    for (std::size_t i = 0; i < ticks.size(); ++i) {
        const std::uint64_t t = ticks[i];
        if (t < begin || t >= end || !std::isfinite(values[i]))
            continue;
        m_polyline.emplace_back(area.left() + static_cast<double>(t - begin) * xScale,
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
    lines << tr("t = %1 s").arg(m_timeline->secondsAt(static_cast<double>(tick)), 0, 'f', 3);
    for (const PlotSeries& s : m_series) {
        if (s.channel < 0 || !s.visible || static_cast<std::size_t>(s.channel) >= m_history->channelCount())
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
        for (std::size_t i = 0; i < m_legendRects.size(); ++i)
            if (m_legendRects[i].contains(event->position().toPoint())) {
                setSeriesVisible(i, !m_series[i].visible);
                return;
            }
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

void TimePlot::mouseDoubleClickEvent(QMouseEvent*)
{
    m_timeline->goLive();
    fitToVisibleData();
}

void TimePlot::wheelEvent(QWheelEvent* event)
{
    // Some platforms turn a Shift+wheel into a horizontal one.
    const QPoint delta = event->angleDelta();
    const double steps = (delta.y() != 0 ? delta.y() : delta.x()) / 120.0;
    if (steps == 0.0)
        return;
    if (event->modifiers() & Qt::ShiftModifier) {
        // The y axis about the value under the mouse.
        const double factor = std::pow(0.8, steps);
        const double fraction = m_lastArea.height() > 0
                                    ? std::clamp((m_lastArea.bottom() + 1 - event->position().y()) / m_lastArea.height(), 0.0, 1.0)
                                    : 0.5;
        const double anchor = m_yMin + fraction * (m_yMax - m_yMin);
        setValueRange(anchor - (anchor - m_yMin) * factor, anchor + (m_yMax - anchor) * factor);
        event->accept();
        return;
    }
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
    case Qt::Key_Home: fitToVisibleData(); break;
    default: QWidget::keyPressEvent(event); return;
    }
    event->accept();
}

void TimePlot::leaveEvent(QEvent*) { m_timeline->clearCursor(); }

void TimePlot::contextMenuEvent(QContextMenuEvent* event)
{
    QMenu menu(this);
    QAction* fit = menu.addAction(tr("&Fit to visible data"), this, &TimePlot::fitToVisibleData);
    fit->setShortcut(Qt::Key_Home);
    fit->setEnabled(!isFittedToData());
    // A section of one check box per series this rig has: a flag of the series and the setter that changes it.
    const auto addSeriesChecks = [&](const QString& title, bool PlotSeries::*flag, void (TimePlot::*set)(std::size_t, bool)) {
        menu.addSection(title);
        for (std::size_t i = 0; i < m_series.size(); ++i) {
            if (m_series[i].channel < 0)
                continue;
            QAction* check = menu.addAction(m_series[i].name, this, [this, i, set](bool on) { (this->*set)(i, on); });
            check->setCheckable(true);
            check->setChecked(m_series[i].*flag);
        }
    };
    addSeriesChecks(tr("Shown"), &PlotSeries::visible, &TimePlot::setSeriesVisible);
    addSeriesChecks(tr("Fitted to the scale"), &PlotSeries::inScale, &TimePlot::setSeriesInScale);
    menu.exec(event->globalPos());
}

} // namespace posicast::ui
