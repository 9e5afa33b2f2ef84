#include "ui/robustness/robustness_window.hpp"

#include "core/control/impulse_shapers.hpp"
#include "core/engine/modal.hpp"
#include "ui/form_fields.hpp"
#include "ui/workbench/locale_number.hpp"

#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineSeries>
#include <QPainter>
#include <QPushButton>
#include <QSpinBox>
#include <QSvgGenerator>
#include <QTabWidget>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace posicast::ui {

namespace {

constexpr int kHistogramBins = 20;
constexpr int kCurvePoints = 301;

// White (0) through yellow to red (2 V_tol and above).
QRgb vibrationColour(double v, double tolerance)
{
    const double x = std::clamp(v / (2.0 * tolerance), 0.0, 1.0);
    const int g = static_cast<int>(255 * (x < 0.5 ? 1.0 : 2.0 * (1.0 - x)));
    const int b = static_cast<int>(255 * (x < 0.5 ? 1.0 - 2.0 * x : 0.0));
    return qRgb(255, g, b);
}

QValueAxis* axis(QChart* chart, Qt::Alignment where, const QString& title)
{
    auto* a = new QValueAxis(chart);
    a->setTitleText(title);
    chart->addAxis(a, where);
    return a;
}

// One colour per shaper, the same on every tab; ten that stay apart from their neighbours and read on
// white (Tableau 10 with its yellow replaced by olive): the chart's own theme repeats after five.
QPen shaperPen(std::size_t index)
{
    static constexpr QRgb kColours[] = {0x4e79a7, 0xf28e2b, 0xe15759, 0x76b7b2, 0x59a14f,
                                        0xbcbd22, 0xb07aa1, 0xff9da7, 0x9c755f, 0x3b3b3b};
    return QPen(QColor::fromRgb(kColours[index % std::size(kColours)]), 2.0);
}

void attach(QChart* chart, QAbstractSeries* s)
{
    chart->addSeries(s);
    for (QAbstractAxis* a : chart->axes())
        s->attachAxis(a);
}

} // namespace

VibrationMap::VibrationMap(QWidget* parent) : QWidget(parent) { setMinimumSize(320, 220); }

void VibrationMap::setData(const control::ImpulseSequence& sequence, const control::Mode& nominal, double tolerableVibration,
                           double frequencyLow, double frequencyHigh, double dampingLow, double dampingHigh)
{
    constexpr int width = 240;
    constexpr int height = 120;
    m_image = QImage(width, height, QImage::Format_RGB32);
    m_tolerance = tolerableVibration;
    for (int row = 0; row < height; ++row) {
        const double zeta = kMaxDamping * (height - 1 - row) / (height - 1);
        for (int col = 0; col < width; ++col) {
            const double error = -kMaxError + 2.0 * kMaxError * col / (width - 1);
            const double v = control::residualVibration(sequence, {nominal.naturalFrequency * (1.0 + error), zeta});
            m_image.setPixel(col, row, std::abs(v - tolerableVibration) < 0.04 * tolerableVibration ? qRgb(0, 0, 0)
                                                                                                    : vibrationColour(v, tolerableVibration));
        }
    }
    m_box = QRectF(QPointF(frequencyLow / nominal.naturalFrequency - 1.0, dampingLow),
                   QPointF(frequencyHigh / nominal.naturalFrequency - 1.0, dampingHigh));
    update();
}

void VibrationMap::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), palette().window());
    const QRect plot = rect().adjusted(60, 12, -16, -44);
    if (m_image.isNull()) {
        p.drawText(plot, Qt::AlignCenter, tr("Run the study to see the map."));
        return;
    }
    p.drawImage(plot, m_image);
    p.setPen(palette().windowText().color());
    p.drawRect(plot);
    const auto toPixel = [&](double error, double zeta) {
        return QPointF(plot.left() + (error + kMaxError) / (2 * kMaxError) * plot.width(),
                       plot.bottom() - zeta / kMaxDamping * plot.height());
    };
    QPen boxPen(QColor(0, 90, 200), 2, Qt::DashLine);
    p.setPen(boxPen);
    p.drawRect(QRectF(toPixel(m_box.left(), m_box.bottom()), toPixel(m_box.right(), m_box.top())));
    p.setPen(palette().windowText().color());
    for (int i = 0; i <= 4; ++i) {
        const double error = -kMaxError + i * kMaxError / 2;
        const QPointF at = toPixel(error, 0.0);
        p.drawText(QRectF(at.x() - 30, plot.bottom() + 2, 60, 16), Qt::AlignCenter, QStringLiteral("%1 %").arg(100 * error));
        const double zeta = i * kMaxDamping / 4;
        const QPointF y = toPixel(-kMaxError, zeta);
        p.drawText(QRectF(0, y.y() - 8, plot.left() - 4, 16), Qt::AlignRight | Qt::AlignVCenter, localeNumber(zeta, 'f', 3));
    }
    p.drawText(QRectF(plot.left(), plot.bottom() + 18, plot.width(), 18), Qt::AlignCenter,
               tr("frequency error \u03c9/\u03c9n \u2212 1; black: V = V_tol (%1 %); dashed: the family's spread").arg(100 * m_tolerance));
    p.save();
    p.translate(12, plot.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-80, -10, 160, 20), Qt::AlignCenter, tr("damping \u03b6"));
    p.restore();
}

