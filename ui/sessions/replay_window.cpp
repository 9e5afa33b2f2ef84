#include "ui/sessions/replay_window.hpp"

#include "core/engine/experiment.hpp"
#include "core/engine/frame.hpp"
#include "ui/channel_labels.hpp"
#include "ui/sessions/filter_controls.hpp"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QElapsedTimer>
#include <QHBoxLayout>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLegendMarker>
#include <QLineSeries>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QSplitter>
#include <QTimer>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace posicast::ui {

namespace {
constexpr int kColumns = 1200;                 // decimation width; more than a chart is wide
constexpr std::int64_t kSampleReadLimit = 400000; // longer ranges are drawn from the chunk overview
constexpr double kFilterMarginS = 1.0;         // extra record each side, so the filter's edges fall outside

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
    const QJsonObject p = QJsonDocument::fromJson(QByteArray::fromStdString(event.payloadJson)).object();
    const std::string& k = event.kind;
    namespace ek = storage::event_kind;
    if (k == ek::kShaperToggled)
        return p.value(QStringLiteral("on")).toBool() ? ReplayWindow::tr("shaper on") : ReplayWindow::tr("shaper off");
    if (k == ek::kMethodChanged)
        return ReplayWindow::tr("method %1").arg(p.value(QStringLiteral("method")).toString());
    if (k == ek::kParameterChanged)
        return ReplayWindow::tr("%1 = %2").arg(p.value(QStringLiteral("name")).toString())
            .arg(p.value(QStringLiteral("value")).toDouble());
    if (k == ek::kEstimatesFrozen)
        return p.value(QStringLiteral("frozen")).toBool() ? ReplayWindow::tr("estimates frozen")
                                                          : ReplayWindow::tr("estimates released");
    if (k == ek::kReferenceProgram) {
        // One spelling for every session, also those recorded as "square_wave" or "set_points".
        const QString program = p.value(QStringLiteral("program")).toString();
        const auto kind = engine::parseReferenceKind(program);
        return ReplayWindow::tr("reference %1").arg(kind ? QString::fromLatin1(engine::referenceKindName(*kind)) : program);
    }
    if (k == ek::kNote)
        return ReplayWindow::tr("note: %1").arg(p.value(QStringLiteral("text")).toString());
    if (k == ek::kFault)
        return ReplayWindow::tr("fault: %1").arg(p.value(QStringLiteral("message")).toString());
    return QString::fromStdString(k + " " + event.payloadJson);
}

ReplayWindow::ReplayWindow(const QString& databasePath, qint64 sessionId, QWidget* parent) : QWidget(parent)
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

