// posicast-cli calibrate: run an excitation program on a rig (simulated, as fast as it goes; or serial, in
// real time) with the shaper off, identify its modes from the reference-to-acceleration response and rank
// the shapers for it; --record keeps the run as a session that `identify --session` re-analyses.

#include "app/cli/cli_support.hpp"
#include "app/cli/identification_output.hpp"
#include "app/cli/run_support.hpp"
#include "app/common/termination_signals.hpp"
#include "core/engine/headless_run.hpp"
#include "core/engine/pipeline.hpp"
#include "core/ident/excitation.hpp"
#include "core/storage/calibration_session.hpp"

#include <chrono>
#include <stdexcept>

namespace posicast::cli {
namespace {

using ExcitationKind = ident::ExcitationKind; // unqualified below, so lupdate files the strings under posicast::cli

ExcitationKind parseExcitation(const QString& text)
{
    if (const std::optional<ExcitationKind> kind = ident::parseExcitationKind(text.toStdString()))
        return *kind;
    throw UsageError(tr("--excitation: '%1' is not sweep, multisine or pulses").arg(text));
}

} // namespace

int runCalibrate(const QStringList& args)
{
    QCommandLineParser parser;
    const QCommandLineOption json(QStringLiteral("json"), tr("Print the result as JSON."));
    const FitBandOptions band = fitBandOptions();
    const QCommandLineOption rigOption(QStringLiteral("rig"), tr("arm, pendulum, a rig file or serial:PATH."), tr("RIG"),
                                       QStringLiteral("arm"));
    const QCommandLineOption excitation(QStringLiteral("excitation"), tr("sweep (default), multisine or pulses."), tr("KIND"),
                                        QStringLiteral("sweep"));
    const QCommandLineOption duration(QStringLiteral("duration"), tr("Length of the excitation [s] (default 60)."),
                                      QStringLiteral("S"), QStringLiteral("60"));
    const QCommandLineOption amplitude(QStringLiteral("amplitude"),
                                       tr("Peak of the excitation about zero [reference unit] (default 0.1)."), tr("A"),
                                       QStringLiteral("0.1"));
    const QCommandLineOption seed(QStringLiteral("seed"), tr("Random seed of the rig's noise."), tr("N"), QStringLiteral("1"));
    const QCommandLineOption record(QStringLiteral("record"), tr("Record the run as a session (see 'posicast-cli sessions')."));
    const QCommandLineOption db(QStringLiteral("db"), tr("Session library for --record (default: the setting, else the application-data folder)."), tr("FILE"));
    const SerialOptions serialFlags = serialOptions();
    const RealTimeOptions rt;
    parser.addOptions({json, rigOption, excitation, duration, amplitude, seed, record, db});
    parser.addOptions(band.all());
    parser.addOptions(serialFlags.all());
    parser.addOptions(rt.all());
    if (!parseArguments(parser, args,
                        tr("Excite a rig over a band, identify its modes (with uncertainties) and rank the shapers for it.")))
        return 0;

    if (parser.isSet(db) && !parser.isSet(record))
        throw UsageError(tr("--db names the library for --record; give --record too (or use 'posicast-cli sessions --db')"));
    const QString library = libraryOption(parser, db);
    // SIGTERM and SIGINT from here on end the run safely: the rig tripped, the recording closed.
    app::TerminationSignals::install();
    // A serial rig is connected first: its HELLO names the model (and the rate).
    QString rigName = parser.value(rigOption);
    std::unique_ptr<rig::SerialRig> serial = connectSerialRig(parser.value(rigOption), parser, serialFlags, rt, rigName);
    rig::SerialRig* const serialRig = serial.get();
    const engine::RigConfig rig = loadRig(rigName);
    engine::ExperimentConfig experiment;
    experiment.source = QStringLiteral("calibrate");
    experiment.seed = parseSeed(QStringLiteral("--seed"), parser.value(seed));
    const double rate = serialRig ? serialRig->info().sampleRateHz : rig.sampleRateHz();

    ident::ExcitationSettings settings;
    settings.kind = parseExcitation(parser.value(excitation));
    const ident::IdentificationOptions options = readFitBand(parser, band, rate);
    settings.fromHz = options.fit.fromHz;
    settings.toHz = options.fit.toHz;
    settings.durationS = parseNumber(QStringLiteral("--duration"), parser.value(duration));
    settings.amplitude = parseNumber(QStringLiteral("--amplitude"), parser.value(amplitude));
    experiment.durationS = settings.durationS;
    experiment.reference = engine::excitationProgram(settings);
    if (const control::Status s = experiment.reference.validateOn(engine::excitationBounds(rig, rate)); !s)
        throw UsageError(tr("excitation: %1").arg(QString::fromStdString(s.error().text())));
    const std::size_t samples = ident::excitationSamples(settings, rate);
    checkpoint();

    // The run: a simulation as fast as it goes (every frame kept), a serial rig in real time; tripped at its end.
    engine::Engine worker(std::make_unique<engine::Pipeline>(rig, experiment, std::move(serial)),
                          headlessEngineOptions(serialRig != nullptr, rt.apply(parser, experiment.realTime), parser.isSet(record)));
    const std::unique_ptr<storage::Recorder> recorder =
        parser.isSet(record) ? startRecording(library, rigName, rig, experiment, worker, serialRig != nullptr) : nullptr;
    if (recorder)   // re-opened, the session is identified over its own band and samples
        recorder->addEvent(storage::excitationEvent(settings));
    const int in = worker.layout().indexOf(engine::channel::kShapedReference);
    const int outIndex = worker.layout().indexOf(engine::channel::kAcceleration);
    std::vector<double> input, output;
    input.reserve(samples);
    output.reserve(samples);
    std::uint64_t lost = 0;
    bool faulted = false;
    engine::runToTheEnd(worker, [&](const engine::Frame& frame) {
        faulted = faulted || (frame.flags & engine::kRigFault) != 0;
        if (faulted || input.size() >= samples)
            return;
        lost += frame.tick - input.size() - lost;   // a real-time worker drops what the queue cannot take
        input.push_back(frame.values[std::size_t(in)]);
        output.push_back(frame.values[std::size_t(outIndex)]);
    }, std::chrono::milliseconds(1), &app::TerminationSignals::flag());
    const RunEnd end = endRun(worker, serialRig, recorder.get());
    const bool stopAcknowledged = end.stopAcknowledged;
    if (end.statistics.rigFaulted)
        throw RunError(tr("%1: nothing was identified").arg(faultText(end)));
    if (end.signal != 0)
        return reportInterruption(QStringLiteral("calibrate"), end);
    if (lost > 0)
        throw RunError(tr("%1 frames of the excitation were lost: an identification needs every sample").arg(lost));
    const ident::Identification id = identifyRecords(input, output, rate, options);

    if (parser.isSet(json)) {
        QJsonObject result = io::calibrationJson(id, serialRig ? parser.value(rigOption) : rig.source, settings);
        if (serialRig)   // how the line carried the excitation: late ticks reused the rig's previous answer
            result.insert(QStringLiteral("serial"), serialJson(*serialRig, stopAcknowledged));
        printJson(result);
        return 0;
    }
    out() << tr("Rig %1: %2 excitation, %3 to %4 Hz, %5 s, amplitude %6; reference r to acceleration acc")
                 .arg(serialRig ? parser.value(rigOption) : rig.source, parser.value(excitation))
                 .arg(settings.fromHz)
                 .arg(settings.toHz)
                 .arg(settings.durationS)
                 .arg(settings.amplitude)
          << '\n';
    if (serialRig) {
        printSerialLine(*serialRig);
        out() << tr("After the run: %1.").arg(end.safeState) << '\n';
    }
    printIdentification(id);
    return 0;
}

} // namespace posicast::cli
