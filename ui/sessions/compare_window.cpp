#include "ui/sessions/compare_window.hpp"

#include "core/engine/frame.hpp"
#include "ui/channel_labels.hpp"
#include "ui/form_fields.hpp"
#include "ui/plots/plot_timeline.hpp"
#include "ui/plots/time_plot.hpp"
#include "ui/sessions/filter_controls.hpp"
#include "ui/sessions/session_summary.hpp"
#include "ui/workbench/workbench.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace posicast::ui {

namespace {
constexpr std::int64_t kMostFrames = 400000;   // longer comparisons are drawn from every k-th sample
namespace ch = engine::channel;
const QColor kColourA(0, 114, 178);
const QColor kColourB(230, 159, 0);
const QColor kGrey(110, 110, 110);

// History channels: the reference of A, the measured channel of A and B, the acceleration of A and B.
enum Channel { kRefA, kMeasuredA, kMeasuredB, kAccA, kAccB, kChannelCount };

QString legendOf(const char* letter, const storage::SessionSummary& s)
{
    const QString started = QString::fromStdString(s.startedUtc);
    const QString time = started.size() >= 19 ? started.mid(11, 8) : started;   // "YYYY-MM-DDTHH:MM:SS..."
    return CompareWindow::tr("%1: %2 (#%3, %4)").arg(QLatin1String(letter), QString::fromStdString(s.name)).arg(s.id).arg(time);
}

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
    return std::isnan(v) ? QStringLiteral("–") : QLocale().toString(v, 'f', decimals);
}

// The reference kind a session's steps were not measured for, as the interface names it ("sine sweep").
QString referenceText(const std::string& kindName)
{
    const QString name = QString::fromStdString(kindName);
    const auto kind = engine::parseReferenceKind(name);
    return kind ? referenceProgramText(*kind) : name;
}
} // namespace

CompareWindow::CompareWindow(const QString& databasePath, qint64 sessionA, qint64 sessionB, QWidget* parent)
    : QWidget(parent), m_history(1, kChannelCount)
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
    m_legendA = legendOf("A", m_a->summary());
    m_legendB = legendOf("B", m_b->summary());
    auto* header = new QLabel(tr("<span style='color:%1'>■</span> <b>%2</b>: %3, %4<br><span style='color:%5'>■</span> <b>%6</b>: %7, %8")
                                  .arg(kColourA.name(), m_legendA.toHtmlEscaped(), QString::fromStdString(m_a->summary().startedUtc),
                                       shaperSummary(m_a->summary()).toHtmlEscaped())
                                  .arg(kColourB.name(), m_legendB.toHtmlEscaped(), QString::fromStdString(m_b->summary().startedUtc),
                                       shaperSummary(m_b->summary()).toHtmlEscaped()));
    header->setWordWrap(true);
    layout->addWidget(header);

    m_timeline = new PlotTimeline(this);
    m_timeline->setSampleRate(m_a->summary().sampleRateHz);
    for (const QString& title : {tr("Position, aligned at the first step"), tr("Acceleration")}) {
        auto* plot = new TimePlot(&m_history, m_timeline, this);
        plot->setTitle(title);
        plot->setPlaceholderText(tr("Nothing recorded here"));
        plot->setMinimumHeight(200);
        m_plots.push_back(plot);
        layout->addWidget(plot, 1);
    }

    // The channels both sessions have in the unit of A's measured one: what can be measured and compared.
    m_channel = new QComboBox;
    m_channel->setObjectName(QStringLiteral("measuredChannel"));
    m_channel->setToolTip(tr("The channel the position plot draws and the metrics measure"));
    const std::string defaultChannel = storage::measuredChannel(*m_a);
    const std::string unit = m_a->signalList()[static_cast<std::size_t>(m_a->signalIndex(defaultChannel))].unit;
    for (const storage::SignalInfo& info : m_a->signalList())
        if (info.unit == unit && m_b->signalIndex(info.name) >= 0 && info.name != ch::kReference && info.name != ch::kShapedReference)
            m_channel->addItem(tr("%1 (%2)").arg(channelText(info.label, info.name),
                                                 QString::fromStdString(info.name)),
                               QString::fromStdString(info.name));
    m_channel->setCurrentIndex(std::max(0, m_channel->findData(QString::fromStdString(defaultChannel))));
    connect(m_channel, &QComboBox::currentIndexChanged, this, &CompareWindow::refresh);
    auto* channelLabel = new QLabel(tr("&Measured:"));
    channelLabel->setBuddy(m_channel);

    m_filter = new FilterControls(std::min(m_a->summary().sampleRateHz, m_b->summary().sampleRateHz));
    connect(m_filter, &FilterControls::changed, this, &CompareWindow::refresh);
    auto* options = new QHBoxLayout;
    options->addWidget(channelLabel);
    options->addWidget(m_channel);
    options->addSpacing(12);
    options->addWidget(m_filter);
    options->addStretch(1);
    layout->addLayout(options);

    m_tableTitle = new QLabel;
    layout->addWidget(m_tableTitle);
    m_table = new QTableWidget(5, 3);
    m_table->setHorizontalHeaderLabels({m_legendA, m_legendB, tr("B / A")});
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
    m_table->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    layout->addWidget(m_table);
    m_stepsNote = new QLabel;
    m_stepsNote->setObjectName(QStringLiteral("stepsNotMeasured"));
    m_stepsNote->setWordWrap(true);
    m_stepsNote->hide();
    layout->addWidget(m_stepsNote);
    m_status = new QLabel;
    m_status->setWordWrap(true);
    layout->addWidget(m_status);
    resize(1100, 800);
    refresh();
}

