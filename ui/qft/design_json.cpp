#include "ui/qft/design_json.hpp"

#include "core/qft/step_specs.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace posicast::ui::qft {

using namespace posicast::qft;

namespace {

QString tr(const char* text) { return QCoreApplication::translate("posicast::ui::qft", text); }

[[noreturn]] void fail(const QString& path, const QString& what)
{
    throw std::invalid_argument(QStringLiteral("%1: %2").arg(path, what).toStdString());
}

// Runs a core constructor or validation and prefixes its English message with the JSON path.
template <class F>
auto withPath(const QString& path, F&& f)
{
    try {
        return f();
    } catch (const std::invalid_argument& e) {
        fail(path, QString::fromStdString(e.what()));
    }
}

QJsonValue member(const QJsonObject& o, const QString& path, const char* key)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined())
        fail(path + QLatin1Char('.') + QLatin1String(key), tr("missing"));
    return v;
}

double number(const QJsonValue& v, const QString& path)
{
    if (!v.isDouble() || !std::isfinite(v.toDouble()))
        fail(path, tr("expected a finite number"));
    return v.toDouble();
}

double numberMember(const QJsonObject& o, const QString& path, const char* key)
{
    return number(member(o, path, key), path + QLatin1Char('.') + QLatin1String(key));
}

double numberOr(const QJsonObject& o, const QString& path, const char* key, double fallback)
{
    return o.contains(QLatin1String(key)) ? numberMember(o, path, key) : fallback;
}

QJsonArray array(const QJsonValue& v, const QString& path)
{
    if (!v.isArray())
        fail(path, tr("expected an array"));
    return v.toArray();
}

QJsonObject object(const QJsonValue& v, const QString& path)
{
    if (!v.isObject())
        fail(path, tr("expected an object"));
    return v.toObject();
}

std::vector<double> numbers(const QJsonValue& v, const QString& path)
{
    std::vector<double> out;
    const QJsonArray a = array(v, path);
    for (qsizetype i = 0; i < a.size(); ++i)
        out.push_back(number(a[i], QStringLiteral("%1[%2]").arg(path).arg(i)));
    return out;
}

QString at(const QString& path, qsizetype i) { return QStringLiteral("%1[%2]").arg(path).arg(i); }
QString dot(const QString& path, const char* key) { return path + QLatin1Char('.') + QLatin1String(key); }

Rational rational(const QJsonValue& v, const QString& path)
{
    const QJsonObject o = object(v, path);
    const auto num = numbers(member(o, path, "numerator"), dot(path, "numerator"));
    const auto den = numbers(member(o, path, "denominator"), dot(path, "denominator"));
    return withPath(path, [&] { return Rational::fromDescending(num, den); });
}

QJsonObject toJson(const Rational& r)
{
    auto arr = [](const control::Polynomial& p) {
        QJsonArray a;
        for (double c : descending(p))
            a.append(c);
        return a;
    };
    return {{QStringLiteral("numerator"), arr(r.numerator())}, {QStringLiteral("denominator"), arr(r.denominator())}};
}

std::vector<std::string> expressions(const QJsonValue& v, const QString& path)
{
    std::vector<std::string> out;
    const QJsonArray a = array(v, path);
    for (qsizetype i = 0; i < a.size(); ++i) {
        if (a[i].isString())
            out.push_back(a[i].toString().toStdString());
        else if (a[i].isDouble())
            out.push_back(QString::number(a[i].toDouble(), 'g', 17).toStdString());
        else
            fail(at(path, i), tr("expected an expression (text) or a number"));
    }
    return out;
}

