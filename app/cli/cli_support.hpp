#pragma once
// Helpers every subcommand uses: strict option parsing (unknown flags are usage errors), number parsing
// that names the bad value, and output in human form or as JSON.

#include "app/cli/cli_command.hpp"
#include "core/control/parameter_range.hpp"
#include "core/control/response_metrics.hpp"

#include <QCommandLineParser>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#include <cstdint>
#include <optional>
#include <string>

namespace posicast::cli {

// Translates in the "posicast::cli" context, the one lupdate gives tr() calls in this namespace.
QString tr(const char* text);

// Parses args with parser (adds --help); throws UsageError naming an unknown option, a stray argument or
// an option given an empty value (no path, name or number is empty). Returns false if --help was given and
// the help has been printed.
bool parseArguments(QCommandLineParser& parser, const QStringList& args, const QString& description);

// A finite number from an option's text, or UsageError naming the option and the text.
double parseNumber(const QString& option, const QString& text);
int parseInteger(const QString& option, const QString& text);
// The same within range, else UsageError "--every: 3e+09 is outside [1, 360] deg": a count or a size is never
// clamped, wrapped or cast from a number outside it. parseInteger's range lies within int's.
double parseNumber(const QString& option, const QString& text, const control::Range& range);
int parseInteger(const QString& option, const QString& text, const control::Range& range);
// A seed: a whole number in engine::kSeed (one range for every seed of every subcommand and file).
std::uint64_t parseSeed(const QString& option, const QString& text);

// "COMMAND ACTION ...": adds options to parser, splits args from index first on into options and
// positional arguments (what starts with '-' is an option, followed by its value if it has a value name;
// "-1" is a bad id, not an option), parses the options (as parseArguments, --help
// naming "COMMAND ACTION", or "COMMAND" when first is 1: no action was given) and returns the positional
// arguments; std::nullopt when --help was given and the help has been printed.
std::optional<QStringList> parseActionArguments(QCommandLineParser& parser, const QStringList& args, qsizetype first,
                                                const QList<QCommandLineOption>& options, const QString& description);

// The session library a --db option names: empty when it is not given (the default library, which
// libraryPath resolves). An empty value given is refused (UsageError naming the option): it would read as
// "not given" and record into, list or delete from the default library.
QString libraryOption(const QCommandLineParser& parser, const QCommandLineOption& db);
// The library's path: libraryOption's, else the default library (storage::defaultDatabasePath).
std::string libraryPath(const QCommandLineParser& parser, const QCommandLineOption& db);

QTextStream& out();
QTextStream& err();

// Prints a JSON object on one line (for scripts) followed by a newline.
void printJson(const QJsonObject& object);

// A number, or null where it is not finite (JSON has no NaN).
QJsonValue jsonNumber(double v);

// One step's metrics as every subcommand writes them (run, sessions show, sessions whatif): timeS (of the
// step, from the record's start), from, to, overshootPercent, settlingBandPercent, settlingTimeS,
// residualRms, rmsAcceleration, residualAcceleration.
QJsonObject stepMetricsJson(const control::StepMetrics& m, double rateHz);

// "stepsNotMeasured" as run and sessions show write it beside "steps": the reference's kind when it is not
// stepwise (control::ResponseMetrics::stepsNotMeasured), null when its steps were measured, so that a script
// tells "no step happened" from "not a stepwise reference".
QJsonValue stepsNotMeasuredJson(const std::string& why);

// The line in place of the steps of a reference that is not stepwise, pointing to what applies instead: its
// identification, of sessionId (0: the run was not recorded) in the library database (empty: the default).
QString noStepsText(const std::string& why, qint64 sessionId, const QString& database);

} // namespace posicast::cli
