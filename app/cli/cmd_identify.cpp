// posicast-cli identify: the modes and the ranked shapers from a recorded session (r_shaped to acc by
// default) or from two columns of a CSV file.

#include "app/cli/cli_support.hpp"
#include "app/cli/identification_output.hpp"
#include "core/storage/calibration_session.hpp"
#include "core/storage/session_store.hpp"

#include <QFile>

#include <algorithm>
#include <cmath>

namespace posicast::cli {
namespace {

struct Records {
    std::vector<double> input, output;
    double sampleRateHz = 0.0;
    QString source;
    std::optional<ident::ExcitationSettings> excitation;   // a calibration's, kept with its session
};

Records fromSession(const std::string& path, std::int64_t id, const QString& inputName, const QString& outputName)
{
    try {
        storage::RecordedResponse recorded = storage::readRecordedResponse(path, id, inputName.toStdString(), outputName.toStdString());
        return {std::move(recorded.input), std::move(recorded.output), recorded.session.sampleRateHz, tr("session %1").arg(id),
                recorded.excitation};
    } catch (const storage::NoSuchSession& e) {
        throw UsageError(QString::fromUtf8(e.what()));
    } catch (const storage::DatabaseError& e) {   // a damaged library or session: not the user's input
        throw RunError(QString::fromUtf8(e.what()));
    } catch (const std::exception& e) {   // no such signal, a bad excitation event
        throw UsageError(QString::fromUtf8(e.what()));
    }
}

Records fromCsv(const QString& file, const QString& inputName, const QString& outputName, std::optional<double> rate)
{
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        throw UsageError(tr("%1: cannot be read (%2)").arg(file, f.errorString()));
    const QList<QByteArray> header = f.readLine().trimmed().split(',');
    const auto column = [&](const QString& name) {
        for (qsizetype i = 0; i < header.size(); ++i)
            if (QString::fromUtf8(header[i].trimmed()) == name)
                return int(i);
        return -1;
    };
    const int in = column(inputName), outColumn = column(outputName);
    const int time = std::max(column(QStringLiteral("t")), column(QStringLiteral("time")));
    if (in < 0 || outColumn < 0)
        throw UsageError(tr("%1: no column '%2'").arg(file, in < 0 ? inputName : outputName));
    if (!rate && time < 0)
        throw UsageError(tr("%1: no time column (t or time [s]); give the sample rate with --rate").arg(file));
    Records r;
    r.source = file;
    std::vector<double> times;
    int line = 1;
    while (!f.atEnd()) {
        ++line;
        const QList<QByteArray> fields = f.readLine().trimmed().split(',');
        if (fields.size() == 1 && fields[0].isEmpty())
            continue;
        const auto number = [&](int c) {
            bool ok = false;
            const double v = c < fields.size() ? fields[c].toDouble(&ok) : 0.0;
            if (!ok || !std::isfinite(v))
                throw UsageError(tr("%1: line %2, column %3: not a number").arg(file).arg(line).arg(c + 1));
            return v;
        };
        r.input.push_back(number(in));
        r.output.push_back(number(outColumn));
        if (time >= 0)
            times.push_back(number(time));
    }
    if (rate) {
        r.sampleRateHz = *rate;
    } else {
        if (times.size() < 2 || !(times.back() > times.front()))
            throw UsageError(tr("%1: the time column does not increase").arg(file));
        r.sampleRateHz = double(times.size() - 1) / (times.back() - times.front());
    }
    return r;
}

// --session: a library's session id (ids count from 1).
constexpr control::Range kSessionId{1, 1e9, ""};
// --rate of a CSV file: its band (ident::ExcitationSettings::kBandHz, up to 10 kHz) must fit below half of it.
constexpr control::Range kCsvRateHz{1e-3, 1e5, "Hz"};

} // namespace

int runIdentify(const QStringList& args)
{
    QCommandLineParser parser;
    const QCommandLineOption json(QStringLiteral("json"), tr("Print the result as JSON."));
    const QCommandLineOption session(QStringLiteral("session"), tr("A recorded session."), tr("ID"));
    const QCommandLineOption db(QStringLiteral("db"), tr("Session library (default: the setting, else the application-data folder)."),
                                tr("FILE"));
    const QCommandLineOption csv(QStringLiteral("csv"), tr("A CSV file with a header line of column names."), tr("FILE"));
    const QCommandLineOption input(QStringLiteral("input"), tr("The input signal or column (default r_shaped)."), tr("NAME"),
                                   QStringLiteral("r_shaped"));
    const QCommandLineOption output(QStringLiteral("output"), tr("The output signal or column (default acc)."), tr("NAME"),
                                    QStringLiteral("acc"));
    const QCommandLineOption rate(QStringLiteral("rate"), tr("Sample rate of the CSV [Hz] (default: from its t or time column)."),
                                  QStringLiteral("HZ"));
    const FitBandOptions band = fitBandOptions(true);
    parser.addOptions({json, session, db, csv, input, output, rate});
    parser.addOptions(band.all());
    if (!parseArguments(parser, args, tr("Identify the modes from a recorded session or a CSV file and rank the shapers.")))
        return 0;
    if (parser.isSet(session) == parser.isSet(csv))
        throw UsageError(tr("give either --session ID or --csv FILE"));
    if (parser.isSet(rate) && parser.isSet(session))
        throw UsageError(tr("--rate is the sample rate of a CSV file; a session records its own"));

    Records records;
    if (parser.isSet(session)) {
        const std::string path = libraryPath(parser, db);
        checkpoint();
        records = fromSession(path, parseInteger(QStringLiteral("--session"), parser.value(session), kSessionId), parser.value(input),
                              parser.value(output));
    } else {
        std::optional<double> r;
        if (parser.isSet(rate))
            r = parseNumber(QStringLiteral("--rate"), parser.value(rate), kCsvRateHz);
        checkpoint();
        records = fromCsv(parser.value(csv), parser.value(input), parser.value(output), r);
    }
    // A calibration's own band unless the options name another.
    const ident::IdentificationOptions options =
        readFitBand(parser, band, records.sampleRateHz, records.excitation ? &*records.excitation : nullptr);
    const ident::Identification id = identifyRecords(records.input, records.output, records.sampleRateHz, options);
    if (parser.isSet(json)) {
        QJsonObject result = io::identificationJson(id);
        result.insert(QStringLiteral("source"), records.source);
        result.insert(QStringLiteral("input"), parser.value(input));
        result.insert(QStringLiteral("output"), parser.value(output));
        printJson(result);
        return 0;
    }
    out() << tr("%1: %2 to %3, %4 samples at %5 Hz")
                 .arg(records.source, parser.value(input), parser.value(output))
                 .arg(records.input.size())
                 .arg(records.sampleRateHz)
          << '\n';
    printIdentification(id);
    return 0;
}

} // namespace posicast::cli