PlantFamily plantFamily(const QJsonObject& o, const QString& path)
{
    std::vector<Rational> cases;
    if (o.contains(QLatin1String("cases"))) {
        const QJsonArray a = array(o.value(QLatin1String("cases")), dot(path, "cases"));
        for (qsizetype i = 0; i < a.size(); ++i)
            cases.push_back(rational(a[i], at(dot(path, "cases"), i)));
    }
    if (!o.contains(QLatin1String("numerator")) && !o.contains(QLatin1String("denominator"))) {
        if (cases.empty())
            fail(path, tr("needs numerator and denominator expressions or a list of cases"));
        return PlantFamily::fromCases(cases);
    }
    std::vector<UncertainParameter> parameters;
    if (o.contains(QLatin1String("parameters"))) {
        const QJsonArray a = array(o.value(QLatin1String("parameters")), dot(path, "parameters"));
        for (qsizetype i = 0; i < a.size(); ++i) {
            const QString p = at(dot(path, "parameters"), i);
            const QJsonObject po = object(a[i], p);
            const QJsonValue name = member(po, p, "name");
            if (!name.isString())
                fail(dot(p, "name"), tr("expected a name"));
            const double min = numberMember(po, p, "min"), max = numberMember(po, p, "max");
            parameters.push_back({name.toString().toStdString(), min, max, numberOr(po, p, "nominal", 0.5 * (min + max))});
        }
    }
    const auto num = expressions(member(o, path, "numerator"), dot(path, "numerator"));
    const auto den = expressions(member(o, path, "denominator"), dot(path, "denominator"));
    return withPath(path, [&] { return PlantFamily(parameters, num, den, cases); });
}

QJsonObject toJson(const PlantFamily& f)
{
    QJsonObject o;
    if (f.isParametric()) {
        QJsonArray ps;
        for (const auto& p : f.parameters())
            ps.append(QJsonObject{{QStringLiteral("name"), QString::fromStdString(p.name)}, {QStringLiteral("min"), p.min},
                                  {QStringLiteral("max"), p.max}, {QStringLiteral("nominal"), p.nominal}});
        auto exprs = [](const std::vector<std::string>& e) {
            QJsonArray a;
            for (const auto& s : e)
                a.append(QString::fromStdString(s));
            return a;
        };
        o[QStringLiteral("parameters")] = ps;
        o[QStringLiteral("numerator")] = exprs(f.numeratorExpressions());
        o[QStringLiteral("denominator")] = exprs(f.denominatorExpressions());
    }
    if (!f.extraCases().empty()) {
        QJsonArray cs;
        for (const Rational& r : f.extraCases())
            cs.append(toJson(r));
        o[QStringLiteral("cases")] = cs;
    }
    return o;
}

// {"name", "frequency" [rad/s], "magnitudeDb", "phaseDeg"} or {"name", "csv": FILE} (relative to baseDir)
MeasuredPlant measuredPlant(const QJsonValue& v, const QString& path, const QString& baseDir)
{
    const QJsonObject o = object(v, path);
    const std::string name = o.value(QLatin1String("name")).toString(path).toStdString();
    if (o.contains(QLatin1String("csv"))) {
        const QString file = o.value(QLatin1String("csv")).toString();
        const QString full = QDir(baseDir.isEmpty() ? QDir::currentPath() : baseDir).filePath(file);
        QFile f(full);
        if (!f.open(QIODevice::ReadOnly))
            fail(dot(path, "csv"), tr("cannot open '%1': %2").arg(full, f.errorString()));
        return withPath(path, [&] { return MeasuredPlant::fromCsv(f.readAll().toStdString(), name); });
    }
    const std::vector<double> w = numbers(member(o, path, "frequency"), dot(path, "frequency"));
    const std::vector<double> mag = numbers(member(o, path, "magnitudeDb"), dot(path, "magnitudeDb"));
    const std::vector<double> phase = numbers(member(o, path, "phaseDeg"), dot(path, "phaseDeg"));
    if (mag.size() != w.size() || phase.size() != w.size())
        fail(path, tr("frequency, magnitudeDb and phaseDeg need the same length"));
    MeasuredPlant m{name, w, {}};
    for (std::size_t i = 0; i < w.size(); ++i)
        m.response.push_back(std::polar(fromDb(mag[i]), phase[i] * std::numbers::pi / 180.0));
    withPath(path, [&] { m.validate(); });
    return m;
}

QJsonObject toJson(const MeasuredPlant& m)
{
    QJsonArray w, mag, phase;
    for (std::size_t i = 0; i < m.omegaRadPerSec.size(); ++i) {
        w.append(m.omegaRadPerSec[i]);
        mag.append(toDb(std::abs(m.response[i])));
        phase.append(std::arg(m.response[i]) * 180.0 / std::numbers::pi);
    }
    return {{QStringLiteral("name"), QString::fromStdString(m.name)}, {QStringLiteral("frequency"), w},
            {QStringLiteral("magnitudeDb"), mag}, {QStringLiteral("phaseDeg"), phase}};
}

