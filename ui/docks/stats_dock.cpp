#include "ui/docks/stats_dock.hpp"

#include "ui/workbench/locale_number.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QScrollArea>
#include <QPainter>
#include <QSpinBox>
#include <QThread>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace posicast::ui {

LatenessHistogram::LatenessHistogram(QWidget* parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("latenessHistogram"));
    setMinimumHeight(70);
    setToolTip(tr("Wake-up lateness of the ticks (start minus deadline): how many fell into each bin, on a log scale"));
}

void LatenessHistogram::setCounts(const Counts& counts)
{
    m_counts = counts;
    update();
}

void LatenessHistogram::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    const QFontMetrics fm = fontMetrics();
    const int labelHeight = fm.height();
    const QRectF plot(0, 0, width(), height() - labelHeight);
    const auto n = static_cast<int>(m_counts.size());
    const double barWidth = plot.width() / n;
    double top = 1.0;
    for (std::uint64_t c : m_counts)
        top = std::max(top, std::log10(1.0 + double(c)));
    const auto& edges = engine::TimingStatistics::kLatenessEdgesNs;
    for (int i = 0; i < n; ++i) {
        const double h = plot.height() * std::log10(1.0 + double(m_counts[std::size_t(i)])) / top;
        // Beyond one period at 1 kHz is a missed deadline there: drawn in the warning colour.
        const QColor colour = edges[std::size_t(i)] >= 1'000'000 ? QColor(200, 60, 40) : palette().highlight().color();
        p.fillRect(QRectF(i * barWidth + 1, plot.bottom() - h, barWidth - 2, h), colour);
        const std::int64_t us = edges[std::size_t(i)] / 1000;
        const QString label = us >= 1000 ? tr("%1m").arg(us / 1000) : QString::number(us);
        p.setPen(palette().windowText().color());
        p.drawText(QRectF(i * barWidth, plot.bottom(), barWidth, labelHeight), Qt::AlignCenter, label);
    }
}

