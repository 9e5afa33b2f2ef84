#pragma once
// Response metrics of a recorded session, for comparing sessions side by side and for the CLI's
// `sessions show`: control's one metrics API (control::responseMetrics) on the session's channels, over a
// window of ticks, with the acceleration optionally zero-phase filtered first.

#include "core/control/response_metrics.hpp"
#include "core/control/zero_phase_filter.hpp"
#include "core/storage/session_reader.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace posicast::storage {

struct MetricsWindow {
    std::int64_t fromTick = 0;  // relative to the session's first tick
    std::int64_t toTick = 0;    // exclusive; <= fromTick means to the end
    control::MetricOptions options;
    std::optional<control::Sos> accelerationFilter; // zero-phase filtered before the acceleration metrics
    std::string measured;       // the channel whose steps are measured; empty: measuredChannel(session)
};

// The channel whose steps are measured: what the operator positions ("out"; "y" in sessions that have no
// "out" channel). The same channel `posicast-cli run` measures.
const char* measuredChannel(const SessionReader& session);

// Why the steps of the session's reference over the window are not measured (engine::stepsNotMeasured of
// the programs in force there): the program its description records (describeRun's "program": {"kind"}),
// then each reference_program event that changed it. The first excitation's kind ("sweep"); empty when every
// program there is stepwise or the session records none (sessions of older builds: measured as before).
std::string stepsNotMeasured(const SessionReader& session, const MetricsWindow& window = {});

// The metrics of one session over a window, from its r, r_shaped (r if missing), measured output and acc
// channels; the steps only if its reference is stepwise there (options.stepsNotMeasured is set from
// stepsNotMeasured(session, window), whatever the window's options say). Throws std::invalid_argument on a
// bad option.
control::ResponseMetrics sessionMetrics(const SessionReader& session, const MetricsWindow& window = {});

} // namespace posicast::storage
