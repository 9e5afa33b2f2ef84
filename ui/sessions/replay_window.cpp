#include "ui/sessions/replay_window.hpp"

#include "core/control/shaper_registry.hpp"
#include "core/engine/experiment.hpp"
#include "core/engine/frame.hpp"
#include "ui/channel_labels.hpp"
#include "ui/form_fields.hpp"
#include "ui/plots/plot_timeline.hpp"
#include "ui/plots/time_plot.hpp"
#include "ui/sessions/filter_controls.hpp"
#include "ui/sessions/session_export.hpp"
#include "ui/sessions/session_summary.hpp"
#include "ui/workbench/workbench.hpp"

#include <QComboBox>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QHBoxLayout>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QMouseEvent>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>

namespace posicast::ui {

namespace {
constexpr int kOverviewColumns = 2000;            // min/max columns of a view too long to read sample by sample
constexpr std::int64_t kSampleReadLimit = 400000; // longer views are drawn from the chunk overview
constexpr double kFilterMarginS = 1.0;            // extra record each side, so the filter's edges fall outside

// Okabe-Ito colours, as the live plots use them.
const QColor kPalette[] = {QColor(110, 110, 110), QColor(230, 159, 0), QColor(0, 114, 178), QColor(0, 158, 115),
                           QColor(213, 94, 0),    QColor(204, 121, 167), QColor(86, 180, 233), QColor(0, 0, 0)};

// A slider that jumps to where it is clicked (the default steps a page towards it), then drags from there.
class JumpSlider : public QSlider {
public:
    using QSlider::QSlider;

protected:
    void mousePressEvent(QMouseEvent* event) override
    {
        if (event->button() == Qt::LeftButton) {
            QStyleOptionSlider option;
            initStyleOption(&option);
            const QRect handle = style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, this);
            if (!handle.contains(event->position().toPoint())) {
                const QRect groove = style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderGroove, this);
                const int x = static_cast<int>(event->position().x()) - groove.x() - handle.width() / 2;
                setValue(QStyle::sliderValueFromPosition(minimum(), maximum(), x, groove.width() - handle.width(),
                                                         option.upsideDown));
            }
        }
        QSlider::mousePressEvent(event);
    }
};

namespace ch = engine::channel;

QColor eventColor(const std::string& kind)
{
    if (kind == storage::event_kind::kFault)
        return QColor(200, 0, 0);
    if (kind == storage::event_kind::kNote)
        return QColor(90, 90, 90);
    if (kind == storage::event_kind::kShaperToggled)
        return QColor(0, 140, 0);
    return QColor(160, 100, 0);
}
} // namespace