StatsDock::StatsDock(QWidget* parent) : QDockWidget(tr("Run statistics"), parent)
{
    setObjectName(QStringLiteral("statsDock"));
    auto* body = new QWidget(this);
    auto* column = new QVBoxLayout(body);
    m_form = new QFormLayout;
    m_form->setRowWrapPolicy(QFormLayout::WrapLongRows);   // a long label puts its value below, never cut off
    column->addLayout(m_form);
    auto make = [&](const QString& name, const QString& tip) {
        auto* value = new QLabel(body);
        value->setTextInteractionFlags(Qt::TextSelectableByMouse);
        value->setToolTip(tip);
        value->setWordWrap(true);
        m_form->addRow(name, value);
        return value;
    };
    m_policy = make(tr("Pacing:"), tr("The scheduling the worker thread got, and what it asked for and was refused"));
    m_lateness = make(tr("Lateness:"), tr("Wake-up lateness of the ticks (start minus deadline): median, 99th and 99.9th percentile, largest"));
    m_overruns = make(tr("Missed deadlines:"), tr("Ticks that woke more than one period after their deadline; the deadlines they missed are skipped and the phase is kept"));
    m_compute = make(tr("Compute:"), tr("One pass of the pipeline without the wait for the rig: median, 99th percentile, largest"));
    m_wait = make(tr("Rig wait:"), tr("How long each tick waited for the rig's reply: median, 99th percentile, largest"));
    m_rate = make(tr("Loop rate:"), tr("Measured ticks per second against the rig's nominal rate"));
    m_jitter = make(tr("Jitter:"), tr("Standard deviation of the tick period, and its largest deviation"));
    m_dropped = make(tr("Dropped frames:"), tr("Frames the plots' queue could not take (the recording is not affected)"));
    m_step = make(tr("Tick compute:"), tr("Time one pass of the pipeline takes, mean and largest"));
    m_ticks = make(tr("Ticks:"), tr("Ticks since start"));
    m_rate->setObjectName(QStringLiteral("statLoopRate"));
    m_overruns->setObjectName(QStringLiteral("statOverruns"));
    m_dropped->setObjectName(QStringLiteral("statDropped"));
    m_policy->setObjectName(QStringLiteral("statPolicy"));
    m_lateness->setObjectName(QStringLiteral("statLateness"));
    m_histogram = new LatenessHistogram(body);
    column->addWidget(m_histogram);

    // The next run's real-time settings (rig/realtime.hpp).
    auto* settings = new QGroupBox(tr("Real time (next run)"), body);
    auto* settingsForm = new QFormLayout(settings);
    m_policyChoice = new QComboBox(settings);
    m_policyChoice->setObjectName(QStringLiteral("realTimePolicy"));
    // Narrow enough for the dock's column at 1366x768 (the lines above wrap to the same width).
    m_policyChoice->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_policyChoice->setMinimumContentsLength(12);
    m_policyChoice->addItem(tr("SCHED_FIFO (when permitted)"));
    m_policyChoice->addItem(tr("SCHED_OTHER, best nice value"));
    m_policyChoice->setToolTip(tr("SCHED_FIFO needs RLIMIT_RTPRIO or CAP_SYS_NICE; without them the worker falls back to the best nice value and says so above"));
    m_priority = new QSpinBox(settings);
    m_priority->setObjectName(QStringLiteral("realTimePriority"));
    m_priority->setRange(1, 99);
    m_priority->setToolTip(tr("SCHED_FIFO priority of the worker; the serial I/O thread runs one above"));
    m_cpu = new QSpinBox(settings);
    m_cpu->setObjectName(QStringLiteral("realTimeCpu"));
    m_cpu->setRange(-1, std::max(0, QThread::idealThreadCount() - 1));
    m_cpu->setSpecialValueText(tr("any"));
    m_cpu->setToolTip(tr("Pin the worker to this CPU"));
    m_spinTailUs = new QSpinBox(settings);
    m_spinTailUs->setObjectName(QStringLiteral("realTimeSpinTail"));
    m_spinTailUs->setRange(0, 1000);
    m_spinTailUs->setSuffix(tr(" µs"));
    m_spinTailUs->setSpecialValueText(tr("off"));
    m_spinTailUs->setToolTip(tr("Busy-wait this long before each deadline instead of sleeping: less lateness, one CPU kept busy"));
    settingsForm->addRow(tr("Policy:"), m_policyChoice);
    settingsForm->addRow(tr("Priority:"), m_priority);
    settingsForm->addRow(tr("CPU:"), m_cpu);
    m_holdCpuLatency = new QCheckBox(tr("Hold CPU wake-up latency at 0 µs"), settings);
    m_holdCpuLatency->setObjectName(QStringLiteral("realTimeHoldCpuLatency"));
    m_holdCpuLatency->setToolTip(tr("Ask the kernel (/dev/cpu_dma_latency) to keep the CPUs out of deep idle states while the run lasts: "
                                    "wake-ups come on time, at some power; needs write access to /dev/cpu_dma_latency"));
    settingsForm->addRow(tr("Spin tail:"), m_spinTailUs);
    settingsForm->addRow(QString(), m_holdCpuLatency);
    column->addWidget(settings);
    column->addStretch(1);
    // In a scroll area: on a small screen (1366x768) the dock shrinks and scrolls instead of making the
    // window taller than the screen, and its lines wrap to the dock's width instead of being cut.
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOn);   // a constant width to wrap the lines to
    scroll->setWidget(body);
    setWidget(scroll);
    setRealTimeSettings(rig::RealTimeSettings{});
    clear();
}

rig::RealTimeSettings StatsDock::realTimeSettings() const
{
    rig::RealTimeSettings s;
    s.fifo = m_policyChoice->currentIndex() == 0;
    s.priority = m_priority->value();
    s.cpu = m_cpu->value();
    s.spinTailS = 1e-6 * m_spinTailUs->value();
    s.holdCpuLatency = m_holdCpuLatency->isChecked();
    return s;
}

