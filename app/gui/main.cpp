// posicast: the workbench GUI. Opens on the simulated flexible arm and starts it, so the first thing a
// user sees is a rig running live; --rig pendulum picks the other rig, --rig serial:PATH a rig on a serial
// port, --no-start only connects. SIGTERM and SIGINT end it as Quit does (the run stopped, the rig tripped
// and its STOP acknowledgement awaited, a recording noted as interrupted); it then exits 128 + the signal.

#include "app/common/i18n.hpp"
#include "app/common/termination_signals.hpp"
#include "posicast/version.hpp"
#include "ui/main_window.hpp"

#include <QApplication>
#include <QTextStream>
#include <QTimer>

namespace {
// The first argument posicast does not know (its own options, and the Qt options QApplication takes),
// or an empty string. Checked before any window system is touched, so a typo exits 2 at once.
QString unknownArgument(const QStringList& args)
{
    const QStringList withValue{QStringLiteral("--rig"), QStringLiteral("--lang"),
                                // Qt's (QGuiApplication, QApplication):
                                QStringLiteral("-platform"), QStringLiteral("-platformpluginpath"),
                                QStringLiteral("-platformtheme"), QStringLiteral("-plugin"),
                                QStringLiteral("-qwindowgeometry"), QStringLiteral("-qwindowicon"),
                                QStringLiteral("-qwindowtitle"), QStringLiteral("-session"),
                                QStringLiteral("-display"), QStringLiteral("-geometry"), QStringLiteral("-style"),
                                QStringLiteral("-stylesheet")};
    const QStringList flags{QStringLiteral("--no-start"), QStringLiteral("-reverse"), QStringLiteral("-widgetcount"),
                            QStringLiteral("-nograb"), QStringLiteral("-dograb"), QStringLiteral("-sync")};
    for (qsizetype i = 1; i < args.size(); ++i) {
        const QString& a = args[i];
        if (withValue.contains(a)) {
            ++i;
            continue;
        }
        const bool known = flags.contains(a) || a.startsWith(QLatin1String("--lang="))
                           || a.startsWith(QLatin1String("-style="))
                           || a.startsWith(QLatin1String("-qmljsdebugger="));
        if (!known)
            return a;
    }
    return {};
}
} // namespace

int main(int argc, char** argv)
{
    // --version and --help answer without a display, before any window system is touched.
    const QStringList early = posicast::app::argumentsFrom(argc, argv);
    if (early.contains(QLatin1String("--version"))) {
        QTextStream(stdout) << "posicast " << posicast::kVersion << '\n';
        return 0;
    }
    if (early.contains(QLatin1String("--help")) || early.contains(QLatin1String("-h"))) {
        QTextStream(stdout) << "Usage: posicast [--lang CODE] [--rig arm|pendulum|serial:PATH] [--no-start] [--version]\n"
                               "Opens the Posicast workbench on a simulated rig (or the serial rig at PATH) and starts it.\n"
                               "SIGTERM and SIGINT stop the run and trip the rig before it exits (status 128 + signal).\n";
        return 0;
    }
    QStringList checked = early;
    bool languageMissing = false;
    posicast::app::takeLanguageFlag(checked, &languageMissing);
    if (languageMissing) {
        QTextStream(stderr) << posicast::app::missingLanguageMessage(QStringLiteral("posicast")) << '\n';
        return 2;
    }
    if (const QString unknown = unknownArgument(checked); !unknown.isEmpty()) {
        QTextStream(stderr) << QCoreApplication::translate("posicast::app", "posicast: unknown option '%1' (see posicast --help)")
                                   .arg(unknown)
                            << '\n';
        return 2;
    }

    // Before any rig is driven: from here on a SIGTERM or SIGINT waits for the event loop (below).
    posicast::app::TerminationSignals::install();
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Posicast"));
    QApplication::setOrganizationName(QStringLiteral("Posicast"));
    QApplication::setApplicationVersion(QString::fromLatin1(posicast::kVersion));

    QStringList args = QApplication::arguments();
    posicast::app::installTranslations(app, posicast::app::takeLanguageFlag(args));

    using RigChoice = posicast::ui::RigDock::RigChoice;
    RigChoice rig = RigChoice::SimulatedArm;
    QString serialPort;
    const qsizetype rigFlag = args.indexOf(QLatin1String("--rig"));
    if (rigFlag >= 0) {
        const QString name = rigFlag + 1 < args.size() ? args[rigFlag + 1] : QString();
        if (name == QLatin1String("pendulum")) {
            rig = RigChoice::SimulatedPendulum;
        } else if (name.startsWith(QLatin1String("serial:")) && name.size() > 7) {
            rig = RigChoice::SerialPort;
            serialPort = name.mid(7);
        } else if (name != QLatin1String("arm")) {
            QTextStream(stderr) << "posicast: --rig takes arm, pendulum or serial:PATH, not '" << name << "'\n";
            return 2;
        }
    }
    const bool start = !args.contains(QLatin1String("--no-start"));

    posicast::ui::MainWindow window;
    if (!serialPort.isEmpty())
        window.rigDock()->setSerialPort(serialPort);
    using posicast::app::TerminationSignals;
    TerminationSignals terminations;
    QObject::connect(&terminations, &TerminationSignals::caught, &window, [&window](int signal) {
        window.quitOnSignal(signal, TerminationSignals::name(signal));
    });
    window.show();
    // Once the event loop runs, so that a problem shows in the window's banner.
    QTimer::singleShot(0, &window, [&window, rig, start] {
        if (window.connectRig(rig) && start)
            window.startRun();
    });
    const int status = QApplication::exec();
    const int caughtSignal = TerminationSignals::received();
    if (caughtSignal == 0)
        return status;
    const QString answer = window.workbench()->stopAcknowledgementText();
    QTextStream(stderr) << "posicast: " << TerminationSignals::name(caughtSignal) << ": the run was stopped and the rig tripped"
                        << (answer.isEmpty() ? QString() : QStringLiteral("; ") + answer) << '\n';
    return TerminationSignals::exitCode(caughtSignal);
}
