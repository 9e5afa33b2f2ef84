// posicast-cli sessions list|show|export|delete|whatif: the session library without a screen (the lab
// server's, --server URL, and publishing to it: app/cli/cmd_lab.cpp).

#include "app/cli/cli_support.hpp"
#include "app/cli/lab_sessions.hpp"
#include "app/cli/run_support.hpp"
#include "app/cli/shaper_options.hpp"
#include "core/storage/export.hpp"
#include "core/storage/session_metrics.hpp"
#include "core/storage/session_reader.hpp"
#include "core/storage/session_store.hpp"
#include "core/storage/what_if.hpp"

#include <QJsonArray>
#include <QJsonParseError>

#include <algorithm>
#include <cmath>
#include <memory>

namespace posicast::cli {
namespace {

QJsonValue parseJson(const std::string& text)
{
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(text));
    return doc.isObject() ? QJsonValue(doc.object()) : QJsonValue(QString::fromStdString(text));
}

QString status(const storage::SessionSummary& s)
{
    if (s.endReason)
        return tr("stopped on error");
    return s.interrupted() ? tr("interrupted") : tr("complete");
}

QJsonObject toJson(const storage::SessionSummary& s)
{
    QJsonArray tags;
    for (const std::string& t : s.tags)
        tags.append(QString::fromStdString(t));
    QJsonObject o{{QStringLiteral("id"), static_cast<qint64>(s.id)},
                  {QStringLiteral("name"), QString::fromStdString(s.name)},
                  {QStringLiteral("started"), QString::fromStdString(s.startedUtc)},
                  {QStringLiteral("ended"), s.endedUtc ? QJsonValue(QString::fromStdString(*s.endedUtc)) : QJsonValue()},
                  {QStringLiteral("interrupted"), s.interrupted()},
                  {QStringLiteral("rig"), QString::fromStdString(s.rig)},
                  {QStringLiteral("rigParameters"), parseJson(s.rigParamsJson)},
                  {QStringLiteral("experiment"), parseJson(s.experimentJson)},
                  {QStringLiteral("appVersion"), QString::fromStdString(s.appVersion)},
                  {QStringLiteral("sampleRateHz"), s.sampleRateHz},
                  {QStringLiteral("frames"), static_cast<qint64>(s.frameCount)},
                  {QStringLiteral("durationS"), s.durationS()},
                  {QStringLiteral("notes"), QString::fromStdString(s.notes)},
                  {QStringLiteral("tags"), tags}};
    if (s.endReason)
        o.insert(QStringLiteral("endReason"), QString::fromStdString(*s.endReason));
    return o;
}

qint64 sessionId(const QStringList& positional)
{
    if (positional.isEmpty())
        throw UsageError(tr("a session id is needed (see 'posicast-cli sessions list')"));
    bool ok = false;
    const qint64 id = positional.first().toLongLong(&ok);
    if (!ok || id <= 0)
        throw UsageError(tr("'%1' is not a session id").arg(positional.first()));
    return id;
}

// A record's metrics as JSON: the band and window it was measured with, every step, the acceleration figures.
QJsonObject toJson(const control::ResponseMetrics& m, const control::MetricOptions& options, double rateHz)
{
    QJsonArray steps;
    for (const control::StepMetrics& step : m.steps)
        steps.append(stepMetricsJson(step, rateHz));
    return {{QStringLiteral("settlingBandPercent"), 100.0 * m.settlingBand},
            {QStringLiteral("residualWindowS"), options.residualWindow},
            {QStringLiteral("steps"), steps},
            {QStringLiteral("stepsNotMeasured"), stepsNotMeasuredJson(m.stepsNotMeasured)},
            {QStringLiteral("rmsAcceleration"), jsonNumber(m.rmsAcceleration)},
            {QStringLiteral("residualAcceleration"), jsonNumber(m.residualAcceleration)}};
}

// The metrics of r, r_shaped, the measured output and acc (channels of one record, of equal length).
control::ResponseMetrics recordMetrics(const std::vector<double>& reference, const std::vector<double>& shaped,
                                       const std::vector<double>& output, const std::vector<double>& acceleration,
                                       double rateHz)
{
    const std::size_t n = std::min(reference.size(), output.size());
    return control::responseMetrics({std::span(reference).first(n), std::span(output).first(n), shaped, acceleration}, rateHz);
}

// sessions whatif: the recorded reference re-run with another shaper; per-step metrics side by side. Refused
// for an excitation (storage::stepsNotMeasured), which has no steps.
int whatIf(const std::string& path, qint64 id, const QCommandLineParser& parser)
{
    const auto option = [&](const char* name) { return parser.value(QString::fromLatin1(name)); };
    const auto isSet = [&](const char* name) { return parser.isSet(QString::fromLatin1(name)); };
    if (!isSet("shaper"))
        throw UsageError(tr("whatif needs --shaper METHOD (%1)").arg(methodNames()));
    storage::WhatIfOptions options;
    const control::ShaperMethod method = parseShaperOption(QStringLiteral("--shaper"), option("shaper"));
    options.shaper.method = method;
    if (isSet("adaptive") && isSet("no-adaptive"))
        throw UsageError(tr("--adaptive and --no-adaptive exclude each other"));
    if (isSet("adaptive") && method == control::ShaperMethod::Off)
        throw UsageError(tr("--adaptive needs a shaper (--shaper METHOD other than off)"));
    if (isSet("adaptive") || isSet("no-adaptive"))
        options.shaper.adaptive = isSet("adaptive");
    if (isSet("modes")) {
        const QString m = option("modes");
        if (m != QLatin1String("model") && m != QLatin1String("paper"))
            throw UsageError(tr("--modes: '%1' is not model or paper").arg(m));
        options.shaper.modes = m == QLatin1String("paper") ? engine::ModeSource::Paper : engine::ModeSource::Model;
    }
    if (isSet("model"))
        options.modelRig = loadRig(option("model"));
    if (isSet("record"))
        options.recordTo = path;

    std::unique_ptr<storage::SessionReader> reader;
    try {
        reader = std::make_unique<storage::SessionReader>(path, id);
    } catch (const storage::NoSuchSession& e) {
        throw UsageError(QString::fromUtf8(e.what()));
    }
    // A what-if compares the responses to the recorded steps; re-running an excitation with another shaper
    // would only print its samples as steps. What answers "which shaper?" for it is its identification.
    if (const std::string why = storage::stepsNotMeasured(*reader); !why.empty())
        throw UsageError(tr("session %1's reference is an excitation (%2): a what-if compares the responses to its steps, "
                            "and an excitation has none. Its identification ranks what each shaper leaves of the "
                            "measured modes: posicast-cli identify --session %1%3")
                             .arg(id).arg(QString::fromStdString(why), isSet("db") ? QStringLiteral(" --db ") + option("db") : QString()));
    const storage::WhatIfResult run = storage::whatIf(*reader, options);

    namespace ch = engine::channel;
    const auto recorded = [&](const char* name) {
        const int index = reader->signalIndex(name);
        return index < 0 ? std::vector<double>{} : reader->samples(index, reader->firstTick(), reader->endTick()).values;
    };
    const double rateHz = reader->summary().sampleRateHz;
    const char* measured = storage::measuredChannel(*reader);
    const control::ResponseMetrics originalMetrics = recordMetrics(recorded(ch::kReference), recorded(ch::kShapedReference),
                                                                   recorded(measured), recorded(ch::kAcceleration), rateHz);
    const control::ResponseMetrics rerunMetrics =
        recordMetrics(storage::channelValues(run, ch::kReference), storage::channelValues(run, ch::kShapedReference),
                      storage::channelValues(run, measured), storage::channelValues(run, ch::kAcceleration), rateHz);
    const std::vector<control::StepMetrics>& original = originalMetrics.steps;
    const std::vector<control::StepMetrics>& rerun = rerunMetrics.steps;
    const QString shaper = methodName(run.experiment.shaper.method);
    const std::size_t steps = std::min(original.size(), rerun.size());

    if (parser.isSet(QStringLiteral("json"))) {
        QJsonArray stepArray;
        for (std::size_t k = 0; k < steps; ++k)
            stepArray.append(QJsonObject{{QStringLiteral("timeS"), double(original[k].begin) / rateHz},
                                         {QStringLiteral("from"), original[k].from},
                                         {QStringLiteral("to"), original[k].to},
                                         {QStringLiteral("original"), stepMetricsJson(original[k], rateHz)},
                                         {QStringLiteral("whatIf"), stepMetricsJson(rerun[k], rateHz)},
                                         {QStringLiteral("rmsRatio"), jsonNumber(control::rmsRatio(original[k].rmsAcceleration, rerun[k].rmsAcceleration))}});
        printJson({{QStringLiteral("session"), static_cast<qint64>(id)},
                   {QStringLiteral("shaper"), shaper},
                   {QStringLiteral("adaptive"), run.experiment.adaptive.enabled},
                   {QStringLiteral("modes"), QString::fromLatin1(engine::modeSourceName(run.experiment.shaper.modes))},
                   {QStringLiteral("setPoints"), static_cast<qint64>(run.experiment.reference.setPoints.size())},
                   {QStringLiteral("frames"), static_cast<qint64>(run.frames.size())},
                   {QStringLiteral("recordedSession"), run.sessionId > 0 ? QJsonValue(static_cast<qint64>(run.sessionId)) : QJsonValue()},
                   {QStringLiteral("measuredChannel"), QLatin1String(measured)},
                   {QStringLiteral("settlingBandPercent"), 100.0 * originalMetrics.settlingBand},
                   {QStringLiteral("steps"), stepArray},
                   {QStringLiteral("rmsAcceleration"), QJsonObject{{QStringLiteral("original"), jsonNumber(originalMetrics.rmsAcceleration)},
                                                                   {QStringLiteral("whatIf"), jsonNumber(rerunMetrics.rmsAcceleration)},
                                                                   {QStringLiteral("ratio"), jsonNumber(control::rmsRatio(originalMetrics.rmsAcceleration, rerunMetrics.rmsAcceleration))}}}});
        return 0;
    }
    const auto num = [](double v, int decimals) { return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("-"); };
    const auto pair = [&](double a, double b, int decimals) { return QStringLiteral("%1 %2").arg(num(a, decimals), 7).arg(num(b, decimals), 7); };
    out() << tr("Session %1 (%2) re-run with shaper %3%4: %5 set points, %6 frames")
                 .arg(id).arg(QString::fromStdString(reader->summary().name), shaper,
                              run.experiment.adaptive.enabled ? tr(" (adaptive)") : QString())
                 .arg(run.experiment.reference.setPoints.size()).arg(run.frames.size())
          << '\n';
    out() << tr("Each column: original, what if. Settling in a %1 % band, residual = half the peak-to-peak acceleration after the move.")
                 .arg(100.0 * originalMetrics.settlingBand) << '\n';
    out() << tr("    time  from ->    to    overshoot [%]     settling [s]     residual acc          RMS acc  ratio") << '\n';
    for (std::size_t k = 0; k < steps; ++k) {
        const control::StepMetrics& a = original[k];
        const control::StepMetrics& b = rerun[k];
        out() << QStringLiteral("%1 s %2 -> %3  %4  %5  %6  %7  %8\n")
                     .arg(double(original[k].begin) / rateHz, 6, 'f', 2)
                     .arg(original[k].from, 5, 'f', 2).arg(original[k].to, 5, 'f', 2)
                     .arg(pair(100.0 * a.overshoot, 100.0 * b.overshoot, 1), pair(a.settlingTime, b.settlingTime, 3),
                          pair(a.residualAcceleration, b.residualAcceleration, 4), pair(a.rmsAcceleration, b.rmsAcceleration, 4),
                          num(control::rmsRatio(a.rmsAcceleration, b.rmsAcceleration), 3));
    }
    out() << tr("RMS acceleration over the run: %1 -> %2 (ratio %3)")
                 .arg(num(originalMetrics.rmsAcceleration, 4), num(rerunMetrics.rmsAcceleration, 4),
                      num(control::rmsRatio(originalMetrics.rmsAcceleration, rerunMetrics.rmsAcceleration), 3))
          << '\n';
    if (run.sessionId > 0)
        err() << tr("Recorded session %1 (%2 frames)").arg(run.sessionId).arg(run.frames.size()) << '\n';
    return 0;
}

// sessions verify [ID]: the library as a whole (SQLite's integrity check, every page and index, and the
// references between rows), then every chunk of one session (or of all) read and checked with the session's
// structure; exit 1 on damage. A file that is no library (or one this build cannot read) is refused as a whole,
// on stderr, before any session is blamed.
int verify(const std::string& path, qint64 onlyId, bool asJson)
{
    storage::SessionStore store(path, storage::Database::Mode::ReadOnly);
    QJsonArray libraryDamage;
    const auto libraryDamaged = [&](const std::string& what) { libraryDamage.append(QString::fromStdString(what)); };
    std::vector<qint64> ids;
    try {
        for (const std::string& p : store.database().integrityProblems())
            libraryDamaged(p);
        if (onlyId > 0) {
            ids.push_back(onlyId);
        } else if (store.database().schemaVersion() >= 2) {
            // The ids alone: a session whose summary is damaged is reported below, not in place of the rest.
            storage::Statement rows(store.database(), "SELECT id FROM session ORDER BY id");
            while (rows.step())
                ids.push_back(rows.integer(0));
        }
    } catch (const storage::DatabaseError& e) {
        libraryDamaged(e.what()); // damage met while checking: the sessions found so far are still verified
    }
    QJsonArray reports;
    bool allOk = libraryDamage.isEmpty();
    if (!asJson) {
        out() << (allOk ? tr("Library %1: ok (integrity check)").arg(QString::fromStdString(path))
                        : tr("Library %1: DAMAGED").arg(QString::fromStdString(path)))
              << '\n';
        for (const QJsonValue& line : std::as_const(libraryDamage))
            out() << "  " << line.toString() << '\n';
    }
    for (const qint64 id : ids) {
        QJsonObject report{{QStringLiteral("id"), id}};
        QJsonArray damage;
        QStringList lines;
        try {
            const storage::SessionReader reader(path, id);
            const storage::VerifyReport r = reader.verify();
            report.insert(QStringLiteral("chunks"), static_cast<qint64>(r.chunks));
            report.insert(QStringLiteral("unchecked"), static_cast<qint64>(r.unchecked));
            for (const storage::ChunkDamage& d : r.damage) {
                damage.append(QJsonObject{{QStringLiteral("signal"), QString::fromStdString(d.signal)},
                                          {QStringLiteral("firstTick"), static_cast<qint64>(d.firstTick)},
                                          {QStringLiteral("lastTick"), static_cast<qint64>(d.lastTick)},
                                          {QStringLiteral("fromS"), d.fromS},
                                          {QStringLiteral("toS"), d.toS},
                                          {QStringLiteral("what"), QString::fromStdString(d.what)}});
                lines << QString::fromStdString(storage::describe(d));
            }
            for (const std::string& p : r.problems) {
                damage.append(QJsonObject{{QStringLiteral("what"), QString::fromStdString(p)}});
                lines << QString::fromStdString(p);
            }
            if (lines.isEmpty())
                lines << (r.unchecked > 0 ? tr("%1 chunks ok (%2 recorded without checksums: lengths and min/max checked)")
                                                .arg(r.chunks).arg(r.unchecked)
                                          : tr("%1 chunks ok").arg(r.chunks));
        } catch (const storage::NoSuchSession& e) {
            throw UsageError(QString::fromUtf8(e.what()));
        } catch (const storage::DatabaseError& e) {
            damage.append(QJsonObject{{QStringLiteral("what"), QString::fromUtf8(e.what())}});
            lines << QString::fromUtf8(e.what());
        }
        report.insert(QStringLiteral("ok"), damage.isEmpty());
        report.insert(QStringLiteral("damage"), damage);
        reports.append(report);
        allOk = allOk && damage.isEmpty();
        if (!asJson) {
            out() << (damage.isEmpty() ? tr("Session %1: %2").arg(id).arg(lines.first())
                                       : tr("Session %1: DAMAGED").arg(id))
                  << '\n';
            if (!damage.isEmpty())
                for (const QString& line : lines)
                    out() << "  " << line << '\n';
        }
    }
    if (asJson)
        printJson({{QStringLiteral("database"), QString::fromStdString(path)}, {QStringLiteral("ok"), allOk},
                   {QStringLiteral("library"), QJsonObject{{QStringLiteral("ok"), libraryDamage.isEmpty()},
                                                           {QStringLiteral("damage"), libraryDamage}}},
                   {QStringLiteral("sessions"), reports}});
    else if (ids.empty())
        out() << tr("No sessions in %1").arg(QString::fromStdString(path)) << '\n';
    out().flush();
    return allOk ? 0 : 1;
}

} // namespace