Specification specification(const QJsonValue& v, const QString& path)
{
    const QJsonObject o = object(v, path);
    const QJsonValue kindValue = member(o, path, "kind");
    const auto kind = specKindFromName(kindValue.toString().toStdString());
    if (!kind)
        fail(dot(path, "kind"), tr("unknown spec kind '%1' (robustStability, outputDisturbance, "
                                   "inputDisturbance, tracking, controlEffort, inputDisturbanceEffort, sensorNoise, "
                                   "weightedSensitivity)").arg(kindValue.toString()));
    const double from = numberMember(o, path, "from"), to = numberMember(o, path, "to");
    Specification s;
    if (*kind == SpecKind::RobustStability
        && (o.contains(QLatin1String("gainMarginDb")) || o.contains(QLatin1String("phaseMarginDeg")))) {
        const double gm = numberOr(o, path, "gainMarginDb", 0.0), pm = numberOr(o, path, "phaseMarginDeg", 0.0);
        return withPath(path, [&] { return robustStabilityFromMargins(gm, pm, from, to); });
    }
    if (o.contains(QLatin1String("step"))) {  // step-response figures, turned into alpha/beta or W(s)
        const QString p = dot(path, "step");
        const QJsonObject step = object(o.value(QLatin1String("step")), p);
        const double ts = numberMember(step, p, "settlingTime");
        if (*kind == SpecKind::Tracking) {
            const double overshoot = numberMember(step, p, "overshoot"), rise = numberMember(step, p, "riseTime");
            return withPath(p, [&] { return trackingFromStep(overshoot, ts, rise, from, to); });
        }
        const double peak = numberMember(step, p, "peak");
        if (*kind == SpecKind::OutputDisturbance)
            return withPath(p, [&] { return outputDisturbanceFromStep(peak, ts, from, to); });
        if (*kind == SpecKind::InputDisturbance)
            return withPath(p, [&] { return inputDisturbanceFromStep(peak, ts, from, to); });
        fail(p, tr("step figures are for tracking, outputDisturbance and inputDisturbance specs"));
    }
    s.kind = *kind;
    s.fromRadPerSec = from;
    s.toRadPerSec = to;
    if (*kind == SpecKind::Tracking) {
        s.alpha = rational(member(o, path, "alpha"), dot(path, "alpha"));
        s.beta = rational(member(o, path, "beta"), dot(path, "beta"));
    } else if (o.contains(QLatin1String("weight"))) {
        s.weight = rational(o.value(QLatin1String("weight")), dot(path, "weight"));
    } else {
        const double value = numberMember(o, path, "limit");
        const QString unit = o.value(QLatin1String("unit")).toString(QStringLiteral("linear"));
        if (unit == QLatin1String("dB"))
            s.limit = fromDb(value);
        else if (unit == QLatin1String("linear"))
            s.limit = value;
        else
            fail(dot(path, "unit"), tr("unknown unit '%1' (dB or linear)").arg(unit));
    }
    withPath(path, [&] { s.validate(); });
    return s;
}

QJsonObject toJson(const Specification& s)
{
    QJsonObject o{{QStringLiteral("kind"), QLatin1String(specKindName(s.kind))},
                  {QStringLiteral("from"), s.fromRadPerSec}, {QStringLiteral("to"), s.toRadPerSec}};
    if (s.step) {   // the figures, not the models made from them: read back, they make the same models
        QJsonObject step{{QStringLiteral("settlingTime"), s.step->settlingTimeS}};
        if (s.kind == SpecKind::Tracking) {
            step[QStringLiteral("overshoot")] = s.step->overshoot;
            step[QStringLiteral("riseTime")] = s.step->riseTimeS;
        } else {
            step[QStringLiteral("peak")] = s.step->peak;
        }
        o[QStringLiteral("step")] = step;
    } else if (s.kind == SpecKind::Tracking) {
        o[QStringLiteral("alpha")] = toJson(s.alpha);
        o[QStringLiteral("beta")] = toJson(s.beta);
    } else if (s.weight) {
        o[QStringLiteral("weight")] = toJson(*s.weight);
    } else {
        o[QStringLiteral("limit")] = toDb(s.limit);
        o[QStringLiteral("unit")] = QStringLiteral("dB");
    }
    return o;
}