RobustnessWindow::RobustnessWindow(QWidget* parent)
    : QWidget(parent),
      m_rig(new QComboBox(this)),
      m_samples(new QSpinBox(this)),
      m_seed(new QSpinBox(this)),
      m_tolerance(quantitySpinBox(this, 0.5, 15.0, 1, tr(" %"))),
      m_tabs(new QTabWidget(this)),
      m_sensitivity(new QChart),
      m_sensitivityView(new QChartView(m_sensitivity, this)),
      m_histogram(new QChart),
      m_histogramView(new QChartView(m_histogram, this)),
      m_map(new VibrationMap(this)),
      m_mapShaper(new QComboBox(this)),
      m_recommendation(new QLabel(this)),
      m_status(new QLabel(this))
{
    setWindowTitle(tr("Robustness"));
    setObjectName(QStringLiteral("robustnessWindow"));
    m_sensitivity->setLocalizeNumbers(true);   // axis labels in the locale (decimal comma in German)
    m_histogram->setLocalizeNumbers(true);
    m_rig->addItems(engine::builtinRigs());
    m_rig->setCurrentText(QStringLiteral("pendulum"));
    m_rig->setToolTip(tr("A rig whose file declares uncertain parameters"));
    m_samples->setRange(10, 20000);
    m_samples->setValue(200);
    m_seed->setRange(0, 1000000);
    m_seed->setValue(1);
    m_tolerance->setValue(5.0);
    auto* run = new QPushButton(tr("&Run"), this);
    run->setObjectName(QStringLiteral("runStudy"));
    connect(run, &QPushButton::clicked, this, &RobustnessWindow::runStudy);
    auto* png = new QPushButton(tr("Export &PNG..."), this);
    auto* svg = new QPushButton(tr("Export &SVG..."), this);
    connect(png, &QPushButton::clicked, this, [this] { exportAs("png"); });
    connect(svg, &QPushButton::clicked, this, [this] { exportAs("svg"); });

    auto* form = new QFormLayout;
    form->addRow(tr("Ri&g:"), m_rig);
    form->addRow(tr("Sa&mples:"), m_samples);
    form->addRow(tr("S&eed:"), m_seed);
    form->addRow(tr("V_&tol:"), m_tolerance);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(run);
    buttons->addStretch();
    buttons->addWidget(png);
    buttons->addWidget(svg);

    m_sensitivityView->setRenderHint(QPainter::Antialiasing);
    m_histogramView->setRenderHint(QPainter::Antialiasing);
    m_sensitivity->setTitle(tr("Sensitivity on the first mode, the family's spread shaded"));
    m_histogram->setTitle(tr("Residual vibration over the samples"));
    // Ten shapers do not fit in a row above the plot: their names would be cut.
    m_sensitivity->legend()->setAlignment(Qt::AlignRight);
    m_histogram->legend()->setAlignment(Qt::AlignRight);
    auto* mapPage = new QWidget(this);
    auto* mapLayout = new QVBoxLayout(mapPage);
    auto* mapRow = new QHBoxLayout;
    mapRow->addWidget(new QLabel(tr("Shaper:"), mapPage));
    mapRow->addWidget(m_mapShaper);
    mapRow->addStretch();
    mapLayout->addLayout(mapRow);
    mapLayout->addWidget(m_map, 1);
    connect(m_mapShaper, &QComboBox::currentIndexChanged, this, &RobustnessWindow::showMap);
    m_tabs->addTab(m_sensitivityView, tr("Sensitivity"));
    m_tabs->addTab(mapPage, tr("Map"));
    m_tabs->addTab(m_histogramView, tr("Histograms"));

    m_recommendation->setWordWrap(true);
    m_recommendation->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* layout = new QVBoxLayout(this);
    auto* top = new QHBoxLayout;
    top->addLayout(form);
    top->addWidget(m_recommendation, 1);
    layout->addLayout(top);
    layout->addLayout(buttons);
    layout->addWidget(m_tabs, 1);
    layout->addWidget(m_status);
    resize(980, 720);
}

void RobustnessWindow::setRig(const QString& rigName) { m_rig->setCurrentText(rigName); }
void RobustnessWindow::setSamples(int samples) { m_samples->setValue(samples); }

