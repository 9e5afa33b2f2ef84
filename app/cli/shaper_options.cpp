#include "app/cli/shaper_options.hpp"

#include "app/cli/cli_support.hpp"
#include "app/cli/run_support.hpp"

namespace posicast::cli {

ShaperOptions::ShaperOptions(QCommandLineParser& parser)
    : m_method(QStringLiteral("method"), tr("Shaper method: %1 (any case).").arg(methodNames(true)), QStringLiteral("METHOD")),
      m_vtol(QString::fromLatin1(control::kTolerableVibration.key.data(), qsizetype(control::kTolerableVibration.key.size())),
             tr("Tolerable vibration V of the EI shapers, %1 to %2 (default %3).")
                 .arg(control::kTolerableVibration.min)
                 .arg(control::kTolerableVibration.max)
                 .arg(control::kTolerableVibration.defaultValue),
             QStringLiteral("V")),
      m_mode(QStringLiteral("mode"),
             tr("A mode to shape for: natural frequency [rad/s] and damping ratio, e.g. 12.5,0.05 (repeatable)."),
             QStringLiteral("WN,ZETA"))
{
    parser.addOption(m_method);
    parser.addOption(m_vtol);
    parser.addOption(m_mode);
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
    const QStringList modes = parser.values(m_mode);
    if (modes.isEmpty())
        throw UsageError(tr("--mode WN,ZETA is required (natural frequency in rad/s, damping ratio)"));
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
