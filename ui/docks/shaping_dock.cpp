#include "ui/docks/shaping_dock.hpp"

#include "ui/form_fields.hpp"
#include "ui/workbench/locale_number.hpp"

#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFontDatabase>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPushButton>
#include <QScatterSeries>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTabWidget>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace posicast::ui {

namespace {

// Impulse methods compared with the one in use in the sensitivity view (at most two others).
constexpr int kComparedShapers = 2;
const QColor kInUse(0, 114, 178);

QChartView* compactChartView(QChart* chart, QWidget* parent)
{
    chart->legend()->hide();
    chart->setLocalizeNumbers(true);   // axis labels in the locale (decimal comma in German)
    chart->setMargins(QMargins(2, 2, 2, 2));
    chart->setBackgroundRoundness(0);
    auto* view = new QChartView(chart, parent);
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumHeight(150);
    view->setFocusPolicy(Qt::NoFocus);
    return view;
}

QValueAxis* makeAxis(const QString& title)
{
    auto* axis = new QValueAxis;
    axis->setTitleText(title);
    QFont f = axis->labelsFont();
    f.setPointSizeF(f.pointSizeF() * 0.85);
    axis->setLabelsFont(f);
    axis->setTitleFont(f);
    return axis;
}

} // namespace

ShapingDock::ShapingDock(QWidget* parent) : QDockWidget(tr("Shaping"), parent)
{
    setObjectName(QStringLiteral("shapingDock"));
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* body = new QWidget(scroll);

    // The big toggle: what the seed's operators flipped to watch the payload stop ringing.
    m_toggle = new QPushButton(body);
    m_toggle->setObjectName(QStringLiteral("shaperToggle"));
    m_toggle->setCheckable(true);
    m_toggle->setMinimumHeight(44);
    QFont big = m_toggle->font();
    big.setPointSizeF(big.pointSizeF() * 1.35);
    big.setBold(true);
    m_toggle->setFont(big);
    m_toggle->setToolTip(tr("Shaped or raw reference into the loop (F2). The shaper keeps running while off, "
                            "so switching back is bumpless."));
    connect(m_toggle, &QPushButton::toggled, this, [this](bool on) {
        updateToggleText();
        emit shaperToggled(on);
    });

    m_method = new QComboBox(body);
    m_method->setObjectName(QStringLiteral("shaperMethod"));
    for (const control::ShaperMethodInfo& info : control::shaperMethods())
        m_method->addItem(QCoreApplication::translate("posicast::control", info.label.data()), static_cast<int>(info.method));
    setMethod(control::ShaperMethod::Zv);
    connect(m_method, &QComboBox::currentIndexChanged, this, [this] {
        updateModeRows();
        emit shaperDesignRequested();
    });
    m_eiTolerance = quantitySpinBox(body, 0.5, 50.0, 1, tr(" %"));
    m_eiTolerance->setValue(5.0);
    m_eiTolerance->setToolTip(tr("EI: the residual vibration tolerated at the design frequency"));
    connect(m_eiTolerance, &QDoubleSpinBox::editingFinished, this, &ShapingDock::shaperDesignRequested);

    m_adaptive = new QCheckBox(tr("&Adaptive (RLS)"), body);
    m_adaptive->setObjectName(QStringLiteral("adaptiveToggle"));
    m_adaptive->setToolTip(tr("Estimate A and B online and retune the shaper from them (seed 000)"));
    connect(m_adaptive, &QCheckBox::toggled, this, &ShapingDock::adaptiveToggled);
    m_freeze = new QCheckBox(tr("Fr&eeze"), body);
    m_freeze->setObjectName(QStringLiteral("freezeToggle"));
    m_freeze->setToolTip(tr("Hold the estimates and the shaper's tuning where they are (RLS stops)"));
    connect(m_freeze, &QCheckBox::toggled, this, &ShapingDock::freezeToggled);
    auto* robustness = new QPushButton(tr("Robustness..."), body);
    robustness->setObjectName(QStringLiteral("robustnessButton"));
    robustness->setToolTip(tr("How the shapers hold up over the rig's uncertain family (Tools \u25b8 Robustness)"));
    connect(robustness, &QPushButton::clicked, this, &ShapingDock::robustnessRequested);
    auto* reset = new QPushButton(tr("Reset estimates"), body);
    reset->setObjectName(QStringLiteral("resetEstimates"));
    reset->setToolTip(tr("Estimates back to A = 1, B = 0 (no shaping until they are learnt again; while frozen, "
                         "the shaper stays untuned until Freeze is cleared)"));
    connect(reset, &QPushButton::clicked, this, &ShapingDock::resetRequested);
    m_postpone = quantitySpinBox(body, 0.0, 60.0, 1, tr(" s"));
    m_postpone->setValue(2.0);
    m_postpone->setToolTip(tr("Adaptation waits this long after the start of a run (seed 000 Fig. 7 used 2 s); "
                              "Postpone pauses it for as long now."));
    auto* postponeLabel = new QLabel(tr("Adapt after:"), body);
    postponeLabel->setToolTip(m_postpone->toolTip());
    auto* postpone = new QPushButton(tr("Postpo&ne"), body);
    postpone->setToolTip(tr("Pause adaptation now for the time on the left"));
    postpone->setObjectName(QStringLiteral("postponeAdaptation"));
    connect(postpone, &QPushButton::clicked, this, [this] { emit postponeRequested(m_postpone->value()); });

    // Live readouts.
    auto* readouts = new QGroupBox(tr("Estimates"), body);
    auto* grid = new QGridLayout(readouts);
    const std::array<QString, 6> names = {tr("A"), tr("B"), tr("ωn"), tr("ζ"), tr("T"), tr("K1")};
    const std::array<QString, 6> tips = {tr("A = ωm²/ωn² (seed 000 Eq. 13)"), tr("B = 2(ζωn − ζm ωm)/ωn² [s]"),
                                         tr("Natural frequency [rad/s]"), tr("Damping ratio"),
                                         tr("Delay T = π/ωd [s] (seed 000 Eq. 18)"), tr("K1 = 1/(1+K)")};
    QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    for (std::size_t i = 0; i < names.size(); ++i) {
        auto* name = new QLabel(names[i] + QLatin1Char(':'), readouts);
        name->setToolTip(tips[i]);
        m_readouts[i] = new QLabel(tr("–"), readouts);
        m_readouts[i]->setFont(mono);
        m_readouts[i]->setToolTip(tips[i]);
        m_readouts[i]->setObjectName(QStringLiteral("readout%1").arg(i));
        const int row = static_cast<int>(i / 2);
        const int col = static_cast<int>(i % 2) * 2;
        grid->addWidget(name, row, col);
        grid->addWidget(m_readouts[i], row, col + 1);
    }

    // Manual mode entry.
    auto* modesBox = new QGroupBox(tr("Modes to shape"), body);
    auto* modes = new QGridLayout(modesBox);
    m_modeCount = new QSpinBox(modesBox);
    m_modeCount->setRange(1, kMaxModes);
    m_modeCount->setValue(1);
    auto* countLabel = new QLabel(tr("Mo&des:"), modesBox);
    countLabel->setBuddy(m_modeCount);
    modes->addWidget(new QLabel(tr("ωn [rad/s]"), modesBox), 0, 1);
    modes->addWidget(new QLabel(tr("ζ"), modesBox), 0, 2);
    for (int i = 0; i < kMaxModes; ++i) {
        QDoubleSpinBox* w = quantitySpinBox(modesBox, 0.01, 10000.0, 3);
        w->setValue(12.0 * (i + 1));
        QDoubleSpinBox* z = quantitySpinBox(modesBox, 0.0, 0.99, 4);
        z->setSingleStep(0.01);
        z->setValue(0.05);
        w->setObjectName(QStringLiteral("modeFrequency%1").arg(i));
        z->setObjectName(QStringLiteral("modeDamping%1").arg(i));
        m_modeFrequency[static_cast<std::size_t>(i)] = w;
        m_modeDamping[static_cast<std::size_t>(i)] = z;
        modes->addWidget(new QLabel(tr("%1.").arg(i + 1), modesBox), i + 1, 0);
        modes->addWidget(w, i + 1, 1);
        modes->addWidget(z, i + 1, 2);
    }
    auto* apply = new QPushButton(tr("Appl&y modes"), modesBox);
    apply->setObjectName(QStringLiteral("applyModes"));
    connect(apply, &QPushButton::clicked, this, &ShapingDock::shaperDesignRequested);
    m_useEstimate = new QPushButton(tr("Use estimate"), modesBox);
    m_useEstimate->setToolTip(tr("Copy the estimated ωn and ζ into mode 1"));
    connect(m_useEstimate, &QPushButton::clicked, this, [this] {
        if (m_last.naturalFrequencyRadS > 0.0) {
            m_modeFrequency[0]->setValue(m_last.naturalFrequencyRadS);
            m_modeDamping[0]->setValue(std::clamp(m_last.damping, 0.0, 0.99));
        }
    });
    auto* modeButtons = new QHBoxLayout;
    modeButtons->addWidget(countLabel);
    modeButtons->addWidget(m_modeCount);
    modeButtons->addWidget(m_useEstimate, 1);
    modeButtons->addWidget(apply, 1);
    modes->addLayout(modeButtons, kMaxModes + 1, 0, 1, 3);
    connect(m_modeCount, &QSpinBox::valueChanged, this, &ShapingDock::updateModeRows);

    // The impulse sequence (stems) and the sensitivity curve (Qt Charts).
    m_impulseChart = new QChart;
    m_impulseChart->setTitle(tr("Impulse sequence"));
    m_stems = new QLineSeries;
    m_tips = new QScatterSeries;
    m_tips->setMarkerSize(7.0);
    m_impulseChart->addSeries(m_stems);
    m_impulseChart->addSeries(m_tips);
    m_impulseTime = makeAxis(tr("t [s]"));
    m_impulseAmplitude = makeAxis(QString());
    m_impulseAmplitude->setLabelFormat(QStringLiteral("%.2g"));
    m_impulseTime->setLabelFormat(QStringLiteral("%.3g"));
    m_impulseChart->addAxis(m_impulseTime, Qt::AlignBottom);
    m_impulseChart->addAxis(m_impulseAmplitude, Qt::AlignLeft);
    for (auto* s : {static_cast<QXYSeries*>(m_stems), static_cast<QXYSeries*>(m_tips)}) {
        s->attachAxis(m_impulseTime);
        s->attachAxis(m_impulseAmplitude);
        s->setColor(QColor(0, 114, 178));
    }
    m_sensitivityChart = new QChart;
    m_sensitivityChart->setTitle(tr("Sensitivity: residual vibration"));
    for (int i = 0; i < kComparedShapers; ++i) {
        auto* other = new QLineSeries;
        other->setPen(QPen(i == 0 ? QColor(150, 150, 150) : QColor(204, 121, 167), 1.2, Qt::DashLine));
        m_comparisons.push_back(other);
        m_sensitivityChart->addSeries(other);
    }
    m_sensitivity = new QLineSeries;
    m_sensitivity->setPen(QPen(kInUse, 2.0));
    m_estimateMarker = new QLineSeries;
    m_estimateMarker->setName(tr("estimate"));
    QPen markerPen(QColor(213, 94, 0), 2, Qt::DashLine);
    m_estimateMarker->setPen(markerPen);
    m_toleranceLine = new QLineSeries;
    m_toleranceLine->setPen(QPen(QColor(0, 158, 115), 1.2, Qt::DotLine));
    m_modeMarkers = new QLineSeries;
    m_modeMarkers->setName(tr("modes"));
    m_modeMarkers->setPen(QPen(QColor(110, 110, 110), 1.0, Qt::DotLine));
    m_sensitivityChart->addSeries(m_sensitivity);
    m_sensitivityChart->addSeries(m_toleranceLine);
    m_sensitivityChart->addSeries(m_modeMarkers);
    m_sensitivityChart->addSeries(m_estimateMarker);
    m_sensitivityFrequency = makeAxis(tr("ω [rad/s]"));
    m_sensitivityHz = makeAxis(tr("f [Hz]"));
    m_sensitivityLevel = makeAxis(tr("V [%]"));
    m_sensitivityFrequency->setLabelFormat(QStringLiteral("%.3g"));
    m_sensitivityHz->setLabelFormat(QStringLiteral("%.3g"));
    m_sensitivityLevel->setLabelFormat(QStringLiteral("%.0f"));
    m_sensitivityLevel->setRange(0.0, 100.0);
    m_sensitivityChart->addAxis(m_sensitivityFrequency, Qt::AlignBottom);
    m_sensitivityChart->addAxis(m_sensitivityHz, Qt::AlignTop);
    m_sensitivityChart->addAxis(m_sensitivityLevel, Qt::AlignLeft);
    std::vector<QLineSeries*> all = m_comparisons;
    all.insert(all.end(), {m_sensitivity, m_estimateMarker, m_toleranceLine, m_modeMarkers});
    for (QLineSeries* series : all) {
        series->attachAxis(m_sensitivityFrequency);
        series->attachAxis(m_sensitivityLevel);
    }
    m_sensitivityChart->legend()->setAlignment(Qt::AlignBottom);

    auto* form = new QFormLayout;
    form->addRow(tr("&Method:"), m_method);
    form->addRow(tr("EI to&lerance:"), m_eiTolerance);
    auto* adaptRow = new QHBoxLayout;
    adaptRow->addWidget(m_adaptive);
    adaptRow->addWidget(m_freeze);
    auto* adaptRow2 = new QHBoxLayout;
    adaptRow2->addWidget(reset);
    adaptRow2->addWidget(postponeLabel);
    adaptRow2->addWidget(m_postpone);
    adaptRow2->addWidget(postpone);

    auto* layout = new QVBoxLayout(body);
    layout->addWidget(m_toggle);
    m_inUse = new QLabel(tr("No run yet."), body);
    m_inUse->setObjectName(QStringLiteral("shaperInUse"));
    m_inUse->setWordWrap(true);
    layout->addWidget(m_inUse);
    layout->addLayout(form);
    layout->addWidget(robustness);
    layout->addLayout(adaptRow);
    layout->addLayout(adaptRow2);
    layout->addWidget(readouts);
    layout->addWidget(modesBox);
    // Both charts in one place, a tab apart: they would not fit one above the other at 1366x768.
    auto* charts = new QTabWidget(body);
    charts->setObjectName(QStringLiteral("shaperCharts"));
    charts->addTab(compactChartView(m_impulseChart, charts), tr("Impulses"));
    charts->addTab(compactChartView(m_sensitivityChart, charts), tr("Sensitivity"));
    m_sensitivityChart->legend()->show();   // the in-use and compared shapers by name
    QFont small = m_sensitivityChart->legend()->font();
    small.setPointSizeF(small.pointSizeF() * 0.8);
    m_sensitivityChart->legend()->setFont(small);
    layout->addWidget(charts, 1);
    scroll->setWidget(body);
    // Scroll vertically on a short screen, never sideways: the dock is as wide as its content needs.
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setMinimumWidth(body->minimumSizeHint().width() + scroll->verticalScrollBar()->sizeHint().width());
    setWidget(scroll);
    updateToggleText();
    updateModeRows();
}