QString describeEvent(const storage::Event& event)
{
    // Stored keys and values stay as recorded (stable across languages); what people read is translated.
    const QJsonObject p = QJsonDocument::fromJson(QByteArray::fromStdString(event.payloadJson)).object();
    const std::string& k = event.kind;
    namespace ek = storage::event_kind;
    const QLocale locale;
    if (k == ek::kShaperToggled)
        return p.value(QStringLiteral("on")).toBool() ? ReplayWindow::tr("shaper on") : ReplayWindow::tr("shaper off");
    if (k == ek::kMethodChanged) {
        const QString name = p.value(QStringLiteral("method")).toString();
        const auto method = control::parseShaperMethod(name.toStdString());
        return ReplayWindow::tr("method: %1")
            .arg(method ? QCoreApplication::translate("posicast::control", control::shaperMethodInfo(*method).label.data()) : name);
    }
    if (k == ek::kParameterChanged) {
        const QString name = p.value(QStringLiteral("name")).toString();
        const double value = p.value(QStringLiteral("value")).toDouble();
        if (name == QLatin1String("adaptive_start_s"))
            return ReplayWindow::tr("adaptation from t = %1 s").arg(locale.toString(value, 'g', 4));
        if (name == QLatin1String("wn"))
            return ReplayWindow::tr("ωn = %1 rad/s").arg(locale.toString(value, 'g', 4));
        if (name == QLatin1String("zeta"))
            return ReplayWindow::tr("ζ = %1").arg(locale.toString(value, 'g', 4));
        return ReplayWindow::tr("%1 = %2").arg(name, locale.toString(value, 'g', 6));
    }
    if (k == ek::kEstimatesFrozen)
        return p.value(QStringLiteral("frozen")).toBool() ? ReplayWindow::tr("estimates frozen")
                                                          : ReplayWindow::tr("estimates released");
    if (k == ek::kReferenceProgram) {
        // One reading for every spelling a version wrote ("square" / "square_wave", "setpoints" / "set_points").
        const QString program = p.value(QStringLiteral("program")).toString();
        const auto kind = engine::parseReferenceKind(program);
        const QString text = kind ? referenceProgramText(*kind) : program;
        if (p.contains(QStringLiteral("fromSession")))
            return ReplayWindow::tr("program: %1 from session %2").arg(text).arg(p.value(QStringLiteral("fromSession")).toInteger());
        return ReplayWindow::tr("program: %1").arg(text);
    }
    if (k == ek::kExcitation) {
        const QString name = p.value(QStringLiteral("excitation")).toString();
        const auto kind = ident::parseExcitationKind(name.toStdString());
        const auto number = [&](const char* key) { return locale.toString(p.value(QLatin1String(key)).toDouble(), 'g', 4); };
        return ReplayWindow::tr("excitation: %1, %2 to %3 Hz, %4 s, amplitude %5")
            .arg(kind ? referenceProgramText(engine::referenceKind(*kind)) : name, number("fromHz"), number("toHz"),
                 number("durationS"), number("amplitude"));
    }
    if (k == ek::kNote)
        return ReplayWindow::tr("note: %1").arg(p.value(QStringLiteral("text")).toString());
    if (k == ek::kFault)
        return ReplayWindow::tr("fault: %1").arg(p.value(QStringLiteral("message")).toString());
    if (k == ek::kTiming)
        return ReplayWindow::tr("timing of the run");
    // A kind this version does not know (a newer session): its key in words, and what it carries.
    return ReplayWindow::tr("%1 (%2)").arg(QString::fromStdString(k).replace(QLatin1Char('_'), QLatin1Char(' ')),
                                          QString::fromStdString(event.payloadJson));
}

// One plot of the replay: the channels it draws, which of them fit its y axis, which are shown.
struct ReplayWindow::Group {
    QString title;
    std::vector<int> channels;
    std::vector<bool> inScale;
    std::vector<bool> shown;
    TimePlot* plot = nullptr;
};

ReplayWindow::ReplayWindow(const QString& databasePath, qint64 sessionId, QWidget* parent)
    : QWidget(parent), m_history(1, 0)
{
    setWindowTitle(tr("Replay session %1").arg(sessionId));
    try {
        m_reader = std::make_unique<storage::SessionReader>(databasePath.toStdString(), sessionId,
                                                            storage::Database::Mode::ReadOnlyLive);
    } catch (const std::exception& e) {
        m_error = tr("Cannot replay session %1: %2").arg(sessionId).arg(QString::fromUtf8(e.what()));
        auto* layout = new QVBoxLayout(this);
        auto* label = new QLabel(m_error);
        label->setWordWrap(true);
        layout->addWidget(label);
        return;
    }
    const auto& s = m_reader->summary();
    setWindowTitle(tr("Replay: %1 (session %2)").arg(QString::fromStdString(s.name)).arg(s.id));
    buildUi();
    seek(std::min(m_windowS, durationS()));
}

ReplayWindow::~ReplayWindow() = default;

ReplayWindow* ReplayWindow::open(const QString& databasePath, qint64 sessionId)
{
    auto* window = new ReplayWindow(databasePath, sessionId);
    window->setAttribute(Qt::WA_DeleteOnClose);
    window->show();
    return window;
}

