// posicast-cli calibrate: run an excitation program on a simulated rig (shaper off), identify its modes
// from the reference-to-acceleration response and rank the shapers for it.

#include "app/cli/cli_support.hpp"
#include "app/cli/identification_output.hpp"
#include "app/cli/run_support.hpp"
#include "core/engine/pipeline.hpp"
#include "core/ident/excitation.hpp"

#include <stdexcept>

namespace posicast::cli {
namespace {

using ExcitationKind = ident::ExcitationKind; // unqualified below, so lupdate files the strings under posicast::cli

ExcitationKind parseExcitation(const QString& text)
{
    if (text == QLatin1String("sweep"))
        return ident::ExcitationKind::Sweep;
    if (text == QLatin1String("multisine"))
        return ident::ExcitationKind::Multisine;
    if (text == QLatin1String("pulses"))
        return ident::ExcitationKind::Pulses;
    throw UsageError(tr("--excitation: '%1' is not sweep, multisine or pulses").arg(text));
}

int runCalibrate(const QStringList& args)
{
    QCommandLineParser parser;
    const QCommandLineOption json(QStringLiteral("json"), tr("Print the result as JSON."));
    const QCommandLineOption rigOption(QStringLiteral("rig"), tr("arm, pendulum or a rig file."), tr("RIG"), QStringLiteral("arm"));
    const QCommandLineOption excitation(QStringLiteral("excitation"), tr("sweep (default), multisine or pulses."), tr("KIND"),
                                        QStringLiteral("sweep"));
    const QCommandLineOption from(QStringLiteral("from"), tr("Lower end of the band [Hz] (default 0.2)."), QStringLiteral("HZ"),
                                  QStringLiteral("0.2"));
    const QCommandLineOption to(QStringLiteral("to"), tr("Upper end of the band [Hz] (default 50)."), QStringLiteral("HZ"),
                                QStringLiteral("50"));
    const QCommandLineOption duration(QStringLiteral("duration"), tr("Length of the excitation [s] (default 60)."),
                                      QStringLiteral("S"), QStringLiteral("60"));
    const QCommandLineOption amplitude(QStringLiteral("amplitude"),
                                       tr("Peak of the excitation about zero [reference unit] (default 0.1)."), tr("A"),
                                       QStringLiteral("0.1"));
    const QCommandLineOption maxModes(QStringLiteral("max-modes"), tr("The most modes the fit tries (default 6)."), tr("N"),
                                      QStringLiteral("6"));
    const QCommandLineOption seed(QStringLiteral("seed"), tr("Random seed of the rig's noise."), tr("N"), QStringLiteral("1"));
    parser.addOptions({json, rigOption, excitation, from, to, duration, amplitude, maxModes, seed});
    if (!parseArguments(parser, args,
                        tr("Excite a rig over a band, identify its modes (with uncertainties) and rank the shapers for it.")))
        return 0;

    const engine::RigConfig rig = loadRig(parser.value(rigOption));
    engine::ExperimentConfig experiment;
    experiment.source = QStringLiteral("calibrate");
    experiment.seed = static_cast<std::uint64_t>(parseInteger(QStringLiteral("--seed"), parser.value(seed)));
    const double rate = engine::Pipeline(rig, experiment).sampleRateHz();

    ident::ExcitationSettings settings;
    settings.kind = parseExcitation(parser.value(excitation));
    settings.fromHz = parseNumber(QStringLiteral("--from"), parser.value(from));
    settings.toHz = std::min(parseNumber(QStringLiteral("--to"), parser.value(to)), 0.45 * rate);
    settings.durationS = parseNumber(QStringLiteral("--duration"), parser.value(duration));
    settings.amplitude = parseNumber(QStringLiteral("--amplitude"), parser.value(amplitude));
    std::vector<double> program;
    try {
        program = ident::excitationSignal(settings, rate);
    } catch (const std::invalid_argument& e) {
        throw UsageError(tr("excitation: %1").arg(QString::fromUtf8(e.what())));
    }
    experiment.durationS = settings.durationS;
    experiment.reference.kind = engine::ReferenceProgram::Kind::SetPoints;
    for (std::size_t k = 0; k < program.size(); ++k)
        experiment.reference.setPoints.emplace_back(double(k) / rate, program[k]);

    engine::Pipeline pipeline(rig, experiment);
    const int in = pipeline.layout().indexOf(engine::channel::kShapedReference);
    const int outIndex = pipeline.layout().indexOf(engine::channel::kAcceleration);
    std::vector<double> input, output;
    input.reserve(program.size());
    output.reserve(program.size());
    engine::Frame frame;
    while (!pipeline.finished()) {
        pipeline.step(frame);
        input.push_back(frame.values[std::size_t(in)]);
        output.push_back(frame.values[std::size_t(outIndex)]);
    }
    const ident::IdentificationOptions options =
        identificationOptions(settings.fromHz, settings.toHz, parseInteger(QStringLiteral("--max-modes"), parser.value(maxModes)));
    const ident::Identification id = identifyRecords(input, output, rate, options);

    if (parser.isSet(json)) {
        const QJsonObject result = ui::calibrationJson(id, rig.source, settings);
        printJson(result);
        return 0;
    }
    out() << tr("Rig %1: %2 excitation, %3 to %4 Hz, %5 s, amplitude %6; reference r to acceleration acc")
                 .arg(rig.source, parser.value(excitation))
                 .arg(settings.fromHz)
                 .arg(settings.toHz)
                 .arg(settings.durationS)
                 .arg(settings.amplitude)
          << '\n';
    printIdentification(id);
    return 0;
}

const CliRegistration registration{
    {"calibrate", QT_TRANSLATE_NOOP("posicast::cli", "Excite a rig, identify its modes and rank the shapers for it."),
     &runCalibrate}};

} // namespace
} // namespace posicast::cli
