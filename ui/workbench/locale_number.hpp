#pragma once
// Numbers on screen in the user's locale (decimal comma in German), without group separators, so that
// readouts, statistics, axes and tables agree with the spin boxes: localeNumber(2468.0, 'f', 1) is
// "2468.0" in English and "2468,0" in German.

#include <QLocale>
#include <QString>

namespace posicast::ui {

inline QString localeNumber(double value, char format = 'g', int precision = 6)
{
    QLocale locale;
    locale.setNumberOptions(locale.numberOptions() | QLocale::OmitGroupSeparator);
    return locale.toString(value, format, precision);
}

} // namespace posicast::ui
