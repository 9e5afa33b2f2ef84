// posicast-cli latency: the worker's pacing loop alone - the same thread setup and the same absolute
// deadlines as a real-time run, with nothing to compute - so that a lab can check a PC before an
// experiment (the role cyclictest plays on a real-time Linux box). Prints the wake-up lateness
// percentiles, the missed deadlines and the scheduling the loop got (docs/engine.md "Checking a PC").

#include "app/cli/cli_support.hpp"
#include "app/cli/run_support.hpp"
#include "core/engine/timing_json.hpp"
#include "core/rig/realtime.hpp"
#include "core/rig/timing_histogram.hpp"

#include <QJsonArray>

#include <cmath>
#include <thread>

namespace posicast::cli {
namespace {

struct LatencyResult {
    rig::ThreadReport report;
    std::uint64_t wakeups = 0;
    std::uint64_t missed = 0;
    std::uint64_t skipped = 0;
};

} // namespace

int runLatency(const QStringList& args)
{
    QCommandLineParser parser;
    const QCommandLineOption rate(QStringLiteral("rate"), tr("Loop rate [Hz] (default 1000)."), tr("HZ"), QStringLiteral("1000"));
    const QCommandLineOption duration(QStringLiteral("duration"), tr("Measure this long [s] (default 10)."), tr("S"), QStringLiteral("10"));
    const QCommandLineOption json(QStringLiteral("json"), tr("Print the result as JSON."));
    const RealTimeOptions rt;
    parser.addOptions({rate, duration, json});
    parser.addOptions(rt.all());
    if (!parseArguments(parser, args, tr("Measure the real-time worker's wake-up lateness on this machine (as cyclictest does).")))
        return 0;
    const double rateHz = parseNumber(QStringLiteral("--rate"), parser.value(rate));
    if (!(rateHz >= 1.0 && rateHz <= 100000.0))
        throw UsageError(tr("--rate: %1 Hz is outside 1 to 100000 Hz").arg(rateHz));
    const double durationS = parseNumber(QStringLiteral("--duration"), parser.value(duration));
    if (!(durationS > 0.0 && durationS <= 86400.0))
        throw UsageError(tr("--duration: %1 s is outside (0, 86400] s").arg(durationS));
    const rig::RealTimeSettings settings = rt.apply(parser, rig::RealTimeSettings{});
    checkpoint();

    const auto periodNs = static_cast<std::int64_t>(std::llround(1e9 / rateHz));
    const auto ticks = static_cast<std::uint64_t>(std::llround(durationS * rateHz));
    rig::TimingHistogram lateness;
    LatencyResult result;
    // The worker's loop (engine.cpp) with an empty tick: its own thread, its own scheduling.
    std::thread loop([&] {
        result.report = rig::makeCurrentThreadRealTime(settings);
        rig::DeadlinePacer pacer(periodNs, static_cast<std::int64_t>(std::llround(settings.spinTailS * 1e9)));
        pacer.start();
        std::uint64_t done = 0;
        while (done < ticks) {
            const rig::DeadlinePacer::Wake w = pacer.wait();
            lateness.add(w.latenessNs);
            // The deadlines of the measured span only: a late last wake skips past its end.
            const std::uint64_t skipped = std::min<std::uint64_t>(w.skipped, ticks - done - 1);
            done += 1 + skipped;
            result.skipped += skipped;
            ++result.wakeups;
        }
        result.missed = pacer.missed();
    });
    loop.join();

    const rig::TimingSummary s = lateness.summary();
    const auto& edges = engine::TimingStatistics::kLatenessEdgesNs;
    const auto counts = lateness.counts(edges);
    if (parser.isSet(json)) {
        QJsonArray histogram;
        for (std::size_t i = 0; i < counts.size(); ++i)
            histogram.append(QJsonObject{{QStringLiteral("fromS"), 1e-9 * double(edges[i])},
                                         {QStringLiteral("count"), double(counts[i])}});
        printJson({{QStringLiteral("rateHz"), rateHz},
                   {QStringLiteral("durationS"), durationS},
                   {QStringLiteral("policy"), QString::fromStdString(result.report.describe())},
                   {QStringLiteral("policyProblems"), QString::fromStdString(result.report.problems)},
                   {QStringLiteral("cpuLatencyHeld"), result.report.cpuLatencyHeld},
                   {QStringLiteral("wakeups"), double(result.wakeups)},
                   {QStringLiteral("lateness"), engine::timingSummaryJson(s)},
                   {QStringLiteral("missedDeadlines"), double(result.missed)},
                   {QStringLiteral("skippedTicks"), double(result.skipped)},
                   {QStringLiteral("histogram"), histogram}});
        return 0;
    }
    const auto us = [](double seconds) { return QString::number(seconds * 1e6, 'f', 1); };
    out() << tr("Pacing loop at %1 Hz for %2 s: %3%4")
                 .arg(rateHz).arg(durationS)
                 .arg(QString::fromStdString(result.report.describe()),
                      result.report.problems.empty() ? QString() : QStringLiteral(" (%1)").arg(QString::fromStdString(result.report.problems)))
          << '\n';
    out() << tr("Wake-up lateness over %1 wake-ups: p50 %2 us, p99 %3 us, p99.9 %4 us, max %5 us")
                 .arg(s.count).arg(us(s.p50S), us(s.p99S), us(s.p999S), us(s.maxS))
          << '\n';
    out() << tr("Missed deadlines (woke more than one period late) %1, ticks skipped %2").arg(result.missed).arg(result.skipped) << '\n';
    for (std::size_t i = 0; i < counts.size(); ++i)
        out() << QStringLiteral("  >= %1 us: %2\n").arg(double(edges[i]) * 1e-3, 6, 'f', 0).arg(counts[i]);
    return 0;
}

} // namespace posicast::cli