void ReplayWindow::buildPlots()
{
    const auto& channels = m_reader->signalList();
    const auto index = [this](const char* name) { return m_reader->signalIndex(name); };
    std::vector<bool> placed(channels.size(), false);
    if (const int flags = index(storage::kFlagsSignal); flags >= 0)
        placed[static_cast<std::size_t>(flags)] = true;
    // A rig channel that repeats a pipeline channel (the arm's "out" is its y; the pendulum's "p" is its
    // "out") is not drawn twice.
    for (std::size_t i = 0; i < channels.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (!placed[j] && !channels[i].label.empty() && channels[i].label == channels[j].label && channels[i].unit == channels[j].unit)
                placed[i] = true;
    const auto add = [&](const QString& title, std::vector<std::pair<int, bool>> wanted, bool shown) {
        Group g;
        g.title = title;
        for (const auto& [signal, inScale] : wanted)
            if (signal >= 0 && !placed[static_cast<std::size_t>(signal)]) {
                placed[static_cast<std::size_t>(signal)] = true;
                g.channels.push_back(signal);
                g.inScale.push_back(inScale);
                g.shown.push_back(shown);
            }
        if (!g.channels.empty())
            m_groups.push_back(std::move(g));
    };
    namespace ch = engine::channel;
    add(tr("Position"), {{index(ch::kReference), true}, {index(ch::kShapedReference), true}, {index(ch::kPosition), true},
                         {index(ch::kOutput), true}}, true);
    // The desired acceleration (seed 000 Eq. 19, of the unshaped r) spikes far beyond the measured one:
    // the axis fits the measured; the plot's menu fits the desired too.
    add(tr("Acceleration"), {{index(ch::kAcceleration), true}, {index(ch::kDesiredAcceleration), false}}, true);
    std::vector<std::pair<int, bool>> command{{index(ch::kCommand), true}};
    if (const int u = index(ch::kCommand); u >= 0)
        for (std::size_t i = 0; i < channels.size(); ++i)
            if (!placed[i] && static_cast<int>(i) != u && channels[i].unit == channels[static_cast<std::size_t>(u)].unit)
                command.emplace_back(static_cast<int>(i), true);
    add(tr("Command"), command, true);
    add(tr("Estimates A, B"), {{index(ch::kEstimateA), true}, {index(ch::kEstimateB), true}}, false);
    add(tr("Estimated mode ωn, ζ"), {{index(ch::kNaturalFrequency), true}, {index(ch::kDamping), true}}, false);
    add(tr("Delayed input T, K1"), {{index(ch::kDelay), true}, {index(ch::kGainK1), true}}, false);
    // The rig's own channels, one plot per unit.
    std::vector<std::string> units;
    for (std::size_t i = 0; i < channels.size(); ++i)
        if (!placed[i] && std::find(units.begin(), units.end(), channels[i].unit) == units.end())
            units.push_back(channels[i].unit);
    for (const std::string& unit : units) {
        std::vector<std::pair<int, bool>> wanted;
        QStringList labels;
        for (std::size_t i = 0; i < channels.size(); ++i)
            if (!placed[i] && channels[i].unit == unit) {
                wanted.emplace_back(static_cast<int>(i), true);
                labels << channelText(channels[i].label, channels[i].name);
            }
        add(labels.join(QStringLiteral(", ")), wanted, false);
    }
    // The history holds the channels, then the filtered trace of the measured acceleration.
    if (const int acc = index(ch::kAcceleration); acc >= 0 && channels.size() < engine::kMaxFrameChannels)
        m_filteredSignals.push_back(acc);

    std::vector<PlotMarker> markers;
    for (const storage::Event& e : m_reader->events())
        if (e.kind != storage::event_kind::kTiming)
            markers.push_back({static_cast<std::uint64_t>(e.tick - m_reader->firstTick()), eventColor(e.kind), describeEvent(e)});
    for (Group& g : m_groups) {
        g.plot = new TimePlot(&m_history, m_timeline, this);
        g.plot->setTitle(g.title);
        g.plot->setPlaceholderText(tr("Nothing recorded here"));
        g.plot->setMarkers(markers);
        std::vector<QString> groupUnits;
        for (int signal : g.channels) {
            const QString unit = QString::fromStdString(channels[static_cast<std::size_t>(signal)].unit);
            if (std::find(groupUnits.begin(), groupUnits.end(), unit) == groupUnits.end())
                groupUnits.push_back(unit);
        }
        QStringList unitText;
        for (const QString& unit : groupUnits)
            unitText << (unit.isEmpty() ? QStringLiteral("1") : unit);   // 1: dimensionless
        g.plot->setUnit(unitText.join(QStringLiteral(", ")));
        g.plot->setProperty("mixedUnits", groupUnits.size() > 1);
        g.plot->setMinimumHeight(120);
        m_plots.push_back(g.plot);
    }
}

void ReplayWindow::applySeries()
{
    const auto& channels = m_reader->signalList();
    const bool filtered = m_loadedFiltered;
    int colour = 0;
    for (Group& g : m_groups) {
        std::vector<PlotSeries> series;
        const bool mixed = g.plot->property("mixedUnits").toBool();
        for (std::size_t k = 0; k < g.channels.size(); ++k) {
            const storage::SignalInfo& info = channels[static_cast<std::size_t>(g.channels[k])];
            QString name = channelText(info.label, info.name);
            if (mixed)
                name = tr("%1 [%2]").arg(name, info.unit.empty() ? QStringLiteral("1") : QString::fromStdString(info.unit));
            const QColor c = kPalette[colour++ % std::size(kPalette)];
            const Qt::PenStyle style = info.name == engine::channel::kReference || !g.inScale[k] ? Qt::DashLine : Qt::SolidLine;
            const auto f = std::find(m_filteredSignals.begin(), m_filteredSignals.end(), g.channels[k]);
            if (filtered && f != m_filteredSignals.end()) {
                // The raw trace stays, lighter, under the filtered one.
                QColor light = c;
                light.setAlpha(90);
                series.push_back({tr("%1 (raw)").arg(name), g.channels[k], light, style, g.inScale[k], bool(g.shown[k])});
                series.push_back({tr("%1 (filtered)").arg(name),
                                  static_cast<int>(channels.size() + static_cast<std::size_t>(f - m_filteredSignals.begin())),
                                  c.darker(130), Qt::SolidLine, g.inScale[k], bool(g.shown[k])});
            } else {
                series.push_back({name, g.channels[k], c, style, g.inScale[k], bool(g.shown[k])});
            }
        }
        g.plot->setSeries(std::move(series));
    }
}

void ReplayWindow::updatePlotVisibility()
{
    for (const Group& g : m_groups)
        g.plot->setVisible(std::find(g.shown.begin(), g.shown.end(), true) != g.shown.end());
}

void ReplayWindow::buildUi()
{
    const auto& s = m_reader->summary();
    m_timeline = new PlotTimeline(this);
    m_timeline->setSampleRate(s.sampleRateHz);
    m_timeline->setMaximumWindowSeconds(std::max(PlotTimeline::kMaxWindowS, durationS()));
    m_timeline->setWindowSeconds(m_windowS);
    buildPlots();
    connect(m_timeline, &PlotTimeline::viewChanged, this, &ReplayWindow::refresh);

    auto* plots = new QVBoxLayout;
    plots->setSpacing(2);
    for (TimePlot* p : m_plots)
        plots->addWidget(p, 1);

    m_channels = new QListWidget;
    m_channels->setToolTip(tr("The recorded channels: tick one to plot it"));
    for (std::size_t gi = 0; gi < m_groups.size(); ++gi)
        for (std::size_t k = 0; k < m_groups[gi].channels.size(); ++k) {
            const storage::SignalInfo& info = m_reader->signalList()[static_cast<std::size_t>(m_groups[gi].channels[k])];
            auto* item = new QListWidgetItem(tr("%1 [%2] (%3)").arg(channelText(info.label, info.name),
                                                                    info.unit.empty() ? QStringLiteral("1") : QString::fromStdString(info.unit),
                                                                    QString::fromStdString(info.name)));
            item->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled);
            item->setCheckState(m_groups[gi].shown[k] ? Qt::Checked : Qt::Unchecked);
            item->setData(Qt::UserRole, QString::fromStdString(info.name));
            m_channels->addItem(item);
        }
    connect(m_channels, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        setChannelShown(item->data(Qt::UserRole).toString(), item->checkState() == Qt::Checked);
    });

    m_events = new QListWidget;
    m_events->setToolTip(tr("Double-click an event to move the playhead there"));
    for (const storage::Event& e : m_reader->events()) {
        if (e.kind == storage::event_kind::kTiming)
            continue;   // in the summary
        const double t = static_cast<double>(e.tick - m_reader->firstTick()) / s.sampleRateHz;
        auto* item = new QListWidgetItem(tr("%1 s  %2").arg(QLocale().toString(t, 'f', 3), describeEvent(e)));
        item->setData(Qt::UserRole, t);
        item->setForeground(eventColor(e.kind));
        m_events->addItem(item);
    }
    connect(m_events, &QListWidget::itemDoubleClicked, this,
            [this](QListWidgetItem* item) { seek(item->data(Qt::UserRole).toDouble() + 0.5 * m_windowS); });

    m_slider = new JumpSlider(Qt::Horizontal);
    m_slider->setObjectName(QStringLiteral("replaySlider"));
    m_slider->setRange(0, static_cast<int>(std::ceil(durationS() * 100.0))); // 10 ms steps
    m_slider->setToolTip(tr("The playhead: click to jump, drag to scrub"));
    connect(m_slider, &QSlider::valueChanged, this, [this](int v) { seek(v / 100.0); });
    m_play = new QPushButton(tr("&Play"));
    m_play->setCheckable(true);
    m_play->setShortcut(Qt::Key_Space);
    connect(m_play, &QPushButton::toggled, this, &ReplayWindow::setPlaying);
    m_speedBox = new QComboBox;
    m_speedBox->setToolTip(tr("Replay speed"));
    for (const double f : {0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0})
        m_speedBox->addItem(tr("%1×").arg(QLocale().toString(f)), f);
    m_speedBox->setCurrentIndex(3);
    connect(m_speedBox, &QComboBox::currentIndexChanged, this,
            [this](int i) { m_speed = m_speedBox->itemData(i).toDouble(); });
    m_windowBox = new QComboBox;
    m_windowBox->setToolTip(tr("How much time the plots show, up to the playhead"));
    for (const double w : {1.0, 2.0, 5.0, 10.0, 30.0, 60.0})
        m_windowBox->addItem(tr("%1 s window").arg(QLocale().toString(w)), w);
    m_windowBox->addItem(tr("whole session"), 0.0);
    m_windowBox->setCurrentIndex(3);
    connect(m_windowBox, &QComboBox::currentIndexChanged, this,
            [this](int i) { setWindowS(m_windowBox->itemData(i).toDouble()); });
    m_time = new QLabel;
    m_filter = new FilterControls(s.sampleRateHz);
    connect(m_filter, &FilterControls::changed, this, [this] {
        m_loadedTo = m_loadedFrom;   // load again, with or without the filtered traces
        refresh();
    });
    auto* fit = new QPushButton(tr("&Fit to visible data"));
    fit->setToolTip(tr("Fit every plot's y axis to the data in view again (Home on a plot; Shift+wheel zooms one axis)"));
    connect(fit, &QPushButton::clicked, this, [this] {
        for (TimePlot* p : m_plots)
            p->fitToVisibleData();
    });
    m_export = new QPushButton(tr("&Export…"));
    m_export->setToolTip(tr("Write the whole session as CSV or as a MATLAB MAT-file"));
    connect(m_export, &QPushButton::clicked, this, [this] {
        const QString written = exportSessionInteractively(this, *m_reader, QString::fromStdString(m_reader->summary().name));
        if (!written.isEmpty())
            m_status->setText(tr("Exported to %1").arg(written));
    });
    m_status = new QLabel;
    m_status->setWordWrap(true);

    auto* transport = new QHBoxLayout;
    transport->addWidget(m_play);
    transport->addWidget(m_speedBox);
    transport->addWidget(m_windowBox);
    transport->addWidget(m_slider, 1);
    transport->addWidget(m_time);
    auto* options = new QHBoxLayout;
    options->addWidget(m_filter);
    options->addStretch(1);
    auto* hint = new QLabel(tr("Wheel: zoom · drag: pan · Shift+wheel: y axis · click a legend: hide · double-click: follow the playhead"));
    hint->setForegroundRole(QPalette::PlaceholderText);
    options->addWidget(hint);
    options->addWidget(fit);
    options->addWidget(m_export);

    auto* side = new QVBoxLayout;
    m_summary = new QLabel(sessionSummaryHtml(s, m_reader->events()));
    m_summary->setObjectName(QStringLiteral("sessionSummary"));
    m_summary->setTextFormat(Qt::RichText);
    m_summary->setWordWrap(true);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_summary->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    auto* summaryScroll = new QScrollArea;
    summaryScroll->setWidget(m_summary);
    summaryScroll->setWidgetResizable(true);
    summaryScroll->setFrameShape(QFrame::NoFrame);
    side->addWidget(summaryScroll, 3);
    side->addWidget(new QLabel(tr("Channels")));
    side->addWidget(m_channels, 2);
    side->addWidget(new QLabel(tr("Events")));
    side->addWidget(m_events, 2);
    side->addWidget(m_status);

    auto* main = new QHBoxLayout;
    main->addLayout(plots, 1);
    auto* sideWidget = new QWidget;
    sideWidget->setLayout(side);
    sideWidget->setFixedWidth(330);
    main->addWidget(sideWidget);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(main, 1);
    layout->addLayout(transport);
    layout->addLayout(options);

    m_timer = new QTimer(this);
    m_timer->setInterval(25); // 40 Hz, like the live plots' refresh
    connect(m_timer, &QTimer::timeout, this, &ReplayWindow::advance);
    applySeries();
    updatePlotVisibility();
    resize(1280, 800);
}

