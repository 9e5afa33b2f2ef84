// posicast-cli qft: QFT bounds and the family check of a design, headless (docs/qft.md).
//   qft bounds --design FILE|builtin:pendulum [--every DEG] [--json]
//   qft check  --design FILE|builtin:pendulum [--dense N] [--json]
//   qft prefilter --design FILE|builtin:pendulum [--order N] [--out FILE] [--json]
//   qft shape --design FILE|builtin:pendulum [--structure SPEC] [--from-current] [--out FILE] [--json]

#include "app/cli/cli_support.hpp"
#include "core/io/qft_design_json.hpp"
#include "core/qft/evaluation.hpp"
#include "core/qft/loop_shaping.hpp"
#include "core/qft/prefilter_shaping.hpp"

#include <QJsonArray>

#include <cmath>

namespace posicast::cli {
namespace {

using namespace posicast::qft;

QJsonValue finiteOrNull(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null); }

QString dbText(double v)
{
    if (std::isinf(v))
        return v > 0 ? QStringLiteral("+inf") : QStringLiteral("-inf");
    return QString::number(v, 'f', 2);
}

QString setText(const GainSet& set)
{
    if (set.empty())
        return tr("none (no LTI controller meets this here)");
    QStringList parts;
    for (const GainInterval& i : set)
        parts << QStringLiteral("[%1, %2]").arg(dbText(i.loDb), dbText(i.hiDb));
    return parts.join(QStringLiteral(" U "));
}

QJsonArray setJson(const GainSet& set)
{
    QJsonArray a;
    for (const GainInterval& i : set)
        a.append(QJsonArray{finiteOrNull(i.loDb), finiteOrNull(i.hiDb)});
    return a;
}

QString specName(const Design& d, int index)
{
    return index < 0 ? tr("all specs") : QString::fromLatin1(specKindName(d.specs[static_cast<std::size_t>(index)].kind));
}

// --design, the option every qft subcommand takes its design from.
QCommandLineOption designOption()
{
    return QCommandLineOption(QStringLiteral("design"), tr("The design: a JSON file or builtin:pendulum."), tr("FILE"));
}

Design designFrom(QCommandLineParser& parser, const QCommandLineOption& option)
{
    if (!parser.isSet(option))
        throw UsageError(tr("--design FILE|builtin:pendulum is required"));
    return io::loadDesign(parser.value(option));
}

int runBounds(const QStringList& args)
{
    QCommandLineParser parser;
    const QCommandLineOption json(QStringLiteral("json"), tr("Print the result as JSON (every phase; null is an infinite end)."));
    const QCommandLineOption design = designOption();
    const QCommandLineOption every(QStringLiteral("every"), tr("Print every DEG degrees of phase (text output; default 10)."), tr("DEG"));
    parser.addOptions({json, design, every});
    if (!parseArguments(parser, args, tr("QFT bounds of a design: the allowed |L0| [dB] per design frequency and phase.")))
        return 0;
    const Design d = designFrom(parser, design);
    // From the design's phase step to a whole turn: a print every DEG of the 360 degrees.
    const double everyDeg = parser.isSet(every) ? parseNumber(QStringLiteral("--every"), parser.value(every),
                                                              control::Range{d.phaseStepDeg, 360.0, "deg"})
                                                : 10.0;
    checkpoint();
    const auto bounds = computeBounds(d);

    if (parser.isSet(json)) {
        QJsonArray freqs;
        for (const FrequencyBounds& fb : bounds) {
            auto boundJson = [&](const Bound& b) {
                QJsonArray allowed;
                for (const GainSet& s : b.allowed)
                    allowed.append(setJson(s));
                return QJsonObject{{QStringLiteral("spec"), b.spec},
                                   {QStringLiteral("kind"), b.spec < 0 ? QStringLiteral("intersection") : specName(d, b.spec)},
                                   {QStringLiteral("shape"), QLatin1String(boundShapeName(b.shape))},
                                   {QStringLiteral("allowedDb"), allowed}};
            };
            QJsonArray specs;
            for (const Bound& b : fb.perSpec)
                specs.append(boundJson(b));
            freqs.append(QJsonObject{{QStringLiteral("omega"), fb.omegaRadPerSec},
                                     {QStringLiteral("specs"), specs},
                                     {QStringLiteral("combined"), boundJson(fb.combined)}});
        }
        QJsonArray phases;
        for (double p : phaseGridDeg(d.phaseStepDeg))
            phases.append(p);
        printJson({{QStringLiteral("design"), QString::fromStdString(d.name)},
                   {QStringLiteral("phasesDeg"), phases},
                   {QStringLiteral("frequencies"), freqs}});
        return 0;
    }
    out() << tr("QFT bounds of '%1': allowed |L0| [dB] per phase [deg]").arg(QString::fromStdString(d.name)) << '\n';
    const int stride = std::max(1, static_cast<int>(std::lround(everyDeg / d.phaseStepDeg)));
    for (const FrequencyBounds& fb : bounds) {
        out() << '\n' << tr("omega = %1 rad/s").arg(fb.omegaRadPerSec) << '\n';
        for (const Bound& b : fb.perSpec)
            out() << "  " << tr("%1: %2 bound").arg(specName(d, b.spec), QLatin1String(boundShapeName(b.shape))) << '\n';
        out() << "  " << tr("intersection: %1 bound").arg(QLatin1String(boundShapeName(fb.combined.shape))) << '\n';
        for (std::size_t p = 0; p < fb.combined.phasesDeg.size(); p += static_cast<std::size_t>(stride))
            out() << QStringLiteral("    %1  ").arg(fb.combined.phasesDeg[p], 7, 'f', 1) << setText(fb.combined.allowed[p]) << '\n';
    }
    return 0;
}

int runCheck(const QStringList& args)
{
    QCommandLineParser parser;
    const QCommandLineOption json(QStringLiteral("json"), tr("Print the result as JSON."));
    const QCommandLineOption design = designOption();
    const QCommandLineOption dense(QStringLiteral("dense"), tr("Points per decade of the re-check between design frequencies (default 50)."), tr("N"));
    parser.addOptions({json, design, dense});
    if (!parseArguments(parser, args, tr("Check a QFT design over its plant family: per design frequency and spec the "
                                         "worst case against its limit, a dense re-check, and closed-loop stability. "
                                         "Exit status 1 when anything fails.")))
        return 0;
    const Design d = designFrom(parser, design);
    const int perDecade = parser.isSet(dense) ? parseInteger(QStringLiteral("--dense"), parser.value(dense),
                                                             control::Range{1, 10000, "points per decade"})
                                              : 50;
    checkpoint();
    const Evaluation e = evaluate(d, perDecade);

    if (parser.isSet(json)) {
        auto rowJson = [&](const CheckRow& r) {
            QJsonObject o{{QStringLiteral("omega"), r.omegaRadPerSec}, {QStringLiteral("spec"), r.spec},
                          {QStringLiteral("quantity"), QLatin1String(checkQuantityName(r.quantity))},
                          {QStringLiteral("worstDb"), finiteOrNull(r.worstDb)}, {QStringLiteral("limitDb"), finiteOrNull(r.limitDb)},
                          {QStringLiteral("marginDb"), finiteOrNull(r.marginDb)}, {QStringLiteral("pass"), r.pass()}};
            if (r.quantity == CheckQuantity::PrefilterBand) {
                o[QStringLiteral("familyMinDb")] = r.familyMinDb;
                o[QStringLiteral("familyMaxDb")] = r.familyMaxDb;
                o[QStringLiteral("alphaDb")] = r.alphaDb;
                o[QStringLiteral("betaDb")] = r.betaDb;
            }
            return o;
        };
        QJsonArray checks, boundArr, denseArr, stab;
        for (const auto& r : e.atDesignFrequencies)
            checks.append(rowJson(r));
        for (const auto& r : e.denseWorst)
            denseArr.append(rowJson(r));
        for (const auto& m : e.boundMargins)
            boundArr.append(QJsonObject{{QStringLiteral("omega"), m.omegaRadPerSec}, {QStringLiteral("spec"), m.spec},
                                        {QStringLiteral("marginDb"), finiteOrNull(m.marginDb)}});
        for (const auto& s : e.stability)
            stab.append(QJsonObject{{QStringLiteral("maxRealPart"), s.maxRealPart}, {QStringLiteral("stable"), s.stable}});
        printJson({{QStringLiteral("design"), QString::fromStdString(d.name)}, {QStringLiteral("pass"), e.pass()},
                   {QStringLiteral("checks"), checks}, {QStringLiteral("boundMargins"), boundArr},
                   {QStringLiteral("denseWorst"), denseArr}, {QStringLiteral("stability"), stab}});
        return e.pass() ? 0 : 1;
    }

    const QString pass = tr("pass"), failText = tr("FAIL");
    out() << tr("QFT check of '%1' over %2 plants").arg(QString::fromStdString(d.name)).arg(e.stability.size()) << '\n';
    out() << tr("omega [rad/s]  quantity           worst [dB]  limit [dB]  margin [dB]  L0 vs bound [dB]") << '\n';
    for (const CheckRow& r : e.atDesignFrequencies) {
        const BoundMargin* m = e.boundMarginOf(r);
        const QString bound = m ? dbText(m->marginDb) : QString();
        out() << QStringLiteral("%1  %2 %3  %4  %5  %6  ")
                     .arg(r.omegaRadPerSec, 13, 'g', 4)
                     .arg(QLatin1String(checkQuantityName(r.quantity)), -18)
                     .arg(dbText(r.worstDb), 10)
                     .arg(dbText(r.limitDb), 10)
                     .arg(dbText(r.marginDb), 11)
                     .arg(bound, 16)
              << (r.pass() ? pass : failText) << '\n';
    }
    out() << '\n' << tr("Dense re-check (%1 points per decade), the worst point of each:").arg(perDecade) << '\n';
    for (const CheckRow& r : e.denseWorst)
        out() << "  " << tr("%1: margin %2 dB at %3 rad/s  %4")
                             .arg(QLatin1String(checkQuantityName(r.quantity)), dbText(r.marginDb))
                             .arg(r.omegaRadPerSec, 0, 'g', 4)
                             .arg(r.pass() ? pass : failText)
              << '\n';
    out() << '\n' << tr("Closed-loop stability by roots: %1 of %2 plants stable, largest real part %3 1/s")
                         .arg(e.stablePlants).arg(e.stability.size()).arg(e.maxRealPart, 0, 'g', 6)
          << '\n';
    out() << (e.pass() ? tr("All checks pass.") : tr("Some checks FAIL (see above).")) << '\n';
    return e.pass() ? 0 : 1;
}

// One line per element, as the designer's element table names them.
QString controllerText(const Controller& c)
{
    QStringList parts;
    for (const Element& e : c.elements()) {
        switch (e.kind) {
        case ElementKind::Gain: parts << tr("gain %1").arg(e.gain, 0, 'g', 6); break;
        case ElementKind::Integrator: parts << tr("integrator"); break;
        case ElementKind::RealPole: parts << tr("real pole %1 rad/s").arg(e.omega, 0, 'g', 5); break;
        case ElementKind::RealZero: parts << tr("real zero %1 rad/s").arg(e.omega, 0, 'g', 5); break;
        case ElementKind::ComplexPole:
            parts << tr("complex pole pair %1 rad/s, zeta %2").arg(e.omega, 0, 'g', 5).arg(e.zeta, 0, 'g', 3);
            break;
        case ElementKind::ComplexZero:
            parts << tr("complex zero pair %1 rad/s, zeta %2").arg(e.omega, 0, 'g', 5).arg(e.zeta, 0, 'g', 3);
            break;
        case ElementKind::LeadLag:
            parts << tr("lead/lag zero %1, pole %2 rad/s").arg(e.omega, 0, 'g', 5).arg(e.omega2, 0, 'g', 5);
            break;
        case ElementKind::Notch:
            parts << tr("notch %1 rad/s, zeta %2 / %3").arg(e.omega, 0, 'g', 5).arg(e.zeta, 0, 'g', 3).arg(e.zeta2, 0, 'g', 3);
            break;
        }
    }
    return parts.join(QStringLiteral(", "));
}

QString polynomialText(const control::Polynomial& p)
{
    QStringList c;
    for (double v : descending(p))
        c << QString::number(v, 'g', 6);
    return c.join(QLatin1Char(' '));
}

void writeOut(QCommandLineParser& parser, const QCommandLineOption& outOption, const Design& d)
{
    if (parser.isSet(outOption))
        io::saveDesign(d, parser.value(outOption));
}

int runPrefilter(const QStringList& args)
{
    QCommandLineParser parser;
    const QCommandLineOption json(QStringLiteral("json"), tr("Print the result as JSON."));
    const QCommandLineOption design = designOption();
    const QCommandLineOption order(QStringLiteral("order"), tr("F's order (pole count, 0 to 8); default: the lowest of 0 to 4 that keeps the band."), tr("N"));
    const QCommandLineOption outFile(QStringLiteral("out"), tr("Write the design with the new F to FILE."), tr("FILE"));
    parser.addOptions({json, design, order, outFile});
    if (!parseArguments(parser, args, tr("Shape the prefilter F automatically so that alpha <= |F T_i| <= beta for every "
                                         "plant of the family over each tracking spec's range, with G as it is. "
                                         "Exit status 1 when no F of the order keeps the band.")))
        return 0;
    Design d = designFrom(parser, design);
    PrefilterShapingOptions options;
    if (parser.isSet(order)) {
        options.order = parseInteger(QStringLiteral("--order"), parser.value(order), control::Range{0, 8, "poles"});
    }
    checkpoint();
    const PrefilterShapingResult r = shapePrefilter(d, options);
    d.prefilter = r.prefilter;
    writeOut(parser, outFile, d);
    const Rational f = r.prefilter.rational();

    if (parser.isSet(json)) {
        QJsonArray tried;
        for (const PrefilterStructureResult& t : r.tried)
            tried.append(QJsonObject{{QStringLiteral("structure"), QString::fromStdString(t.structure.text())},
                                     {QStringLiteral("marginDb"), finiteOrNull(t.marginDb)}});
        printJson({{QStringLiteral("design"), QString::fromStdString(d.name)},
                   {QStringLiteral("feasible"), r.feasible},
                   {QStringLiteral("order"), r.structure.poleCount()},
                   {QStringLiteral("structure"), QString::fromStdString(r.structure.text())},
                   {QStringLiteral("marginDb"), finiteOrNull(r.marginDb)},
                   {QStringLiteral("prefilter"), io::controllerToJson(r.prefilter)},
                   {QStringLiteral("tried"), tried}});
        return r.feasible ? 0 : 1;
    }
    out() << tr("Prefilter for '%1': order %2 (%3)").arg(QString::fromStdString(d.name)).arg(r.structure.poleCount())
                 .arg(QString::fromStdString(r.structure.text())) << '\n';
    out() << "  F = " << controllerText(r.prefilter) << '\n';
    out() << "  F(s) = (" << polynomialText(f.numerator()) << ") / (" << polynomialText(f.denominator()) << ")\n";
    out() << "  " << tr("band margin %1 dB (the least distance of |F T_i| inside [alpha, beta] over the grid)")
                         .arg(dbText(r.marginDb)) << '\n';
    out() << tr("Structures tried (best band margin [dB]):") << '\n';
    for (const PrefilterStructureResult& t : r.tried)
        out() << QStringLiteral("  %1  %2\n").arg(QString::fromStdString(t.structure.text()), -8).arg(dbText(t.marginDb), 8);
    if (parser.isSet(outFile))
        out() << tr("Written to %1").arg(parser.value(outFile)) << '\n';
    out() << (r.feasible ? tr("F keeps every plant inside [alpha, beta].")
                         : tr("No F of this order keeps every plant inside [alpha, beta]; this is the least violation."))
          << '\n';
    return r.feasible ? 0 : 1;
}

int runShape(const QStringList& args)
{
    QCommandLineParser parser;
    const QCommandLineOption json(QStringLiteral("json"), tr("Print the result as JSON."));
    const QCommandLineOption design = designOption();
    const QCommandLineOption structure(QStringLiteral("structure"), tr("G's structure: i, z, p, cz, cp with counts (integrators, real zeros and poles, complex zero and pole pairs), e.g. z1p2; default: that of the design's G."), tr("SPEC"));
    const QCommandLineOption fromCurrent(QStringLiteral("from-current"), tr("Start from the design's G (local refinement only) instead of from scratch."));
    const QCommandLineOption keepPrefilter(QStringLiteral("keep-prefilter"), tr("Keep the design's F instead of shaping a new one for the new G."));
    const QCommandLineOption seed(QStringLiteral("seed"), tr("Seed of the global stage (default 1)."), tr("N"));
    const QCommandLineOption outFile(QStringLiteral("out"), tr("Write the design with the new G (and F) to FILE."), tr("FILE"));
    parser.addOptions({json, design, structure, fromCurrent, keepPrefilter, seed, outFile});
    if (!parseArguments(parser, args, tr("Shape G automatically: the structure's G that meets every bound at every design "
                                         "frequency, keeps every plant stable and has the lowest high-frequency gain; "
                                         "then F for it. Exit status 1 when no feasible G was found.")))
        return 0;
    Design d = designFrom(parser, design);
    LoopShapingOptions options;
    try {
        options.structure = parser.isSet(structure) ? ControllerStructure::parse(parser.value(structure).toStdString())
                                                    : ControllerStructure::of(d.controller);
    } catch (const std::invalid_argument& e) {
        throw UsageError(QStringLiteral("--structure: %1").arg(QString::fromStdString(e.what())));
    }
    options.fromCurrent = parser.isSet(fromCurrent);
    if (parser.isSet(seed))
        options.seed = static_cast<unsigned>(parseSeed(QStringLiteral("--seed"), parser.value(seed)));
    checkpoint();
    const Controller before = d.controller;
    const LoopShapingResult r = shapeLoop(d, options);
    d.controller = r.controller;
    PrefilterShapingResult f;
    if (!parser.isSet(keepPrefilter) && r.feasible) {
        bool tracking = false;
        for (const Specification& s : d.specs)
            tracking = tracking || s.kind == SpecKind::Tracking;
        if (tracking) {
            f = shapePrefilter(d);
            d.prefilter = f.prefilter;
        }
    }
    writeOut(parser, outFile, d);
    const double hfBefore = highFrequencyGain(before), hfAfter = r.highFrequencyGain;

    if (parser.isSet(json)) {
        printJson({{QStringLiteral("design"), QString::fromStdString(d.name)},
                   {QStringLiteral("feasible"), r.feasible},
                   {QStringLiteral("cancelled"), r.cancelled},
                   {QStringLiteral("structure"), QString::fromStdString(options.structure.text())},
                   {QStringLiteral("controller"), io::controllerToJson(r.controller)},
                   {QStringLiteral("prefilter"), io::controllerToJson(d.prefilter)},
                   {QStringLiteral("highFrequencyGain"), hfAfter},
                   {QStringLiteral("previousHighFrequencyGain"), hfBefore},
                   {QStringLiteral("relativeDegree"), relativeDegree(r.controller)},
                   {QStringLiteral("worstBoundMarginDb"), finiteOrNull(r.worstBoundMarginDb)},
                   {QStringLiteral("maxRealPart"), r.maxRealPart},
                   {QStringLiteral("evaluations"), r.evaluations},
                   {QStringLiteral("evaluationsToFirstFeasible"), r.evaluationsToFirstFeasible},
                   {QStringLiteral("secondsToFirstFeasible"), r.secondsToFirstFeasible},
                   {QStringLiteral("seconds"), r.seconds},
                   {QStringLiteral("constraintFrequencies"), static_cast<int>(r.constraintFrequencies.size())}});
        return r.feasible ? 0 : 1;
    }
    const Rational g = r.controller.rational();
    out() << tr("Loop shaping of '%1', structure %2, %3").arg(QString::fromStdString(d.name), QString::fromStdString(options.structure.text()),
                                                            options.fromCurrent ? tr("from the current G") : tr("from scratch")) << '\n';
    out() << "  G = " << controllerText(r.controller) << '\n';
    out() << "  G(s) = (" << polynomialText(g.numerator()) << ") / (" << polynomialText(g.denominator()) << ")\n";
    out() << "  " << tr("high-frequency gain lim |s^%1 G(s)|: %2 (%3 dB); the design's G before: %4 (%5 dB)")
                         .arg(relativeDegree(r.controller)).arg(hfAfter, 0, 'g', 6).arg(dbText(toDb(hfAfter)))
                         .arg(hfBefore, 0, 'g', 6).arg(dbText(toDb(hfBefore))) << '\n';
    out() << "  " << tr("worst margin against the bounds %1 dB over %2 constraint frequencies; slowest closed-loop pole %3 1/s")
                         .arg(dbText(r.worstBoundMarginDb)).arg(r.constraintFrequencies.size()).arg(r.maxRealPart, 0, 'g', 4) << '\n';
    out() << "  " << tr("%1 evaluations in %2 s; first feasible G after %3 evaluations (%4 s)")
                         .arg(r.evaluations).arg(r.seconds, 0, 'f', 2).arg(r.evaluationsToFirstFeasible)
                         .arg(r.secondsToFirstFeasible, 0, 'f', 2) << '\n';
    if (!f.prefilter.elements().empty())
        out() << "  F = " << controllerText(f.prefilter) << "  " << tr("(band margin %1 dB)").arg(dbText(f.marginDb)) << '\n';
    if (parser.isSet(outFile))
        out() << tr("Written to %1").arg(parser.value(outFile)) << '\n';
    out() << (r.feasible ? tr("G meets every bound and keeps every plant stable.")
                         : tr("No feasible G found for this structure; this is the last point tried.")) << '\n';
    return r.feasible ? 0 : 1;
}

} // namespace

int runQft(const QStringList& args)
{
    const QString usage = tr("usage: qft bounds|check|prefilter|shape --design FILE|builtin:pendulum [--json]");
    if (args.size() < 2)
        throw UsageError(usage);
    const QString sub = args[1];
    if (sub == QLatin1String("--help") || sub == QLatin1String("-h")) {
        out() << usage << '\n';
        return 0;
    }
    if (sub.startsWith(QLatin1Char('-')))   // an option where the qft command belongs
        throw UsageError(tr("say what to do: bounds, check, prefilter or shape (%1)").arg(usage));
    // The subcommand's own arguments, named "qft COMMAND" (in its --help).
    const QStringList own = QStringList{QStringLiteral("qft ") + sub} + args.mid(2);
    if (sub == QLatin1String("bounds"))
        return runBounds(own);
    if (sub == QLatin1String("check"))
        return runCheck(own);
    if (sub == QLatin1String("prefilter"))
        return runPrefilter(own);
    if (sub == QLatin1String("shape"))
        return runShape(own);
    throw UsageError(tr("unknown qft command '%1' (bounds, check, prefilter or shape)").arg(sub));
}

} // namespace posicast::cli
