#include "app/cli/cli_support.hpp"

#include "core/storage/session_store.hpp"
#include "core/engine/experiment.hpp"

#include <QCoreApplication>

#include <cmath>

namespace posicast::cli {

QString tr(const char* text)
{
    return QCoreApplication::translate("posicast::cli", text);
}

bool parseArguments(QCommandLineParser& parser, const QStringList& args, const QString& description)
{
    parser.setApplicationDescription(description);
    parser.setOptionsAfterPositionalArgumentsMode(QCommandLineParser::ParseAsOptions);
    const QCommandLineOption help({QStringLiteral("h"), QStringLiteral("help")}, tr("Show this help."));
    parser.addOption(help);
    if (!parser.parse(args))
        throw UsageError(parser.errorText());
    if (parser.isSet(help)) {
        // Qt's first line names the executable's path; name the subcommand instead.
        const QString text = parser.helpText();
        out() << tr("Usage: posicast-cli %1 [options]").arg(args.value(0)) << text.mid(text.indexOf(QLatin1Char('\n')));
        return false;
    }
    const QStringList extra = parser.positionalArguments();
    if (!extra.isEmpty())
        throw UsageError(tr("unexpected argument '%1'").arg(extra.first()));
    // An empty path or name would fall back to a default, or fail only when the run has been made.
    for (const QString& name : parser.optionNames())
        for (const QString& value : parser.values(name))
            if (value.trimmed().isEmpty())
                throw UsageError(tr("%1%2: the value is empty").arg(name.size() == 1 ? QStringLiteral("-") : QStringLiteral("--"), name));
    return true;
}

double parseNumber(const QString& option, const QString& text)
{
    bool ok = false;
    const double value = text.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(value))
        throw UsageError(tr("%1: '%2' is not a finite number").arg(option, text));
    return value;
}

int parseInteger(const QString& option, const QString& text)
{
    bool ok = false;
    const int value = text.trimmed().toInt(&ok);
    if (!ok)
        throw UsageError(tr("%1: '%2' is not a whole number").arg(option, text));
    return value;
}

double parseNumber(const QString& option, const QString& text, const control::Range& range)
{
    const double value = parseNumber(option, text);
    if (const control::Status s = control::checkRange(option.toStdString().c_str(), value, range); !s)
        throw UsageError(QString::fromStdString(s.error().text()));
    return value;
}

int parseInteger(const QString& option, const QString& text, const control::Range& range)
{
    // Read as a number first, so that 3e9 or -1 is refused as out of range rather than as text.
    const double value = parseNumber(option, text, range);
    if (value != std::floor(value))
        throw UsageError(tr("%1: '%2' is not a whole number").arg(option, text));
    return static_cast<int>(value);   // in range, and every range given here lies within int's
}

std::uint64_t parseSeed(const QString& option, const QString& text)
{
    return static_cast<std::uint64_t>(parseInteger(option, text, engine::kSeed));
}

namespace {

// Arguments of a subcommand with positional ones among the options.
struct SplitArguments {
    QStringList options;
    QStringList positional;
};

SplitArguments splitArguments(const QStringList& args, qsizetype first, const QStringList& valueOptions)
{
    SplitArguments split;
    for (qsizetype i = first; i < args.size(); ++i) {
        bool number = false;
        args[i].toDouble(&number); // "-1" is a (bad) session id, not an option
        if (args[i].startsWith(QLatin1Char('-')) && !number) {
            split.options << args[i];
            if (valueOptions.contains(args[i]) && i + 1 < args.size())
                split.options << args[++i];
        } else {
            split.positional << args[i];
        }
    }
    return split;
}

} // namespace

std::optional<QStringList> parseActionArguments(QCommandLineParser& parser, const QStringList& args, qsizetype first,
                                                const QList<QCommandLineOption>& options, const QString& description)
{
    QStringList valueOptions;
    for (const QCommandLineOption& o : options) {
        parser.addOption(o);
        if (!o.valueName().isEmpty())
            for (const QString& name : o.names())
                valueOptions << (name.size() == 1 ? QStringLiteral("-") : QStringLiteral("--")) + name;
    }
    const SplitArguments split = splitArguments(args, first, valueOptions);
    const QString name = first > 1 ? args.value(0) + QLatin1Char(' ') + args.value(1) : args.value(0);
    if (!parseArguments(parser, QStringList{name} + split.options, description))
        return std::nullopt;
    return split.positional;
}

QTextStream& out()
{
    static QTextStream stream(stdout);
    return stream;
}

QTextStream& err()
{
    static QTextStream stream(stderr);
    return stream;
}

void printJson(const QJsonObject& object)
{
    out() << QJsonDocument(object).toJson(QJsonDocument::Compact) << '\n';
    out().flush();
}

QJsonValue jsonNumber(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue();
}

QJsonObject stepMetricsJson(const control::StepMetrics& m, double rateHz)
{
    return {{QStringLiteral("timeS"), double(m.begin) / rateHz},
            {QStringLiteral("from"), m.from},
            {QStringLiteral("to"), m.to},
            {QStringLiteral("overshootPercent"), jsonNumber(100.0 * m.overshoot)},
            {QStringLiteral("settlingBandPercent"), 100.0 * m.settlingBand},
            {QStringLiteral("settlingTimeS"), jsonNumber(m.settlingTime)},
            {QStringLiteral("residualRms"), jsonNumber(m.residualRms)},
            {QStringLiteral("rmsAcceleration"), jsonNumber(m.rmsAcceleration)},
            {QStringLiteral("residualAcceleration"), jsonNumber(m.residualAcceleration)}};
}

QJsonValue stepsNotMeasuredJson(const std::string& why)
{
    return why.empty() ? QJsonValue() : QJsonValue(QString::fromStdString(why));
}

QString noStepsText(const std::string& why, qint64 sessionId, const QString& database)
{
    const QString inDatabase = database.isEmpty() ? QString() : QStringLiteral(" --db ") + database;
    const QString identify = sessionId > 0 ? QStringLiteral("posicast-cli identify --session %1%2").arg(sessionId).arg(inDatabase)
                                           : tr("record the run (--record), then posicast-cli identify --session ID");
    return tr("No steps: the reference is an excitation (%1), and overshoot, settling and residual RMS do not apply "
              "to it. What applies is its identification: %2")
        .arg(QString::fromStdString(why), identify);
}

QString libraryOption(const QCommandLineParser& parser, const QCommandLineOption& db)
{
    if (!parser.isSet(db))
        return {};
    const QString path = parser.value(db);
    if (path.isEmpty())
        throw UsageError(tr("--%1: an empty path names no session library; give the library's file, or leave --%1 out "
                            "for the default library").arg(db.names().constFirst()));
    return path;
}

std::string libraryPath(const QCommandLineParser& parser, const QCommandLineOption& db)
{
    const QString path = libraryOption(parser, db);
    return path.isEmpty() ? storage::defaultDatabasePath() : path.toStdString();
}

} // namespace posicast::cli