double ReplayWindow::durationS() const
{
    if (!m_reader)
        return 0.0;
    return static_cast<double>(m_reader->endTick() - m_reader->firstTick()) / m_reader->summary().sampleRateHz;
}

void ReplayWindow::seek(double seconds)
{
    if (!m_reader)
        return;
    m_playheadS = std::clamp(seconds, 0.0, durationS());
    {
        const QSignalBlocker block(m_slider);
        m_slider->setValue(static_cast<int>(std::lround(m_playheadS * 100.0)));
    }
    m_timeline->setNewestTick(static_cast<std::uint64_t>(std::llround(m_playheadS * m_reader->summary().sampleRateHz)));
    m_timeline->goLive();
    refresh();
}

void ReplayWindow::setPlaying(bool playing)
{
    if (!m_reader)
        return;
    {
        const QSignalBlocker block(m_play);
        m_play->setChecked(playing);
    }
    m_play->setText(playing ? tr("&Pause") : tr("&Play"));
    m_play->setShortcut(Qt::Key_Space);
    if (playing) {
        if (m_playheadS >= durationS())
            seek(0.0);
        m_clock.start();
        m_timer->start();
    } else {
        m_timer->stop();
    }
}

bool ReplayWindow::isPlaying() const
{
    return m_timer && m_timer->isActive();
}

