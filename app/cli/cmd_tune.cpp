// posicast-cli tune: from an estimate (A, B) of the pole/zero shaper to the plant mode and the
// delayed-input shaper, seed 000 Eq. 17-18, with the A_min and zeta_max guards.

#include "app/cli/cli_support.hpp"
#include "core/control/delayed_input_tuning.hpp"

#include <QJsonArray>

#include <numbers>

namespace posicast::cli {
namespace {

control::ReferenceModel parseModel(const QString& text)
{
    const QStringList parts = text.split(QLatin1Char(','));
    if (parts.size() != 2)
        throw UsageError(tr("--model: '%1' is not WM,ZM (e.g. 12,1)").arg(text));
    return {parseNumber(QStringLiteral("--model"), parts[0]), parseNumber(QStringLiteral("--model"), parts[1])};
}

} // namespace

int runTune(const QStringList& args)
{
    QCommandLineParser parser;
    const QCommandLineOption a(QStringLiteral("A"), tr("Estimate of A = wm^2/wn^2 (seed 000 Eq. 13)."), QStringLiteral("A"));
    const QCommandLineOption b(QStringLiteral("B"), tr("Estimate of B = 2 (zeta wn - zeta_m wm)/wn^2 [s]."),
                               QStringLiteral("B"));
    const QCommandLineOption model(QStringLiteral("model"),
                                   tr("Reference model M: wm [rad/s] and zeta_m (default 12,1: 144/(s+12)^2)."),
                                   QStringLiteral("WM,ZM"));
    const QCommandLineOption aMin(QStringLiteral("a-min"), tr("Guard A_min > 0 (default 0.01)."), QStringLiteral("X"));
    const QCommandLineOption zetaMax(QStringLiteral("zeta-max"), tr("Guard zeta_max in (0, 1) (default 0.9)."),
                                     QStringLiteral("Z"));
    const QCommandLineOption json(QStringLiteral("json"), tr("Print the result as JSON."));
    for (const auto* o : {&a, &b, &model, &aMin, &zetaMax, &json})
        parser.addOption(*o);
    if (!parseArguments(parser, args,
                        tr("From an estimate (A, B) to the mode (wn, zeta) and the delayed-input shaper (T, K1, K2), "
                           "seed 000 Eq. 17-18.")))
        return 0;
    if (!parser.isSet(a) || !parser.isSet(b))
        throw UsageError(tr("--A and --B are required"));
    const double estimateA = parseNumber(QStringLiteral("--A"), parser.value(a));
    const double estimateB = parseNumber(QStringLiteral("--B"), parser.value(b));
    const control::ReferenceModel m = parser.isSet(model) ? parseModel(parser.value(model)) : control::ReferenceModel{};
    control::TuningGuards guards;
    if (parser.isSet(aMin))
        guards.aMin = parseNumber(QStringLiteral("--a-min"), parser.value(aMin));
    if (parser.isSet(zetaMax))
        guards.zetaMax = parseNumber(QStringLiteral("--zeta-max"), parser.value(zetaMax));
    const control::DelayedInputMap map(m, guards); // std::invalid_argument (exit 2) names a bad model or guard
    const control::DelayedInputTuning t = map(estimateA, estimateB);
    checkpoint();

    if (parser.isSet(json)) {
        QJsonArray acted;
        if (t.aMinActed)
            acted.append(QStringLiteral("aMin"));
        if (t.zetaMaxActed)
            acted.append(QStringLiteral("zetaMax"));
        printJson({{QStringLiteral("A"), estimateA},
                   {QStringLiteral("B"), estimateB},
                   {QStringLiteral("model"), QJsonObject{{QStringLiteral("naturalFrequency"), m.naturalFrequency},
                                                         {QStringLiteral("damping"), m.damping}}},
                   {QStringLiteral("aMin"), guards.aMin},
                   {QStringLiteral("zetaMax"), guards.zetaMax},
                   {QStringLiteral("naturalFrequency"), t.mode.naturalFrequency},
                   {QStringLiteral("damping"), t.mode.damping},
                   {QStringLiteral("rawDamping"), t.rawDamping},
                   {QStringLiteral("delay"), t.shaper.delay},
                   {QStringLiteral("k1"), t.shaper.k1},
                   {QStringLiteral("k2"), t.shaper.k2},
                   {QStringLiteral("guards"), acted}});
        return 0;
    }
    out() << tr("Reference model: \u03c9m = %1 rad/s, \u03b6m = %2").arg(m.naturalFrequency).arg(m.damping) << '\n';
    out() << tr("Estimate: A = %1, B = %2 s").arg(estimateA).arg(estimateB) << '\n';
    out() << tr("Mode (Eq. 17): \u03c9n = %1 rad/s (%2 Hz), \u03b6 = %3")
                 .arg(t.mode.naturalFrequency, 0, 'g', 6)
                 .arg(t.mode.naturalFrequency / (2.0 * std::numbers::pi), 0, 'g', 6)
                 .arg(t.mode.damping, 0, 'g', 6)
          << '\n';
    out() << tr("Delayed-input shaper (Eq. 18): T = %1 s, K1 = %2, K2 = %3")
                 .arg(t.shaper.delay, 0, 'g', 6)
                 .arg(t.shaper.k1, 0, 'g', 6)
                 .arg(t.shaper.k2, 0, 'g', 6)
          << '\n';
    if (t.aMinActed)
        out() << tr("Guard A_min acted: A = %1 < %2, computed with A = %2").arg(estimateA).arg(guards.aMin) << '\n';
    if (t.zetaMaxActed)
        out() << tr("Guard \u03b6_max acted: Eq. 17 gives \u03b6 = %1, |\u03b6| \u2265 %2, computed with \u03b6 = %3")
                     .arg(t.rawDamping, 0, 'g', 6)
                     .arg(guards.zetaMax)
                     .arg(t.mode.damping)
              << '\n';
    if (!t.aMinActed && !t.zetaMaxActed)
        out() << tr("No guard acted.") << '\n';
    return 0;
}

} // namespace posicast::cli
