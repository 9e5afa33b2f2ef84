#include "core/io/qft_design_json.hpp"

#include "core/io/json_reader.hpp"
#include "core/qft/step_specs.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <numbers>
#include <stdexcept>

namespace posicast::io {

using namespace posicast::qft;

namespace {

QString tr(const char* text) { return QCoreApplication::translate("posicast::io", text); }

// Runs a core constructor or validation and reports its English message at path.
template <class F>
auto withPath(const JsonReader& r, const QString& path, F&& f)
{
    try {
        return f();
    } catch (const std::invalid_argument& e) {
        r.fail(path, QString::fromStdString(e.what()));
    }
}

Rational rational(const JsonReader& r, const QJsonValue& v, const QString& path)
{
    const QJsonObject o = r.object(v, path);
    r.onlyKeys(o, path, {"numerator", "denominator"});
    const auto num = r.numbers(r.required(o, path, "numerator"), JsonReader::join(path, "numerator"));
    const auto den = r.numbers(r.required(o, path, "denominator"), JsonReader::join(path, "denominator"));
    return withPath(r, path, [&] { return Rational::fromDescending(num, den); });
}

QJsonObject toJson(const Rational& rat)
{
    auto arr = [](const control::Polynomial& p) {
        QJsonArray a;
        for (double c : descending(p))
            a.append(c);
        return a;
    };
    return {{QStringLiteral("numerator"), arr(rat.numerator())}, {QStringLiteral("denominator"), arr(rat.denominator())}};
}

std::vector<std::string> expressions(const JsonReader& r, const QJsonValue& v, const QString& path)
{
    std::vector<std::string> out;
    const QJsonArray a = r.array(v, path);
    for (qsizetype i = 0; i < a.size(); ++i) {
        if (a[i].isString())
            out.push_back(a[i].toString().toStdString());
        else if (a[i].isDouble())
            out.push_back(QString::number(r.number(a[i], JsonReader::at(path, i)), 'g', 17).toStdString());
        else
            r.fail(JsonReader::at(path, i), tr("expected an expression (text) or a number"));
    }
    return out;
}

PlantFamily plantFamily(const JsonReader& r, const QJsonObject& o, const QString& path)
{
    r.onlyKeys(o, path, {"parameters", "numerator", "denominator", "cases"});
    std::vector<Rational> cases;
    if (JsonReader::has(o, "cases")) {
        const QString key = JsonReader::join(path, "cases");
        const QJsonArray a = r.array(o.value(QLatin1String("cases")), key);
        for (qsizetype i = 0; i < a.size(); ++i)
            cases.push_back(rational(r, a[i], JsonReader::at(key, i)));
    }
    if (!JsonReader::has(o, "numerator") && !JsonReader::has(o, "denominator")) {
        if (cases.empty())
            r.fail(path, tr("needs numerator and denominator expressions or a list of cases"));
        if (JsonReader::has(o, "parameters"))
            r.fail(JsonReader::join(path, "parameters"), tr("uncertain parameters need numerator and denominator expressions"));
        return PlantFamily::fromCases(cases);
    }
    std::vector<UncertainParameter> parameters;
    if (JsonReader::has(o, "parameters")) {
        const QString key = JsonReader::join(path, "parameters");
        const QJsonArray a = r.array(o.value(QLatin1String("parameters")), key);
        for (qsizetype i = 0; i < a.size(); ++i) {
            const QString p = JsonReader::at(key, i);
            const QJsonObject po = r.object(a[i], p);
            r.onlyKeys(po, p, {"name", "min", "max", "nominal"});
            const QString name = r.string(po, p, "name");
            const double min = r.number(r.required(po, p, "min"), JsonReader::join(p, "min"));
            const double max = r.number(r.required(po, p, "max"), JsonReader::join(p, "max"));
            double nominal = 0.5 * (min + max);
            r.number(po, p, "nominal", nominal);
            parameters.push_back({name.toStdString(), min, max, nominal});
        }
    }
    const auto num = expressions(r, r.required(o, path, "numerator"), JsonReader::join(path, "numerator"));
    const auto den = expressions(r, r.required(o, path, "denominator"), JsonReader::join(path, "denominator"));
    return withPath(r, path, [&] { return PlantFamily(parameters, num, den, cases); });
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
        for (const Rational& c : f.extraCases())
            cs.append(toJson(c));
        o[QStringLiteral("cases")] = cs;
    }
    return o;
}

// {"name", "frequency" [rad/s], "magnitudeDb", "phaseDeg"} or {"name", "csv": FILE} (relative to baseDir)
MeasuredPlant measuredPlant(const JsonReader& r, const QJsonValue& v, const QString& path, const QString& baseDir)
{
    const QJsonObject o = r.object(v, path);
    const std::string name = (JsonReader::has(o, "name") ? r.string(o, path, "name") : path).toStdString();
    if (JsonReader::has(o, "csv")) {
        r.onlyKeys(o, path, {"name", "csv"});
        const QString file = r.string(o, path, "csv");
        const QString full = QDir(baseDir.isEmpty() ? QDir::currentPath() : baseDir).filePath(file);
        QFile csv(full);
        if (!csv.open(QIODevice::ReadOnly))
            r.fail(JsonReader::join(path, "csv"), tr("cannot open '%1': %2").arg(full, csv.errorString()));
        return withPath(r, path, [&] { return MeasuredPlant::fromCsv(csv.readAll().toStdString(), name); });
    }
    r.onlyKeys(o, path, {"name", "frequency", "magnitudeDb", "phaseDeg"});
    const std::vector<double> w = r.numbers(r.required(o, path, "frequency"), JsonReader::join(path, "frequency"));
    const std::vector<double> mag = r.numbers(r.required(o, path, "magnitudeDb"), JsonReader::join(path, "magnitudeDb"));
    const std::vector<double> phase = r.numbers(r.required(o, path, "phaseDeg"), JsonReader::join(path, "phaseDeg"));
    if (mag.size() != w.size() || phase.size() != w.size())
        r.fail(path, tr("frequency, magnitudeDb and phaseDeg need the same length"));
    MeasuredPlant m{name, w, {}};
    for (std::size_t i = 0; i < w.size(); ++i)
        m.response.push_back(std::polar(fromDb(mag[i]), phase[i] * std::numbers::pi / 180.0));
    withPath(r, path, [&] { m.validate(); });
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

Specification specification(const JsonReader& r, const QJsonValue& v, const QString& path)
{
    const QJsonObject o = r.object(v, path);
    const QString kindName = r.string(o, path, "kind");
    const auto kind = specKindFromName(kindName.toStdString());
    if (!kind)
        r.fail(JsonReader::join(path, "kind"), tr("unknown spec kind '%1' (robustStability, outputDisturbance, "
                                                  "inputDisturbance, tracking, controlEffort, inputDisturbanceEffort, "
                                                  "sensorNoise, weightedSensitivity)").arg(kindName));
    const bool stepFigures = *kind == SpecKind::Tracking || *kind == SpecKind::OutputDisturbance
        || *kind == SpecKind::InputDisturbance;
    if (stepFigures && JsonReader::has(o, "step"))
        r.onlyKeys(o, path, {"kind", "from", "to", "step"});
    else if (*kind == SpecKind::Tracking)
        r.onlyKeys(o, path, {"kind", "from", "to", "alpha", "beta"});
    else if (*kind == SpecKind::RobustStability)
        r.onlyKeys(o, path, {"kind", "from", "to", "limit", "unit", "weight", "gainMarginDb", "phaseMarginDeg"});
    else
        r.onlyKeys(o, path, {"kind", "from", "to", "limit", "unit", "weight"});
    const double from = r.number(r.required(o, path, "from"), JsonReader::join(path, "from"));
    const double to = r.number(r.required(o, path, "to"), JsonReader::join(path, "to"));
    if (*kind == SpecKind::RobustStability && (JsonReader::has(o, "gainMarginDb") || JsonReader::has(o, "phaseMarginDeg"))) {
        double gm = 0.0, pm = 0.0;
        r.number(o, path, "gainMarginDb", gm);
        r.number(o, path, "phaseMarginDeg", pm);
        return withPath(r, path, [&] { return robustStabilityFromMargins(gm, pm, from, to); });
    }
    if (stepFigures && JsonReader::has(o, "step")) {  // step-response figures, turned into alpha/beta or W(s)
        const QString p = JsonReader::join(path, "step");
        const QJsonObject step = r.object(o, path, "step");
        const auto figure = [&](const char* key) { return r.number(r.required(step, p, key), JsonReader::join(p, key)); };
        if (*kind == SpecKind::Tracking) {
            r.onlyKeys(step, p, {"overshoot", "settlingTime", "riseTime"});
            const double overshoot = figure("overshoot"), ts = figure("settlingTime"), rise = figure("riseTime");
            const StepRequirement figures{overshoot, rise, 0.0, ts};
            return withPath(r, p, [&] { return specFromStep(*kind, figures, from, to); });
        }
        r.onlyKeys(step, p, {"peak", "settlingTime"});
        const double peak = figure("peak"), ts = figure("settlingTime");
        const StepRequirement figures{0.0, 0.0, peak, ts};
        return withPath(r, p, [&] { return specFromStep(*kind, figures, from, to); });
    }
    Specification s;
    s.kind = *kind;
    s.fromRadPerSec = from;
    s.toRadPerSec = to;
    if (*kind == SpecKind::Tracking) {
        s.alpha = rational(r, r.required(o, path, "alpha"), JsonReader::join(path, "alpha"));
        s.beta = rational(r, r.required(o, path, "beta"), JsonReader::join(path, "beta"));
    } else if (JsonReader::has(o, "weight")) {
        s.weight = rational(r, o.value(QLatin1String("weight")), JsonReader::join(path, "weight"));
    } else {
        const double value = r.number(r.required(o, path, "limit"), JsonReader::join(path, "limit"));
        const QString unit = JsonReader::has(o, "unit") ? r.string(o, path, "unit") : QStringLiteral("linear");
        if (unit == QLatin1String("dB"))
            s.limit = fromDb(value);
        else if (unit == QLatin1String("linear"))
            s.limit = value;
        else
            r.fail(JsonReader::join(path, "unit"), tr("unknown unit '%1' (dB or linear)").arg(unit));
    }
    withPath(r, path, [&] { s.validate(); });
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

Controller controller(const JsonReader& r, const QJsonValue& v, const QString& path)
{
    std::vector<Element> elements;
    const QJsonArray a = r.array(v, path);
    for (qsizetype i = 0; i < a.size(); ++i) {
        const QString p = JsonReader::at(path, i);
        const QJsonObject o = r.object(a[i], p);
        const QString type = r.string(o, p, "type");
        const auto kind = elementKindFromName(type.toStdString());
        if (!kind)
            r.fail(JsonReader::join(p, "type"), tr("unknown element '%1' (gain, integrator, realPole, realZero, complexPole, "
                                                   "complexZero, leadLag, notch)").arg(type));
        Element e;
        e.kind = *kind;
        const auto value = [&](const char* key) { return r.number(r.required(o, p, key), JsonReader::join(p, key)); };
        switch (*kind) {
        case ElementKind::Gain:
            r.onlyKeys(o, p, {"type", "k"});
            e.gain = value("k");
            break;
        case ElementKind::Integrator:
            r.onlyKeys(o, p, {"type"});
            break;
        case ElementKind::RealPole:
        case ElementKind::RealZero:
            r.onlyKeys(o, p, {"type", "omega"});
            e.omega = value("omega");
            break;
        case ElementKind::ComplexPole:
        case ElementKind::ComplexZero:
            r.onlyKeys(o, p, {"type", "omega", "zeta"});
            e.omega = value("omega");
            e.zeta = value("zeta");
            break;
        case ElementKind::LeadLag:
            r.onlyKeys(o, p, {"type", "zero", "pole"});
            e.omega = value("zero");
            e.omega2 = value("pole");
            break;
        case ElementKind::Notch:
            r.onlyKeys(o, p, {"type", "omega", "zetaZero", "zetaPole"});
            e.omega = value("omega");
            e.zeta = value("zetaZero");
            e.zeta2 = value("zetaPole");
            break;
        }
        withPath(r, p, [&] { e.validate(); });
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

Design designFromJson(const QByteArray& json, const QString& file, const QString& baseDir)
{
    const JsonReader r(file);
    const QJsonObject o = r.document(json);
    r.onlyKeys(o, QString(), {"format", "version", "name", "note", "plant", "sampling", "frequencies", "phaseStepDeg",
                              "specs", "controller", "prefilter"});
    const QString format = r.string(o, QString(), "format");
    if (format != QLatin1String("posicast-qft-design"))
        r.fail(QStringLiteral("format"), tr("expected \"posicast-qft-design\", got \"%1\"").arg(format));
    double version = 1.0;
    r.number(o, QString(), "version", version);
    if (version != 1.0)
        r.fail(QStringLiteral("version"), tr("only version 1 is known"));

    Design d;
    if (JsonReader::has(o, "name"))
        d.name = r.string(o, QString(), "name").toStdString();
    if (JsonReader::has(o, "note"))
        d.note = r.string(o, QString(), "note").toStdString();
    QJsonObject plant = r.object(o, QString(), "plant");
    if (JsonReader::has(plant, "measured")) {
        const QString p = QStringLiteral("plant.measured");
        const QJsonArray a = r.array(plant.value(QLatin1String("measured")), p);
        for (qsizetype i = 0; i < a.size(); ++i)
            d.measured.push_back(measuredPlant(r, a[i], JsonReader::at(p, i), baseDir));
        plant.remove(QLatin1String("measured"));
    }
    d.plant = plantFamily(r, plant, QStringLiteral("plant"));
    if (JsonReader::has(o, "sampling")) {
        const QString p = QStringLiteral("sampling");
        const QJsonObject s = r.object(o, QString(), "sampling");
        r.onlyKeys(s, p, {"pointsPerParameter", "interior"});
        r.integer(s, p, "pointsPerParameter", d.sampling.pointsPerParameter);
        r.boolean(s, p, "interior", d.sampling.interior);
    }
    d.frequencies = r.numbers(r.required(o, QString(), "frequencies"), QStringLiteral("frequencies"));
    r.number(o, QString(), "phaseStepDeg", d.phaseStepDeg);
    const QJsonArray specs = r.array(r.required(o, QString(), "specs"), QStringLiteral("specs"));
    for (qsizetype i = 0; i < specs.size(); ++i)
        d.specs.push_back(specification(r, specs[i], JsonReader::at(QStringLiteral("specs"), i)));
    d.controller = controller(r, r.required(o, QString(), "controller"), QStringLiteral("controller"));
    if (JsonReader::has(o, "prefilter"))
        d.prefilter = controller(r, o.value(QLatin1String("prefilter")), QStringLiteral("prefilter"));
    r.check(d.validate());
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
            throw FileError(tr("unknown built-in design '%1' (known: %2)")
                                .arg(name, builtinDesigns().join(QStringLiteral(", ")))
                                .toStdString());
        path = QStringLiteral(":/qft/%1.json").arg(name);
    }
    return designFromJson(readFile(path, source), source, QFileInfo(path).absolutePath());
}

void saveDesign(const Design& design, const QString& path)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(designToJson(design)) < 0 || !file.commit())
        throw std::runtime_error(tr("cannot write '%1': %2").arg(path, file.errorString()).toStdString());
}

} // namespace posicast::io
