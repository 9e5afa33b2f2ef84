// posicast-cli: every capability of the workbench without a screen (the subcommands: dispatch.cpp).

#include "app/cli/cli_command.hpp"
#include "app/cli/cli_support.hpp"
#include "app/common/i18n.hpp"
#include "posicast/version.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QLocale>

#include <algorithm>

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("Posicast"));
    QCoreApplication::setOrganizationName(QStringLiteral("Posicast"));
    QCoreApplication::setApplicationVersion(QString::fromLatin1(posicast::kVersion));

    QStringList args = QCoreApplication::arguments();
    const bool languageGiven = std::any_of(args.begin() + 1, args.end(), [](const QString& a) {
        return a == QLatin1String("--lang") || a.startsWith(QLatin1String("--lang="));
    });
    bool languageMissing = false;
    const QString language = posicast::app::takeLanguageFlag(args, &languageMissing);
    if (languageMissing || (languageGiven && language.trimmed().isEmpty())) {
        posicast::cli::err() << posicast::app::missingLanguageMessage(QStringLiteral("posicast-cli")) << '\n';
        return 2;
    }
    // English is built in; any other language needs its translation (a code it has none for is refused,
    // not silently shown in English).
    const QString installed = posicast::app::installTranslations(app, language);
    if (languageGiven && installed.isEmpty() && QLocale(language).language() != QLocale::English) {
        QStringList known{QStringLiteral("en")};
        for (const QString& file : QDir(QStringLiteral(":/i18n")).entryList({QStringLiteral("posicast_*.qm")}))
            known << file.mid(9, file.size() - 12);
        posicast::cli::err() << posicast::cli::tr("posicast-cli: --lang %1: no such language here (%2)")
                                    .arg(language, known.join(QStringLiteral(", ")))
                             << '\n';
        return 2;
    }
    args.removeFirst();
    return posicast::cli::dispatch(args);
}