void ReplayWindow::setSpeed(double factor)
{
    m_speed = std::clamp(factor, 0.01, 100.0);
    if (m_speedBox) {
        const QSignalBlocker block(m_speedBox);
        selectItemWithData(m_speedBox, m_speed);
    }
}

void ReplayWindow::setWindowS(double seconds)
{
    if (!m_reader)
        return;
    m_windowS = seconds > 0.0 ? std::min(seconds, durationS()) : durationS();
    if (m_windowBox) {
        const QSignalBlocker block(m_windowBox);
        selectItemWithData(m_windowBox, seconds > 0.0 ? seconds : 0.0);
    }
    m_timeline->setWindowSeconds(std::max(m_windowS, PlotTimeline::kMinWindowS));
    m_timeline->goLive();
    refresh();
}

TimePlot* ReplayWindow::plotOf(const QString& channel) const
{
    const int signal = m_reader ? m_reader->signalIndex(channel.toStdString()) : -1;
    for (const Group& g : m_groups)
        if (std::find(g.channels.begin(), g.channels.end(), signal) != g.channels.end())
            return g.plot;
    return nullptr;
}

void ReplayWindow::setChannelShown(const QString& channel, bool shown)
{
    const int signal = m_reader ? m_reader->signalIndex(channel.toStdString()) : -1;
    for (Group& g : m_groups)
        for (std::size_t k = 0; k < g.channels.size(); ++k)
            if (g.channels[k] == signal)
                g.shown[k] = shown;
    if (m_channels) {
        const QSignalBlocker block(m_channels);
        for (int i = 0; i < m_channels->count(); ++i)
            if (m_channels->item(i)->data(Qt::UserRole).toString() == channel)
                m_channels->item(i)->setCheckState(shown ? Qt::Checked : Qt::Unchecked);
    }
    applySeries();
    updatePlotVisibility();
}

