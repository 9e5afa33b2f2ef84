// posicast-cli shaper: the impulse sequence of any impulse shaper of the registry for one or more modes
// (SI also for bands: --band), and with --rate the taps it runs with on that sample grid.

#include "app/cli/cli_support.hpp"
#include "app/cli/shaper_options.hpp"
#include "core/control/streaming_shaper.hpp"
#include "core/io/mode_json.hpp"

#include <QJsonArray>

#include <numbers>

namespace posicast::cli {
namespace {

// Each band with the worst residual vibration over it (the designer's dense check).
QJsonArray bandsJson(const ShaperChoice& choice)
{
    QJsonArray array;
    for (std::size_t i = 0; i < choice.bands.size(); ++i) {
        const control::InsensitivityBand& b = choice.bands[i];
        array.append(QJsonObject{{QStringLiteral("lowFrequency"), b.lowFrequency},
                                 {QStringLiteral("highFrequency"), b.highFrequency},
                                 {QStringLiteral("lowDamping"), b.lowDamping},
                                 {QStringLiteral("highDamping"), b.highDamping},
                                 {QStringLiteral("worstResidualVibration"), choice.bandWorstVibration[i]}});
    }
    return array;
}

} // namespace

int runShaper(const QStringList& args)
{
    QCommandLineParser parser;
    const ShaperOptions shaperOptions(parser);
    const QCommandLineOption rate(QStringLiteral("rate"), tr("Also show the taps at this sample rate [Hz]."),
                                  QStringLiteral("HZ"));
    const QCommandLineOption json(QStringLiteral("json"), tr("Print the result as JSON."));
    parser.addOption(rate);
    parser.addOption(json);
    if (!parseArguments(parser, args, tr("Design an impulse shaper and print its impulses (times in s).")))
        return 0;
    const ShaperChoice choice = shaperOptions.read(parser);
    const control::ImpulseSequence& s = choice.sequence;
    std::optional<control::ShaperTaps> taps;
    if (parser.isSet(rate))
        taps = control::ShaperTaps::sample(s, parseNumber(QStringLiteral("--rate"), parser.value(rate)));
    checkpoint();

    if (parser.isSet(json)) {
        QJsonObject result{{QStringLiteral("method"), methodName(choice.spec.method)},
                           {QStringLiteral("modes"), io::modesJson(choice.modes)},
                           {QStringLiteral("duration"), s.duration()}};
        if (control::shaperMethodInfo(choice.spec.method).usesTolerableVibration)
            result.insert(QStringLiteral("tolerableVibration"), choice.spec.tolerableVibration);
        if (control::shaperMethodInfo(choice.spec.method).usesInsensitivity && choice.bands.empty())
            result.insert(QStringLiteral("insensitivity"), choice.spec.insensitivity);
        if (!choice.bands.empty())
            result.insert(QStringLiteral("bands"), bandsJson(choice));
        QJsonArray impulses;
        for (const control::Impulse& p : s.impulses())
            impulses.append(QJsonObject{{QStringLiteral("time"), p.time}, {QStringLiteral("amplitude"), p.amplitude}});
        result.insert(QStringLiteral("impulses"), impulses);
        if (taps) {
            QJsonArray tapArray;
            for (const control::Tap& t : taps->taps())
                tapArray.append(QJsonObject{{QStringLiteral("delay"), static_cast<qint64>(t.delay)},
                                            {QStringLiteral("gain"), t.gain}});
            QJsonArray sampledV;
            for (const control::Mode& m : choice.modes)
                sampledV.append(control::residualVibration(taps->sequence(), m));
            result.insert(QStringLiteral("rate"), taps->sampleRate());
            result.insert(QStringLiteral("taps"), tapArray);
            result.insert(QStringLiteral("sampledResidualVibration"), sampledV);
        }
        printJson(result);
        return 0;
    }

    out() << tr("%1 shaper: impulses: %2, duration %3 s")
                 .arg(methodTitle(choice.spec.method))
                 .arg(s.size())
                 .arg(s.duration(), 0, 'f', 6)
          << '\n';
    if (control::shaperMethodInfo(choice.spec.method).usesTolerableVibration)
        out() << tr("  tolerable vibration V = %1 %").arg(100.0 * choice.spec.tolerableVibration) << '\n';
    for (std::size_t i = 0; i < choice.bands.size(); ++i)
        out() << tr("  band %1: \u03c9 = %2 to %3 rad/s, \u03b6 = %4 to %5, worst residual vibration %6 %")
                     .arg(i + 1)
                     .arg(choice.bands[i].lowFrequency)
                     .arg(choice.bands[i].highFrequency)
                     .arg(choice.bands[i].lowDamping)
                     .arg(choice.bands[i].highDamping)
                     .arg(100.0 * choice.bandWorstVibration[i], 0, 'f', 3)
              << '\n';
    if (control::shaperMethodInfo(choice.spec.method).usesInsensitivity && choice.bands.empty())
        out() << tr("  insensitivity I = %1 (band \u03c9n \u00b1 %2 %)").arg(choice.spec.insensitivity).arg(50.0 * choice.spec.insensitivity)
              << '\n';
    for (std::size_t i = 0; i < choice.modes.size(); ++i) {
        const control::Mode& m = choice.modes[i];
        out() << tr("  mode %1: \u03c9n = %2 rad/s (%3 Hz), \u03b6 = %4, residual vibration %5 %")
                     .arg(i + 1)
                     .arg(m.naturalFrequency)
                     .arg(m.naturalFrequency / (2.0 * std::numbers::pi), 0, 'g', 4)
                     .arg(m.damping)
                     .arg(100.0 * control::residualVibration(s, m), 0, 'f', 3)
              << '\n';
    }
    out() << '\n' << QStringLiteral("%1  %2  %3\n").arg(QStringLiteral("#"), 4).arg(tr("time [s]"), 12).arg(tr("amplitude"), 12);
    for (std::size_t i = 0; i < s.size(); ++i)
        out() << QStringLiteral("%1  %2  %3\n").arg(i + 1, 4).arg(s[i].time, 12, 'f', 6).arg(s[i].amplitude, 12, 'f', 8);
    out() << tr("sum of amplitudes: %1").arg(s.amplitudeSum(), 0, 'f', 8) << '\n';
    if (taps) {
        out() << '\n'
              << tr("Sampled at %1 Hz: taps: %2, up to %3 samples (impulses between samples split linearly "
                    "over both neighbours)")
                     .arg(taps->sampleRate())
                     .arg(taps->size())
                     .arg(taps->maxDelay())
              << '\n';
        for (std::size_t i = 0; i < choice.modes.size(); ++i)
            out() << tr("  residual vibration of the sampled taps on mode %1: %2 %")
                         .arg(i + 1)
                         .arg(100.0 * control::residualVibration(taps->sequence(), choice.modes[i]), 0, 'f', 3)
                  << '\n';
        out() << QStringLiteral("%1  %2  %3\n").arg(QStringLiteral("#"), 4).arg(tr("delay [samples]"), 16).arg(tr("gain"), 12);
        for (std::size_t i = 0; i < taps->size(); ++i)
            out() << QStringLiteral("%1  %2  %3\n")
                         .arg(i + 1, 4)
                         .arg(taps->taps()[i].delay, 16)
                         .arg(taps->taps()[i].gain, 12, 'f', 8);
    }
    return 0;
}

} // namespace posicast::cli