control::ShaperMethod ShapingDock::method() const
{
    return static_cast<control::ShaperMethod>(m_method->currentData().toInt());
}

void ShapingDock::setMethod(control::ShaperMethod method)
{
    selectItemWithData(m_method, static_cast<int>(method));
}

double ShapingDock::eiTolerance() const { return m_eiTolerance->value() / 100.0; }
void ShapingDock::setEiTolerance(double fraction) { m_eiTolerance->setValue(100.0 * fraction); }

std::vector<ModeEntry> ShapingDock::modes() const
{
    std::vector<ModeEntry> out;
    const int n = control::isImpulseMethod(method()) ? m_modeCount->value() : 1;
    for (int i = 0; i < n; ++i)
        out.push_back({m_modeFrequency[static_cast<std::size_t>(i)]->value(),
                       m_modeDamping[static_cast<std::size_t>(i)]->value()});
    return out;
}

void ShapingDock::setModes(const std::vector<ModeEntry>& modes)
{
    const std::size_t n = std::min<std::size_t>(modes.size(), kMaxModes);
    for (std::size_t i = 0; i < n; ++i) {
        m_modeFrequency[i]->setValue(modes[i].naturalFrequencyRadS);
        m_modeDamping[i]->setValue(modes[i].damping);
    }
    if (n > 0)
        m_modeCount->setValue(static_cast<int>(n));
}