QList<QPointF> ReplayWindow::shownPoints(const QString& channel, bool filtered) const
{
    QList<QPointF> points;
    const int signal = m_reader ? m_reader->signalIndex(channel.toStdString()) : -1;
    if (signal < 0 || m_history.empty())
        return points;
    std::size_t column = static_cast<std::size_t>(signal);
    if (filtered) {
        const auto f = std::find(m_filteredSignals.begin(), m_filteredSignals.end(), signal);
        if (!m_loadedFiltered || f == m_filteredSignals.end())
            return points;
        column = m_reader->signalList().size() + static_cast<std::size_t>(f - m_filteredSignals.begin());
    }
    const std::uint64_t begin = m_timeline->viewBegin();
    const std::uint64_t end = m_timeline->viewEnd();
    const auto ticks = m_history.ticks();
    const auto values = m_history.channel(column);
    for (std::size_t i = 0; i < ticks.size(); ++i)
        if (ticks[i] >= begin && ticks[i] < end && std::isfinite(values[i]))
            points.append({m_timeline->secondsAt(static_cast<double>(ticks[i])), values[i]});
    return points;
}

QString ReplayWindow::summaryHtml() const
{
    return m_summary ? m_summary->text() : QString();
}

QString ReplayWindow::exportTo(const QString& path) const
{
    return m_reader ? exportSession(*m_reader, path) : m_error;
}