int runSessions(const QStringList& given)
{
    QStringList args = given;
    if (const auto handled = runLabSessions(args))
        return *handled;
    // An option where the action belongs ("sessions --db FILE") is no action.
    const QString action = args.value(1).startsWith(QLatin1Char('-')) ? QString() : args.value(1);
    const QStringList actions{QStringLiteral("list"), QStringLiteral("show"), QStringLiteral("export"),
                              QStringLiteral("delete"), QStringLiteral("whatif"), QStringLiteral("verify")};
    const bool helpAsked = args.contains(QStringLiteral("--help")) || args.contains(QStringLiteral("-h"));
    if (action.isEmpty() && !helpAsked)
        throw UsageError(tr("say what to do: list, show, export, delete, verify or whatif"));
    QCommandLineParser parser;
    const QCommandLineOption db(QStringLiteral("db"), tr("Session library (default: the setting, else the application-data folder)."), tr("FILE"));
    const QCommandLineOption json(QStringLiteral("json"), tr("Print the result as JSON."));
    const QCommandLineOption search(QStringLiteral("search"), tr("list: only sessions whose name, rig, notes or a tag contain TEXT."), tr("TEXT"));
    const QCommandLineOption format(QStringLiteral("format"), tr("export: csv or mat (MATLAB level 5)."), tr("FORMAT"), QStringLiteral("csv"));
    const QCommandLineOption outFile(QStringLiteral("out"), tr("export: the file to write."), tr("FILE"));
    const QCommandLineOption shaper(QStringLiteral("shaper"), tr("whatif: the shaper to re-run with (%1).").arg(methodNames()), tr("METHOD"));
    const QCommandLineOption adaptive(QStringLiteral("adaptive"), tr("whatif: tune the shaper online (RLS)."));
    const QCommandLineOption fixed(QStringLiteral("no-adaptive"), tr("whatif: do not tune the shaper online."));
    const QCommandLineOption modes(QStringLiteral("modes"), tr("whatif: design from the rig's 'model' modes or the 'paper' ones."), tr("SOURCE"));
    const QCommandLineOption model(QStringLiteral("model"), tr("whatif: simulate this rig (arm, pendulum or a rig file); needed for sessions of a serial rig."), tr("RIG"));
    const QCommandLineOption record(QStringLiteral("record"), tr("whatif: record the re-run as a session tagged 'what-if'."));

    // The action and a session id are positional; everything else is an option.
    const QString help = tr("Lists, shows, exports, deletes, verifies and re-runs (what if) recorded sessions.\n"
                            "  sessions list [--search TEXT]\n  sessions show ID\n"
                            "  sessions export ID --format csv|mat --out FILE\n  sessions delete ID\n"
                            "  sessions verify [ID]\n"
                            "  sessions whatif ID --shaper METHOD [--adaptive|--no-adaptive] [--modes model|paper] [--record]\n"
                            "  sessions publish ID|--all --server URL; list, show, export, whatif --server URL: the lab library");
    const std::optional<QStringList> parsed = parseActionArguments(parser, args, actions.contains(action) ? 2 : 1,
                                                                   {db, json, search, format, outFile, shaper, adaptive, fixed, modes, model, record}, help);
    if (!parsed)
        return 0;
    const QStringList& positional = *parsed;
    if (!actions.contains(action))
        throw UsageError(tr("unknown action '%1' (list, show, export, delete, verify or whatif)").arg(action));
    if (positional.size() > 1 || (action == QLatin1String("list") && !positional.isEmpty()))
        throw UsageError(tr("unexpected argument '%1'").arg(positional.last()));

    const std::string path = libraryPath(parser, db);
    if (action != QLatin1String("list") && (action != QLatin1String("verify") || !positional.isEmpty()))
        sessionId(positional);   // checked before the library is opened
    checkpoint();
    if (action == QLatin1String("list")) {
        std::unique_ptr<storage::SessionStore> store;
        try {
            store = std::make_unique<storage::SessionStore>(path, storage::Database::Mode::ReadOnly);
        } catch (const storage::NoSuchLibrary&) {
            if (parser.isSet(db))
                throw; // a mistyped --db is an error; the default library simply does not exist yet
        }
        const auto sessions = store ? store->list(parser.value(search).toStdString()) : std::vector<storage::SessionSummary>{};
        if (parser.isSet(json)) {
            QJsonArray all;
            for (const auto& s : sessions)
                all.append(toJson(s));
            printJson({{QStringLiteral("database"), QString::fromStdString(path)}, {QStringLiteral("sessions"), all}});
            return 0;
        }
        if (sessions.empty())
            out() << tr("No sessions in %1").arg(QString::fromStdString(path)) << '\n';
        for (const auto& s : sessions)
            out() << QStringLiteral("%1  %2  %3  %4 s  %5  %6")
                         .arg(s.id, 4).arg(QString::fromStdString(s.startedUtc), QString::fromStdString(s.rig))
                         .arg(s.durationS(), 0, 'f', 1).arg(status(s), QString::fromStdString(s.name))
                  << '\n';
        return 0;
    }

    if (action == QLatin1String("verify"))
        return verify(path, positional.isEmpty() ? 0 : sessionId(positional), parser.isSet(json));
    const qint64 id = sessionId(positional);
    if (action == QLatin1String("whatif"))
        return whatIf(path, id, parser);
    if (action == QLatin1String("show")) {
        const storage::SessionReader reader(path, id);
        const auto& s = reader.summary();
        QJsonArray signalArray;
        for (const auto& sig : reader.signalList())
            signalArray.append(QJsonObject{{QStringLiteral("name"), QString::fromStdString(sig.name)},
                                       {QStringLiteral("unit"), QString::fromStdString(sig.unit)},
                                       {QStringLiteral("label"), QString::fromStdString(sig.label)},
                                       {QStringLiteral("rateHz"), sig.rateHz}});
        QJsonArray events;
        for (const auto& e : reader.events())
            events.append(QJsonObject{{QStringLiteral("tick"), static_cast<qint64>(e.tick)},
                                      {QStringLiteral("kind"), QString::fromStdString(e.kind)},
                                      {QStringLiteral("payload"), parseJson(e.payloadJson)}});
        const storage::MetricsWindow window;
        const control::ResponseMetrics metrics = storage::sessionMetrics(reader, window);
        if (parser.isSet(json)) {
            QJsonObject o = toJson(s);
            o.insert(QStringLiteral("signals"), signalArray);
            o.insert(QStringLiteral("events"), events);
            QJsonObject m = toJson(metrics, window.options, s.sampleRateHz);
            m.insert(QStringLiteral("measuredChannel"), QLatin1String(storage::measuredChannel(reader)));
            o.insert(QStringLiteral("metrics"), m);
            printJson(o);
            return 0;
        }
        out() << tr("Session %1: %2").arg(s.id).arg(QString::fromStdString(s.name)) << '\n'
              << tr("  started %1, %2").arg(QString::fromStdString(s.startedUtc), status(s)) << '\n'
              << tr("  rig %1 %2, %3 Hz, %4 frames, %5 s")
                     .arg(QString::fromStdString(s.rig), QString::fromStdString(s.rigParamsJson))
                     .arg(s.sampleRateHz).arg(s.frameCount).arg(s.durationS(), 0, 'f', 3) << '\n';
        if (s.endReason)
            out() << "  " << QString::fromStdString(*s.endReason) << '\n';
        out() << tr("  signals:");
        for (const auto& sig : reader.signalList())
            out() << ' ' << QString::fromStdString(sig.name) << " [" << QString::fromStdString(sig.unit) << ']';
        out() << '\n' << tr("  %1 events").arg(reader.events().size()) << '\n';
        for (const auto& e : reader.events())
            out() << "    " << e.tick << ' ' << QString::fromStdString(e.kind) << ' '
                  << QString::fromStdString(e.payloadJson) << '\n';
        if (!metrics.stepsNotMeasured.empty())
            out() << "  " << noStepsText(metrics.stepsNotMeasured, s.id, parser.isSet(db) ? parser.value(db) : QString()) << '\n';
        else
            out() << tr("  metrics of %1 per step (settling in a %2 % band, residual RMS from %3 s):")
                         .arg(QLatin1String(storage::measuredChannel(reader)))
                         .arg(100.0 * metrics.settlingBand)
                         .arg(window.options.residualWindow)
                  << '\n';
        for (const control::StepMetrics& m : metrics.steps)
            out() << tr("    %1 s  %2 -> %3: overshoot %4 %, settling %5 s, residual RMS %6")
                         .arg(double(m.begin) / s.sampleRateHz, 0, 'f', 3)
                         .arg(m.from).arg(m.to)
                         .arg(std::isfinite(m.overshoot) ? QString::number(100.0 * m.overshoot, 'f', 1) : QStringLiteral("-"))
                         .arg(std::isfinite(m.settlingTime) ? QString::number(m.settlingTime, 'f', 3) : tr("not settled"))
                         .arg(std::isfinite(m.residualRms) ? QString::number(m.residualRms, 'g', 4) : QStringLiteral("-"))
                  << '\n';
        // What a record says whatever its reference: the acceleration over all of it.
        const int acc = reader.signalIndex(engine::channel::kAcceleration);
        if (acc >= 0)
            out() << tr("  RMS acceleration over the session: %1 %2")
                         .arg(std::isfinite(metrics.rmsAcceleration) ? QString::number(metrics.rmsAcceleration, 'g', 4) : QStringLiteral("-"),
                              QString::fromStdString(reader.signalList()[static_cast<std::size_t>(acc)].unit))
                  << '\n';
        return 0;
    }
    if (action == QLatin1String("export")) {
        if (!parser.isSet(outFile))
            throw UsageError(tr("export needs --out FILE"));
        const QString fmt = parser.value(format);
        if (fmt != QLatin1String("csv") && fmt != QLatin1String("mat"))
            throw UsageError(tr("--format: '%1' is neither csv nor mat").arg(fmt));
        const storage::SessionReader reader(path, id);
        const std::string target = parser.value(outFile).toStdString();
        if (fmt == QLatin1String("mat"))
            storage::exportMat(reader, target);
        else
            storage::exportCsv(reader, target);
        if (parser.isSet(json))
            printJson({{QStringLiteral("id"), static_cast<qint64>(id)}, {QStringLiteral("format"), fmt},
                       {QStringLiteral("out"), parser.value(outFile)},
                       {QStringLiteral("frames"), static_cast<qint64>(reader.summary().frameCount)}});
        else
            out() << tr("Wrote session %1 (%2 frames) to %3").arg(id).arg(reader.summary().frameCount).arg(parser.value(outFile)) << '\n';
        return 0;
    }
    // Opened to write, but never created: deleting from a mistyped path is an error, not a new library.
    { const storage::SessionStore existing(path, storage::Database::Mode::ReadOnly); }
    try {
        storage::SessionStore store(path);
        store.remove(id);
    } catch (const storage::NoSuchSession&) {
        throw;
    } catch (const storage::DatabaseError& e) {
        // A refused open or a failed write (a full disk): rolled back, the library as it was.
        throw RunError(tr("session %1 was not deleted: %2").arg(id).arg(QString::fromUtf8(e.what())));
    }
    if (parser.isSet(json))
        printJson({{QStringLiteral("deleted"), static_cast<qint64>(id)}});
    else
        out() << tr("Deleted session %1").arg(id) << '\n';
    return 0;
}

} // namespace posicast::cli
