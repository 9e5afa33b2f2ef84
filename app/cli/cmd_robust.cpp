// posicast-cli robust: Monte-Carlo over a rig's uncertain parameters (core/study): the family's closed-loop
// modes, each shaper's residual vibration (and with --nonlinear the settling time of a full run) with
// median, p95 and worst case, and the shortest shaper whose p95 residual vibration stays under --vtol.

#include "app/cli/cli_support.hpp"
#include "app/cli/run_support.hpp"
#include "app/cli/shaper_options.hpp"
#include "core/engine/modal.hpp"
#include "core/io/mode_json.hpp"
#include "core/study/robustness_study.hpp"

#include <QJsonArray>

namespace posicast::cli {
namespace {

using study::StudyShaper; // unqualified in signatures below, so that lupdate keeps this file's tr() context

// The ranges of study::StudyOptions, as the options spell them.
constexpr control::Range kSamples{1, 100000, "samples"};
constexpr control::Range kModes{1, double(engine::kMaxShaperModes), "modes"};
constexpr control::Range kThreads{0, 1024, "threads"};

// METHOD[:MODES]: "zvd", "zvd:3" (ZVD on the first three nominal modes, of the rig's nominalModes).
StudyShaper parseStudyShaper(const QString& text, double ei, std::size_t nominalModes)
{
    const QStringList parts = text.split(QLatin1Char(':'));
    if (parts.size() > 2)
        throw UsageError(tr("--method: '%1' is not METHOD[:MODES] (e.g. zvd or zvd:3)").arg(text));
    StudyShaper shaper;
    shaper.spec.method = parseShaperOption(QStringLiteral("--method"), parts[0]);
    shaper.spec.tolerableVibration = ei;
    if (parts.size() == 2) {
        shaper.modes = static_cast<std::uint32_t>(parseInteger(QStringLiteral("--method %1").arg(text), parts[1], kModes));
        if (shaper.modes > nominalModes)
            throw UsageError(tr("--method %1: the rig has %2 nominal modes to design for").arg(text).arg(nominalModes));
    }
    return shaper;
}

QJsonObject distributionJson(const study::Distribution& d)
{
    return {{QStringLiteral("median"), jsonNumber(d.median)}, {QStringLiteral("p95"), jsonNumber(d.p95)},
            {QStringLiteral("worst"), jsonNumber(d.worst)}, {QStringLiteral("worstSample"), qint64(d.worstSample)},
            {QStringLiteral("missing"), qint64(d.missing)}};
}

QJsonObject parametersJson(const study::StudyResult& r, std::size_t sample)
{
    QJsonObject o;
    for (std::size_t p = 0; p < r.parameters.size(); ++p)
        o.insert(QString::fromStdString(r.parameters[p].name), r.samples[sample][p]);
    return o;
}

QString parametersText(const study::StudyResult& r, std::size_t sample)
{
    QStringList parts;
    for (std::size_t p = 0; p < r.parameters.size(); ++p)
        parts << QStringLiteral("%1 = %2").arg(QString::fromStdString(r.parameters[p].name)).arg(r.samples[sample][p], 0, 'g', 4);
    return parts.join(QStringLiteral(", "));
}

} // namespace

int runRobust(const QStringList& args)
{
    QCommandLineParser parser;
    const QCommandLineOption rigOption(QStringLiteral("rig"), tr("Rig file or built-in name (pendulum, arm)."), QStringLiteral("RIG"),
                                       QStringLiteral("pendulum"));
    const QCommandLineOption methods(QStringLiteral("method"),
                                     tr("A shaper to study, METHOD[:MODES] (%1; MODES: the first nominal modes it is designed "
                                        "for, default 1, at most the rig's; repeatable; default zv, zvd, ei, si and zvd on all modes).")
                                         .arg(methodNames(true)),
                                     QStringLiteral("METHOD"));
    const QCommandLineOption samples(QStringLiteral("samples"), tr("Samples of the family (default 200)."), QStringLiteral("N"),
                                     QStringLiteral("200"));
    const QCommandLineOption seed(QStringLiteral("seed"), tr("Seed of the Latin hypercube (default 1)."), QStringLiteral("S"),
                                  QStringLiteral("1"));
    const QCommandLineOption vtol(QStringLiteral("vtol"),
                                  tr("Tolerable residual vibration V_tol of the recommendation and of SI (default 0.05)."),
                                  QStringLiteral("V"), QStringLiteral("0.05"));
    const QCommandLineOption modes(QStringLiteral("modes"),
                                   tr("Residual vibration: the largest over each sample's first K closed-loop modes (default 1)."),
                                   QStringLiteral("K"), QStringLiteral("1"));
    const QCommandLineOption nonlinear(QStringLiteral("nonlinear"), tr("Also run the experiment on every sample (full nonlinear model)."));
    const QCommandLineOption experimentOption(QStringLiteral("experiment"),
                                              tr("Experiment file or built-in name for --nonlinear (default: pendulum-square-zvd "
                                                 "on the pendulum, arm-adaptive-zv on the arm)."),
                                              QStringLiteral("FILE"));
    const QCommandLineOption threads(QStringLiteral("threads"), tr("Threads (default: every core)."), QStringLiteral("N"),
                                     QStringLiteral("0"));
    const QCommandLineOption json(QStringLiteral("json"), tr("Print the result as JSON."));
    for (const QCommandLineOption* o : {&rigOption, &methods, &samples, &seed, &vtol, &modes, &nonlinear, &experimentOption, &threads, &json})
        parser.addOption(*o);
    if (!parseArguments(parser, args, tr("Monte-Carlo over the rig's uncertain parameters: how each shaper holds up over the family.")))
        return 0;

    const engine::RigConfig rig = loadRig(parser.value(rigOption));
    study::StudyOptions options;
    options.samples = static_cast<std::size_t>(parseInteger(QStringLiteral("--samples"), parser.value(samples), kSamples));
    options.seed = parseSeed(QStringLiteral("--seed"), parser.value(seed));
    options.tolerableVibration = parseNumber(QStringLiteral("--vtol"), parser.value(vtol));
    options.evaluatedModes = static_cast<std::uint32_t>(parseInteger(QStringLiteral("--modes"), parser.value(modes), kModes));
    options.threads = static_cast<unsigned>(parseInteger(QStringLiteral("--threads"), parser.value(threads), kThreads));
    // By default ZVD on every nominal mode (up to kMaxShaperModes) besides the single-mode shapers.
    const std::size_t nominalModes = engine::closedLoopModes(rig).size();
    QStringList methodTexts = parser.values(methods);
    if (methodTexts.isEmpty()) {
        methodTexts = {QStringLiteral("zv"), QStringLiteral("zvd"), QStringLiteral("ei"), QStringLiteral("si")};
        if (nominalModes > 1)
            methodTexts << QStringLiteral("zvd:%1").arg(std::min<std::size_t>(nominalModes, engine::kMaxShaperModes));
    }
    for (const QString& text : methodTexts)
        options.shapers.push_back(parseStudyShaper(text, control::kTolerableVibration.defaultValue, nominalModes));
    if (parser.isSet(experimentOption) && !parser.isSet(nonlinear))
        throw UsageError(tr("--experiment names the run of --nonlinear; give --nonlinear too"));
    if (parser.isSet(nonlinear)) {
        const QString name = parser.isSet(experimentOption) ? parser.value(experimentOption) : engine::defaultExperiment(rig.kind);
        try {
            options.experiment = engine::loadExperimentConfig(name);
        } catch (const engine::ConfigError& e) {
            throw UsageError(QString::fromUtf8(e.what()));
        }
    }

    checkpoint();
    int lastPercent = -1;
    const study::StudyResult r = study::runStudy(rig, options, [&](std::size_t done, std::size_t total) {
        const int percent = static_cast<int>(100 * done / total);
        if (percent / 10 != lastPercent / 10 && total >= 50) {
            lastPercent = percent;
            err() << QStringLiteral("\r%1 / %2 (%3 %)").arg(done).arg(total).arg(percent) << (done == total ? "\n" : "");
            err().flush();
        }
    });

    if (parser.isSet(json)) {
        QJsonArray parameters;
        for (const qft::UncertainParameter& p : r.parameters)
            parameters.append(QJsonObject{{QStringLiteral("name"), QString::fromStdString(p.name)}, {QStringLiteral("min"), p.min},
                                          {QStringLiteral("max"), p.max}, {QStringLiteral("nominal"), p.nominal}});
        QJsonArray modeArray;
        for (std::size_t k = 0; k < r.nominalModes.size(); ++k)
            modeArray.append(QJsonObject{{QStringLiteral("nominal"), io::modeJson(r.nominalModes[k])},
                                         {QStringLiteral("naturalFrequency"), distributionJson(r.modeFrequency[k])},
                                         {QStringLiteral("naturalFrequencyMin"), jsonNumber(r.modeFrequencyMin[k])},
                                         {QStringLiteral("naturalFrequencyMax"), jsonNumber(r.modeFrequencyMax[k])},
                                         {QStringLiteral("damping"), distributionJson(r.modeDamping[k])},
                                         {QStringLiteral("dampingMin"), jsonNumber(r.modeDampingMin[k])},
                                         {QStringLiteral("dampingMax"), jsonNumber(r.modeDampingMax[k])}});
        QJsonArray shapers;
        for (const study::ShaperOutcome& o : r.shapers) {
            QJsonObject s{{QStringLiteral("method"), methodName(o.shaper.spec.method)},
                          {QStringLiteral("title"), QString::fromStdString(o.title)},
                          {QStringLiteral("modes"), qint64(o.shaper.modes)},
                          {QStringLiteral("duration"), o.sequence.duration()},
                          {QStringLiteral("impulses"), qint64(o.sequence.size())},
                          {QStringLiteral("residualVibration"), distributionJson(o.vibration)},
                          {QStringLiteral("worstVibrationParameters"), parametersJson(r, o.vibration.worstSample)}};
            if (control::shaperMethodInfo(o.shaper.spec.method).usesInsensitivity)
                s.insert(QStringLiteral("insensitivity"), o.shaper.spec.insensitivity);
            if (options.experiment) {
                s.insert(QStringLiteral("settlingTimeS"), distributionJson(o.settling));
                s.insert(QStringLiteral("worstSettlingParameters"), parametersJson(r, o.settling.worstSample));
                s.insert(QStringLiteral("residualAcceleration"), distributionJson(o.acceleration));
            }
            shapers.append(s);
        }
        QJsonObject result{{QStringLiteral("rig"), rig.source}, {QStringLiteral("samples"), qint64(options.samples)},
                           {QStringLiteral("seed"), qint64(options.seed)}, {QStringLiteral("threads"), qint64(r.threads)},
                           {QStringLiteral("tolerableVibration"), options.tolerableVibration},
                           {QStringLiteral("evaluatedModes"), qint64(options.evaluatedModes)},
                           {QStringLiteral("parameters"), parameters}, {QStringLiteral("modes"), modeArray},
                           {QStringLiteral("shapers"), shapers}};
        if (options.experiment)
            result.insert(QStringLiteral("experiment"), options.experiment->source);
        result.insert(QStringLiteral("recommended"), r.recommended ? QJsonValue(QString::fromStdString(r.shapers[*r.recommended].title))
                                                                   : QJsonValue());
        printJson(result);
        return 0;
    }

    out() << tr("%1: %2 samples (Latin hypercube, seed %3) on %4 threads over:").arg(rig.source).arg(options.samples).arg(options.seed).arg(r.threads) << '\n';
    for (const qft::UncertainParameter& p : r.parameters)
        out() << QStringLiteral("  %1 %2 .. %3 (nominal %4)\n").arg(QString::fromStdString(p.name)).arg(p.min).arg(p.max).arg(p.nominal);
    out() << tr("Closed-loop modes (nominal; median, range over the family):") << '\n';
    for (std::size_t k = 0; k < r.nominalModes.size(); ++k)
        out() << tr("  mode %1: \u03c9n %2 rad/s (%3, %4 .. %5), \u03b6 %6 (%7, %8 .. %9)")
                     .arg(k + 1)
                     .arg(r.nominalModes[k].naturalFrequency, 0, 'f', 3)
                     .arg(r.modeFrequency[k].median, 0, 'f', 3)
                     .arg(r.modeFrequencyMin[k], 0, 'f', 3)
                     .arg(r.modeFrequencyMax[k], 0, 'f', 3)
                     .arg(r.nominalModes[k].damping, 0, 'f', 4)
                     .arg(r.modeDamping[k].median, 0, 'f', 4)
                     .arg(r.modeDampingMin[k], 0, 'f', 4)
                     .arg(r.modeDampingMax[k], 0, 'f', 4)
              << '\n';
    out() << tr("Residual vibration over the first %1 mode(s) [%]; settling time (3 %) of the run [s]:").arg(options.evaluatedModes) << '\n';
    out() << QStringLiteral("%1 %2 %3 %4 %5").arg(tr("shaper"), -10).arg(tr("duration [s]"), 13).arg(tr("V median"), 9).arg(tr("V p95"), 8).arg(tr("V worst"), 8);
    if (options.experiment)
        out() << QStringLiteral(" %1 %2 %3").arg(tr("Ts median"), 10).arg(tr("Ts p95"), 8).arg(tr("Ts worst"), 9);
    out() << '\n';
    for (const study::ShaperOutcome& o : r.shapers) {
        out() << QStringLiteral("%1 %2 %3 %4 %5")
                     .arg(QString::fromStdString(o.title), -10)
                     .arg(o.sequence.duration(), 13, 'f', 3)
                     .arg(100 * o.vibration.median, 9, 'f', 2)
                     .arg(100 * o.vibration.p95, 8, 'f', 2)
                     .arg(100 * o.vibration.worst, 8, 'f', 2);
        if (options.experiment)
            out() << QStringLiteral(" %1 %2 %3").arg(o.settling.median, 10, 'f', 3).arg(o.settling.p95, 8, 'f', 3).arg(o.settling.worst, 9, 'f', 3);
        out() << '\n';
    }
    for (const study::ShaperOutcome& o : r.shapers)
        out() << tr("  %1: worst residual vibration at %2").arg(QString::fromStdString(o.title), parametersText(r, o.vibration.worstSample)) << '\n';
    if (r.recommended) {
        const study::ShaperOutcome& best = r.shapers[*r.recommended];
        out() << tr("Recommended: %1, the shortest shaper whose p95 residual vibration (%2 %) stays under %3 %; it delays the "
                    "reference by %4 s.")
                     .arg(QString::fromStdString(best.title))
                     .arg(100 * best.vibration.p95, 0, 'f', 2)
                     .arg(100 * options.tolerableVibration)
                     .arg(best.sequence.duration(), 0, 'f', 3)
              << '\n';
    } else {
        out() << tr("No shaper studied keeps the p95 residual vibration under %1 %; try si or a wider V_tol.").arg(100 * options.tolerableVibration)
              << '\n';
    }
    return 0;
}

} // namespace posicast::cli