CompareWindow::~CompareWindow() = default;

CompareWindow* CompareWindow::open(const QString& databasePath, qint64 sessionA, qint64 sessionB)
{
    auto* window = new CompareWindow(databasePath, sessionA, sessionB);
    window->setAttribute(Qt::WA_DeleteOnClose);
    window->show();
    return window;
}

QString CompareWindow::measuredChannel() const
{
    return m_channel ? m_channel->currentData().toString() : QString();
}

void CompareWindow::setMeasuredChannel(const QString& channel)
{
    if (m_channel)
        selectItemWithData(m_channel, channel);
}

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
    const std::string measured = measuredChannel().toStdString();
    storage::MetricsWindow window;
    window.accelerationFilter = filter;
    window.measured = measured;
    try {
        m_metricsA = storage::sessionMetrics(*m_a, window);
        m_metricsB = storage::sessionMetrics(*m_b, window);

        // One history on A's ticks, t = 0 at the alignment; B's samples go to the nearest of A's ticks.
        const std::int64_t alignA = alignmentTick(*m_a);
        const std::int64_t alignB = alignmentTick(*m_b);
        const double rateA = m_a->summary().sampleRateHz;
        const double rateB = m_b->summary().sampleRateHz;
        const auto toA = [&](std::int64_t tickB) {
            return static_cast<std::int64_t>(std::llround(static_cast<double>(tickB - alignB) * rateA / rateB));
        };
        const std::int64_t lead = std::max(alignA - m_a->firstTick(), -toA(m_b->firstTick()));
        const std::int64_t length = lead + std::max(m_a->endTick() - alignA, toA(m_b->endTick()));
        const std::int64_t stride = std::max<std::int64_t>(1, (length + kMostFrames - 1) / kMostFrames);
        const auto frames = static_cast<std::size_t>((length + stride - 1) / stride);
        std::vector<std::array<double, kChannelCount>> values(frames);
        for (auto& v : values)
            v.fill(std::nan(""));
        const auto fill = [&](const storage::SessionReader& r, const char* name, int channel, bool filtered, bool isA) {
            const int index = r.signalIndex(name);
            if (index < 0)
                return;
            storage::Series s = r.samples(index, r.firstTick(), r.endTick());
            if (filtered && filter)
                s.values = control::zeroPhaseFilter(*filter, s.values);
            for (std::size_t i = 0; i < s.ticks.size(); ++i) {
                const std::int64_t at = lead + (isA ? s.ticks[i] - alignA : toA(s.ticks[i]));
                if (at >= 0 && at < length && at % stride == 0)
                    values[static_cast<std::size_t>(at / stride)][static_cast<std::size_t>(channel)] = s.values[i];
            }
        };
        fill(*m_a, ch::kReference, kRefA, false, true);
        fill(*m_a, measured.c_str(), kMeasuredA, false, true);
        fill(*m_b, measured.c_str(), kMeasuredB, false, false);
        fill(*m_a, ch::kAcceleration, kAccA, true, true);
        fill(*m_b, ch::kAcceleration, kAccB, true, false);
        if (m_history.capacity() != frames)
            m_history = SampleHistory(std::max<std::size_t>(1, frames), kChannelCount);
        else
            m_history.reset(kChannelCount);
        engine::Frame frame;
        frame.channelCount = kChannelCount;
        for (std::size_t j = 0; j < frames; ++j) {
            frame.tick = j * static_cast<std::uint64_t>(stride);
            std::copy(values[j].begin(), values[j].end(), frame.values.begin());
            m_history.append(frame);
        }
        m_timeline->setTimeOffsetSeconds(static_cast<double>(lead) / rateA);
        m_timeline->setMaximumWindowSeconds(std::max(PlotTimeline::kMaxWindowS, static_cast<double>(length) / rateA));
        m_timeline->setWindowSeconds(static_cast<double>(length) / rateA);
        m_timeline->setNewestTick(static_cast<std::uint64_t>(std::max<std::int64_t>(0, length - 1)));
        m_timeline->goLive();

        const auto unitOf = [this](const std::string& channel) {
            const int index = m_a->signalIndex(channel);
            return index < 0 ? QString() : QString::fromStdString(m_a->signalList()[static_cast<std::size_t>(index)].unit);
        };
        const QString filteredText = filter ? tr(" (filtered)") : QString();
        m_plots[0]->setUnit(unitOf(measured));
        m_plots[0]->setSeries({{tr("reference (A)"), kRefA, kGrey, Qt::DashLine},
                               {m_legendA, kMeasuredA, kColourA, Qt::SolidLine},
                               {m_legendB, kMeasuredB, kColourB, Qt::SolidLine}});
        m_plots[1]->setUnit(unitOf(ch::kAcceleration));
        m_plots[1]->setSeries({{m_legendA + filteredText, kAccA, kColourA, Qt::SolidLine},
                               {m_legendB + filteredText, kAccB, kColourB, Qt::SolidLine}});
    } catch (const storage::DatabaseError& e) {
        // A damaged chunk: nothing is drawn or compared, and the status names its time range.
        m_status->setText(QString::fromUtf8(e.what()));
        return;
    } catch (const std::invalid_argument& e) {
        m_status->setText(QString::fromUtf8(e.what()));
        return;
    }

    // The first step of each session, measured as `posicast-cli run` and `sessions show` measure it.
    const auto unitOf = [this](const std::string& channel) {
        const int index = m_a->signalIndex(channel);
        return index < 0 ? QString() : QString::fromStdString(m_a->signalList()[static_cast<std::size_t>(index)].unit);
    };
    const QString acc = unitOf(ch::kAcceleration);
    const bool neitherHasSteps = !m_metricsA.stepsNotMeasured.empty() && !m_metricsB.stepsNotMeasured.empty();
    m_tableTitle->setText(neitherHasSteps ? tr("Measured on %1; neither reference has steps").arg(m_channel->currentText())
                                          : tr("The first step of each, measured on %1; settling within ±%2 % of the step")
                                                .arg(m_channel->currentText(), QLocale().toString(100.0 * window.options.settlingBand)));
    m_table->setVerticalHeaderLabels({tr("Overshoot [%]"),
                                      tr("Settling time (%1 % band) [s]").arg(QLocale().toString(100.0 * window.options.settlingBand)),
                                      tr("Residual RMS after %1 s [%2]").arg(QLocale().toString(window.options.residualWindow)).arg(unitOf(measured)),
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
    constexpr int kStepRows = 3;   // the first step's; the acceleration rows after them are the record's
    // An excitation's reference has no steps: its step cells say so instead of a number.
    const control::ResponseMetrics* const metricsOf[2] = {&m_metricsA, &m_metricsB};
    const auto noSteps = [&](int c) { return c < 2 && !metricsOf[c]->stepsNotMeasured.empty(); };
    for (int r = 0; r < 5; ++r)
        for (int c = 0; c < 3; ++c) {
            // A settling time of NaN means the output was still outside the band when the record ended.
            const bool unsettled = r == 1 && c < 2 && std::isnan(rows[r][c]);
            QString text = unsettled ? tr("not settled") : number(rows[r][c], c == 2 ? 3 : decimals[r]);
            if (r < kStepRows && noSteps(c))
                text = tr("no steps: %1 (excitation)").arg(referenceText(metricsOf[c]->stepsNotMeasured));
            else if (r < kStepRows && c == 2 && (noSteps(0) || noSteps(1)))
                text = number(std::nan(""), 0);
            auto* item = new QTableWidgetItem(text);
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            m_table->setItem(r, c, item);
        }
    QStringList notes;
    for (int c = 0; c < 2; ++c)
        if (noSteps(c))
            notes << tr("%1 has no steps: its reference is a %2, an excitation, and overshoot, settling and residual RMS "
                        "do not apply to it. What applies is its identification: Open in Calibrate in the session "
                        "browser, or Tools ▸ Calibrate…")
                         .arg(c == 0 ? m_legendA : m_legendB, referenceText(metricsOf[c]->stepsNotMeasured));
    m_stepsNote->setText(notes.join(QLatin1Char('\n')));
    m_stepsNote->setVisible(!notes.isEmpty());
}

QString CompareWindow::stepsNote() const
{
    return m_stepsNote && !m_stepsNote->isHidden() ? m_stepsNote->text() : QString();
}

} // namespace posicast::ui
