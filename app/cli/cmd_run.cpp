// posicast-cli run: one experiment on a simulated rig, headless, as fast as the machine goes (or paced in
// real time with --realtime); prints per-step metrics, final estimates and the worker's timing.
// --rig serial:PATH runs it on a rig over a serial line (docs/protocol.md), in real time.

#include "app/cli/cli_support.hpp"
#include "app/cli/run_support.hpp"
#include "app/cli/shaper_options.hpp"
#include "app/common/termination_signals.hpp"
#include "core/control/response_metrics.hpp"
#include "core/engine/headless_run.hpp"
#include "core/storage/atomic_file.hpp"
#include "core/storage/engine_recording.hpp"
#include "core/engine/modal.hpp"
#include "core/engine/timing_json.hpp"
#include "core/rig/serial_rig.hpp"

#include <QFileInfo>
#include <QJsonArray>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

namespace posicast::cli {
namespace {

// The first time after which x stays within `band` (relative) of its final value [s], online in bounded
// memory: the range of x over blocks of ticks, at most kBlocks of them; when they are all used, neighbours
// merge and a block holds twice the ticks. Exact while the run has at most kBlocks ticks (65 s at 500 Hz),
// to one block after that (0.9 s for 8 hours at 1 kHz).
class ConvergenceMeter {
public:
    explicit ConvergenceMeter(double band) : m_band(band) { m_blocks.reserve(kBlocks); }

    void add(double x)
    {
        if (m_inBlock == 0)
            m_blocks.push_back({x, x, !std::isfinite(x)});
        Block& b = m_blocks.back();
        b.lo = std::min(b.lo, x);
        b.hi = std::max(b.hi, x);
        b.bad = b.bad || !std::isfinite(x);
        m_last = x;
        if (++m_inBlock < m_blockTicks)
            return;
        m_inBlock = 0;
        if (m_blocks.size() < kBlocks)
            return;
        for (std::size_t i = 0; i < kBlocks / 2; ++i) {
            const Block& a = m_blocks[2 * i];
            const Block& c = m_blocks[2 * i + 1];
            m_blocks[i] = {std::min(a.lo, c.lo), std::max(a.hi, c.hi), a.bad || c.bad};
        }
        m_blocks.resize(kBlocks / 2);
        m_blockTicks *= 2;
    }