void ReplayWindow::buildUi()
{
    const auto& s = m_reader->summary();
    struct Wanted {
        int chart;
        const char* channel;
        QColor color;
        Qt::PenStyle style;
    };
    m_charts = {makeTimeChart(tr("Position"), tr("position")), makeTimeChart(tr("Acceleration"), tr("acceleration")),
                makeTimeChart(tr("Command"), tr("command"))};
    const Wanted wanted[] = {{0, ch::kReference, QColor(120, 120, 120), Qt::DashLine},
                             {0, ch::kShapedReference, QColor(31, 119, 180), Qt::SolidLine},
                             {0, ch::kPosition, QColor(255, 127, 14), Qt::SolidLine},
                             {1, ch::kAcceleration, QColor(214, 39, 40), Qt::SolidLine},
                             {1, ch::kDesiredAcceleration, QColor(44, 160, 44), Qt::DashLine},
                             {2, ch::kCommand, QColor(148, 103, 189), Qt::SolidLine}};
    for (const Wanted& w : wanted) {
        const int index = m_reader->signalIndex(w.channel);
        if (index < 0)
            continue;
        const auto& info = m_reader->signalList()[static_cast<std::size_t>(index)];
        const QString name = QStringLiteral("%1 [%2]").arg(info.label.empty() ? QString::fromStdString(info.name) : channelLabelText(info.label),
                                                           QString::fromStdString(info.unit));
        m_series.emplace_back(QString::fromLatin1(w.channel), addSeries(m_charts[static_cast<std::size_t>(w.chart)], name, w.color, w.style));
    }

    auto* charts = new QVBoxLayout;
    for (const TimeChart& c : m_charts) {
        auto* view = new QChartView(c.chart);
        view->setRenderHint(QPainter::Antialiasing);
        view->setMinimumHeight(170);
        charts->addWidget(view);
    }

    m_events = new QListWidget;
    m_events->setToolTip(tr("Double-click an event to move the playhead there"));
    for (const storage::Event& e : m_reader->events()) {
        const double t = static_cast<double>(e.tick - m_reader->firstTick()) / s.sampleRateHz;
        auto* item = new QListWidgetItem(tr("%1 s  %2").arg(t, 0, 'f', 3).arg(describeEvent(e)));
        item->setData(Qt::UserRole, t);
        item->setForeground(eventColor(e.kind));
        m_events->addItem(item);
    }
    connect(m_events, &QListWidget::itemDoubleClicked, this,
            [this](QListWidgetItem* item) { seek(item->data(Qt::UserRole).toDouble() + 0.5 * m_windowS); });

    m_timeline = new QSlider(Qt::Horizontal);
    m_timeline->setRange(0, static_cast<int>(std::ceil(durationS() * 100.0))); // 10 ms steps
    connect(m_timeline, &QSlider::valueChanged, this, [this](int v) { seek(v / 100.0); });
    m_play = new QPushButton(tr("Play"));
    m_play->setCheckable(true);
    connect(m_play, &QPushButton::toggled, this, &ReplayWindow::setPlaying);
    m_speedBox = new QComboBox;
    for (const double f : {0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0})
        m_speedBox->addItem(tr("%1x").arg(f), f);
    m_speedBox->setCurrentIndex(3);
    connect(m_speedBox, &QComboBox::currentIndexChanged, this,
            [this](int i) { m_speed = m_speedBox->itemData(i).toDouble(); });
    m_windowBox = new QComboBox;
    for (const double w : {1.0, 2.0, 5.0, 10.0, 30.0, 60.0})
        m_windowBox->addItem(tr("%1 s window").arg(w), w);
    m_windowBox->addItem(tr("whole session"), 0.0);
    m_windowBox->setCurrentIndex(3);
    connect(m_windowBox, &QComboBox::currentIndexChanged, this,
            [this](int i) { setWindowS(m_windowBox->itemData(i).toDouble()); });
    m_time = new QLabel;
    m_filter = new FilterControls(s.sampleRateHz);
    connect(m_filter, &FilterControls::changed, this, &ReplayWindow::refresh);
    m_status = new QLabel;
    m_status->setWordWrap(true);

    auto* transport = new QHBoxLayout;
    transport->addWidget(m_play);
    transport->addWidget(m_speedBox);
    transport->addWidget(m_windowBox);
    transport->addWidget(m_timeline, 1);
    transport->addWidget(m_time);
    auto* options = new QHBoxLayout;
    options->addWidget(m_filter);
    options->addStretch(1);

    auto* side = new QVBoxLayout;
    auto* header = new QLabel(tr("<b>%1</b><br>%2, %3 Hz<br>started %4<br>%5")
                                  .arg(QString::fromStdString(s.name).toHtmlEscaped(), QString::fromStdString(s.rig))
                                  .arg(s.sampleRateHz).arg(QString::fromStdString(s.startedUtc))
                                  .arg(s.interrupted() ? tr("interrupted (no end was written)") : tr("complete")));
    header->setWordWrap(true);
    side->addWidget(header);
    side->addWidget(new QLabel(tr("Events")));
    side->addWidget(m_events, 1);
    side->addWidget(m_status);

    auto* main = new QHBoxLayout;
    main->addLayout(charts, 1);
    auto* sideWidget = new QWidget;
    sideWidget->setLayout(side);
    sideWidget->setMaximumWidth(280);
    main->addWidget(sideWidget);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(main, 1);
    layout->addLayout(transport);
    layout->addLayout(options);

    m_timer = new QTimer(this);
    m_timer->setInterval(33); // ~30 Hz, like the live plots' refresh
    connect(m_timer, &QTimer::timeout, this, &ReplayWindow::advance);
    resize(1100, 760);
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
        const QSignalBlocker block(m_timeline);
        m_timeline->setValue(static_cast<int>(std::lround(m_playheadS * 100.0)));
    }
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
    m_play->setText(playing ? tr("Pause") : tr("Play"));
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
        const int index = m_speedBox->findData(m_speed);
        if (index >= 0)
            m_speedBox->setCurrentIndex(index);
    }
}

void ReplayWindow::setWindowS(double seconds)
{
    m_windowS = seconds;
    if (m_windowBox) {
        const QSignalBlocker block(m_windowBox);
        const int index = m_windowBox->findData(seconds > 0.0 ? seconds : 0.0);
        if (index >= 0)
            m_windowBox->setCurrentIndex(index);
    }
    refresh();
}

