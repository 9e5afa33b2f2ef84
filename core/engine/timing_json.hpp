#pragma once
// The worker's timing statistics as JSON, the one form `posicast-cli run --json` prints under "timing"
// and a recorded session keeps in its "timing" event (docs/engine.md "Timing statistics").

#include "core/engine/engine.hpp"

#include <QJsonObject>

namespace posicast::engine {

// {count, p50S, p99S, p999S, maxS, meanS} [s].
QJsonObject timingSummaryJson(const rig::TimingSummary& s);

// {ticks, policy, policyProblems, pacedByRig, lateness, compute, exchangeWait, missedDeadlines,
//  skippedTicks, framesDropped}.
QJsonObject timingJson(const EngineStatistics& stats);

} // namespace posicast::engine
