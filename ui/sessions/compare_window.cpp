#include "ui/sessions/compare_window.hpp"

#include "core/engine/frame.hpp"
#include "ui/sessions/filter_controls.hpp"

#include <QChart>
#include <QChartView>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QTableWidget>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace posicast::ui {

namespace {
constexpr int kColumns = 1200;
namespace ch = engine::channel;

// The tick of the first change of the reference, or the first tick: where a comparison lines up.
std::int64_t alignmentTick(const storage::SessionReader& r)
{
    const int index = r.signalIndex(ch::kReference);
    if (index < 0)
        return r.firstTick();
    const storage::Series s = r.samples(index, r.firstTick(), r.endTick());
    for (std::size_t i = 1; i < s.values.size(); ++i)
        if (s.values[i] != s.values[0])
            return s.ticks[i];
    return r.firstTick();
}

QString number(double v, int decimals)
{
    return std::isnan(v) ? QStringLiteral("–") : QString::number(v, 'f', decimals);
}
} // namespace

CompareWindow::CompareWindow(const QString& databasePath, qint64 sessionA, qint64 sessionB, QWidget* parent)
    : QWidget(parent)
{
    setWindowTitle(tr("Compare sessions %1 and %2").arg(sessionA).arg(sessionB));
    auto* layout = new QVBoxLayout(this);
    try {
        m_a = std::make_unique<storage::SessionReader>(databasePath.toStdString(), sessionA);
        m_b = std::make_unique<storage::SessionReader>(databasePath.toStdString(), sessionB);
    } catch (const std::exception& e) {
        m_a.reset();
        m_b.reset();
        m_error = tr("Cannot compare sessions %1 and %2: %3").arg(sessionA).arg(sessionB).arg(QString::fromUtf8(e.what()));
        auto* label = new QLabel(m_error);
        label->setWordWrap(true);
        layout->addWidget(label);
        return;
    }
    const QString nameA = QString::fromStdString(m_a->summary().name);
    const QString nameB = QString::fromStdString(m_b->summary().name);
    m_charts = {makeTimeChart(tr("Position, aligned at the first step"), tr("position")),
                makeTimeChart(tr("Acceleration"), tr("acceleration"))};
    m_reference = addSeries(m_charts[0], tr("reference (A)"), QColor(120, 120, 120), Qt::DashLine);
    m_positionA = addSeries(m_charts[0], tr("A: %1").arg(nameA), QColor(31, 119, 180));
    m_positionB = addSeries(m_charts[0], tr("B: %1").arg(nameB), QColor(255, 127, 14));
    m_accelerationA = addSeries(m_charts[1], tr("A: %1").arg(nameA), QColor(31, 119, 180));
    m_accelerationB = addSeries(m_charts[1], tr("B: %1").arg(nameB), QColor(255, 127, 14));
    for (const TimeChart& c : m_charts) {
        auto* view = new QChartView(c.chart);
        view->setRenderHint(QPainter::Antialiasing);
        view->setMinimumHeight(200);
        layout->addWidget(view, 1);
    }
    m_filter = new FilterControls(std::min(m_a->summary().sampleRateHz, m_b->summary().sampleRateHz));
    connect(m_filter, &FilterControls::changed, this, &CompareWindow::refresh);
    auto* options = new QHBoxLayout;
    options->addWidget(m_filter);
    options->addStretch(1);
    layout->addLayout(options);

    m_table = new QTableWidget(5, 3);
    m_table->setHorizontalHeaderLabels({tr("A: %1").arg(nameA), tr("B: %1").arg(nameB), tr("B / A")});
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
    m_table->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    layout->addWidget(m_table);
    m_status = new QLabel;
    layout->addWidget(m_status);
    resize(1000, 760);
    refresh();
}

CompareWindow::~CompareWindow() = default;