Controller controller(const QJsonValue& v, const QString& path)
{
    std::vector<Element> elements;
    const QJsonArray a = array(v, path);
    for (qsizetype i = 0; i < a.size(); ++i) {
        const QString p = at(path, i);
        const QJsonObject o = object(a[i], p);
        const QJsonValue type = member(o, p, "type");
        const auto kind = elementKindFromName(type.toString().toStdString());
        if (!kind)
            fail(dot(p, "type"), tr("unknown element '%1' (gain, integrator, realPole, realZero, complexPole, "
                                    "complexZero, leadLag, notch)").arg(type.toString()));
        Element e;
        e.kind = *kind;
        switch (*kind) {
        case ElementKind::Gain: e.gain = numberMember(o, p, "k"); break;
        case ElementKind::Integrator: break;
        case ElementKind::RealPole:
        case ElementKind::RealZero: e.omega = numberMember(o, p, "omega"); break;
        case ElementKind::ComplexPole:
        case ElementKind::ComplexZero:
            e.omega = numberMember(o, p, "omega");
            e.zeta = numberMember(o, p, "zeta");
            break;
        case ElementKind::LeadLag:
            e.omega = numberMember(o, p, "zero");
            e.omega2 = numberMember(o, p, "pole");
            break;
        case ElementKind::Notch:
            e.omega = numberMember(o, p, "omega");
            e.zeta = numberMember(o, p, "zetaZero");
            e.zeta2 = numberMember(o, p, "zetaPole");
            break;
        }
        withPath(p, [&] { e.validate(); });
        elements.push_back(e);
    }
    return Controller(std::move(elements));
}

QJsonArray toJson(const Controller& c)
{
    QJsonArray a;
    for (const Element& e : c.elements()) {
        QJsonObject o{{QStringLiteral("type"), QLatin1String(elementKindName(e.kind))}};
        switch (e.kind) {
        case ElementKind::Gain: o[QStringLiteral("k")] = e.gain; break;
        case ElementKind::Integrator: break;
        case ElementKind::RealPole:
        case ElementKind::RealZero: o[QStringLiteral("omega")] = e.omega; break;
        case ElementKind::ComplexPole:
        case ElementKind::ComplexZero:
            o[QStringLiteral("omega")] = e.omega;
            o[QStringLiteral("zeta")] = e.zeta;
            break;
        case ElementKind::LeadLag:
            o[QStringLiteral("zero")] = e.omega;
            o[QStringLiteral("pole")] = e.omega2;
            break;
        case ElementKind::Notch:
            o[QStringLiteral("omega")] = e.omega;
            o[QStringLiteral("zetaZero")] = e.zeta;
            o[QStringLiteral("zetaPole")] = e.zeta2;
            break;
        }
        a.append(o);
    }
    return a;
}

} // namespace

QJsonArray controllerToJson(const Controller& controller) { return toJson(controller); }

