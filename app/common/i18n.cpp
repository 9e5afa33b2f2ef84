#include "app/common/i18n.hpp"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace posicast::app {

QString takeLanguageFlag(QStringList& args, bool* missingValue)
{
    QString lang;
    const auto missing = [&] {
        if (missingValue)
            *missingValue = true;
    };
    for (qsizetype i = 1; i < args.size();) {
        const QString& a = args.at(i);
        if (a == QLatin1String("--lang")) {
            if (i + 1 < args.size() && !args.at(i + 1).startsWith(QLatin1Char('-'))) {
                lang = args.at(i + 1);
                args.remove(i, 2);
            } else {
                missing();
                args.remove(i);
            }
        } else if (a.startsWith(QLatin1String("--lang="))) {
            lang = a.mid(7);
            if (lang.isEmpty())
                missing();
            args.remove(i);
        } else {
            ++i;
        }
    }
    return lang;
}

QString missingLanguageMessage(const QString& program)
{
    return QCoreApplication::translate("posicast::app", "%1: --lang needs a language code, e.g. --lang de").arg(program);
}

QString installTranslations(QCoreApplication& app, const QString& lang)
{
    const QLocale locale = lang.isEmpty() ? QLocale::system() : QLocale(lang);
    if (locale.language() == QLocale::English || locale.language() == QLocale::C)
        return {};
    auto* own = new QTranslator(&app);
    if (!own->load(locale, QStringLiteral("posicast"), QStringLiteral("_"), QStringLiteral(":/i18n"))) {
        delete own;
        return {};
    }
    app.installTranslator(own);
    // Qt's own strings (standard buttons, dialogs), where the system has them installed.
    auto* qt = new QTranslator(&app);
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        app.installTranslator(qt);
    else
        delete qt;
    QLocale::setDefault(locale);
    return QLocale::languageToCode(locale.language());
}

QStringList argumentsFrom(int argc, char** argv)
{
    QStringList args;
    for (int i = 0; i < argc; ++i)
        args << QString::fromLocal8Bit(argv[i]);
    return args;
}

} // namespace posicast::app