void CompareWindow::refresh()
{
    if (!isValid())
        return;
    std::optional<control::Sos> filter;
    try {
        filter = m_filter->filter();
        m_status->clear();
    } catch (const std::invalid_argument& e) {
        m_status->setText(QString::fromUtf8(e.what()));
    }
    storage::MetricsWindow window;
    window.accelerationFilter = filter;
    try {
        m_metricsA = storage::sessionMetrics(*m_a, window);
        m_metricsB = storage::sessionMetrics(*m_b, window);

        const std::int64_t alignA = alignmentTick(*m_a);
        const std::int64_t alignB = alignmentTick(*m_b);
        const double rateA = m_a->summary().sampleRateHz;
        const double rateB = m_b->summary().sampleRateHz;
        const double x0 = -std::min(static_cast<double>(alignA - m_a->firstTick()) / rateA,
                                    static_cast<double>(alignB - m_b->firstTick()) / rateB);
        const double x1 = std::max(static_cast<double>(m_a->endTick() - alignA) / rateA,
                                   static_cast<double>(m_b->endTick() - alignB) / rateB);
        const auto curve = [&](const storage::SessionReader& r, std::int64_t align, const char* channel, bool filtered) {
            const int index = r.signalIndex(channel);
            if (index < 0)
                return QList<QPointF>{};
            storage::Series s = r.samples(index, r.firstTick(), r.endTick());
            if (filtered && filter)
                s.values = control::zeroPhaseFilter(*filter, s.values);
            return decimatedPoints(s, align, r.summary().sampleRateHz, x0, x1, kColumns);
        };
        m_reference->replace(curve(*m_a, alignA, ch::kReference, false));
        m_positionA->replace(curve(*m_a, alignA, storage::measuredChannel(*m_a), false));
        m_positionB->replace(curve(*m_b, alignB, storage::measuredChannel(*m_b), false));
        m_accelerationA->replace(curve(*m_a, alignA, ch::kAcceleration, true));
        m_accelerationB->replace(curve(*m_b, alignB, ch::kAcceleration, true));
        for (const TimeChart& c : m_charts) {
            setTimeRange(c, x0, x1);
            fitValueAxis(c);
        }
    } catch (const storage::DatabaseError& e) {
        // A damaged chunk: nothing is drawn or compared, and the status names its time range.
        m_status->setText(QString::fromUtf8(e.what()));
        return;
    }

    // The first step of each session, measured as `posicast-cli run` and `sessions show` measure it.
    const auto unitOf = [this](const char* channel) {
        const int index = m_a->signalIndex(channel);
        return index < 0 ? QString() : QString::fromStdString(m_a->signalList()[static_cast<std::size_t>(index)].unit);
    };
    const QString acc = unitOf(ch::kAcceleration);
    m_table->setVerticalHeaderLabels({tr("Overshoot [%]"),
                                      tr("Settling time (%1 % band) [s]").arg(100.0 * window.options.settlingBand),
                                      tr("Residual RMS after %1 s [%2]").arg(window.options.residualWindow).arg(unitOf(storage::measuredChannel(*m_a))),
                                      tr("Residual acceleration, peak [%1]").arg(acc),
                                      tr("RMS acceleration [%1]").arg(acc)});
    const control::StepMetrics none{.overshoot = control::StepMetrics::kNone, .settlingTime = control::StepMetrics::kNone,
                                    .residualRms = control::StepMetrics::kNone};
    const control::StepMetrics& a = m_metricsA.firstStep() ? *m_metricsA.firstStep() : none;
    const control::StepMetrics& b = m_metricsB.firstStep() ? *m_metricsB.firstStep() : none;
    const auto ratio = [](double x, double y) { return x != 0.0 ? y / x : std::nan(""); };
    const double rows[5][3] = {
        {100.0 * a.overshoot, 100.0 * b.overshoot, ratio(a.overshoot, b.overshoot)},
        {a.settlingTime, b.settlingTime, ratio(a.settlingTime, b.settlingTime)},
        {a.residualRms, b.residualRms, ratio(a.residualRms, b.residualRms)},
        {m_metricsA.residualAcceleration, m_metricsB.residualAcceleration,
         ratio(m_metricsA.residualAcceleration, m_metricsB.residualAcceleration)},
        {m_metricsA.rmsAcceleration, m_metricsB.rmsAcceleration,
         control::rmsRatio(m_metricsA.rmsAcceleration, m_metricsB.rmsAcceleration)}};
    const int decimals[5] = {1, 3, 5, 4, 4};
    for (int r = 0; r < 5; ++r)
        for (int c = 0; c < 3; ++c) {
            // A settling time of NaN means the output was still outside the band when the record ended.
            const bool unsettled = r == 1 && c < 2 && std::isnan(rows[r][c]);
            auto* item = new QTableWidgetItem(unsettled ? tr("not settled") : number(rows[r][c], c == 2 ? 3 : decimals[r]));
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            m_table->setItem(r, c, item);
        }
}

} // namespace posicast::ui