void RobustnessWindow::runStudy()
{
    QGuiApplication::setOverrideCursor(Qt::WaitCursor);
    try {
        const engine::RigConfig rig = engine::loadRigConfig(m_rig->currentText());
        study::StudyOptions options;
        options.samples = static_cast<std::size_t>(m_samples->value());
        options.seed = static_cast<std::uint64_t>(m_seed->value());
        options.tolerableVibration = m_tolerance->value() / 100.0;
        for (const control::ShaperMethodInfo& info : control::shaperMethods())
            if (info.kind == control::ShaperKind::Impulse)
                options.shapers.push_back({{info.method}, 1});
        const std::uint32_t modes = static_cast<std::uint32_t>(std::min<std::size_t>(engine::kMaxShaperModes, engine::closedLoopModes(rig).size()));
        if (modes > 1)
            options.shapers.push_back({{control::ShaperMethod::Zvd}, modes});
        m_result = study::runStudy(rig, options);
        m_status->setText(tr("%1: %2 samples of %3 uncertain parameters, seed %4, %5 threads")
                              .arg(rig.source).arg(options.samples).arg(rig.uncertain.size()).arg(options.seed).arg(m_result->threads));
    } catch (const std::exception& e) {
        m_result.reset();
        m_status->setText(QString::fromUtf8(e.what()));
    }
    QGuiApplication::restoreOverrideCursor();
    const QString current = m_mapShaper->currentText();
    m_mapShaper->blockSignals(true);
    m_mapShaper->clear();
    if (m_result)
        for (const study::ShaperOutcome& o : m_result->shapers)
            m_mapShaper->addItem(QString::fromStdString(o.title));
    const int keep = m_mapShaper->findText(current);
    m_mapShaper->setCurrentIndex(keep >= 0 ? keep : 0);
    m_mapShaper->blockSignals(false);
    if (!m_result) {
        m_recommendation->clear();
        return;
    }
    const double tolerance = m_tolerance->value() / 100.0;
    if (m_result->recommended) {
        const study::ShaperOutcome& best = m_result->shapers[*m_result->recommended];
        m_recommendation->setText(tr("<b>Recommended: %1</b>, the shortest shaper whose p95 residual vibration (%2 %) stays under "
                                     "%3 % over the family; it delays the reference by %4 s.")
                                      .arg(QString::fromStdString(best.title))
                                      .arg(100 * best.vibration.p95, 0, 'f', 2)
                                      .arg(100 * tolerance)
                                      .arg(best.sequence.duration(), 0, 'f', 3));
    } else {
        m_recommendation->setText(tr("No shaper keeps the p95 residual vibration under %1 % over the family.").arg(100 * tolerance));
    }
    showSensitivity();
    showHistograms();
    showMap();
}

void RobustnessWindow::showSensitivity()
{
    m_sensitivity->removeAllSeries();
    for (QAbstractAxis* a : m_sensitivity->axes())
        m_sensitivity->removeAxis(a);
    const study::StudyResult& r = *m_result;
    const control::Mode nominal = r.nominalModes.front();
    const double from = 0.5 * nominal.naturalFrequency;
    const double to = 1.5 * nominal.naturalFrequency;
    QValueAxis* x = axis(m_sensitivity, Qt::AlignBottom, tr("\u03c9 [rad/s] (first mode, \u03b6 = %1)").arg(nominal.damping, 0, 'f', 3));
    QValueAxis* y = axis(m_sensitivity, Qt::AlignLeft, tr("residual vibration V [%]"));
    x->setRange(from, to);
    const double top = std::min(100.0, 5.0 * m_tolerance->value()); // V_tol and what the shapers leave near it [%]
    y->setRange(0.0, top);
    // The family's spread of the first mode.
    auto* lower = new QLineSeries;
    auto* upper = new QLineSeries;
    lower->append(r.modeFrequencyMin.front(), 0.0);
    lower->append(r.modeFrequencyMax.front(), 0.0);
    upper->append(r.modeFrequencyMin.front(), top);
    upper->append(r.modeFrequencyMax.front(), top);
    auto* spread = new QAreaSeries(upper, lower);
    spread->setName(tr("family (%1 .. %2 rad/s)").arg(r.modeFrequencyMin.front(), 0, 'f', 2).arg(r.modeFrequencyMax.front(), 0, 'f', 2));
    spread->setColor(QColor(0, 90, 200, 40));
    spread->setBorderColor(QColor(0, 90, 200, 90));
    attach(m_sensitivity, spread);
    auto* tolerance = new QLineSeries;
    tolerance->setName(tr("V_tol"));
    tolerance->append(from, m_tolerance->value());
    tolerance->append(to, m_tolerance->value());
    tolerance->setPen(QPen(Qt::black, 1, Qt::DashLine));
    attach(m_sensitivity, tolerance);
    for (std::size_t i = 0; i < r.shapers.size(); ++i) {
        const study::ShaperOutcome& o = r.shapers[i];
        auto* curve = new QLineSeries;
        curve->setPen(shaperPen(i));
        curve->setName(tr("%1 (%2 s)").arg(QString::fromStdString(o.title)).arg(o.sequence.duration(), 0, 'f', 2));
        for (int k = 0; k < kCurvePoints; ++k) {
            const double w = from + (to - from) * k / (kCurvePoints - 1);
            curve->append(w, 100.0 * control::residualVibration(o.sequence, {w, nominal.damping}));
        }
        attach(m_sensitivity, curve);
    }
}