    // NaN before the first sample.
    double timeS(double rateHz) const
    {
        if (m_blocks.empty())
            return std::nan("");
        const double tolerance = m_band * std::abs(m_last);
        std::size_t k = m_blocks.size();
        while (k > 0 && !m_blocks[k - 1].bad && std::abs(m_blocks[k - 1].lo - m_last) <= tolerance
               && std::abs(m_blocks[k - 1].hi - m_last) <= tolerance)
            --k;
        return double(k) * double(m_blockTicks) / rateHz;
    }
    double resolutionS(double rateHz) const { return double(m_blockTicks) / rateHz; }

private:
    static constexpr std::size_t kBlocks = std::size_t{1} << 15;
    struct Block {
        double lo, hi;
        bool bad;           // holds a non-finite sample: never within the band
    };
    double m_band;
    std::vector<Block> m_blocks;
    std::uint64_t m_blockTicks = 1;
    std::uint64_t m_inBlock = 0;
    double m_last = std::nan("");
};

// The estimates of the last healthy frame (NaN before one).
struct Estimates {
    double delay = std::nan(""), a = std::nan(""), b = std::nan(""), wn = std::nan(""), zeta = std::nan(""),
           k1 = std::nan("");
};

QString number(double v, int decimals)
{
    return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("-");
}

} // namespace

int runRun(const QStringList& args)
{
    QCommandLineParser parser;
    const QCommandLineOption json(QStringLiteral("json"), tr("Print the result as JSON."));
    const QCommandLineOption rigOption(QStringLiteral("rig"), tr("arm, pendulum or a rig file (default: the experiment's rig)."), tr("RIG"));
    const QCommandLineOption experimentOption(QStringLiteral("experiment"),
                                              tr("An experiment file or builtin:NAME (default: the rig's demonstration)."), tr("FILE"));
    const QCommandLineOption duration(QStringLiteral("duration"), tr("Run this long instead [s]."), tr("S"));
    const QCommandLineOption method({QStringLiteral("shaper"), QStringLiteral("method")},
                                    tr("Shaper method: %1 (any case).").arg(methodNames()), tr("METHOD"));
    const QCommandLineOption mode(QStringLiteral("mode"), tr("Design the shaper for this mode (repeatable)."), tr("WN,ZETA"));
    const QCommandLineOption modes(QStringLiteral("modes"), tr("Design from the rig's 'model' modes or the 'paper' ones."), tr("SOURCE"));
    const QCommandLineOption adaptive(QStringLiteral("adaptive"), tr("Tune the shaper online (RLS)."));
    const QCommandLineOption fixed(QStringLiteral("no-adaptive"), tr("Do not tune the shaper online."));
    const QCommandLineOption seed(QStringLiteral("seed"), tr("Random seed of the rig's noise."), tr("N"));
    const QCommandLineOption realtime(QStringLiteral("realtime"), tr("Pace the run in real time (reports jitter)."));
    const QCommandLineOption record(QStringLiteral("record"), tr("Record the run as a session (see 'posicast-cli sessions')."));
    const QCommandLineOption db(QStringLiteral("db"), tr("Session library for --record (default: the setting, else the application-data folder)."), tr("FILE"));
    const SerialOptions serialFlags = serialOptions();
    const QCommandLineOption frames(QStringLiteral("frames"), tr("Write every frame to FILE as CSV."), tr("FILE"));
    const RealTimeOptions rt;
    parser.addOptions({json, rigOption, experimentOption, duration, method, mode, modes, adaptive, fixed, seed, realtime,
                       record, db, frames});
    parser.addOptions(serialFlags.all());
    parser.addOptions(rt.all());
    if (!parseArguments(parser, args, tr("Run an experiment on a simulated rig, headless.")))
        return 0;

    if (parser.isSet(db) && !parser.isSet(record))
        throw UsageError(tr("--db names the library for --record; give --record too (or use 'posicast-cli sessions --db')"));
    // --frames is written when the run ends: a name that cannot become a file is refused before it starts.
    if (parser.isSet(frames) && QFileInfo(parser.value(frames)).isDir())
        throw UsageError(tr("--frames: '%1' is a folder; give a file name").arg(parser.value(frames)));

    // SIGTERM and SIGINT from here on end the run safely: the rig tripped, the recording closed.
    app::TerminationSignals::install();
    // Which rig and experiment. A serial rig is connected first: its HELLO names the model to design from.
    // A rig named without an experiment runs its kind's demonstration; an experiment without a rig runs on
    // the rig it names (else the arm).
    QString rigName = parser.value(rigOption);
    std::unique_ptr<rig::SerialRig> serial = connectSerialRig(parser.value(rigOption), parser, serialFlags, rt, rigName);
    rig::SerialRig* const serialRig = serial.get();
    std::optional<engine::RigConfig> namedRig;
    if (!rigName.isEmpty())
        namedRig = loadRig(rigName);
    const QString experimentName = parser.isSet(experimentOption) ? parser.value(experimentOption)
                                   : namedRig                      ? engine::defaultExperiment(namedRig->kind)
                                                                   : engine::defaultExperiment(engine::RigKind::Arm);
    engine::ExperimentConfig experiment;
    try {
        experiment = engine::loadExperimentConfig(experimentName);
    } catch (const engine::ConfigError& e) {
        throw UsageError(QString::fromUtf8(e.what()));
    }
    if (rigName.isEmpty())
        rigName = experiment.rig.isEmpty() ? QStringLiteral("arm") : experiment.rig;
    const engine::RigConfig rig = namedRig ? *namedRig : loadRig(rigName);
    const QString library = libraryOption(parser, db);

    // Overrides.
    if (parser.isSet(duration)) {
        experiment.durationS = parseNumber(QStringLiteral("--duration"), parser.value(duration));
        if (const control::Status s = control::checkRange("--duration", experiment.durationS, engine::ExperimentConfig::kDurationS); !s)
            throw UsageError(QString::fromStdString(s.error().text()));
    }
    if (parser.isSet(seed))
        experiment.seed = parseSeed(QStringLiteral("--seed"), parser.value(seed));
    if (parser.isSet(method)) {
        const control::ShaperMethod m = parseShaperOption(QStringLiteral("--shaper"), parser.value(method));
        experiment.shaper.method = m;
        experiment.shaper.enabled = m != control::ShaperMethod::Off;
        if (m == control::ShaperMethod::Off)
            experiment.adaptive.enabled = false;
    }
    if (parser.isSet(mode)) {
        experiment.shaper.modes = engine::ModeSource::Custom;
        experiment.shaper.customModes = parseModes(parser.values(mode));
        experiment.shaper.modeCount = 0;
    } else if (parser.isSet(modes)) {
        const QString m = parser.value(modes);
        if (m != QLatin1String("model") && m != QLatin1String("paper"))
            throw UsageError(tr("--modes: '%1' is not model or paper").arg(m));
        experiment.shaper.modes = m == QLatin1String("paper") ? engine::ModeSource::Paper : engine::ModeSource::Model;
    }
    if (parser.isSet(adaptive) && parser.isSet(fixed))
        throw UsageError(tr("--adaptive and --no-adaptive exclude each other"));
    if (parser.isSet(adaptive)) {
        if (experiment.shaper.method == control::ShaperMethod::Off)
            throw UsageError(tr("--adaptive needs a shaper (--shaper METHOD other than off)"));
        experiment.adaptive.enabled = true;
    }
    if (parser.isSet(fixed))
        experiment.adaptive.enabled = false;
    if (const control::Status s = experiment.validate(); !s)
        throw UsageError(tr("%1 with these options: %2").arg(experimentName, QString::fromStdString(s.error().text())));
    // What the rig bounds (an excitation's band and swing), on the rate it runs at.
    const double runRateHz = serialRig ? serialRig->info().sampleRateHz : rig.sampleRateHz();
    if (const control::Status s = experiment.reference.validateOn(engine::excitationBounds(rig, runRateHz)); !s)
        throw UsageError(tr("%1 on rig %2: %3").arg(experimentName, rigName, QString::fromStdString(s.within("reference").error().text())));

    checkpoint();
    const bool realTimePacing = parser.isSet(realtime) || serialRig != nullptr;
    engine::Engine worker(std::make_unique<engine::Pipeline>(rig, experiment, std::move(serial)),
                          headlessEngineOptions(realTimePacing, rt.apply(parser, experiment.realTime), parser.isSet(record)));
    const std::unique_ptr<storage::Recorder> recorder =
        parser.isSet(record) ? startRecording(library, rigName, rig, experiment, worker, serialRig != nullptr) : nullptr;
    const engine::FrameLayout& layout = worker.layout();
    const double rateHz = layout.sampleRateHz;

    // --frames: every frame as it is drained, into a temporary file renamed over FILE when the run ends
    // (also when it was cut short by a fault), so FILE is never half-written.
    std::unique_ptr<storage::AtomicFile> framesFile;
    std::ostream* framesOut = nullptr;
    if (parser.isSet(frames)) {
        try {
            framesFile = std::make_unique<storage::AtomicFile>(parser.value(frames).toStdString());
        } catch (const std::runtime_error& e) {
            throw RunError(QString::fromUtf8(e.what()));
        }
        framesOut = &framesFile->stream();
        framesOut->precision(17);
        *framesOut << "tick,flags";
        for (const engine::ChannelInfo& c : layout.channels)
            *framesOut << ',' << c.name;
        *framesOut << '\n';
    }

    // Everything is measured online as the frames arrive: a run's memory does not grow with its length
    // (only with its number of steps, one StepMetrics each).
    Estimates last;
    ConvergenceMeter delayConvergence(0.02);
    std::uint64_t heldTicks = 0, refusedTicks = 0; // adaptation kept the last good design (frame.hpp)
    // Per-step metrics on the rig's output channel, measured online as the frames arrive (the one metrics
    // API, as `sessions show` and the Compare window measure a recorded run); none of an excitation.
    control::MetricOptions metricOptions;
    metricOptions.stepsNotMeasured = engine::stepsNotMeasured(experiment.reference.kind);
    control::StepMeter meter(rateHz, metricOptions);
    std::vector<control::StepMetrics> steps;
    // A latched fault: the metrics cover the healthy part before it only.
    std::size_t healthy = 0;
    bool faultSeen = false;
    engine::runToTheEnd(worker, [&](const engine::Frame& frame) {
        faultSeen = faultSeen || (frame.flags & engine::kRigFault) != 0;
        if (!faultSeen) {
            ++healthy;
            if (meter.add({frame.values[engine::kChanReference], frame.values[engine::kChanOutput],
                           frame.values[engine::kChanShapedReference], frame.values[engine::kChanAcceleration]}))
                steps.push_back(meter.completed());
            last = {frame.values[engine::kChanDelay], frame.values[engine::kChanEstimateA],
                    frame.values[engine::kChanEstimateB], frame.values[engine::kChanNaturalFrequency],
                    frame.values[engine::kChanDamping], frame.values[engine::kChanGainK1]};
            delayConvergence.add(last.delay);
        }
        heldTicks += (frame.flags & engine::kShaperHeld) != 0;
        refusedTicks += (frame.flags & engine::kShaperRefused) != 0;
        if (framesOut) {
            *framesOut << frame.tick << ',' << frame.flags;
            for (std::uint32_t i = 0; i < frame.channelCount; ++i)
                *framesOut << ',' << frame.values[i];
            *framesOut << '\n';
        }
    }, std::chrono::milliseconds(1), &app::TerminationSignals::flag());
    if (framesFile) {
        try {
            framesFile->commit();
        } catch (const std::runtime_error& e) {
            throw RunError(QString::fromUtf8(e.what()));
        }
    }
    const RunEnd end = endRun(worker, serialRig, recorder.get());
    const engine::EngineStatistics& stats = end.statistics;
    if (end.signal != 0 && !stats.rigFaulted)
        return reportInterruption(QStringLiteral("run"), end);
    const bool stopAcknowledged = end.stopAcknowledged;
    const QString fault = stats.rigFaulted ? faultText(end) : QString();

    if (meter.finish())
        steps.push_back(meter.completed());
    const bool adaptiveRun = experiment.adaptive.enabled;
    const double convergence = adaptiveRun ? delayConvergence.timeS(rateHz) : std::nan("");
    const double speed = stats.wallTimeS > 0.0 ? double(stats.ticks) / rateHz / stats.wallTimeS : 0.0;
    const QString unit = QString::fromStdString(layout.channels[engine::kChanOutput].unit);

    if (parser.isSet(json)) {
        QJsonArray stepArray;
        for (const control::StepMetrics& s : steps)
            stepArray.append(stepMetricsJson(s, rateHz));
        QJsonObject timing = engine::timingJson(stats);
        timing.insert(QStringLiteral("wallTimeS"), stats.wallTimeS);
        timing.insert(QStringLiteral("realTimeMultiple"), speed);
        timing.insert(QStringLiteral("meanStepS"), stats.meanStepS);
        timing.insert(QStringLiteral("maxStepS"), stats.maxStepS);
        timing.insert(QStringLiteral("meanPeriodS"), stats.meanPeriodS);
        timing.insert(QStringLiteral("jitterS"), stats.jitterS);
        timing.insert(QStringLiteral("overruns"), double(stats.overruns));
        printJson({{QStringLiteral("rig"), rig.source},
                   {QStringLiteral("experiment"), experiment.source},
                   {QStringLiteral("shaper"), methodName(experiment.shaper.method)},
                   {QStringLiteral("adaptive"), adaptiveRun},
                   {QStringLiteral("seed"), double(experiment.seed)},
                   {QStringLiteral("measuredChannel"), QLatin1String(engine::channel::kOutput)},
                   {QStringLiteral("settlingBandPercent"), 100.0 * metricOptions.settlingBand},
                   {QStringLiteral("residualWindowS"), metricOptions.residualWindow},
                   {QStringLiteral("steps"), stepArray},
                   {QStringLiteral("stepsNotMeasured"), stepsNotMeasuredJson(metricOptions.stepsNotMeasured)},
                   {QStringLiteral("rmsAcceleration"), jsonNumber(meter.rmsAcceleration())},
                   {QStringLiteral("residualAcceleration"), jsonNumber(meter.residualAcceleration())},
                   {QStringLiteral("estimates"), QJsonObject{{QStringLiteral("A"), jsonNumber(last.a)},
                                                             {QStringLiteral("B"), jsonNumber(last.b)},
                                                             {QStringLiteral("wn"), jsonNumber(last.wn)},
                                                             {QStringLiteral("zeta"), jsonNumber(last.zeta)},
                                                             {QStringLiteral("T"), jsonNumber(last.delay)},
                                                             {QStringLiteral("K1"), jsonNumber(last.k1)},
                                                             {QStringLiteral("convergenceTimeS"), jsonNumber(convergence)},
                                                             {QStringLiteral("convergenceResolutionS"), delayConvergence.resolutionS(rateHz)},
                                                             {QStringLiteral("shaperHeldTicks"), double(heldTicks)},
                                                             {QStringLiteral("shaperRefusedTicks"), double(refusedTicks)}}},
                   {QStringLiteral("metricsCover"), QJsonObject{{QStringLiteral("fromS"), 0.0},
                                                                {QStringLiteral("toS"), double(healthy) / rateHz},
                                                                {QStringLiteral("healthyOnly"), stats.rigFaulted}}},
                   {QStringLiteral("timing"), timing},
                   {QStringLiteral("serial"), serialRig ? serialJson(*serialRig, stopAcknowledged) : QJsonValue()},
                   {QStringLiteral("fault"), fault.isEmpty() ? QJsonValue() : QJsonValue(fault)}});
        if (!stats.rigFaulted)
            return 0;
        err() << "posicast-cli run: " << fault << '\n';   // the JSON on stdout, the one line as without --json
        return 1;
    }

    out() << tr("Rig %1, experiment %2, shaper %3%4, %5 s at %6 Hz, seed %7")
                 .arg(rig.source, experiment.source, methodName(experiment.shaper.method),
                      adaptiveRun ? tr(" (adaptive)") : QString())
                 .arg(experiment.durationS)
                 .arg(rateHz)
                 .arg(experiment.seed)
          << '\n';
    if (!meter.measuresSteps())
        out() << noStepsText(metricOptions.stepsNotMeasured, recorder ? recorder->sessionId() : 0,
                             parser.isSet(db) ? parser.value(db) : QString()) << '\n';
    else
        out() << tr("   time    from ->     to   overshoot  settling(%1 %)  residual RMS  RMS acc [g]").arg(100.0 * metricOptions.settlingBand) << '\n';
    for (const control::StepMetrics& s : steps)
        out() << QStringLiteral("%1 s %2 -> %3 %4 %  %5 s  %6 %7  %8\n")
                     .arg(double(s.begin) / rateHz, 6, 'f', 2)
                     .arg(s.from, 7, 'f', 3)
                     .arg(s.to, 6, 'f', 3)
                     .arg(number(100.0 * s.overshoot, 1), 9)
                     .arg(number(s.settlingTime, 3), 9)
                     .arg(number(s.residualRms, 5), 12)
                     .arg(unit)
                     .arg(number(s.rmsAcceleration, 4), 10);
    out() << tr("RMS acceleration over the run: %1 g").arg(number(meter.rmsAcceleration(), 4)) << '\n';
    if (adaptiveRun && healthy > 0) {
        out() << tr("Final estimates: A %1, B %2 s, wn %3 rad/s, zeta %4, T %5 s, K1 %6; T within 2 % of its final value from %7 s")
                     .arg(last.a, 0, 'f', 4).arg(last.b, 0, 'f', 5).arg(last.wn, 0, 'f', 3)
                     .arg(last.zeta, 0, 'f', 4).arg(last.delay, 0, 'f', 4).arg(last.k1, 0, 'f', 4)
                     .arg(number(convergence, 2))
              << '\n';
        out() << tr("Adaptation kept the last good shaper on %1 ticks (estimate at a guard limit) and refused a redesign on %2")
                     .arg(heldTicks)
                     .arg(refusedTicks)
              << '\n';
    }
    out() << tr("Timing: %1 ticks in %2 s wall (%3 x real time); step mean %4 us, max %5 us; frames dropped %6")
                 .arg(stats.ticks).arg(stats.wallTimeS, 0, 'f', 3).arg(speed, 0, 'f', 1)
                 .arg(stats.meanStepS * 1e6, 0, 'f', 2).arg(stats.maxStepS * 1e6, 0, 'f', 1)
                 .arg(stats.uiDropped)
          << '\n';
    if (realTimePacing) {
        const engine::TimingStatistics& t = stats.timing;
        const auto us = [](double s) { return QString::number(s * 1e6, 'f', 0); };
        out() << tr("Pacing: %1%2").arg(QString::fromStdString(t.policy),
                                       t.policyProblems.empty() ? QString() : QStringLiteral(" (%1)").arg(QString::fromStdString(t.policyProblems)))
              << '\n';
        for (const auto& [name, h] : {std::pair{tr("lateness"), t.lateness}, std::pair{tr("compute"), t.compute},
                                      std::pair{tr("exchange wait"), t.exchangeWait}})
            out() << tr("  %1: p50 %2 us, p99 %3 us, p99.9 %4 us, max %5 us").arg(name, us(h.p50S), us(h.p99S), us(h.p999S), us(h.maxS)) << '\n';
        out() << tr("  missed deadlines %1, skipped ticks %2 (missed deadlines are skipped, the phase is kept)")
                     .arg(t.missedDeadlines).arg(t.skippedTicks)
              << '\n';
    }
    if (stats.rigFaulted)
        out() << tr("The metrics cover the healthy part before the fault only: 0 to %1 s.").arg(double(healthy) / rateHz, 0, 'f', 3) << '\n';
    if (serialRig) {
        printSerialLine(*serialRig);
        out() << tr("After the run: %1.").arg(end.safeState) << '\n';
    }
    if (stats.rigFaulted)
        throw RunError(fault);
    return 0;
}

} // namespace posicast::cli
