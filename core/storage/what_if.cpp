#include "core/storage/what_if.hpp"

#include "core/control/number_text.hpp"

#include "core/engine/headless_run.hpp"
#include "core/engine/pipeline.hpp"
#include "core/io/json_reader.hpp"
#include "core/io/mode_json.hpp"
#include "core/storage/recorder.hpp"
#include "posicast/version.hpp"

#include "core/engine/modal.hpp"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <chrono>
#include <cmath>

namespace posicast::storage {

namespace {
QJsonObject parseObject(const std::string& json)
{
    return QJsonDocument::fromJson(QByteArray::fromStdString(json)).object();
}

std::string sessionName(const SessionSummary& s)
{
    return "session " + control::numberText(s.id);
}

std::string shaperText(const engine::ExperimentConfig& e)
{
    std::string text(control::shaperMethodName(e.shaper.method));
    if (e.shaper.method != control::ShaperMethod::Off)
        text += std::string(e.adaptive.enabled ? ", adaptive" : ", fixed") + ", " + engine::modeSourceName(e.shaper.modes) + " modes";
    return text;
}

QJsonArray numbers(const std::vector<double>& values)
{
    QJsonArray a;
    for (double v : values)
        a.append(v);
    return a;
}

// Coefficients in descending powers of s, as written on paper (and as rig files spell them).
QJsonObject transferFunctionJson(const control::TransferFunction& tf)
{
    const auto descending = [](const control::Polynomial& p) {
        std::vector<double> c(p.ascending().rbegin(), p.ascending().rend());
        return numbers(c);
    };
    return {{QStringLiteral("num"), descending(tf.numerator())}, {QStringLiteral("den"), descending(tf.denominator())}};
}

QJsonObject programJson(const engine::ReferenceProgram& p)
{
    using K = engine::ReferenceProgram::Kind;
    QJsonObject o{{QStringLiteral("kind"), QString::fromLatin1(engine::referenceKindName(p.kind))},
                  {QStringLiteral("initial"), p.initial}};
    if (p.kind != K::Knob)
        o.insert(QStringLiteral("startS"), p.startS);
    if (p.kind == K::Steps) {
        o.insert(QStringLiteral("levels"), numbers(p.levels));
        o.insert(QStringLiteral("intervalS"), p.intervalS);
        o.insert(QStringLiteral("repeat"), p.repeat);
    } else if (p.kind == K::SquareWave) {
        o.insert(QStringLiteral("amplitude"), p.amplitude);
        o.insert(QStringLiteral("periodS"), p.periodS);
        o.insert(QStringLiteral("offset"), p.offset);
    } else if (p.kind == K::SetPoints) {
        QJsonArray points;
        for (const auto& [t, v] : p.setPoints)
            points.append(QJsonArray{t, v});
        o.insert(QStringLiteral("setPoints"), points);
    } else if (p.isExcitation()) {
        const ident::ExcitationSettings& e = p.excitation;
        o.insert(QStringLiteral("fromHz"), e.fromHz);
        o.insert(QStringLiteral("toHz"), e.toHz);
        o.insert(QStringLiteral("durationS"), e.durationS);
        o.insert(QStringLiteral("amplitude"), e.amplitude);
        o.insert(QStringLiteral("offset"), e.offset);
        if (p.kind == K::Pulses) {
            o.insert(QStringLiteral("pulseWidthS"), e.pulseWidthS);
            o.insert(QStringLiteral("pulsePeriodS"), e.pulsePeriodS);
        }
    }
    return o;
}
} // namespace

SessionInfo describeRun(const QString& rigName, const engine::RigConfig& rig,
                        const engine::ExperimentConfig& experiment, bool serialDrive, RunLength length)
{
    SessionInfo info;
    info.name = (rigName + QLatin1Char(' ') + experiment.source).toStdString();
    info.rig = rigName.toStdString();
    QJsonObject rigJson{{QStringLiteral("source"), rig.source},
                        {QStringLiteral("kind"), rig.kind == engine::RigKind::Arm ? QStringLiteral("arm")
                                                                                  : QStringLiteral("pendulum")},
                        {QStringLiteral("drive"), serialDrive ? QStringLiteral("serial") : QStringLiteral("simulation")}};
    if (rig.kind == engine::RigKind::Pendulum)   // the outer loop u = G (F r_shaped - y) the run started with
        rigJson.insert(QStringLiteral("outerLoop"), QJsonObject{{QStringLiteral("prefilter"), transferFunctionJson(rig.prefilter)},
                                                                {QStringLiteral("controller"), transferFunctionJson(rig.controller)}});
    info.rigParamsJson = io::compactJson(rigJson);

    const engine::ShaperSettings& shaper = experiment.shaper;
    QJsonObject e{{QStringLiteral("source"), experiment.source},
                  {QStringLiteral("seed"), static_cast<qint64>(experiment.seed)},
                  {QStringLiteral("shaper"), QString::fromStdString(std::string(control::shaperMethodName(shaper.method)))},
                  {QStringLiteral("shaperOn"), shaper.enabled},
                  {QStringLiteral("modes"), QString::fromLatin1(engine::modeSourceName(shaper.modes))},
                  {QStringLiteral("adaptive"), experiment.adaptive.enabled},
                  {QStringLiteral("program"), programJson(experiment.reference)}};
    if (length == RunLength::UntilStopped)
        e.insert(QStringLiteral("untilStopped"), true);   // a live run: its length is the recorded one
    else
        e.insert(QStringLiteral("durationS"), experiment.durationS);
    if (shaper.method != control::ShaperMethod::Off) {
        // The modes the shaper was designed for (an impulse method convolves one sequence per mode).
        QJsonArray modes;
        try {
            for (const control::Mode& m : engine::designModes(rig, shaper))
                modes.append(io::modeJson(m));
        } catch (const engine::ConfigError&) {
            // No modes from that source (the arm has no paper modes): the shaper is designed from the estimate.
        }
        e.insert(QStringLiteral("shapedModes"), modes);
        if (shaper.method == control::ShaperMethod::Ei)
            e.insert(QStringLiteral("eiTolerance"), shaper.eiTolerance);
    }
    if (experiment.adaptive.enabled)
        e.insert(QStringLiteral("adaptiveStartS"), experiment.adaptive.startS);
    info.experimentJson = io::compactJson(e);
    info.appVersion = kVersion;
    return info;
}

engine::ReferenceProgram setPointsFromRecording(const Series& reference, double rateHz)
{
    if (!(rateHz > 0.0))
        throw std::invalid_argument("set points need a positive sample rate, got " + control::numberText(rateHz) + " Hz");
    engine::ReferenceProgram program;
    program.kind = engine::ReferenceProgram::Kind::SetPoints;
    if (reference.values.empty())
        return program;
    program.initial = reference.values.front();
    for (std::size_t k = 1; k < reference.values.size(); ++k)
        if (reference.values[k] != reference.values[k - 1])   // exact: the re-run must hold the recorded doubles
            program.setPoints.emplace_back(static_cast<double>(reference.ticks[k]) / rateHz, reference.values[k]);
    return program;
}

engine::ExperimentConfig recordedExperiment(const SessionSummary& session)
{
    const QJsonObject recorded = parseObject(session.experimentJson);
    const QString source = recorded.value(QLatin1String("source")).toString();
    if (source.isEmpty())
        throw WhatIfError(sessionName(session) + " does not record its experiment file (experiment: "
                          + session.experimentJson + ")");
    engine::ExperimentConfig e = engine::loadExperimentConfig(source);
    e.durationS = recorded.value(QLatin1String("durationS")).toDouble(e.durationS);
    e.seed = static_cast<std::uint64_t>(recorded.value(QLatin1String("seed")).toInteger(static_cast<qint64>(e.seed)));
    if (const auto method = control::parseShaperMethod(recorded.value(QLatin1String("shaper")).toString().toStdString()))
        e.shaper.method = *method;
    e.shaper.enabled = recorded.value(QLatin1String("shaperOn")).toBool(e.shaper.method != control::ShaperMethod::Off);
    e.adaptive.enabled = recorded.value(QLatin1String("adaptive")).toBool(e.adaptive.enabled);
    const auto modes = engine::parseModeSource(recorded.value(QLatin1String("modes")).toString());
    if (modes && *modes != engine::ModeSource::Custom)
        e.shaper.modes = *modes;
    else if (modes && e.shaper.modes != engine::ModeSource::Custom)
        throw WhatIfError(sessionName(session) + " designed its shaper for modes given on the command line, which "
                          "are not recorded: choose the modes (model or paper)");
    return e;
}

WhatIfResult whatIf(const SessionReader& session, const WhatIfOptions& options)
{
    const SessionSummary& s = session.summary();
    const QJsonObject rigParams = parseObject(s.rigParamsJson);
    engine::RigConfig rig;
    if (options.modelRig) {
        rig = *options.modelRig;
    } else if (rigParams.value(QLatin1String("drive")).toString() == QLatin1String("serial")) {
        throw WhatIfError(sessionName(s) + " was recorded from a serial rig: name a model rig to simulate instead");
    } else {
        const QString rigSource = rigParams.value(QLatin1String("source")).toString();
        if (rigSource.isEmpty())
            throw WhatIfError(sessionName(s) + " does not record its rig file (rig parameters: " + s.rigParamsJson + ")");
        rig = engine::loadRigConfig(rigSource);
    }
    const int r = session.signalIndex(engine::channel::kReference);
    if (r < 0 || session.endTick() <= session.firstTick())
        throw WhatIfError(sessionName(s) + " has no recorded reference r to re-run");

    WhatIfResult result;
    engine::ExperimentConfig& e = result.experiment;
    e = recordedExperiment(s);
    e.reference = setPointsFromRecording(session.samples(r, session.firstTick(), session.endTick()), s.sampleRateHz);
    e.durationS = static_cast<double>(session.endTick()) / s.sampleRateHz;   // as many ticks as recorded
    e.shaper.method = options.shaper.method;
    e.shaper.enabled = options.shaper.method != control::ShaperMethod::Off;
    if (options.shaper.modes) {
        if (*options.shaper.modes == engine::ModeSource::Custom)
            throw WhatIfError("a what-if run designs its shaper from the model's or the paper's modes");
        e.shaper.modes = *options.shaper.modes;
    }
    e.adaptive.enabled = e.shaper.enabled && options.shaper.adaptive.value_or(e.adaptive.enabled);

    engine::EngineOptions engineOptions;
    engineOptions.pacing = engine::Pacing::AsFastAsPossible;
    engineOptions.uiQueueCapacity = 1 << 14;
    if (!options.recordTo.empty())
        engineOptions.recorderQueueCapacity = 1 << 14;
    engine::Engine worker(std::make_unique<engine::Pipeline>(rig, e), engineOptions);
    result.layout = worker.layout();
    if (result.layout.sampleRateHz != s.sampleRateHz)
        throw WhatIfError(sessionName(s) + " was recorded at " + control::numberText(s.sampleRateHz) + " Hz, the rig "
                          + rig.source.toStdString() + " runs at " + control::numberText(result.layout.sampleRateHz) + " Hz");

    std::unique_ptr<Recorder> recorder;
    if (!options.recordTo.empty()) {
        SessionInfo info = describeRun(QString::fromStdString(s.rig), rig, e, false);
        info.name = "what if " + shaperText(e) + ": " + s.name;
        info.tags = {"what-if"};
        info.notes = "What if: the reference of " + sessionName(s) + " (" + s.name + ") re-run on the simulated rig "
                     + rig.source.toStdString() + " with shaper " + shaperText(e) + ".";
        recorder = std::make_unique<Recorder>(options.recordTo, info, worker.layout(), *worker.recorderFrames());
        recorder->addEvent({0, event_kind::kReferenceProgram,
                            io::compactJson({{QStringLiteral("program"), QString::fromLatin1(engine::referenceKindName(engine::ReferenceProgram::Kind::SetPoints))},
                                         {QStringLiteral("fromSession"), static_cast<qint64>(s.id)}})});
        recorder->addEvent({0, event_kind::kShaperToggled, io::compactJson({{QStringLiteral("on"), e.shaper.enabled}})});
        recorder->addEvent({0, event_kind::kMethodChanged,
                            io::compactJson({{QStringLiteral("method"), QString::fromStdString(std::string(control::shaperMethodName(e.shaper.method)))}})});
        recorder->start();
    }

    result.frames.reserve(static_cast<std::size_t>(worker.pipeline().durationTicks()));
    engine::runToTheEnd(worker, [&](const engine::Frame& frame) { result.frames.push_back(frame); });
    if (recorder) {
        recorder->stop();
        if (recorder->failed())
            throw DatabaseError(recorder->errorMessage());
        result.sessionId = recorder->sessionId();
    }
    return result;
}

std::vector<double> channelValues(const WhatIfResult& run, const char* name)
{
    const int index = run.layout.indexOf(name);
    std::vector<double> values;
    if (index < 0)
        return values;
    values.reserve(run.frames.size());
    for (const engine::Frame& f : run.frames)
        values.push_back(f.values[static_cast<std::size_t>(index)]);
    return values;
}

} // namespace posicast::storage
