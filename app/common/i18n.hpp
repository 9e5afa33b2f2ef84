#pragma once
// Language selection shared by the three programs: the system locale, or --lang CODE (also --lang=CODE).

#include <QString>
#include <QStringList>

class QCoreApplication;

namespace posicast::app {

// Removes --lang CODE / --lang=CODE from args and returns CODE (empty if absent). A --lang without a
// code (last, followed by another option, or "--lang=") is removed too and sets *missingValue.
QString takeLanguageFlag(QStringList& args, bool* missingValue = nullptr);

// The one line a program prints (then exits 2) for a --lang without a code.
QString missingLanguageMessage(const QString& program);

// Loads the translation for lang ("de", "de_DE", "en"; empty means the system locale) into app.
// Returns the language actually installed, or an empty string when the built-in English is used.
QString installTranslations(QCoreApplication& app, const QString& lang);

// The same flag read from argv before any QCoreApplication exists (for --version / --help paths).
QStringList argumentsFrom(int argc, char** argv);

} // namespace posicast::app
