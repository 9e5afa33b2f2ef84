// posicast-cli sensitivity: residual vibration V of a shaper against the frequency ratio omega/omega_n,
// one column per mode it was designed for.

#include "app/cli/cli_support.hpp"
#include "app/cli/shaper_options.hpp"
#include "core/io/mode_json.hpp"

#include <QJsonArray>

namespace posicast::cli {

int runSensitivity(const QStringList& args)
{
    QCommandLineParser parser;
    const ShaperOptions shaperOptions(parser);
    const QCommandLineOption from(QStringLiteral("from"), tr("First frequency ratio \u03c9/\u03c9n (default 0.5)."),
                                  QStringLiteral("R0"), QStringLiteral("0.5"));
    const QCommandLineOption to(QStringLiteral("to"), tr("Last frequency ratio \u03c9/\u03c9n (default 1.5)."),
                                QStringLiteral("R1"), QStringLiteral("1.5"));
    const QCommandLineOption points(QStringLiteral("points"), tr("Number of ratios (default 21)."),
                                    QStringLiteral("N"), QStringLiteral("21"));
    const QCommandLineOption json(QStringLiteral("json"), tr("Print the result as JSON."));
    parser.addOption(from);
    parser.addOption(to);
    parser.addOption(points);
    parser.addOption(json);
    if (!parseArguments(parser, args,
                        tr("Residual vibration of a shaper against the frequency ratio \u03c9/\u03c9n (the sensitivity curve).")))
        return 0;
    const ShaperChoice choice = shaperOptions.read(parser);
    const double r0 = parseNumber(QStringLiteral("--from"), parser.value(from));
    const double r1 = parseNumber(QStringLiteral("--to"), parser.value(to));
    const int n = parseInteger(QStringLiteral("--points"), parser.value(points), control::Range{1, 1e6, "points"});
    std::vector<std::vector<control::SensitivityPoint>> curves;
    for (const control::Mode& m : choice.modes)
        curves.push_back(control::sensitivityCurve(choice.sequence, m, r0, r1, n));
    checkpoint();

    if (parser.isSet(json)) {
        QJsonArray ratios;
        for (const auto& p : curves.front())
            ratios.append(p.frequencyRatio);
        QJsonArray modes;
        for (std::size_t i = 0; i < curves.size(); ++i) {
            QJsonArray v;
            for (const auto& p : curves[i])
                v.append(p.residualVibration);
            QJsonObject mode = io::modeJson(choice.modes[i]);
            mode.insert(QStringLiteral("residualVibration"), v);
            modes.append(mode);
        }
        printJson({{QStringLiteral("method"), methodName(choice.spec.method)},
                   {QStringLiteral("ratios"), ratios},
                   {QStringLiteral("modes"), modes}});
        return 0;
    }

    out() << tr("Residual vibration V [%] of the %1 shaper (impulses: %2, duration %3 s) against \u03c9/\u03c9n")
                 .arg(methodTitle(choice.spec.method))
                 .arg(choice.sequence.size())
                 .arg(choice.sequence.duration(), 0, 'f', 6)
          << '\n';
    for (std::size_t i = 0; i < choice.modes.size(); ++i)
        out() << tr("  column %1: mode \u03c9n = %2 rad/s, \u03b6 = %3")
                     .arg(i + 1)
                     .arg(choice.modes[i].naturalFrequency)
                     .arg(choice.modes[i].damping)
              << '\n';
    out() << QStringLiteral("%1").arg(QStringLiteral("\u03c9/\u03c9n"), 8);
    for (std::size_t i = 0; i < curves.size(); ++i)
        out() << QStringLiteral("  %1").arg(tr("V%1 [%]").arg(i + 1), 10);
    out() << '\n';
    for (std::size_t k = 0; k < curves.front().size(); ++k) {
        out() << QStringLiteral("%1").arg(curves.front()[k].frequencyRatio, 8, 'f', 4);
        for (const auto& curve : curves)
            out() << QStringLiteral("  %1").arg(100.0 * curve[k].residualVibration, 10, 'f', 4);
        out() << '\n';
    }
    return 0;
}

} // namespace posicast::cli
