// posicast-cli's table of subcommands and the dispatch to them (main.cpp's main() calls dispatch; so does the
// option-parsing fuzz harness, fuzz/fuzz_cli_options.cpp, under --check).

#include "app/cli/cli_command.hpp"
#include "app/cli/cli_support.hpp"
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

bool checkOnly = false;

// Thrown by checkpoint() under --check: the subcommand's checks passed and its work is not done.
struct ChecksPassed {};

void printHelp()
{
    out() << tr("Usage: posicast-cli [--lang CODE] [--check] COMMAND [OPTIONS]\n"
                "       posicast-cli --version | --help\n\n"
                "--check: check COMMAND's options and the files they name, then stop: nothing is run, written or "
                "connected to.\n\n"
                "Commands:\n");
    for (const CliCommand& c : commands())
        out() << "  " << QString::fromLatin1(c.name).leftJustified(14) << ' ' << QCoreApplication::translate("posicast::cli", c.summary) << '\n';
    out() << '\n' << tr("Run 'posicast-cli COMMAND --help' for the options of one command.") << '\n';
}
} // namespace

const std::vector<CliCommand>& commands() { return kCommands; }

void checkpoint()
{
    if (checkOnly)
        throw ChecksPassed{};
}

int dispatch(const QStringList& given)
{
    QStringList args = given;
    if (!args.isEmpty() && args.first() == QLatin1String("--check")) {
        checkOnly = true;
        args.removeFirst();
        if (args.isEmpty() || args.first().startsWith(QLatin1Char('-'))) {
            err() << tr("posicast-cli: --check needs a command (posicast-cli --check COMMAND [OPTIONS])") << '\n';
            return 2;
        }
    }
    if (args.isEmpty() || args.first() == QLatin1String("--help") || args.first() == QLatin1String("-h")) {
        if (args.size() > 1) {
            err() << tr("posicast-cli: %1 takes no argument ('%2'); for a command's help: posicast-cli COMMAND --help")
                         .arg(args[0], args[1])
                  << '\n';
            return 2;
        }
        printHelp();
        return args.isEmpty() ? 2 : 0;
    }
    if (args.first() == QLatin1String("--version")) {
        if (args.size() > 1) {
            err() << tr("posicast-cli: --version takes no argument ('%1')").arg(args[1]) << '\n';
            return 2;
        }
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
    } catch (const ChecksPassed&) {
        out() << tr("posicast-cli %1: the options and the files they name are valid; nothing was run").arg(name) << '\n';
        return 0;
    } catch (const UsageError& e) {
        return fail(e.what(), 2);
    } catch (const std::invalid_argument& e) {
        return fail(e.what(), 2);   // a design function refused a value: the user's input
    } catch (const std::exception& e) {
        return fail(e.what(), 1);
    }
}

} // namespace posicast::cli