void StatsDock::setRealTimeSettings(const rig::RealTimeSettings& s)
{
    m_policyChoice->setCurrentIndex(s.fifo ? 0 : 1);
    m_priority->setValue(s.priority);
    m_cpu->setValue(s.cpu);
    m_spinTailUs->setValue(static_cast<int>(std::lround(s.spinTailS * 1e6)));
    m_holdCpuLatency->setChecked(s.holdCpuLatency);
}

void StatsDock::clear()
{
    for (QLabel* l : {m_policy, m_lateness, m_overruns, m_compute, m_wait, m_rate, m_jitter, m_dropped, m_step, m_ticks})
        l->setText(tr("–"));
    m_histogram->setCounts({});
}

void StatsDock::showStatistics(const engine::EngineStatistics& s)
{
    const engine::TimingStatistics& t = s.timing;
    const auto us = [](double seconds) { return localeNumber(seconds * 1e6, 'f', 0); };
    m_policy->setText(t.policy.empty() ? tr("–")
                      : t.policyProblems.empty()
                          ? QString::fromStdString(t.policy)
                          : tr("%1 (%2)").arg(QString::fromStdString(t.policy), QString::fromStdString(t.policyProblems)));
    m_lateness->setText(t.lateness.count == 0
                            ? tr("–")
                            : tr("p50 %1 µs, p99 %2 µs, p99.9 %3 µs, max %4 µs")
                                  .arg(us(t.lateness.p50S), us(t.lateness.p99S), us(t.lateness.p999S), us(t.lateness.maxS)));
    m_overruns->setText(tr("%1 (%2 ticks skipped)").arg(s.overruns).arg(t.skippedTicks));
    m_compute->setText(t.compute.count == 0 ? tr("–")
                                            : tr("p50 %1 µs, p99 %2 µs, max %3 µs").arg(us(t.compute.p50S), us(t.compute.p99S), us(t.compute.maxS)));
    m_wait->setText(t.exchangeWait.count == 0
                        ? tr("–")
                        : tr("p50 %1 µs, p99 %2 µs, max %3 µs").arg(us(t.exchangeWait.p50S), us(t.exchangeWait.p99S), us(t.exchangeWait.maxS)));
    m_histogram->setCounts(t.latenessCounts);
    const double rate = s.meanPeriodS > 0.0 ? 1.0 / s.meanPeriodS : 0.0;
    m_rate->setText(tr("%1 Hz (nominal %2 Hz)").arg(localeNumber(rate, 'f', 1), localeNumber(s.nominalPeriodS > 0.0 ? 1.0 / s.nominalPeriodS : 0.0, 'f', 0)));
    m_jitter->setText(tr("%1 µs (max %2 µs)").arg(localeNumber(s.jitterS * 1e6, 'f', 1), localeNumber(s.maxDeviationS * 1e6, 'f', 0)));
    m_dropped->setText(QString::number(s.uiDropped));
    m_step->setText(tr("%1 µs (max %2 µs)").arg(localeNumber(s.meanStepS * 1e6, 'f', 1), localeNumber(s.maxStepS * 1e6, 'f', 0)));
    m_ticks->setText(QString::number(s.ticks));
}

QString StatsDock::text() const
{
    QStringList lines;
    for (int r = 0; r < m_form->rowCount(); ++r) {
        auto* name = qobject_cast<QLabel*>(m_form->itemAt(r, QFormLayout::LabelRole)->widget());
        auto* value = qobject_cast<QLabel*>(m_form->itemAt(r, QFormLayout::FieldRole)->widget());
        lines << name->text() + QLatin1Char(' ') + value->text();
    }
    return lines.join(QLatin1Char('\n'));
}

} // namespace posicast::ui