void ReplayWindow::advance()
{
    // By the time that really passed, so a late timer (a busy machine) does not slow the replay down.
    seek(m_playheadS + m_speed * static_cast<double>(m_clock.restart()) / 1000.0);
    if (m_playheadS >= durationS())
        setPlaying(false);
}

void ReplayWindow::loadRange(std::int64_t from, std::int64_t to)
{
    const auto& channels = m_reader->signalList();
    const std::int64_t origin = m_reader->firstTick();
    const double rate = m_reader->summary().sampleRateHz;
    const std::int64_t total = m_reader->endTick() - origin;
    from = std::clamp<std::int64_t>(from, 0, total);
    to = std::clamp<std::int64_t>(to, from, total);
    const bool overview = to - from > kSampleReadLimit;
    std::optional<control::Sos> filter;
    m_loadStatus.clear();
    try {
        filter = m_filter->filter();
    } catch (const std::invalid_argument& e) {
        m_loadStatus = QString::fromUtf8(e.what());
    }
    if (filter && overview) {
        m_loadStatus = tr("The filter applies to views up to %1 s; this one is drawn unfiltered from the overview.")
                           .arg(QLocale().toString(static_cast<double>(kSampleReadLimit) / rate));
        filter.reset();
    }
    const std::size_t channelCount = channels.size() + (filter ? m_filteredSignals.size() : 0);

    // The frames' ticks, and each channel's values on them (NaN where a signal has none).
    std::vector<std::int64_t> ticks;
    std::vector<std::vector<double>> values(channelCount);
    const auto place = [&](std::size_t channel, const std::vector<std::int64_t>& at, const std::vector<double>& v) {
        values[channel].assign(ticks.size(), std::nan(""));
        std::size_t j = 0;
        for (std::size_t i = 0; i < at.size(); ++i) {
            while (j < ticks.size() && ticks[j] < at[i])
                ++j;
            if (j < ticks.size() && ticks[j] == at[i])
                values[channel][j] = v[i];
        }
    };
    if (overview) {
        for (std::size_t i = 0; i < channels.size(); ++i) {
            try {
                const storage::Envelope env = m_reader->overview(static_cast<int>(i), from + origin, to + origin, kOverviewColumns);
                // Each column as two frames: its minimum, then its maximum half a column later.
                if (ticks.empty())
                    for (std::size_t px = 0; px < env.min.size(); ++px)
                        for (const double half : {0.0, 0.5})
                            ticks.push_back(env.fromTick - origin
                                            + static_cast<std::int64_t>((static_cast<double>(px) + half) * env.ticksPerPixel));
                values[i].assign(ticks.size(), std::nan(""));
                for (std::size_t px = 0; px < env.min.size() && 2 * px + 1 < ticks.size(); ++px) {
                    values[i][2 * px] = env.min[px];
                    values[i][2 * px + 1] = env.max[px];
                }
            } catch (const storage::DatabaseError& e) {
                m_loadStatus = QString::fromUtf8(e.what());
                values[i].assign(ticks.size(), std::nan(""));
            }
        }
    } else {
        std::vector<storage::Series> read(channels.size());
        for (std::size_t i = 0; i < channels.size(); ++i) {
            try {
                read[i] = m_reader->samples(static_cast<int>(i), from + origin, to + origin);
            } catch (const storage::DatabaseError& e) {
                // A damaged chunk: the signal is not drawn in this range, and the status names it.
                m_loadStatus = QString::fromUtf8(e.what());
            }
            if (read[i].ticks.size() > ticks.size())
                ticks = read[i].ticks;
        }
        for (std::size_t i = 0; i < channels.size(); ++i)
            place(i, read[i].ticks, read[i].values);
        for (std::size_t k = 0; filter && k < m_filteredSignals.size(); ++k) {
            try {
                const auto margin = static_cast<std::int64_t>(kFilterMarginS * rate);
                storage::Series padded = m_reader->samples(m_filteredSignals[k], from + origin - margin, to + origin + margin);
                padded.values = control::zeroPhaseFilter(*filter, padded.values);
                place(channels.size() + k, padded.ticks, padded.values);
            } catch (const storage::DatabaseError& e) {
                m_loadStatus = QString::fromUtf8(e.what());
                values[channels.size() + k].assign(ticks.size(), std::nan(""));
            }
        }
        for (std::int64_t& t : ticks)
            t -= origin;
    }

    // A frame holds kMaxFrameChannels values: a layout that full leaves its flags signal (the last) out of
    // the history; the flags still shade the plots.
    const std::size_t historyChannels = std::min(channelCount, engine::kMaxFrameChannels);
    const std::size_t frames = std::max<std::size_t>(1, ticks.size());
    if (m_history.capacity() < frames || m_history.capacity() > 4 * frames + 4096)
        m_history = SampleHistory(frames, historyChannels);
    else
        m_history.reset(historyChannels);
    const int flags = m_reader->signalIndex(storage::kFlagsSignal);
    engine::Frame frame;
    frame.channelCount = static_cast<std::uint32_t>(historyChannels);
    for (std::size_t j = 0; j < ticks.size(); ++j) {
        frame.tick = static_cast<std::uint64_t>(ticks[j]);
        for (std::size_t c = 0; c < historyChannels; ++c)
            frame.values[c] = values[c][j];
        frame.flags = flags >= 0 && std::isfinite(values[static_cast<std::size_t>(flags)][j])
                          ? static_cast<std::uint32_t>(values[static_cast<std::size_t>(flags)][j])
                          : 0u;
        m_history.append(frame);
    }
    m_loadedFrom = from;
    m_loadedTo = to;
    m_loadedFromOverview = overview;
    const bool filteredBefore = m_loadedFiltered;
    m_loadedFiltered = filter.has_value();
    if (filteredBefore != m_loadedFiltered)
        applySeries();
}

