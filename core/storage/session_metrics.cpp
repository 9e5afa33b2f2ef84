#include "core/storage/session_metrics.hpp"

#include "core/control/number_text.hpp"

#include "core/control/response_metrics.hpp"
#include "core/control/status.hpp"
#include "core/engine/experiment.hpp"
#include "core/engine/frame.hpp"

#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace posicast::storage {

const char* measuredChannel(const SessionReader& session)
{
    return session.signalIndex(engine::channel::kOutput) >= 0 ? engine::channel::kOutput : engine::channel::kPosition;
}

namespace {
struct TickRange {
    std::int64_t from = 0, to = 0;   // absolute ticks, to exclusive
};

TickRange ticksOf(const SessionReader& session, const MetricsWindow& window)
{
    return {session.firstTick() + std::max<std::int64_t>(0, window.fromTick),
            window.toTick > window.fromTick ? std::min(session.endTick(), session.firstTick() + window.toTick)
                                            : session.endTick()};
}

QJsonObject objectOf(const std::string& json)
{
    return QJsonDocument::fromJson(QByteArray::fromStdString(json)).object();
}

// The kind a program's name spells (a name this build does not know: none).
std::optional<engine::ReferenceProgram::Kind> kindOf(const QJsonValue& name)
{
    return name.isString() ? engine::parseReferenceKind(name.toString()) : std::nullopt;
}
} // namespace

std::string stepsNotMeasured(const SessionReader& session, const MetricsWindow& window)
{
    const TickRange ticks = ticksOf(session, window);
    // The program at the window's start, then every change inside it.
    std::optional<engine::ReferenceProgram::Kind> kind =
        kindOf(objectOf(session.summary().experimentJson).value(QLatin1String("program")).toObject().value(QLatin1String("kind")));
    const auto reason = [&] { return kind ? engine::stepsNotMeasured(*kind) : std::string(); };
    for (const Event& e : session.events(std::numeric_limits<std::int64_t>::min(), ticks.to)) {
        if (e.kind != event_kind::kReferenceProgram)
            continue;
        const auto changed = kindOf(objectOf(e.payloadJson).value(QLatin1String("program")));
        if (!changed)
            continue;
        if (e.tick > ticks.from)   // the program in force from before the window up to this change inside it
            if (std::string why = reason(); !why.empty())
                return why;
        kind = changed;
    }
    return reason();
}

control::ResponseMetrics sessionMetrics(const SessionReader& session, const MetricsWindow& window)
{
    const TickRange ticks = ticksOf(session, window);
    const std::int64_t from = ticks.from, to = ticks.to;
    const auto values = [&](const char* name) {
        const int index = session.signalIndex(name);
        return index < 0 || to <= from ? std::vector<double>{} : session.samples(index, from, to).values;
    };
    std::vector<double> acceleration = values(engine::channel::kAcceleration);
    if (window.accelerationFilter && !acceleration.empty())
        acceleration = control::zeroPhaseFilter(*window.accelerationFilter, acceleration);
    const std::vector<double> reference = values(engine::channel::kReference);
    const std::string measured = window.measured.empty() ? measuredChannel(session) : window.measured;
    if (session.signalIndex(measured) < 0)
        throw std::invalid_argument(control::message("session ", session.summary().id, " has no channel '", measured, "' to measure"));
    const std::vector<double> output = values(measured.c_str());
    const std::vector<double> shaped = values(engine::channel::kShapedReference);
    const std::size_t n = std::min(reference.size(), output.size());
    control::MetricOptions options = window.options;
    options.stepsNotMeasured = stepsNotMeasured(session, window);
    return control::responseMetrics({std::span(reference).first(n), std::span(output).first(n), shaped, acceleration},
                                    session.summary().sampleRateHz, options);
}

} // namespace posicast::storage
