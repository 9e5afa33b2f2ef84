// posicast-cli: every capability of the workbench without a screen.

#include "app/cli/cli_command.hpp"
#include "app/cli/cli_support.hpp"
#include "app/common/i18n.hpp"
#include "posicast/version.hpp"

#include <QCoreApplication>

#include <algorithm>

namespace posicast::cli {

namespace {
const std::vector<CliCommand> kCommands{
    {"calibrate", QT_TRANSLATE_NOOP("posicast::cli", "Excite a rig, identify its modes and rank the shapers for it."), &runCalibrate},
    {"demo", QT_TRANSLATE_NOOP("posicast::cli", "Show what Posicast does, headless (the README's run command)."), &runDemo},
    {"identify", QT_TRANSLATE_NOOP("posicast::cli", "Identify the modes from a recorded session or a CSV file and rank the shapers."), &runIdentify},
    {"lab", QT_TRANSLATE_NOOP("posicast::cli", "Create or migrate the lab library on a PostgreSQL server; its status and connection."), &runLab},
    {"latency", QT_TRANSLATE_NOOP("posicast::cli", "Measure the real-time loop's wake-up lateness on this machine (as cyclictest)."), &runLatency},
    {"modes", QT_TRANSLATE_NOOP("posicast::cli", "Closed-loop modes of a rig, computed and as the seed gives them."), &runModes},
    {"qft", QT_TRANSLATE_NOOP("posicast::cli", "QFT design: bounds per frequency and phase, check over the plant family, automatic loop and prefilter shaping."), &runQft},
    {"robust", QT_TRANSLATE_NOOP("posicast::cli", "Monte-Carlo over the rig's uncertain parameters: shapers over the family, and the shortest that holds."), &runRobust},
    {"run", QT_TRANSLATE_NOOP("posicast::cli", "Run an experiment on a simulated rig, headless, and print its metrics."), &runRun},
    {"sensitivity", QT_TRANSLATE_NOOP("posicast::cli", "Residual vibration of a shaper against the frequency ratio (sensitivity curve)."), &runSensitivity},
    {"sessions", QT_TRANSLATE_NOOP("posicast::cli", "List, show, export (CSV, MAT), delete, verify or re-run (what if) recorded sessions."), &runSessions},
    {"shaper", QT_TRANSLATE_NOOP("posicast::cli", "Design an impulse shaper (any of the registry's) for one or more modes."), &runShaper},
    {"tune", QT_TRANSLATE_NOOP("posicast::cli", "Map an estimate (A, B) to wn, zeta, T, K1, K2 (seed 000 Eq. 17-18)."), &runTune},
};

void printHelp()
{
    out() << tr("Usage: posicast-cli [--lang CODE] COMMAND [OPTIONS]\n"
                "       posicast-cli --version | --help\n\n"
                "Commands:\n");
    for (const CliCommand& c : commands())
        out() << "  " << QString::fromLatin1(c.name).leftJustified(14) << ' ' << QCoreApplication::translate("posicast::cli", c.summary) << '\n';
    out() << '\n' << tr("Run 'posicast-cli COMMAND --help' for the options of one command.") << '\n';
}
} // namespace

const std::vector<CliCommand>& commands() { return kCommands; }

int dispatch(const QStringList& args)
{
    if (args.isEmpty() || args.first() == QLatin1String("--help") || args.first() == QLatin1String("-h")) {
        printHelp();
        return args.isEmpty() ? 2 : 0;
    }
    if (args.first() == QLatin1String("--version")) {
        out() << "posicast-cli " << kVersion << '\n';
        return 0;
    }
    const QString name = args.first();
    if (name.startsWith(QLatin1Char('-'))) {
        err() << tr("posicast-cli: unknown option '%1' (see posicast-cli --help)").arg(name) << '\n';
        return 2;
    }
    const auto& all = commands();
    const auto it = std::find_if(all.begin(), all.end(),
                                 [&](const CliCommand& c) { return name == QLatin1String(c.name); });
    if (it == all.end()) {
        err() << tr("posicast-cli: unknown command '%1' (see posicast-cli --help)").arg(name) << '\n';
        return 2;
    }
    const auto fail = [&](const char* what, int status) {
        err() << "posicast-cli " << name << ": " << QString::fromUtf8(what) << '\n';
        return status;
    };
    try {
        return it->run(args);
    } catch (const UsageError& e) {
        return fail(e.what(), 2);
    } catch (const std::invalid_argument& e) {
        return fail(e.what(), 2);   // a design function refused a value: the user's input
    } catch (const std::exception& e) {
        return fail(e.what(), 1);
    }
}

} // namespace posicast::cli

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("Posicast"));
    QCoreApplication::setOrganizationName(QStringLiteral("Posicast"));
    QCoreApplication::setApplicationVersion(QString::fromLatin1(posicast::kVersion));

    QStringList args = QCoreApplication::arguments();
    bool languageMissing = false;
    posicast::app::installTranslations(app, posicast::app::takeLanguageFlag(args, &languageMissing));
    if (languageMissing) {
        posicast::cli::err() << posicast::app::missingLanguageMessage(QStringLiteral("posicast-cli")) << '\n';
        return 2;
    }
    args.removeFirst();
    return posicast::cli::dispatch(args);
}
