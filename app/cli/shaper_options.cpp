#include "app/cli/shaper_options.hpp"

#include "app/cli/cli_support.hpp"
#include "app/cli/run_support.hpp"

namespace posicast::cli {

ShaperOptions::ShaperOptions(QCommandLineParser& parser)
    : m_method(QStringLiteral("method"), tr("Shaper method: %1 (any case).").arg(methodNames(true)), QStringLiteral("METHOD")),
      m_vtol(QString::fromLatin1(control::kTolerableVibration.key.data(), qsizetype(control::kTolerableVibration.key.size())),
             tr("Tolerable vibration V of the EI and SI shapers, %1 to %2 (default %3).")
                 .arg(control::kTolerableVibration.min)
                 .arg(control::kTolerableVibration.max)
                 .arg(control::kTolerableVibration.defaultValue),
             QStringLiteral("V")),
      m_mode(QStringLiteral("mode"),
             tr("A mode to shape for: natural frequency [rad/s] and damping ratio, e.g. 12.5,0.05 (repeatable)."),
             QStringLiteral("WN,ZETA")),
      m_width(QString::fromLatin1(control::kInsensitivity.key.data(), qsizetype(control::kInsensitivity.key.size())),
              tr("SI: relative width I of the band around each mode, WN (1 - I/2) to WN (1 + I/2), %1 to %2 "
                 "(default %3).")
                  .arg(control::kInsensitivity.min)
                  .arg(control::kInsensitivity.max)
                  .arg(control::kInsensitivity.defaultValue),
              QStringLiteral("I")),
      m_band(QStringLiteral("band"),
             tr("SI: a band to keep V under, W0,W1 [rad/s] with optional damping Z0 or range Z0,Z1 (default 0; "
                "repeatable, all bands designed together)."),
             QStringLiteral("W0,W1[,Z0[,Z1]]"))
{
    parser.addOption(m_method);
    parser.addOption(m_vtol);
    parser.addOption(m_mode);
    parser.addOption(m_width);
    parser.addOption(m_band);
}

ShaperChoice ShaperOptions::read(const QCommandLineParser& parser) const
{
    ShaperChoice choice;
    if (!parser.isSet(m_method))
        throw UsageError(tr("--method is required (%1)").arg(methodNames(true)));
    const QString methodText = parser.value(m_method);
    const auto method = control::parseShaperMethod(methodText.toStdString());
    if (!method || !control::isImpulseMethod(*method))
        throw UsageError(tr("--method: '%1' is not an impulse shaper (%2)").arg(methodText, methodNames(true)));
    choice.spec.method = *method;
    if (parser.isSet(m_vtol)) {
        if (!control::shaperMethodInfo(*method).usesTolerableVibration)
            throw UsageError(tr("--vtol applies to the EI shapers only, not to %1").arg(methodName(*method)));
        choice.spec.tolerableVibration = parseNumber(QStringLiteral("--vtol"), parser.value(m_vtol));
    }
    const bool si = control::shaperMethodInfo(*method).usesInsensitivity;
    if (parser.isSet(m_width)) {
        if (!si)
            throw UsageError(tr("--width applies to the SI shaper only, not to %1").arg(methodName(*method)));
        choice.spec.insensitivity = parseNumber(QStringLiteral("--width"), parser.value(m_width));
    }
    const QStringList bands = parser.values(m_band);
    if (!bands.isEmpty()) {
        if (!si)
            throw UsageError(tr("--band applies to the SI shaper only, not to %1").arg(methodName(*method)));
        if (parser.isSet(m_mode) || parser.isSet(m_width))
            throw UsageError(tr("--band replaces --mode and --width; give either bands or modes"));
        control::SpecifiedInsensitivitySpec design;
        design.tolerableVibration = choice.spec.tolerableVibration;
        for (const QString& text : bands) {
            const QStringList parts = text.split(QLatin1Char(','));
            if (parts.size() < 2 || parts.size() > 4)
                throw UsageError(tr("--band: '%1' is not W0,W1[,Z0[,Z1]] (e.g. 10,14 or 10,14,0.05)").arg(text));
            control::InsensitivityBand band{parseNumber(QStringLiteral("--band"), parts[0]),
                                            parseNumber(QStringLiteral("--band"), parts[1])};
            if (parts.size() >= 3)
                band.lowDamping = band.highDamping = parseNumber(QStringLiteral("--band"), parts[2]);
            if (parts.size() == 4)
                band.highDamping = parseNumber(QStringLiteral("--band"), parts[3]);
            design.bands.push_back(band);
            choice.modes.push_back({0.5 * (band.lowFrequency + band.highFrequency), 0.5 * (band.lowDamping + band.highDamping)});
        }
        const control::SpecifiedInsensitivityResult result = control::designSpecifiedInsensitivity(design);
        choice.sequence = result.sequence;
        choice.bands = design.bands;
        for (const control::InsensitivityBand& band : design.bands)
            choice.bandWorstVibration.push_back(control::worstVibrationOverBand(result.sequence, band));
        return choice;
    }
    const QStringList modes = parser.values(m_mode);
    if (modes.isEmpty())
        throw UsageError(si ? tr("--mode WN,ZETA or --band W0,W1 is required for SI")
                            : tr("--mode WN,ZETA is required (natural frequency in rad/s, damping ratio)"));
    choice.modes = parseModes(modes);
    choice.sequence = control::designShaper(choice.spec, choice.modes);
    return choice;
}

QString methodTitle(control::ShaperMethod method)
{
    const std::string_view title = control::shaperMethodInfo(method).title;
    return QString::fromLatin1(title.data(), qsizetype(title.size()));
}

QString methodName(control::ShaperMethod method)
{
    const std::string_view name = control::shaperMethodName(method);
    return QString::fromLatin1(name.data(), qsizetype(name.size()));
}

QString methodNames(bool impulseOnly)
{
    return QString::fromStdString(control::shaperMethodNames(impulseOnly));
}

using control::ShaperMethod; // unqualified below, so that lupdate keeps this file's tr() context

ShaperMethod parseShaperOption(const QString& option, const QString& text)
{
    const auto method = control::parseShaperMethod(text.toStdString());
    if (!method)
        throw UsageError(tr("%1: '%2' is not one of %3").arg(option, text, methodNames()));
    return *method;
}

} // namespace posicast::cli