bool ShapingDock::shaperOn() const { return m_toggle->isChecked(); }
bool ShapingDock::adaptiveOn() const { return m_adaptive->isChecked(); }
bool ShapingDock::frozen() const { return m_freeze->isChecked(); }
double ShapingDock::postponeS() const { return m_postpone->value(); }

void ShapingDock::setShaperOn(bool on)
{
    const QSignalBlocker block(m_toggle);
    m_toggle->setChecked(on);
    updateToggleText();
}

void ShapingDock::setAdaptiveOn(bool on)
{
    const QSignalBlocker block(m_adaptive);
    m_adaptive->setChecked(on);
}

void ShapingDock::updateToggleText()
{
    const bool on = m_toggle->isChecked();
    m_toggle->setText(on ? tr("Shaper ON  (F2)") : tr("Shaper OFF  (F2)"));
    m_toggle->setStyleSheet(on ? QStringLiteral("QPushButton { background: #007a4d; color: white; }")
                               : QString());
}

void ShapingDock::updateModeRows()
{
    const control::ShaperMethodInfo& info = control::shaperMethodInfo(method());
    const bool impulse = info.kind == control::ShaperKind::Impulse;
    m_modeCount->setEnabled(impulse);
    const int rows = impulse ? m_modeCount->value() : 1;
    for (int i = 0; i < kMaxModes; ++i) {
        m_modeFrequency[static_cast<std::size_t>(i)]->setEnabled(impulse && i < rows);
        m_modeDamping[static_cast<std::size_t>(i)]->setEnabled(impulse && i < rows);
    }
    m_eiTolerance->setEnabled(info.usesTolerableVibration);
}

