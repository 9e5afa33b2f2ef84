#include "ui/sessions/session_summary.hpp"

#include "core/control/shaper_registry.hpp"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>

#include <cmath>

namespace posicast::ui {

namespace {


QJsonObject parse(const std::string& json)
{
    return QJsonDocument::fromJson(QByteArray::fromStdString(json)).object();
}

// Significant digits, as a person writes them (no trailing zeros).
QString num(double v, int digits = 4)
{
    QLocale locale;
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    return locale.toString(v, 'g', digits);
}

// A polynomial in s from descending coefficients: "s^2 + 46.63 s + 509.3".
QString polynomialText(const QJsonArray& descending)
{
    QStringList terms;
    const int degree = static_cast<int>(descending.size()) - 1;
    for (int i = 0; i <= degree; ++i) {
        const double c = descending[i].toDouble();
        const int power = degree - i;
        if (c == 0.0)
            continue;
        const QString s = power == 0 ? QString() : power == 1 ? QStringLiteral("s") : QStringLiteral("s<sup>%1</sup>").arg(power);
        const QString coefficient = (c == 1.0 && power > 0) ? QString() : num(std::abs(c));
        const QString term = coefficient.isEmpty() ? s : s.isEmpty() ? coefficient : coefficient + QStringLiteral(" ") + s;
        terms << (terms.isEmpty() ? (c < 0 ? QStringLiteral("−") : QString()) + term
                                  : (c < 0 ? QStringLiteral("− ") : QStringLiteral("+ ")) + term);
    }
    return terms.isEmpty() ? QStringLiteral("0") : terms.join(QLatin1Char(' '));
}

QString transferFunctionText(const QJsonObject& tf)
{
    return QStringLiteral("(%1) / (%2)").arg(polynomialText(tf.value(QLatin1String("num")).toArray()),
                                             polynomialText(tf.value(QLatin1String("den")).toArray()));
}

QString methodTitle(const QString& name)
{
    const auto method = control::parseShaperMethod(name.toStdString());
    return method ? QString::fromStdString(std::string(control::shaperMethodInfo(*method).title)) : name;
}

QString milliseconds(double seconds) { return QCoreApplication::translate("posicast::ui::SessionSummary", "%1 ms").arg(num(seconds * 1e3, 3)); }

} // namespace

QString shaperSummary(const storage::SessionSummary& session)
{
    const QJsonObject e = parse(session.experimentJson);
    const QString method = e.value(QLatin1String("shaper")).toString();
    if (method.isEmpty())
        return QCoreApplication::translate("posicast::ui::SessionSummary", "not recorded");
    const auto parsed = control::parseShaperMethod(method.toStdString());
    if (parsed && *parsed == control::ShaperMethod::Off)
        return QCoreApplication::translate("posicast::ui::SessionSummary", "off");
    QString text = methodTitle(method);
    const QJsonArray modes = e.value(QLatin1String("shapedModes")).toArray();
    if (!modes.isEmpty()) {
        QStringList list;
        for (const QJsonValue& m : modes) {
            // Sessions recorded before the one mode spelling (core/io/mode_json.hpp) wrote {"omegaN", "zeta"}.
            const QJsonObject o = m.toObject();
            const double frequency = o.value(o.contains(QLatin1String("omegaN")) ? QLatin1String("omegaN") : QLatin1String("naturalFrequency")).toDouble();
            const double damping = o.value(o.contains(QLatin1String("zeta")) ? QLatin1String("zeta") : QLatin1String("damping")).toDouble();
            list << QCoreApplication::translate("posicast::ui::SessionSummary", "%1 rad/s (ζ %2)").arg(num(frequency), num(damping, 3));
        }
        text += modes.size() == 1 ? QCoreApplication::translate("posicast::ui::SessionSummary", " on 1 mode: %1").arg(list.join(QString()))
                                  : QCoreApplication::translate("posicast::ui::SessionSummary", " on %1 modes, one sequence each, convolved: %2").arg(modes.size()).arg(list.join(QStringLiteral(", ")));
    }
    const QString source = e.value(QLatin1String("modes")).toString();
    if (source == QLatin1String("model"))
        text += QCoreApplication::translate("posicast::ui::SessionSummary", "; modes from the rig's model");
    else if (source == QLatin1String("paper"))
        text += QCoreApplication::translate("posicast::ui::SessionSummary", "; modes from the paper");
    else if (source == QLatin1String("custom"))
        text += QCoreApplication::translate("posicast::ui::SessionSummary", "; modes entered by hand");
    if (e.contains(QLatin1String("shaperOn")))
        text += e.value(QLatin1String("shaperOn")).toBool() ? QCoreApplication::translate("posicast::ui::SessionSummary", "; on at the start") : QCoreApplication::translate("posicast::ui::SessionSummary", "; off at the start");
    if (e.contains(QLatin1String("eiTolerance")))
        text += QCoreApplication::translate("posicast::ui::SessionSummary", "; tolerable vibration %1 %").arg(num(100.0 * e.value(QLatin1String("eiTolerance")).toDouble(), 3));
    return text;
}

QString programSummary(const storage::SessionSummary& session)
{
    const QJsonObject p = parse(session.experimentJson).value(QLatin1String("program")).toObject();
    const QString kind = p.value(QLatin1String("kind")).toString();
    const QString from = p.value(QLatin1String("startS")).toDouble() > 0.0
                             ? QCoreApplication::translate("posicast::ui::SessionSummary", ", from %1 s").arg(num(p.value(QLatin1String("startS")).toDouble()))
                             : QString();
    if (kind == QLatin1String("knob"))
        return QCoreApplication::translate("posicast::ui::SessionSummary", "the knob, starting at %1").arg(num(p.value(QLatin1String("initial")).toDouble()));
    if (kind == QLatin1String("steps")) {
        QStringList levels;
        for (const QJsonValue& v : p.value(QLatin1String("levels")).toArray())
            levels << num(v.toDouble());
        return QCoreApplication::translate("posicast::ui::SessionSummary", "steps %1, every %2 s%3%4").arg(levels.join(QStringLiteral(", ")))
            .arg(num(p.value(QLatin1String("intervalS")).toDouble()))
            .arg(p.value(QLatin1String("repeat")).toBool() ? QCoreApplication::translate("posicast::ui::SessionSummary", ", repeated") : QString(), from);
    }
    if (kind == QLatin1String("square") || kind == QLatin1String("square_wave"))   // also as older sessions spell it
        return QCoreApplication::translate("posicast::ui::SessionSummary", "square wave %1 + %2, period %3 s%4").arg(num(p.value(QLatin1String("offset")).toDouble()))
            .arg(num(p.value(QLatin1String("amplitude")).toDouble()))
            .arg(num(p.value(QLatin1String("periodS")).toDouble()), from);
    if (kind == QLatin1String("setpoints") || kind == QLatin1String("set_points"))
        return QCoreApplication::translate("posicast::ui::SessionSummary", "%n set point(s)", nullptr, static_cast<int>(p.value(QLatin1String("setPoints")).toArray().size()));
    return QCoreApplication::translate("posicast::ui::SessionSummary", "not recorded");
}

QString sessionSummaryHtml(const storage::SessionSummary& s, const std::vector<storage::Event>& events)
{
    const QJsonObject rig = parse(s.rigParamsJson);
    const QJsonObject e = parse(s.experimentJson);
    QStringList rows;
    const auto row = [&rows](const QString& key, const QString& value) {
        rows << QStringLiteral("<tr><td valign=top><b>%1</b></td><td>%2</td></tr>").arg(key, value);
    };
    QString rigText = QString::fromStdString(s.rig).toHtmlEscaped();
    const QString drive = rig.value(QLatin1String("drive")).toString();
    if (drive == QLatin1String("serial"))
        rigText += QCoreApplication::translate("posicast::ui::SessionSummary", ", on a serial port");
    else if (drive == QLatin1String("simulation"))
        rigText += QCoreApplication::translate("posicast::ui::SessionSummary", ", simulated");
    if (rig.contains(QLatin1String("source")) && rig.value(QLatin1String("source")).toString() != QString::fromStdString(s.rig))
        rigText += QStringLiteral(" (%1)").arg(rig.value(QLatin1String("source")).toString().toHtmlEscaped());
    row(QCoreApplication::translate("posicast::ui::SessionSummary", "Rig"), QCoreApplication::translate("posicast::ui::SessionSummary", "%1, %2 Hz").arg(rigText, num(s.sampleRateHz, 6)));
    const QJsonObject loop = rig.value(QLatin1String("outerLoop")).toObject();
    if (!loop.isEmpty())
        row(QCoreApplication::translate("posicast::ui::SessionSummary", "Controller"), QCoreApplication::translate("posicast::ui::SessionSummary", "G(s) = %1<br>F(s) = %2")
                                  .arg(transferFunctionText(loop.value(QLatin1String("controller")).toObject()),
                                       transferFunctionText(loop.value(QLatin1String("prefilter")).toObject())));
    row(QCoreApplication::translate("posicast::ui::SessionSummary", "Shaper"), shaperSummary(s).toHtmlEscaped());
    if (e.contains(QLatin1String("adaptive")))
        row(QCoreApplication::translate("posicast::ui::SessionSummary", "Adaptive"), e.value(QLatin1String("adaptive")).toBool()
                                ? QCoreApplication::translate("posicast::ui::SessionSummary", "on, from %1 s").arg(num(e.value(QLatin1String("adaptiveStartS")).toDouble()))
                                : QCoreApplication::translate("posicast::ui::SessionSummary", "off"));
    row(QCoreApplication::translate("posicast::ui::SessionSummary", "Program"), programSummary(s).toHtmlEscaped());
    QString length = QCoreApplication::translate("posicast::ui::SessionSummary", "%1 s, %2 frames").arg(num(s.durationS(), 5)).arg(s.frameCount);
    if (e.value(QLatin1String("untilStopped")).toBool())
        length += QCoreApplication::translate("posicast::ui::SessionSummary", ", until stopped");
    row(QCoreApplication::translate("posicast::ui::SessionSummary", "Recorded"), QCoreApplication::translate("posicast::ui::SessionSummary", "%1<br>started %2%3").arg(length, QString::fromStdString(s.startedUtc).toHtmlEscaped(),
                                                  s.interrupted() ? QCoreApplication::translate("posicast::ui::SessionSummary", "<br>interrupted (no end was written)") : QString()));
    for (const storage::Event& ev : events) {
        if (ev.kind != storage::event_kind::kTiming)
            continue;
        const QJsonObject t = parse(ev.payloadJson);
        const QJsonObject late = t.value(QLatin1String("lateness")).toObject();
        row(QCoreApplication::translate("posicast::ui::SessionSummary", "Timing"), QCoreApplication::translate("posicast::ui::SessionSummary", "%1; wake-up lateness p50 %2, p99 %3, max %4; %5 missed deadlines, %6 frames dropped")
                              .arg(t.value(QLatin1String("policy")).toString().toHtmlEscaped(),
                                   milliseconds(late.value(QLatin1String("p50S")).toDouble()),
                                   milliseconds(late.value(QLatin1String("p99S")).toDouble()),
                                   milliseconds(late.value(QLatin1String("maxS")).toDouble()))
                              .arg(t.value(QLatin1String("missedDeadlines")).toInteger())
                              .arg(t.value(QLatin1String("framesDropped")).toInteger()));
    }
    if (!s.tags.empty()) {
        QStringList tags;
        for (const std::string& tag : s.tags)
            tags << QString::fromStdString(tag).toHtmlEscaped();
        row(QCoreApplication::translate("posicast::ui::SessionSummary", "Tags"), tags.join(QStringLiteral(", ")));
    }
    if (!s.notes.empty())
        row(QCoreApplication::translate("posicast::ui::SessionSummary", "Notes"), QString::fromStdString(s.notes).toHtmlEscaped());
    row(QCoreApplication::translate("posicast::ui::SessionSummary", "Version"), QString::fromStdString(s.appVersion).toHtmlEscaped());
    return QStringLiteral("<b>%1</b><table cellspacing=2>%2</table>")
        .arg(QString::fromStdString(s.name).toHtmlEscaped(), rows.join(QString()));
}

} // namespace posicast::ui
