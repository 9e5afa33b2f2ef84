#include "ui/plots/live_plots.hpp"

#include "core/engine/pipeline.hpp"

#include "ui/form_fields.hpp"
#include "ui/plots/plot_timeline.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>

namespace posicast::ui {

namespace {
// Okabe-Ito colours: distinguishable with the common colour-vision deficiencies, on light and dark bases.
const QColor kBlue(0, 114, 178);
const QColor kOrange(230, 159, 0);
const QColor kVermillion(213, 94, 0);
const QColor kGreen(0, 158, 115);
const QColor kPurple(204, 121, 167);
const QColor kGrey(110, 110, 110);

// A placeholder until the first run sizes the history for its rig's rate.
constexpr std::size_t kInitialCapacity = 1000;
} // namespace

LivePlots::LivePlots(QWidget* parent)
    : QWidget(parent), m_history(kInitialCapacity, 0), m_timeline(new PlotTimeline(this))
{
    setObjectName(QStringLiteral("livePlots"));
    auto* controls = new QHBoxLayout;
    auto* windowLabel = new QLabel(tr("&Window:"), this);
    m_window = new QComboBox(this);
    m_window->setObjectName(QStringLiteral("plotWindow"));
    for (int seconds : {5, 10, 20, 30, 60})
        m_window->addItem(tr("%n s", "plot window length", seconds), seconds);
    m_window->setCurrentIndex(1);
    windowLabel->setBuddy(m_window);
    m_window->setToolTip(tr("How much time the live plots show"));
    connect(m_window, &QComboBox::currentIndexChanged, this,
            [this](int i) { m_timeline->setWindowSeconds(m_window->itemData(i).toDouble()); });

    m_live = new QToolButton(this);
    m_live->setObjectName(QStringLiteral("plotLive"));
    m_live->setCheckable(true);
    m_live->setChecked(true);
    m_live->setText(tr("Live"));
    m_live->setToolButtonStyle(Qt::ToolButtonTextOnly);
    m_live->setToolTip(tr("Live: the plots follow the newest data. Unchecked: paused to zoom (wheel, +/-), pan "
                          "(drag, arrow keys) and read values with the crosshair while the rig keeps running. "
                          "Double-click a plot or press End to return to live."));
    connect(m_live, &QToolButton::toggled, m_timeline, &PlotTimeline::setLive);
    connect(m_timeline, &PlotTimeline::liveChanged, m_live, &QToolButton::setChecked);
    auto* hint = new QLabel(tr("Wheel: zoom · drag: pan · double-click: live"), this);
    hint->setForegroundRole(QPalette::PlaceholderText);

    controls->addWidget(windowLabel);
    controls->addWidget(m_window);
    controls->addWidget(m_live);
    controls->addSpacing(12);
    controls->addWidget(hint);
    controls->addStretch();

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->setSpacing(2);
    layout->addLayout(controls);
    const QStringList titles = {tr("Position"), tr("Acceleration"), tr("Estimates A, B"),
                                tr("Delayed input T, K1")};
    for (const QString& title : titles) {
        auto* plot = new TimePlot(&m_history, m_timeline, this);
        plot->setTitle(title);
        m_plots.push_back(plot);
        layout->addWidget(plot, 1);
    }
    m_plots[0]->setObjectName(QStringLiteral("positionPlot"));
    m_plots[1]->setObjectName(QStringLiteral("accelerationPlot"));
    m_plots[2]->setObjectName(QStringLiteral("estimatesPlot"));
    m_plots[3]->setObjectName(QStringLiteral("delayPlot"));
    m_plots[1]->setUnit(tr("g"));
    // Where the shaped reference drove the loop, on the position plot (seed 001's on/off comparison).
    m_plots[0]->setShading(engine::kShaperOn, QColor(0, 158, 115, 34), tr("shaper on"));
    startRun(engine::FrameLayout{1000.0, {}});
}

void LivePlots::setWindowSeconds(double seconds)
{
    selectItemWithData(m_window, static_cast<int>(std::lround(seconds)));
    m_timeline->setWindowSeconds(seconds);
}

void LivePlots::startRun(const engine::FrameLayout& layout, RigTraits traits)
{
    const double rate = layout.sampleRateHz > 0.0 ? layout.sampleRateHz : 1000.0;
    const auto capacity = static_cast<std::size_t>(std::ceil(kHistorySeconds * rate));
    if (capacity != m_history.capacity())
        m_history = SampleHistory(capacity, layout.channels.size());
    else
        m_history.reset(layout.channels.size());
    m_timeline->setSampleRate(rate);
    m_timeline->restart();
    m_tripEndsMeasurement = traits.tripEndsMeasurement;
    m_events.clear();
    for (TimePlot* plot : m_plots)
        plot->setMarkers({});

    namespace ch = engine::channel;
    auto at = [&layout](const char* name) { return layout.indexOf(name); };
    m_measuredChannels = 0;
    for (std::size_t c = 0; c < layout.channels.size() && c < 32; ++c) {
        const std::string& key = layout.channels[c].name;
        const bool pipelineOwn = c < engine::kFirstRigChannel;
        if (!pipelineOwn || key == ch::kPosition || key == ch::kAcceleration || key == ch::kOutput)
            m_measuredChannels |= 1u << c;
    }
    const int payload = traits.separateOutput ? at(ch::kOutput) : -1;
    const int y = at(ch::kPosition);
    m_plots[0]->setUnit(y >= 0 ? QString::fromStdString(layout.channels[static_cast<std::size_t>(y)].unit) : QString());
    m_plots[0]->setSeries({{tr("reference r"), at(ch::kReference), kGrey, Qt::DashLine},
                           {tr("shaped r"), at(ch::kShapedReference), kOrange, Qt::SolidLine},
                           {tr("measured y"), at(ch::kPosition), kBlue, Qt::SolidLine},
                           {tr("payload"), payload, kGreen, Qt::SolidLine}});
    // The desired acceleration (seed 000 Eq. 19, of the unshaped r) has spikes ten times the measured one:
    // the axis fits the measured, and the context menu can fit the desired too.
    m_plots[1]->setSeries({{tr("desired"), traits.desiredAcceleration ? at(ch::kDesiredAcceleration) : -1, kOrange,
                            Qt::DashLine, false},
                           {tr("measured"), at(ch::kAcceleration), kBlue, Qt::SolidLine}});
    m_plots[2]->setSeries({{tr("A"), at(ch::kEstimateA), kBlue, Qt::SolidLine},
                           {tr("B [s]"), at(ch::kEstimateB), kVermillion, Qt::DashLine}});
    m_plots[3]->setSeries({{tr("T [s]"), at(ch::kDelay), kBlue, Qt::SolidLine},
                           {tr("K1"), at(ch::kGainK1), kPurple, Qt::DashLine}});
}

void LivePlots::append(const engine::Frame& frame) noexcept
{
    // After the emergency stop a simulation still measures; a rig whose trip ends its measurements does not.
    const bool measuredAfterTrip = (frame.flags & engine::kEmergencyStop) && !m_tripEndsMeasurement;
    if (!(frame.flags & engine::kRigFault) || measuredAfterTrip) {
        m_history.append(frame);
        return;
    }
    engine::Frame unmeasured = frame;
    for (std::uint32_t c = 0; c < unmeasured.channelCount; ++c)
        if (m_measuredChannels & (1u << c))
            unmeasured.values[c] = std::nan("");
    m_history.append(unmeasured);
}

void LivePlots::addEvent(std::uint64_t tick, const QString& label, const QColor& colour)
{
    m_events.push_back({tick, label, colour});
    std::vector<PlotMarker> markers;
    for (const PlotEvent& e : m_events)
        markers.push_back({e.tick, e.colour, e.label});
    for (TimePlot* plot : m_plots)
        plot->setMarkers(markers);
}

void LivePlots::setDelayedInputShown(bool shown) { m_plots[3]->setVisible(shown); }

void LivePlots::refresh()
{
    if (!m_history.empty())
        m_timeline->setNewestTick(m_history.lastTick());
    // Paused, the view does not move: the timeline's own signals repaint on zoom, pan and crosshair.
    if (!m_timeline->isLive())
        return;
    for (TimePlot* plot : m_plots)
        if (plot->isVisible())
            plot->update();
}

} // namespace posicast::ui
