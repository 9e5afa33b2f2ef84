#include "core/storage/session_metrics.hpp"

#include "core/control/number_text.hpp"

#include "core/control/response_metrics.hpp"
#include "core/control/status.hpp"
#include "core/engine/frame.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace posicast::storage {

const char* measuredChannel(const SessionReader& session)
{
    return session.signalIndex(engine::channel::kOutput) >= 0 ? engine::channel::kOutput : engine::channel::kPosition;
}

control::ResponseMetrics sessionMetrics(const SessionReader& session, const MetricsWindow& window)
{
    const std::int64_t from = session.firstTick() + std::max<std::int64_t>(0, window.fromTick);
    const std::int64_t to = window.toTick > window.fromTick
                                ? std::min(session.endTick(), session.firstTick() + window.toTick)
                                : session.endTick();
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
    return control::responseMetrics({std::span(reference).first(n), std::span(output).first(n), shaped, acceleration},
                                    session.summary().sampleRateHz, window.options);
}

} // namespace posicast::storage
