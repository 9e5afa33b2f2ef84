#include "core/storage/engine_recording.hpp"

#include "core/engine/timing_json.hpp"
#include "core/io/json_reader.hpp"
#include "core/storage/what_if.hpp"

#include <QJsonObject>

#include <stdexcept>

namespace posicast::storage {

std::unique_ptr<Recorder> startEngineRecording(const std::string& databasePath, const QString& rigName,
                                               const engine::RigConfig& rig, const engine::ExperimentConfig& experiment,
                                               bool serialDrive, engine::Engine& worker,
                                               const std::vector<std::string>& tags, Recorder::ErrorCallback onError,
                                               RunLength length)
{
    if (!worker.recorderFrames())
        throw std::logic_error("the engine was made without a recorder queue");
    const std::string path = databasePath.empty() ? defaultDatabasePath() : databasePath;
    SessionInfo info = describeRun(rigName, rig, experiment, serialDrive, length);
    info.tags = tags;
    const std::string_view method = control::shaperMethodName(experiment.shaper.method);
    auto recorder = std::make_unique<Recorder>(path, info, worker.layout(), *worker.recorderFrames());
    namespace ek = event_kind;
    recorder->addEvent({0, ek::kReferenceProgram,
                        io::compactJson({{QStringLiteral("program"), QString::fromLatin1(engine::referenceKindName(experiment.reference.kind))}})});
    recorder->addEvent({0, ek::kShaperToggled, io::compactJson({{QStringLiteral("on"), experiment.shaper.enabled}})});
    recorder->addEvent({0, ek::kMethodChanged, io::compactJson({{QStringLiteral("method"), QString::fromLatin1(method.data(), qsizetype(method.size()))}})});
    if (experiment.adaptive.enabled)
        recorder->addEvent({0, ek::kParameterChanged,
                            io::compactJson({{QStringLiteral("name"), QStringLiteral("adaptive_start_s")},
                                         {QStringLiteral("value"), experiment.adaptive.startS}})});
    recorder->setErrorCallback(std::move(onError));
    recorder->start();
    return recorder;
}

std::string timingEventPayload(const engine::EngineStatistics& stats)
{
    return io::compactJson(engine::timingJson(stats));
}

void recordTiming(Recorder& recorder, const engine::EngineStatistics& stats)
{
    recorder.addEvent({static_cast<std::int64_t>(stats.ticks), event_kind::kTiming, timingEventPayload(stats)});
}

} // namespace posicast::storage
