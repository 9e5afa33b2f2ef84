#include "ui/calibrate/frf_plot.hpp"

#include "ui/workbench/locale_number.hpp"

#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <QPixmap>
#include <QSvgGenerator>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace posicast::ui {

namespace {

const QColor kMeasured(31, 119, 180);
const QColor kFitted(214, 39, 40);
const QColor kMode(120, 120, 120);
const QColor kCoherence(148, 103, 189);

double decibel(double magnitude) { return 20.0 * std::log10(std::max(magnitude, 1e-300)); }
double powerDecibel(double power) { return 10.0 * std::log10(std::max(power, 1e-300)); }
double degrees(std::complex<double> h) { return std::arg(h) * 180.0 / std::numbers::pi; }

// One panel: a rectangle with a log-frequency x and a linear y.
struct Panel {
    QRectF area;
    double logLow, logHigh; // log10 f [Hz]
    double yLow, yHigh;

    double x(double hz) const { return area.left() + (std::log10(hz) - logLow) / (logHigh - logLow) * area.width(); }
    double y(double v) const { return area.bottom() - (v - yLow) / (yHigh - yLow) * area.height(); }
};

// 1, 2 and 5 times the powers of ten in [low, high] [Hz].
std::vector<double> frequencyTicks(double low, double high)
{
    std::vector<double> ticks;
    for (int d = int(std::floor(std::log10(low))); d <= int(std::ceil(std::log10(high))); ++d)
        for (double m : {1.0, 2.0, 5.0}) {
            const double f = m * std::pow(10.0, d);
            if (f >= low * 0.999 && f <= high * 1.001)
                ticks.push_back(f);
        }
    return ticks;
}

// About five round steps over [low, high].
double niceStep(double span)
{
    const double raw = span / 5.0;
    const double base = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * base >= raw)
            return m * base;
    return 10.0 * base;
}

void drawFrame(QPainter& p, const Panel& panel, const QString& yTitle, double yStep, bool frequencyLabels)
{
    const QFontMetricsF fm(p.font());
    p.setPen(QPen(QColor(225, 225, 225), 1));
    for (double f : frequencyTicks(std::pow(10.0, panel.logLow), std::pow(10.0, panel.logHigh)))
        p.drawLine(QPointF(panel.x(f), panel.area.top()), QPointF(panel.x(f), panel.area.bottom()));
    const double first = std::ceil(panel.yLow / yStep) * yStep;
    for (double v = first; v <= panel.yHigh + 1e-9 * yStep; v += yStep)
        p.drawLine(QPointF(panel.area.left(), panel.y(v)), QPointF(panel.area.right(), panel.y(v)));
    p.setPen(QPen(Qt::black, 1));
    p.drawRect(panel.area);
    for (double v = first; v <= panel.yHigh + 1e-9 * yStep; v += yStep) {
        const QString text = localeNumber(std::abs(v) < 1e-9 * yStep ? 0.0 : v, 'g', 4);
        p.drawText(QRectF(panel.area.left() - 60, panel.y(v) - fm.height() / 2, 55, fm.height()),
                   Qt::AlignRight | Qt::AlignVCenter, text);
    }
    if (frequencyLabels)
        for (double f : frequencyTicks(std::pow(10.0, panel.logLow), std::pow(10.0, panel.logHigh)))
            p.drawText(QRectF(panel.x(f) - 30, panel.area.bottom() + 3, 60, fm.height()), Qt::AlignHCenter | Qt::AlignTop,
                       localeNumber(f, 'g', 3));
    p.save();
    p.translate(panel.area.left() - 62 - fm.height() / 2, panel.area.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-panel.area.height() / 2 - 40, -fm.height() / 2, panel.area.height() + 80, fm.height()),
               Qt::AlignCenter, yTitle);
    p.restore();
}

// wrapJump: a step larger than this between neighbours is a wrap (phase), not drawn as a line.
void drawCurve(QPainter& p, const Panel& panel, const std::vector<double>& hz, const std::function<double(std::size_t)>& value,
               const QPen& pen, double wrapJump = 1e300)
{
    QPainterPath path;
    bool started = false;
    double previous = 0.0;
    for (std::size_t i = 0; i < hz.size(); ++i) {
        const double v = value(i);
        if (!std::isfinite(v) || hz[i] <= 0.0) {
            started = false;
            continue;
        }
        if (started && std::abs(v - previous) > wrapJump)
            started = false;
        previous = v;
        const QPointF point(panel.x(hz[i]), panel.y(std::clamp(v, panel.yLow, panel.yHigh)));
        if (started)
            path.lineTo(point);
        else
            path.moveTo(point);
        started = true;
    }
    p.setPen(pen);
    p.setBrush(Qt::NoBrush);
    p.drawPath(path);
}

} // namespace