void RobustnessWindow::showHistograms()
{
    m_histogram->removeAllSeries();
    for (QAbstractAxis* a : m_histogram->axes())
        m_histogram->removeAxis(a);
    const study::StudyResult& r = *m_result;
    double top = 0.0;
    for (const study::ShaperOutcome& o : r.shapers)
        top = std::max(top, std::isfinite(o.vibration.worst) ? o.vibration.worst : 0.0);
    top = std::max(top, 1e-6);
    QValueAxis* x = axis(m_histogram, Qt::AlignBottom, tr("residual vibration V over the first mode [%]"));
    QValueAxis* y = axis(m_histogram, Qt::AlignLeft, tr("samples"));
    x->setRange(0.0, 100.0 * top);
    double highest = 1.0;
    for (std::size_t i = 0; i < r.shapers.size(); ++i) {
        const study::ShaperOutcome& o = r.shapers[i];
        std::vector<int> counts(kHistogramBins, 0);
        for (double v : o.residualVibration)
            if (std::isfinite(v))
                ++counts[static_cast<std::size_t>(std::min(kHistogramBins - 1, static_cast<int>(v / top * kHistogramBins)))];
        auto* steps = new QLineSeries;
        steps->setPen(shaperPen(i));
        steps->setName(tr("%1: median %2 %, p95 %3 %").arg(QString::fromStdString(o.title))
                           .arg(100 * o.vibration.median, 0, 'f', 2).arg(100 * o.vibration.p95, 0, 'f', 2));
        for (int b = 0; b < kHistogramBins; ++b) {
            const double left = 100.0 * top * b / kHistogramBins;
            const double right = 100.0 * top * (b + 1) / kHistogramBins;
            steps->append(left, counts[static_cast<std::size_t>(b)]);
            steps->append(right, counts[static_cast<std::size_t>(b)]);
            highest = std::max(highest, static_cast<double>(counts[static_cast<std::size_t>(b)]));
        }
        attach(m_histogram, steps);
    }
    y->setRange(0.0, highest * 1.05);
}

void RobustnessWindow::showMap()
{
    if (!m_result || m_mapShaper->currentIndex() < 0)
        return;
    const study::StudyResult& r = *m_result;
    const study::ShaperOutcome& o = r.shapers[static_cast<std::size_t>(m_mapShaper->currentIndex())];
    m_map->setData(o.sequence, r.nominalModes.front(), m_tolerance->value() / 100.0, r.modeFrequencyMin.front(),
                   r.modeFrequencyMax.front(), r.modeDampingMin.front(), r.modeDampingMax.front());
}

bool RobustnessWindow::exportView(const QString& path)
{
    QWidget* view = m_tabs->currentWidget();
    if (path.endsWith(QLatin1String(".svg"), Qt::CaseInsensitive)) {
        QSvgGenerator svg;
        svg.setFileName(path);
        svg.setSize(view->size());
        svg.setViewBox(QRect(QPoint(0, 0), view->size()));
        svg.setTitle(windowTitle() + QStringLiteral(" \u2014 ") + m_tabs->tabText(m_tabs->currentIndex()));
        QPainter painter;
        if (!painter.begin(&svg)) {
            m_status->setText(tr("Could not write %1").arg(path));
            return false;
        }
        view->render(&painter);
        painter.end();
        m_status->setText(tr("Saved %1").arg(path));
        return true;
    }
    const bool saved = view->grab().save(path, "PNG");
    m_status->setText(saved ? tr("Saved %1").arg(path) : tr("Could not write %1").arg(path));
    return saved;
}

void RobustnessWindow::exportAs(const char* suffix)
{
    const bool isSvg = qstrcmp(suffix, "svg") == 0;
    const QString path = QFileDialog::getSaveFileName(this, tr("Export the view"), QStringLiteral("robustness.%1").arg(QLatin1String(suffix)),
                                                      isSvg ? tr("SVG images (*.svg)") : tr("PNG images (*.png)"));
    if (!path.isEmpty())
        exportView(path);
}

} // namespace posicast::ui