void ReplayWindow::refresh()
{
    if (!m_reader || m_plots.empty() || m_loading)
        return;
    m_loading = true;
    const auto begin = static_cast<std::int64_t>(m_timeline->viewBegin());
    const auto end = std::min(static_cast<std::int64_t>(m_timeline->viewEnd()), m_reader->endTick() - m_reader->firstTick());
    const std::int64_t span = std::max<std::int64_t>(1, end - begin);
    const bool covered = begin >= m_loadedFrom && end <= m_loadedTo && !m_loadedFromOverview && m_loadedTo > m_loadedFrom;
    if (!covered) {
        // Half a view more each side while it is cheap, so panning and playing need not read again at once.
        if (2 * span <= kSampleReadLimit)
            loadRange(begin - span / 2, end + span / 2);
        else
            loadRange(begin, end);
    }
    m_markersShown = 0;
    for (const storage::Event& e : m_reader->events()) {
        const std::int64_t t = e.tick - m_reader->firstTick();
        if (t >= begin && t < std::max(end, begin + 1) && e.kind != storage::event_kind::kTiming)
            ++m_markersShown;
    }
    m_time->setText(tr("%1 / %2 s").arg(QLocale().toString(m_playheadS, 'f', 2), QLocale().toString(durationS(), 'f', 2)));
    m_status->setText(m_loadStatus);
    for (TimePlot* p : m_plots)
        p->update();
    m_loading = false;
}

} // namespace posicast::ui
