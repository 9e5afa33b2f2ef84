#include "core/storage/calibration_session.hpp"

#include "core/control/number_text.hpp"
#include "core/io/identification_json.hpp"
#include "core/io/json_reader.hpp"
#include "core/storage/session_reader.hpp"

#include <QByteArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <stdexcept>

namespace posicast::storage {

Event excitationEvent(const ident::ExcitationSettings& excitation)
{
    return {0, event_kind::kExcitation, io::compactJson(io::excitationJson(excitation))};
}

bool isCalibration(const SessionSummary& session)
{
    const QJsonDocument experiment = QJsonDocument::fromJson(QByteArray::fromStdString(session.experimentJson));
    return experiment.isObject() && experiment.object().value(QLatin1String("source")).toString() == QLatin1String(kCalibrationSource);
}

std::optional<ident::ExcitationSettings> recordedExcitation(const SessionSummary& session, const std::vector<Event>& events)
{
    for (const Event& event : events) {
        if (event.kind != event_kind::kExcitation)
            continue;
        const io::JsonReader reader(QStringLiteral("session %1").arg(session.id));
        const QJsonObject payload = reader.document(QByteArray::fromStdString(event.payloadJson));
        return io::readExcitation(reader, payload, QString::fromLatin1(event_kind::kExcitation), session.sampleRateHz);
    }
    return std::nullopt;
}

RecordedResponse readRecordedResponse(const std::string& libraryPath, std::int64_t sessionId, const std::string& input,
                                      const std::string& output)
{
    const SessionReader reader(libraryPath, sessionId);
    RecordedResponse r;
    r.session = reader.summary();
    r.excitation = recordedExcitation(r.session, reader.events());
    std::int64_t end = reader.endTick();
    if (r.excitation)   // the run went on for a moment after its excitation, until it was stopped
        end = std::min(end, reader.firstTick() + std::int64_t(ident::excitationSamples(*r.excitation, r.session.sampleRateHz)));
    const auto series = [&](const std::string& name, std::string& unit) {
        const int index = reader.signalIndex(name);
        if (index < 0)
            throw std::invalid_argument("session " + control::numberText(sessionId) + " has no signal '" + name + "'");
        unit = reader.signalList()[std::size_t(index)].unit;
        return reader.samples(index, reader.firstTick(), end).values;
    };
    r.input = series(input, r.inputUnit);
    r.output = series(output, r.outputUnit);
    // Both signals hold a sample of every frame; a session that lost chunks of one of them is damaged, not a
    // shorter record.
    if (r.input.size() != r.output.size())
        reader.database().fail("session " + control::numberText(sessionId) + ": signal '" + input + "' holds "
                               + control::numberText(r.input.size()) + " samples, '" + output + "' "
                               + control::numberText(r.output.size()) + " (damaged)");
    return r;
}

std::vector<SessionSummary> calibrationSessions(const std::string& libraryPath)
{
    std::vector<SessionSummary> calibrations;
    try {
        for (SessionSummary& s : SessionStore(libraryPath, Database::Mode::ReadOnly).list())
            if (isCalibration(s))
                calibrations.push_back(std::move(s));
    } catch (const NoSuchLibrary&) {
        // nothing recorded yet
    }
    return calibrations;
}

} // namespace posicast::storage
