// posicast-cli modes: the closed-loop modes of a rig (linearised, with its own loop closed) beside the
// seed's, and the shaper designed from them in one step.

#include "app/cli/cli_support.hpp"
#include "app/cli/run_support.hpp"
#include "app/cli/shaper_options.hpp"
#include "core/control/impulse_shapers.hpp"
#include "core/engine/commands.hpp"
#include "core/engine/modal.hpp"
#include "core/io/mode_json.hpp"

#include <QJsonArray>

#include <cmath>
#include <numbers>

namespace posicast::cli {
namespace {

QJsonArray modesWithHalfPeriods(const std::vector<control::Mode>& modes)
{
    QJsonArray a;
    for (const control::Mode& m : modes) {
        QJsonObject o = io::modeJson(m);
        o.insert(QStringLiteral("halfPeriodS"), control::halfPeriod(m));
        a.append(o);
    }
    return a;
}

void printModes(const QString& title, const std::vector<control::Mode>& modes)
{
    out() << title << '\n';
    if (modes.empty())
        out() << "  " << tr("(none given)") << '\n';
    for (const control::Mode& m : modes)
        out() << QStringLiteral("  wn %1 rad/s (%2 Hz)  zeta %3  damped half period %4 s\n")
                     .arg(m.naturalFrequency, 8, 'f', 3)
                     .arg(m.naturalFrequency / (2.0 * std::numbers::pi), 7, 'f', 3)
                     .arg(m.damping, 7, 'f', 4)
                     .arg(control::halfPeriod(m), 7, 'f', 4);
}

} // namespace

int runModes(const QStringList& args)
{
    QCommandLineParser parser;
    const QCommandLineOption json(QStringLiteral("json"), tr("Print the result as JSON."));
    const QCommandLineOption rigOption(QStringLiteral("rig"), tr("arm, pendulum or a rig file."), tr("RIG"),
                                       QStringLiteral("arm"));
    const QCommandLineOption method({QStringLiteral("method"), QStringLiteral("shaper")},
                                    tr("Also design this impulse shaper from the computed modes: %1.").arg(methodNames(true)), tr("METHOD"));
    const QCommandLineOption source(QStringLiteral("modes"), tr("Design from the 'model' (default) or the 'paper' modes."),
                                    tr("SOURCE"), QStringLiteral("model"));
    parser.addOptions({json, rigOption, method, source});
    if (!parseArguments(parser, args, tr("The closed-loop modes of a rig, computed from its model and as the seed gives them.")))
        return 0;

    if (parser.value(source) != QLatin1String("model") && parser.value(source) != QLatin1String("paper"))
        throw UsageError(tr("--modes: '%1' is not model or paper").arg(parser.value(source)));
    const engine::RigConfig rig = loadRig(parser.value(rigOption));
    const std::vector<control::Mode> computed = engine::closedLoopModes(rig);
    const std::vector<control::Mode> paper = engine::paperModes(rig.kind);

    QJsonObject result{{QStringLiteral("rig"), rig.source},
                       {QStringLiteral("computed"), modesWithHalfPeriods(computed)},
                       {QStringLiteral("paper"), modesWithHalfPeriods(paper)}};
    engine::Command shaper;
    const bool design = parser.isSet(method);
    if (design) {
        const auto m = control::parseShaperMethod(parser.value(method).toStdString());
        if (!m || !control::isImpulseMethod(*m))
            throw UsageError(tr("--method: '%1' is not an impulse shaper (%2)").arg(parser.value(method), methodNames(true)));
        const std::vector<control::Mode>& from = parser.value(source) == QLatin1String("paper") ? paper : computed;
        if (from.empty())
            throw UsageError(tr("--modes: this rig has no %1 modes").arg(parser.value(source)));
        engine::ShaperSpec spec;
        spec.method = *m;
        spec.modeCount = static_cast<std::uint32_t>(std::min(from.size(), engine::kMaxShaperModes));
        std::copy_n(from.begin(), spec.modeCount, spec.modes.begin());
        shaper = engine::Command::setShaper(spec);
        QJsonArray impulses;
        for (const control::Impulse& i : shaper.impulses.impulses())
            impulses.append(QJsonArray{i.time, i.amplitude});
        result.insert(QStringLiteral("shaper"), QJsonObject{{QStringLiteral("method"), methodName(*m)},
                                                            {QStringLiteral("impulses"), impulses}});
    }
    checkpoint();
    if (parser.isSet(json)) {
        printJson(result);
        return 0;
    }
    out() << tr("Rig %1: closed-loop modes (linearised at rest, loop closed)").arg(rig.source) << '\n';
    printModes(tr("Computed from the model:"), computed);
    printModes(tr("As the seed reports them:"), paper);
    if (design) {
        out() << tr("%1 shaper from the %2 modes: %3 impulses over %4 s")
                     .arg(parser.value(method), parser.value(source))
                     .arg(shaper.impulses.size())
                     .arg(shaper.impulses.duration(), 0, 'f', 4)
              << '\n';
        for (const control::Impulse& i : shaper.impulses.impulses())
            out() << QStringLiteral("  t %1 s  A %2\n").arg(i.time, 8, 'f', 4).arg(i.amplitude, 9, 'f', 6);
        for (const control::Mode& m : computed)
            out() << tr("  residual vibration on the computed mode %1 rad/s: %2 %")
                         .arg(m.naturalFrequency, 0, 'f', 3)
                         .arg(100.0 * control::residualVibration(shaper.impulses, m), 0, 'f', 3)
                  << '\n';
    }
    return 0;
}

} // namespace posicast::cli
