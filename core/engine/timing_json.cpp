#include "core/engine/timing_json.hpp"

namespace posicast::engine {

QJsonObject timingSummaryJson(const rig::TimingSummary& s)
{
    return {{QStringLiteral("count"), double(s.count)}, {QStringLiteral("p50S"), s.p50S},
            {QStringLiteral("p99S"), s.p99S},           {QStringLiteral("p999S"), s.p999S},
            {QStringLiteral("maxS"), s.maxS},           {QStringLiteral("meanS"), s.meanS}};
}

QJsonObject timingJson(const EngineStatistics& stats)
{
    const TimingStatistics& t = stats.timing;
    return {{QStringLiteral("ticks"), double(stats.ticks)},
            {QStringLiteral("policy"), QString::fromStdString(t.policy)},
            {QStringLiteral("policyProblems"), QString::fromStdString(t.policyProblems)},
            {QStringLiteral("pacedByRig"), t.pacedByRig},
            {QStringLiteral("lateness"), timingSummaryJson(t.lateness)},
            {QStringLiteral("compute"), timingSummaryJson(t.compute)},
            {QStringLiteral("exchangeWait"), timingSummaryJson(t.exchangeWait)},
            {QStringLiteral("missedDeadlines"), double(t.missedDeadlines)},
            {QStringLiteral("skippedTicks"), double(t.skippedTicks)},
            {QStringLiteral("framesDropped"), double(stats.uiDropped + stats.recorderDropped)}};
}

} // namespace posicast::engine
