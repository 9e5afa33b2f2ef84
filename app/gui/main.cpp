// posicast: the workbench GUI. Opens on the simulated flexible arm and starts it, so the first thing a
// user sees is a rig running live; --rig pendulum picks the other rig, --no-start only connects.

#include "app/common/i18n.hpp"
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
        QTextStream(stdout) << "Usage: posicast [--lang CODE] [--rig arm|pendulum] [--no-start] [--version]\n"
                               "Opens the Posicast workbench on a simulated rig and starts it.\n";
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

    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Posicast"));
    QApplication::setOrganizationName(QStringLiteral("Posicast"));
    QApplication::setApplicationVersion(QString::fromLatin1(posicast::kVersion));

    QStringList args = QApplication::arguments();
    posicast::app::installTranslations(app, posicast::app::takeLanguageFlag(args));

    using RigChoice = posicast::ui::RigDock::RigChoice;
    RigChoice rig = RigChoice::SimulatedArm;
    const qsizetype rigFlag = args.indexOf(QLatin1String("--rig"));
    if (rigFlag >= 0) {
        const QString name = rigFlag + 1 < args.size() ? args[rigFlag + 1] : QString();
        if (name == QLatin1String("pendulum"))
            rig = RigChoice::SimulatedPendulum;
        else if (name != QLatin1String("arm")) {
            QTextStream(stderr) << "posicast: --rig takes arm or pendulum, not '" << name << "'\n";
            return 2;
        }
    }
    const bool start = !args.contains(QLatin1String("--no-start"));

    posicast::ui::MainWindow window;
    window.show();
    // Once the event loop runs, so that a problem shows in the window's banner.
    QTimer::singleShot(0, &window, [&window, rig, start] {
        if (window.connectRig(rig) && start)
            window.startRun();
    });
    return QApplication::exec();
}