FrfPlot::FrfPlot(QWidget* parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("frfPlot"));
    setBackgroundRole(QPalette::Base);
    setAutoFillBackground(true);
}

void FrfPlot::setCurves(FrfCurves curves)
{
    m_curves = std::move(curves);
    m_selected = m_curves.shapers.empty() ? -1 : 0;
    update();
}

void FrfPlot::clear()
{
    m_curves = {};
    m_selected = -1;
    update();
}

void FrfPlot::setMagnitude(Magnitude magnitude)
{
    m_magnitude = magnitude;
    update();
}

void FrfPlot::setSelectedShaper(int index)
{
    m_selected = index >= 0 && std::size_t(index) < m_curves.shapers.size() ? index : -1;
    update();
}

void FrfPlot::setShowAllShapers(bool all)
{
    m_showAll = all;
    update();
}

std::vector<std::size_t> FrfPlot::shownShapers() const
{
    std::vector<std::size_t> shown;
    for (std::size_t i = 0; i < m_curves.shapers.size(); ++i)
        if (m_showAll || int(i) == m_selected)
            shown.push_back(i);
    return shown;
}

std::vector<double> FrfPlot::shaperCurve(std::size_t i) const
{
    const FrfCurves& c = m_curves;
    const std::vector<double>& v = c.shapers.at(i).vibration;
    std::vector<double> curve(c.frequencyHz.size());
    for (std::size_t k = 0; k < curve.size(); ++k)
        curve[k] = m_magnitude == Magnitude::Response ? std::abs(c.measured[k]) * v[k] : c.outputPsd[k] * v[k] * v[k];
    return curve;
}

QColor FrfPlot::shaperColour(control::ShaperMethod method)
{
    // Apart from the measured (blue), the model (red) and the modes (grey), and from each other.
    switch (method) {
    case control::ShaperMethod::Zv: return {255, 127, 14};      // orange
    case control::ShaperMethod::Zvd: return {44, 160, 44};      // green
    case control::ShaperMethod::Zvdd: return {140, 86, 75};     // brown
    case control::ShaperMethod::Ei: return {227, 119, 194};     // pink
    case control::ShaperMethod::Mzv: return {23, 190, 207};     // cyan
    case control::ShaperMethod::TwoHumpEi: return {188, 189, 34};   // olive
    case control::ShaperMethod::ThreeHumpEi: return {106, 61, 154}; // violet
    case control::ShaperMethod::Si: return {0, 0, 0};           // black
    default: break;
    }
    return {90, 90, 90};
}

QPen FrfPlot::shaperPen(std::size_t i) const
{
    const ShaperCurve& shaper = m_curves.shapers.at(i);
    const bool selected = int(i) == m_selected;
    QPen pen(shaper.colour, selected ? 2.8 : 1.2, shaper.allModes ? Qt::DashLine : Qt::SolidLine);
    if (shaper.allModes)
        pen.setDashPattern({5.0, 2.5});
    return pen;
}

QIcon FrfPlot::shaperIcon(std::size_t i) const
{
    QPixmap swatch(28, 12);
    swatch.fill(Qt::transparent);
    QPainter p(&swatch);
    p.setRenderHint(QPainter::Antialiasing);
    QPen pen = shaperPen(i);
    pen.setWidthF(2.4);
    p.setPen(pen);
    p.drawLine(QPointF(1, 6), QPointF(27, 6));
    return QIcon(swatch);
}

void FrfPlot::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    draw(p, rect());
}