Design designFromJson(const QByteArray& json, const QString& baseDir)
{
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
    if (error.error != QJsonParseError::NoError)
        throw std::invalid_argument(
            tr("not valid JSON: %1 at offset %2").arg(error.errorString()).arg(error.offset).toStdString());
    if (!doc.isObject())
        throw std::invalid_argument(tr("a design must be a JSON object").toStdString());
    const QJsonObject o = doc.object();
    const QString root = QStringLiteral("design");
    const QString format = o.value(QLatin1String("format")).toString();
    if (format != QLatin1String("posicast-qft-design"))
        fail(dot(root, "format"), tr("expected \"posicast-qft-design\", got \"%1\"").arg(format));
    if (numberOr(o, root, "version", 1.0) != 1.0)
        fail(dot(root, "version"), tr("only version 1 is known"));

    Design d;
    d.name = o.value(QLatin1String("name")).toString().toStdString();
    d.note = o.value(QLatin1String("note")).toString().toStdString();
    d.plant = plantFamily(object(member(o, root, "plant"), dot(root, "plant")), dot(root, "plant"));
    const QJsonObject plantObject = o.value(QLatin1String("plant")).toObject();
    if (plantObject.contains(QLatin1String("measured"))) {
        const QString p = dot(dot(root, "plant"), "measured");
        const QJsonArray a = array(plantObject.value(QLatin1String("measured")), p);
        for (qsizetype i = 0; i < a.size(); ++i)
            d.measured.push_back(measuredPlant(a[i], at(p, i), baseDir));
    }
    if (o.contains(QLatin1String("sampling"))) {
        const QString p = dot(root, "sampling");
        const QJsonObject s = object(o.value(QLatin1String("sampling")), p);
        const double points = numberOr(s, p, "pointsPerParameter", d.sampling.pointsPerParameter);
        if (points != std::floor(points) || points < 2 || points > 1000)
            fail(dot(p, "pointsPerParameter"), tr("expected a whole number from 2 to 1000"));
        d.sampling.pointsPerParameter = static_cast<int>(points);
        d.sampling.interior = s.value(QLatin1String("interior")).toBool(false);
    }
    d.frequencies = numbers(member(o, root, "frequencies"), dot(root, "frequencies"));
    d.phaseStepDeg = numberOr(o, root, "phaseStepDeg", 1.0);
    const QJsonArray specs = array(member(o, root, "specs"), dot(root, "specs"));
    for (qsizetype i = 0; i < specs.size(); ++i)
        d.specs.push_back(specification(specs[i], at(dot(root, "specs"), i)));
    d.controller = controller(member(o, root, "controller"), dot(root, "controller"));
    if (o.contains(QLatin1String("prefilter")))
        d.prefilter = controller(o.value(QLatin1String("prefilter")), dot(root, "prefilter"));
    withPath(root, [&] { d.validate(); });
    return d;
}

QByteArray designToJson(const Design& design)
{
    QJsonArray specs, frequencies;
    for (const Specification& s : design.specs)
        specs.append(toJson(s));
    QJsonObject plant = toJson(design.plant);
    if (!design.measured.empty()) {
        QJsonArray measured;
        for (const MeasuredPlant& m : design.measured)
            measured.append(toJson(m));
        plant[QStringLiteral("measured")] = measured;
    }
    for (double w : design.frequencies)
        frequencies.append(w);
    const QJsonObject o{
        {QStringLiteral("format"), QStringLiteral("posicast-qft-design")},
        {QStringLiteral("version"), 1},
        {QStringLiteral("name"), QString::fromStdString(design.name)},
        {QStringLiteral("note"), QString::fromStdString(design.note)},
        {QStringLiteral("plant"), plant},
        {QStringLiteral("sampling"), QJsonObject{{QStringLiteral("pointsPerParameter"), design.sampling.pointsPerParameter},
                                                 {QStringLiteral("interior"), design.sampling.interior}}},
        {QStringLiteral("frequencies"), frequencies},
        {QStringLiteral("phaseStepDeg"), design.phaseStepDeg},
        {QStringLiteral("specs"), specs},
        {QStringLiteral("controller"), toJson(design.controller)},
        {QStringLiteral("prefilter"), toJson(design.prefilter)},
    };
    return QJsonDocument(o).toJson(QJsonDocument::Indented);
}

QStringList builtinDesigns() { return {QStringLiteral("pendulum")}; }

Design loadDesign(const QString& source)
{
    const QString builtinPrefix = QStringLiteral("builtin:");
    QString path = source;
    if (source.startsWith(builtinPrefix)) {
        const QString name = source.mid(builtinPrefix.size());
        if (!builtinDesigns().contains(name))
            throw std::invalid_argument(tr("unknown built-in design '%1' (known: %2)")
                                            .arg(name, builtinDesigns().join(QStringLiteral(", ")))
                                            .toStdString());
        path = QStringLiteral(":/qft/%1.json").arg(name);
    }
    const QString baseDir = QFileInfo(path).absolutePath();
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw std::invalid_argument(tr("cannot open '%1': %2").arg(source, file.errorString()).toStdString());
    try {
        return designFromJson(file.readAll(), baseDir);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(QStringLiteral("%1: %2").arg(source, QString::fromStdString(e.what())).toStdString());
    }
}

void saveDesign(const Design& design, const QString& path)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(designToJson(design)) < 0 || !file.commit())
        throw std::runtime_error(tr("cannot write '%1': %2").arg(path, file.errorString()).toStdString());
}

} // namespace posicast::ui::qft