void ShapingDock::showEstimates(const Estimates& e)
{
    m_last = e;
    const std::array<double, 6> values = {e.a, e.b, e.naturalFrequencyRadS, e.damping, e.delayS, e.gainK1};
    const std::array<QString, 6> units = {QString(), tr(" s"), tr(" rad/s"), QString(), tr(" s"), QString()};
    for (std::size_t i = 0; i < values.size(); ++i)
        m_readouts[i]->setText(std::isfinite(values[i]) ? localeNumber(values[i], 'f', 4) + units[i] : tr("–"));
    markEstimate(e.naturalFrequencyRadS);
}

QString ShapingDock::readoutText() const
{
    QStringList lines;
    for (const QLabel* l : m_readouts)
        lines << l->text();
    return lines.join(QLatin1Char('\n'));
}

void ShapingDock::showShaper(const std::vector<QPointF>& impulses, const std::vector<SensitivityCurve>& curves,
                             const std::vector<double>& modeFrequenciesRadS, double toleranceV,
                             double estimatedFrequencyRadS)
{
    QList<QPointF> stems;
    QList<QPointF> tips;
    double tMax = 0.0;
    double aMax = 0.0;
    for (const QPointF& p : impulses) {
        // A stem down to the axis and back along it to the next: one series draws the whole sequence.
        stems << QPointF(p.x(), 0.0) << p << QPointF(p.x(), 0.0);
        tips << p;
        tMax = std::max(tMax, p.x());
        aMax = std::max(aMax, p.y());
    }
    m_impulseCount = impulses.size();
    m_impulseChart->setTitle(tr("Impulse sequence (%n impulses)", "", static_cast<int>(impulses.size())));
    m_stems->replace(stems);
    m_tips->replace(tips);
    // Ranges from exactly 0 on round steps, so that no tick reads 2.78e-17.
    m_impulseTime->setRange(0.0, std::max(tMax, 0.1) * 1.08);
    m_impulseTime->applyNiceNumbers();
    m_impulseAmplitude->setRange(0.0, std::max(0.1, aMax * 1.15));
    m_impulseAmplitude->applyNiceNumbers();

    m_sensitivityPoints = curves.empty() ? std::vector<QPointF>{} : curves.front().points;
    const auto toPercent = [](const std::vector<QPointF>& points) {
        QList<QPointF> out;
        out.reserve(static_cast<qsizetype>(points.size()));
        for (const QPointF& p : points)
            out << QPointF(p.x(), 100.0 * p.y());
        return out;
    };
    m_sensitivity->replace(toPercent(m_sensitivityPoints));
    m_sensitivity->setName(curves.empty() ? QString() : curves.front().name);
    for (std::size_t i = 0; i < m_comparisons.size(); ++i) {
        const bool shown = i + 1 < curves.size();
        m_comparisons[i]->replace(shown ? toPercent(curves[i + 1].points) : QList<QPointF>{});
        m_comparisons[i]->setName(shown ? curves[i + 1].name : QString());
    }
    const double fMax = m_sensitivityPoints.empty() ? 1.0 : m_sensitivityPoints.back().x();
    m_sensitivityFrequency->setRange(0.0, fMax);
    m_sensitivityHz->setRange(0.0, fMax / (2.0 * M_PI));
    m_toleranceLine->setName(tr("V = %1 %").arg(localeNumber(100.0 * toleranceV, 'f', 0)));
    m_toleranceLine->replace(m_sensitivityPoints.empty()
                                 ? QList<QPointF>{}
                                 : QList<QPointF>{{0.0, 100.0 * toleranceV}, {fMax, 100.0 * toleranceV}});
    QList<QPointF> marks;
    for (double w : modeFrequenciesRadS)   // a vertical line per shaped mode, joined along the axis
        marks << QPointF(w, 0.0) << QPointF(w, 100.0) << QPointF(w, 0.0);
    m_modeMarkers->replace(m_sensitivityPoints.empty() ? QList<QPointF>{} : marks);
    // The legend names only the curves shown.
    const auto markers = m_sensitivityChart->legend()->markers();
    for (QLegendMarker* marker : markers)
        marker->setVisible(!marker->label().isEmpty() && !static_cast<QXYSeries*>(marker->series())->points().isEmpty());
    m_sensitivityChart->setTitle(m_sensitivityPoints.empty() ? tr("Sensitivity: residual vibration")
                                                             : tr("Residual vibration of the shaper in use"));
    markEstimate(estimatedFrequencyRadS);
}

void ShapingDock::showNoSequence(const QString& why)
{
    showShaper({}, {}, {}, 0.0, 0.0);
    m_impulseChart->setTitle(why);
}

void ShapingDock::showInUse(const QString& text, bool warning)
{
    m_inUse->setText(text);
    m_inUse->setStyleSheet(warning ? QStringLiteral("color: #b00020; font-weight: bold;") : QString());
}

QString ShapingDock::inUseText() const { return m_inUse->text(); }

void ShapingDock::markEstimate(double estimatedFrequencyRadS)
{
    if (!(estimatedFrequencyRadS > 0.0) || m_sensitivityPoints.empty()) {
        m_estimateMarker->clear();
        return;
    }
    // Redrawn only when it moved by a pixel or so: every redraw of a chart costs the GUI thread.
    const QList<QPointF> shown = m_estimateMarker->points();
    if (!shown.isEmpty() && std::abs(shown.front().x() - estimatedFrequencyRadS) < 2e-3 * m_sensitivityPoints.back().x())
        return;
    m_estimateMarker->replace(QList<QPointF>{{estimatedFrequencyRadS, 0.0}, {estimatedFrequencyRadS, 100.0}});
}

} // namespace posicast::ui