void FrfPlot::draw(QPainter& p, const QRectF& rect) const
{
    p.fillRect(rect, Qt::white);
    p.setFont(font());
    const QFontMetricsF fm(p.font());
    const FrfCurves& c = m_curves;
    if (c.frequencyHz.size() < 2) {
        p.setPen(Qt::darkGray);
        p.drawText(rect, Qt::AlignCenter | Qt::TextWordWrap,
                   tr("Run a calibration: the measured frequency response, the fitted model, what each shaper leaves "
                      "of it and the coherence appear here."));
        return;
    }
    const bool response = m_magnitude == Magnitude::Response;
    const std::vector<std::size_t> shown = shownShapers();

    // The legend's entries: the measured curves, then the shapers in the ranking's order.
    struct Entry {
        QPen pen;
        QString text;
        bool bold = false;
    };
    std::vector<Entry> entries{{QPen(kMeasured, 1.4), response ? tr("measured H1") : tr("measured PSD")}};
    if (response)
        entries.push_back({QPen(kFitted, 1.6, Qt::DashLine), tr("fitted model")});
    entries.push_back({QPen(kMode, 1, Qt::DashLine), tr("identified mode")});
    const std::size_t firstShaperEntry = entries.size() + 1;   // after the heading
    if (!shown.empty()) {
        entries.push_back({QPen(Qt::NoPen), tr("left by each shaper (vibration, duration):"), false});
        for (std::size_t i : shown)
            entries.push_back({shaperPen(i), c.shapers[i].label, int(i) == m_selected});
    }
    QFont bold = p.font();
    bold.setBold(true);
    const QFontMetricsF boldMetrics(bold);
    double textWidth = 0;
    for (const Entry& e : entries)
        textWidth = std::max(textWidth, (e.bold ? boldMetrics : fm).horizontalAdvance(e.text));
    const double legendWidth = std::min(textWidth + 44.0, 0.4 * rect.width());

    const double left = rect.left() + 80 + fm.height(), right = rect.right() - legendWidth - 20;
    const double top = rect.top() + 8, bottom = rect.bottom() - 2 * fm.height() - 10;
    const double gap = fm.height() + 8;
    const double usable = bottom - top - 2 * gap;
    const double magnitudeHeight = 0.5 * usable, phaseHeight = 0.25 * usable, coherenceHeight = 0.25 * usable;
    const double logLow = std::log10(c.frequencyHz.front()), logHigh = std::log10(c.frequencyHz.back());

    // The first panel's measured curve [dB]: 20 log10 |H|, or 10 log10 S_yy.
    const auto measuredDb = [&](std::size_t k) { return response ? decibel(std::abs(c.measured[k])) : powerDecibel(c.outputPsd[k]); };
    // Its range: the measured one, at most 60 dB below its peak, padded (a shaper's notches go to -inf dB).
    double high = -1e300, low = 1e300;
    for (std::size_t k = 0; k < c.frequencyHz.size(); ++k) {
        high = std::max(high, measuredDb(k));
        low = std::min(low, measuredDb(k));
    }
    if (response)
        for (const auto& h : c.fitted)
            high = std::max(high, decibel(std::abs(h)));
    std::vector<std::vector<double>> shaperDb;
    for (std::size_t i : shown) {
        std::vector<double> curve = shaperCurve(i);
        for (double& v : curve) {
            v = response ? decibel(v) : powerDecibel(v);
            low = std::min(low, v);
        }
        shaperDb.push_back(std::move(curve));
    }
    low = std::max(low, high - 60.0);
    const double magnitudeStep = niceStep(high - low + 10.0);
    const Panel magnitude{QRectF(left, top, right - left, magnitudeHeight), logLow, logHigh,
                          std::floor((low - 5.0) / magnitudeStep) * magnitudeStep,
                          std::ceil((high + 5.0) / magnitudeStep) * magnitudeStep};
    const Panel phase{QRectF(left, top + magnitudeHeight + gap, right - left, phaseHeight), logLow, logHigh, -180.0, 180.0};
    const Panel coherence{QRectF(left, phase.area.bottom() + gap, right - left, coherenceHeight), logLow, logHigh, 0.0, 1.0};

    drawFrame(p, magnitude,
              response ? tr("|H| [dB re 1 %1]").arg(c.responseUnit) : tr("PSD [dB re 1 %1²/Hz]").arg(c.outputUnit),
              magnitudeStep, false);
    drawFrame(p, phase, tr("phase [°]"), 90.0, false);
    drawFrame(p, coherence, tr("coherence γ² [-]"), 0.25, true);
    p.drawText(QRectF(left, coherence.area.bottom() + fm.height() + 4, right - left, fm.height()), Qt::AlignHCenter,
               tr("frequency f [Hz]"));

    // Identified modes: dashed lines through all three panels, labelled in the gaps between the panels (clear
    // of the curves), the second gap when the first has no room left.
    double labelEnd[2] = {-1e300, -1e300};
    for (std::size_t i = 0; i < c.modeHz.size(); ++i) {
        const double f = c.modeHz[i];
        if (f <= 0.0 || std::log10(f) < logLow || std::log10(f) > logHigh)
            continue;
        const double x = magnitude.x(f);
        p.setPen(QPen(kMode, 1, Qt::DashLine));
        for (const Panel* panel : {&magnitude, &phase, &coherence})
            p.drawLine(QPointF(x, panel->area.top()), QPointF(x, panel->area.bottom()));
        const QString label = tr("mode %1: %2 Hz").arg(i + 1).arg(localeNumber(f, 'f', 3));
        const double w = fm.horizontalAdvance(label);
        const double start = std::min(x + 3, right - w);
        const int row = start > labelEnd[0] + 6 ? 0 : 1;
        labelEnd[row] = start + w;
        const double baseline = (row == 0 ? magnitude.area.bottom() : phase.area.bottom()) + fm.ascent() + 3;
        p.setPen(kMode.darker(150));
        p.drawText(QPointF(start, baseline), label);
    }
    p.save();
    p.setClipRect(magnitude.area);
    // The other shapers under the measured curve, the selected one over everything.
    std::size_t selectedAt = shown.size();
    for (std::size_t j = 0; j < shown.size(); ++j) {
        if (int(shown[j]) == m_selected) {
            selectedAt = j;
            continue;
        }
        drawCurve(p, magnitude, c.frequencyHz, [&](std::size_t k) { return shaperDb[j][k]; }, shaperPen(shown[j]));
    }
    drawCurve(p, magnitude, c.frequencyHz, measuredDb, QPen(kMeasured, 1.4));
    if (response)
        drawCurve(p, magnitude, c.fittedHz, [&](std::size_t i) { return decibel(std::abs(c.fitted[i])); },
                  QPen(kFitted, 1.6, Qt::DashLine));
    if (selectedAt < shown.size())
        drawCurve(p, magnitude, c.frequencyHz, [&](std::size_t k) { return shaperDb[selectedAt][k]; }, shaperPen(shown[selectedAt]));
    p.setClipRect(phase.area);
    drawCurve(p, phase, c.frequencyHz, [&](std::size_t i) { return degrees(c.measured[i]); }, QPen(kMeasured, 1.2), 180.0);
    drawCurve(p, phase, c.fittedHz, [&](std::size_t i) { return degrees(c.fitted[i]); }, QPen(kFitted, 1.4, Qt::DashLine),
              180.0);
    p.setClipRect(coherence.area);
    drawCurve(p, coherence, c.frequencyHz, [&](std::size_t i) { return c.coherence[i]; }, QPen(kCoherence, 1.4));
    p.restore();

    // The legend: beside the panels, from the top of the first.
    const double lineHeight = fm.height() + 2;
    const QRectF box(right + 12, magnitude.area.top(), legendWidth, double(entries.size()) * lineHeight + 8);
    p.setPen(QPen(QColor(190, 190, 190)));
    p.setBrush(Qt::white);
    p.drawRect(box);
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const Entry& e = entries[i];
        const double y = box.top() + 4 + (double(i) + 0.5) * lineHeight;
        const bool heading = i + 1 == firstShaperEntry;
        if (!heading) {
            p.setPen(e.pen);
            p.drawLine(QPointF(box.left() + 6, y), QPointF(box.left() + 30, y));
        }
        p.setFont(e.bold ? bold : font());
        p.setPen(Qt::black);
        const double textLeft = heading ? box.left() + 6 : box.left() + 36;
        const double room = box.right() - textLeft - 4;
        p.drawText(QRectF(textLeft, y - fm.height() / 2, room, fm.height()), Qt::AlignVCenter,
                   (e.bold ? boldMetrics : fm).elidedText(e.text, Qt::ElideRight, room));
    }
    p.setFont(font());
}

bool FrfPlot::save(const QString& path) const
{
    const QSize size(std::max(width(), 1100), std::max(height(), 640));
    if (QFileInfo(path).suffix().compare(QLatin1String("svg"), Qt::CaseInsensitive) == 0) {
        QSvgGenerator svg;
        svg.setFileName(path);
        svg.setSize(size);
        svg.setViewBox(QRect(QPoint(0, 0), size));
        svg.setTitle(tr("Frequency response"));
        QPainter p;
        if (!p.begin(&svg))
            return false;
        draw(p, QRectF(QPointF(0, 0), size));
        return p.end();
    }
    QImage image(size, QImage::Format_ARGB32);
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    draw(p, QRectF(QPointF(0, 0), size));
    p.end();
    return image.save(path);
}

} // namespace posicast::ui