QLineSeries* ReplayWindow::series(const QString& channel) const
{
    for (const auto& [name, s] : m_series)
        if (name == channel)
            return s;
    return nullptr;
}

void ReplayWindow::advance()
{
    // By the time that really passed, so a late timer (a busy machine) does not slow the replay down.
    seek(m_playheadS + m_speed * static_cast<double>(m_clock.restart()) / 1000.0);
    if (m_playheadS >= durationS())
        setPlaying(false);
}

void ReplayWindow::refresh()
{
    if (!m_reader || m_charts.empty())
        return;
    const double rate = m_reader->summary().sampleRateHz;
    const std::int64_t origin = m_reader->firstTick();
    const bool whole = m_windowS <= 0.0 || m_windowS >= durationS();
    const double x1 = whole ? durationS() : std::max(m_playheadS, m_windowS);
    const double x0 = whole ? 0.0 : x1 - m_windowS;
    const auto tickAt = [&](double x) { return origin + static_cast<std::int64_t>(std::llround(x * rate)); };
    const std::int64_t from = tickAt(x0);
    const std::int64_t to = std::min(m_reader->endTick(), tickAt(x1) + 1);
    const bool fromSamples = to - from <= kSampleReadLimit;
    std::optional<control::Sos> filter;
    QString status;
    try {
        filter = m_filter->filter();
    } catch (const std::invalid_argument& e) {
        status = QString::fromUtf8(e.what());
    }
    if (filter && !fromSamples)
        status = tr("The filter applies to windows up to %1 s; this one is drawn unfiltered from the overview.")
                     .arg(static_cast<double>(kSampleReadLimit) / rate);

    for (const auto& [name, line] : m_series) {
        const int index = m_reader->signalIndex(name.toStdString());
        QList<QPointF> points;
        try {
            if (!fromSamples) {
                points = envelopePoints(m_reader->overview(index, from, to, kColumns), origin, rate);
            } else if (filter && name == QLatin1String(ch::kAcceleration)) {
                const auto margin = static_cast<std::int64_t>(kFilterMarginS * rate);
                storage::Series padded = m_reader->samples(index, from - margin, to + margin);
                padded.values = control::zeroPhaseFilter(*filter, padded.values);
                storage::Series shown;
                for (std::size_t i = 0; i < padded.ticks.size(); ++i)
                    if (padded.ticks[i] >= from && padded.ticks[i] < to) {
                        shown.ticks.push_back(padded.ticks[i]);
                        shown.values.push_back(padded.values[i]);
                    }
                points = decimatedPoints(shown, origin, rate, x0, x1, kColumns);
            } else {
                points = decimatedPoints(m_reader->samples(index, from, to), origin, rate, x0, x1, kColumns);
            }
        } catch (const storage::DatabaseError& e) {
            // A damaged chunk: the signal is not drawn in this window, and the status names the range.
            status = QString::fromUtf8(e.what());
        }
        line->replace(points);
    }
    const std::vector<storage::Event> events = m_reader->events(from, to);
    m_markersShown = 0;
    for (const TimeChart& c : m_charts) {
        setTimeRange(c, x0, std::max(x1, x0 + 1e-3));
        fitValueAxis(c);
        drawMarkers(c, events);
    }
    m_markersShown = static_cast<int>(events.size());
    if (m_time)
        m_time->setText(tr("%1 / %2 s").arg(m_playheadS, 0, 'f', 2).arg(durationS(), 0, 'f', 2));
    if (m_status)
        m_status->setText(status);
}

void ReplayWindow::drawMarkers(const TimeChart& chart, const std::vector<storage::Event>& events)
{
    for (QAbstractSeries* s : chart.chart->series())
        if (s->property("marker").toBool()) {
            chart.chart->removeSeries(s);
            delete s;
        }
    const double rate = m_reader->summary().sampleRateHz;
    for (const storage::Event& e : events) {
        auto* marker = new QLineSeries;
        marker->setProperty("marker", true);
        QPen pen(eventColor(e.kind));
        pen.setStyle(Qt::DotLine);
        pen.setWidthF(1.5);
        marker->setPen(pen);
        const double x = static_cast<double>(e.tick - m_reader->firstTick()) / rate;
        marker->append(x, chart.value->min());
        marker->append(x, chart.value->max());
        chart.chart->addSeries(marker);
        marker->attachAxis(chart.time);
        marker->attachAxis(chart.value);
        chart.chart->legend()->markers(marker).value(0)->setVisible(false);
    }
}

} // namespace posicast::ui
