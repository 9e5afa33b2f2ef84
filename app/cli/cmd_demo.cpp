// posicast-cli demo: what the README's run command shows on a machine without a display - the two
// simulated rigs of the seeds, each without and with its shaper, as four headless runs.

#include "app/cli/cli_support.hpp"
#include "posicast/version.hpp"

#include <QCoreApplication>

namespace posicast::cli {
namespace {

struct DemoRun {
    const char* title;          // marked for translation
    QStringList arguments;      // of `posicast-cli run`
};

} // namespace

int runDemo(const QStringList& args)
{
    QCommandLineParser parser;
    if (!parseArguments(parser, args, tr("Run the simulated flexible arm and two-staged pendulum, each without "
                                         "and with its shaper, and print what happened.")))
        return 0;

    const DemoRun runs[] = {
        {QT_TRANSLATE_NOOP("posicast::cli", "Flexible arm (seed 000), operator steps, no shaper"),
         {QStringLiteral("--rig"), QStringLiteral("arm"), QStringLiteral("--shaper"), QStringLiteral("off")}},
        {QT_TRANSLATE_NOOP("posicast::cli",
                           "Flexible arm, delayed-input shaper tuned online by RLS from A = 1, B = 0 (seed 000 Eq. 17-18)"),
         {QStringLiteral("--rig"), QStringLiteral("arm")}},
        {QT_TRANSLATE_NOOP("posicast::cli", "Two-staged pendulum (seed 001) under the seed's G and F, square wave, no shaper"),
         {QStringLiteral("--rig"), QStringLiteral("pendulum"), QStringLiteral("--shaper"), QStringLiteral("off")}},
        {QT_TRANSLATE_NOOP("posicast::cli", "Two-staged pendulum, 27-impulse ZVD shaper from its three closed-loop modes"),
         {QStringLiteral("--rig"), QStringLiteral("pendulum")}},
    };

    checkpoint();
    out() << tr("Posicast %1 headless demo: four runs of the simulated rigs, as fast as the machine goes.")
                 .arg(QString::fromLatin1(kVersion))
          << "\n\n";
    int index = 1;
    for (const DemoRun& run : runs) {
        out() << QStringLiteral("[%1/%2] ").arg(index++).arg(std::size(runs))
              << QCoreApplication::translate("posicast::cli", run.title) << '\n'
              << "$ posicast-cli run " << run.arguments.join(QLatin1Char(' ')) << '\n';
        out().flush();
        const int status = dispatch(QStringList{QStringLiteral("run")} + run.arguments);
        out() << '\n';
        if (status != 0)
            return status;
    }
    out() << tr("Compare the overshoot, settling time and RMS acceleration of each pair above.\n"
                "More: posicast-cli --help; with a display, bash scripts/run.sh opens the workbench.")
          << '\n';
    return 0;
}

} // namespace posicast::cli
