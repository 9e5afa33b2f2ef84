#include "core/engine/experiment.hpp"

#include "core/engine/uncertainty.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <initializer_list>
#include <limits>

namespace posicast::engine {
namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("posicast::engine", text);
}

// Reads one file strictly: every key must be known, every value of the right type and range. Errors say
// "FILE: KEY: why" with KEY as a dotted path ("shaper.method", "reference.levels[2]").
class Reader {
public:
    explicit Reader(QString file) : m_file(std::move(file)) {}

    [[noreturn]] void fail(const QString& key, const QString& why) const
    {
        throw ConfigError(QStringLiteral("%1: %2: %3").arg(m_file, key, why).toStdString());
    }

    QJsonObject document(const QByteArray& json) const
    {
        QJsonParseError error{};
        const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
        if (error.error != QJsonParseError::NoError)
            throw ConfigError(tr("%1: not valid JSON at byte %2: %3")
                                  .arg(m_file).arg(error.offset).arg(error.errorString()).toStdString());
        if (!doc.isObject())
            throw ConfigError(tr("%1: the file must hold one JSON object").arg(m_file).toStdString());
        return doc.object();
    }

    void onlyKeys(const QJsonObject& o, const QString& path, std::initializer_list<const char*> allowed) const
    {
        for (auto it = o.begin(); it != o.end(); ++it) {
            bool known = false;
            for (const char* a : allowed)
                known = known || it.key() == QLatin1String(a);
            if (!known) {
                QStringList names;
                for (const char* a : allowed)
                    names << QLatin1String(a);
                fail(join(path, it.key()), tr("unknown key (known here: %1)").arg(names.join(QStringLiteral(", "))));
            }
        }
    }

    static QString join(const QString& path, const QString& key)
    {
        return path.isEmpty() ? key : path + QLatin1Char('.') + key;
    }

    double number(const QJsonValue& v, const QString& key) const
    {
        if (!v.isDouble() || !std::isfinite(v.toDouble()))
            fail(key, tr("must be a finite number"));
        return v.toDouble();
    }

    // Optional number at o[key]; `check` says whether a value is allowed and `why` what is expected.
    void number(const QJsonObject& o, const QString& path, const char* key, double& target,
                bool (*check)(double), const char* why) const
    {
        if (!o.contains(QLatin1String(key)))
            return;
        const QString full = join(path, QLatin1String(key));
        const double v = number(o.value(QLatin1String(key)), full);
        if (check && !check(v))
            fail(full, tr(why) + tr(" (got %1)").arg(v));
        target = v;
    }

    void integer(const QJsonObject& o, const QString& path, const char* key, int& target, int min, int max) const
    {
        if (!o.contains(QLatin1String(key)))
            return;
        const QString full = join(path, QLatin1String(key));
        const double v = number(o.value(QLatin1String(key)), full);
        if (v != std::floor(v) || v < min || v > max)
            fail(full, tr("must be a whole number from %1 to %2 (got %3)").arg(min).arg(max).arg(v));
        target = static_cast<int>(v);
    }

    void boolean(const QJsonObject& o, const QString& path, const char* key, bool& target) const
    {
        if (!o.contains(QLatin1String(key)))
            return;
        const QJsonValue v = o.value(QLatin1String(key));
        if (!v.isBool())
            fail(join(path, QLatin1String(key)), tr("must be true or false"));
        target = v.toBool();
    }

    QJsonObject object(const QJsonObject& o, const QString& path, const char* key) const
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (!v.isObject())
            fail(join(path, QLatin1String(key)), tr("must be an object { ... }"));
        return v.toObject();
    }

    QString string(const QJsonObject& o, const QString& path, const char* key) const
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (!v.isString())
            fail(join(path, QLatin1String(key)), tr("must be a string"));
        return v.toString();
    }

    std::vector<double> numbers(const QJsonValue& v, const QString& key) const
    {
        if (!v.isArray())
            fail(key, tr("must be an array of numbers"));
        std::vector<double> out;
        const QJsonArray a = v.toArray();
        for (int i = 0; i < a.size(); ++i)
            out.push_back(number(a[i], QStringLiteral("%1[%2]").arg(key).arg(i)));
        return out;
    }

    const QString& file() const { return m_file; }

private:
    QString m_file;
};

bool positive(double v) { return v > 0.0; }
bool nonNegative(double v) { return v >= 0.0; }
bool unitOpen(double v) { return v > 0.0 && v < 1.0; }

// (unqualified, so that lupdate keeps the messages in this file's context)
using control::TransferFunction;

TransferFunction readTf(const Reader& r, const QJsonObject& o, const QString& path, const char* key)
{
    const QJsonObject tf = r.object(o, path, key);
    const QString full = Reader::join(path, QLatin1String(key));
    r.onlyKeys(tf, full, {"numerator", "denominator"});
    const std::vector<double> numerator = r.numbers(tf.value(QLatin1String("numerator")), full + QStringLiteral(".numerator"));
    const std::vector<double> denominator = r.numbers(tf.value(QLatin1String("denominator")), full + QStringLiteral(".denominator"));
    if (denominator.empty() || denominator.front() == 0.0)
        r.fail(full + QStringLiteral(".denominator"), tr("needs a nonzero leading coefficient (descending powers of s)"));
    if (numerator.empty() || numerator.size() > denominator.size())
        r.fail(full + QStringLiteral(".numerator"), tr("must not be longer than the denominator (a proper transfer function)"));
    if (denominator.size() - 1 > kMaxOuterLoopOrder)
        r.fail(full + QStringLiteral(".denominator"), tr("order above %1").arg(kMaxOuterLoopOrder));
    return TransferFunction::fromDescending(numerator, denominator);
}

void readArm(const Reader& r, const QJsonObject& o, rig::FlexibleArmParameters& p)
{
    const QString path = QStringLiteral("parameters");
    r.onlyKeys(o, path, {"sampleRateHz", "substeps", "hubInertiaKgM2", "hubFrictionNmS", "torqueLimitNm", "kpNmPerRad",
                         "kdNmSPerRad", "beamLengthM", "beamWidthM", "beamThicknessM", "youngsModulusPa",
                         "densityKgM3", "beamModalDamping", "beamModes", "encoderCountsPerRev",
                         "accelerometerPositionM", "accelerometerNoiseG", "gravity"});
    const char* mustBePositive = QT_TRANSLATE_NOOP("posicast::engine", "must be positive");
    const char* mustBeNonNegative = QT_TRANSLATE_NOOP("posicast::engine", "must be zero or positive");
    r.number(o, path, "sampleRateHz", p.sampleRateHz, positive, mustBePositive);
    r.integer(o, path, "substeps", p.substeps, 1, 100);
    r.number(o, path, "hubInertiaKgM2", p.hubInertiaKgM2, positive, mustBePositive);
    r.number(o, path, "hubFrictionNmS", p.hubFrictionNmS, nonNegative, mustBeNonNegative);
    r.number(o, path, "torqueLimitNm", p.torqueLimitNm, positive, mustBePositive);
    r.number(o, path, "kpNmPerRad", p.kpNmPerRad, positive, mustBePositive);
    r.number(o, path, "kdNmSPerRad", p.kdNmSPerRad, nonNegative, mustBeNonNegative);
    r.number(o, path, "beamLengthM", p.beamLengthM, positive, mustBePositive);
    r.number(o, path, "beamWidthM", p.beamWidthM, positive, mustBePositive);
    r.number(o, path, "beamThicknessM", p.beamThicknessM, positive, mustBePositive);
    r.number(o, path, "youngsModulusPa", p.youngsModulusPa, positive, mustBePositive);
    r.number(o, path, "densityKgM3", p.densityKgM3, positive, mustBePositive);
    r.number(o, path, "beamModalDamping", p.beamModalDamping, [](double v) { return v >= 0.0 && v < 1.0; },
             QT_TRANSLATE_NOOP("posicast::engine", "must be in [0, 1)"));
    r.integer(o, path, "beamModes", p.beamModes, 1, 3);
    r.integer(o, path, "encoderCountsPerRev", p.encoderCountsPerRev, 1, 1 << 30);
    r.number(o, path, "accelerometerPositionM", p.accelerometerPositionM, nonNegative, mustBeNonNegative);
    r.number(o, path, "accelerometerNoiseG", p.accelerometerNoiseG, nonNegative, mustBeNonNegative);
    r.number(o, path, "gravity", p.gravity, positive, mustBePositive);
}

void readPendulum(const Reader& r, const QJsonObject& o, rig::PendulumParameters& p)
{
    const QString path = QStringLiteral("parameters");
    r.onlyKeys(o, path, {"sampleRateHz", "substeps", "sliderMassKg", "link1MassKg", "link2MassKg", "payloadMassKg",
                         "link1InertiaKgM2", "link2InertiaKgM2", "payloadInertiaKgM2", "link1LengthM",
                         "link2LengthM", "sliderFrictionKgS", "link1FrictionKgS", "link2FrictionKgS", "gravity",
                         "forceLimitN", "payloadMassMinKg", "payloadMassMaxKg", "coinForceN", "coinCorrelationS",
                         "accelerometerNoiseG"});
    const char* mustBePositive = QT_TRANSLATE_NOOP("posicast::engine", "must be positive");
    const char* mustBeNonNegative = QT_TRANSLATE_NOOP("posicast::engine", "must be zero or positive");
    const bool payloadGiven = o.contains(QLatin1String("payloadMassKg"));
    r.number(o, path, "sampleRateHz", p.sampleRateHz, positive, mustBePositive);
    r.integer(o, path, "substeps", p.substeps, 1, 1000);
    r.number(o, path, "sliderMassKg", p.sliderMassKg, positive, mustBePositive);
    r.number(o, path, "link1MassKg", p.link1MassKg, positive, mustBePositive);
    r.number(o, path, "link2MassKg", p.link2MassKg, positive, mustBePositive);
    r.number(o, path, "payloadMassKg", p.payloadMassKg, positive, mustBePositive);
    r.number(o, path, "link1InertiaKgM2", p.link1InertiaKgM2, nonNegative, mustBeNonNegative);
    r.number(o, path, "link2InertiaKgM2", p.link2InertiaKgM2, nonNegative, mustBeNonNegative);
    r.number(o, path, "payloadInertiaKgM2", p.payloadInertiaKgM2, nonNegative, mustBeNonNegative);
    r.number(o, path, "link1LengthM", p.link1LengthM, positive, mustBePositive);
    r.number(o, path, "link2LengthM", p.link2LengthM, positive, mustBePositive);
    r.number(o, path, "sliderFrictionKgS", p.sliderFrictionKgS, nonNegative, mustBeNonNegative);
    r.number(o, path, "link1FrictionKgS", p.link1FrictionKgS, nonNegative, mustBeNonNegative);
    r.number(o, path, "link2FrictionKgS", p.link2FrictionKgS, nonNegative, mustBeNonNegative);
    r.number(o, path, "gravity", p.gravity, positive, mustBePositive);
    r.number(o, path, "forceLimitN", p.forceLimitN, positive, mustBePositive);
    if (payloadGiven)   // a fixed payload unless a range is given too
        p.payloadMassMinKg = p.payloadMassMaxKg = p.payloadMassKg;
    r.number(o, path, "payloadMassMinKg", p.payloadMassMinKg, positive, mustBePositive);
    r.number(o, path, "payloadMassMaxKg", p.payloadMassMaxKg, positive, mustBePositive);
    if (p.payloadMassMaxKg < p.payloadMassMinKg)
        r.fail(path + QStringLiteral(".payloadMassMaxKg"), tr("must not be below payloadMassMinKg"));
    r.number(o, path, "coinForceN", p.coinForceN, nonNegative, mustBeNonNegative);
    r.number(o, path, "coinCorrelationS", p.coinCorrelationS, positive, mustBePositive);
    r.number(o, path, "accelerometerNoiseG", p.accelerometerNoiseG, nonNegative, mustBeNonNegative);
}

ReferenceProgram readReference(const Reader& r, const QJsonObject& o)
{
    const QString path = QStringLiteral("reference");
    ReferenceProgram ref;
    const QString kind = r.string(o, path, "kind");
    r.number(o, path, "initial", ref.initial, nullptr, nullptr);
    r.number(o, path, "startS", ref.startS, nonNegative, QT_TRANSLATE_NOOP("posicast::engine", "must be zero or positive"));
    if (kind == QLatin1String("knob")) {
        r.onlyKeys(o, path, {"kind", "initial", "startS"});
        ref.kind = ReferenceProgram::Kind::Knob;
    } else if (kind == QLatin1String("steps")) {
        r.onlyKeys(o, path, {"kind", "initial", "startS", "intervalS", "levels", "repeat"});
        ref.kind = ReferenceProgram::Kind::Steps;
        r.boolean(o, path, "repeat", ref.repeat);
        r.number(o, path, "intervalS", ref.intervalS, positive, QT_TRANSLATE_NOOP("posicast::engine", "must be positive"));
        ref.levels = r.numbers(o.value(QLatin1String("levels")), path + QStringLiteral(".levels"));
        if (ref.levels.empty())
            r.fail(path + QStringLiteral(".levels"), tr("needs at least one level"));
    } else if (kind == QLatin1String("square")) {
        r.onlyKeys(o, path, {"kind", "initial", "startS", "amplitude", "periodS", "offset"});
        ref.kind = ReferenceProgram::Kind::SquareWave;
        if (!o.contains(QLatin1String("amplitude")) || !o.contains(QLatin1String("periodS")))
            r.fail(path, tr("a square wave needs amplitude and periodS"));
        r.number(o, path, "amplitude", ref.amplitude, nullptr, nullptr);
        r.number(o, path, "periodS", ref.periodS, positive, QT_TRANSLATE_NOOP("posicast::engine", "must be positive"));
        r.number(o, path, "offset", ref.offset, nullptr, nullptr);
    } else if (kind == QLatin1String("setpoints")) {
        r.onlyKeys(o, path, {"kind", "initial", "startS", "points"});
        ref.kind = ReferenceProgram::Kind::SetPoints;
        const QJsonValue points = o.value(QLatin1String("points"));
        if (!points.isArray() || points.toArray().isEmpty())
            r.fail(path + QStringLiteral(".points"), tr("must be a non-empty array of [time_s, value] pairs"));
        const QJsonArray a = points.toArray();
        for (int i = 0; i < a.size(); ++i) {
            const QString key = QStringLiteral("%1.points[%2]").arg(path).arg(i);
            const std::vector<double> pair = r.numbers(a[i], key);
            if (pair.size() != 2)
                r.fail(key, tr("must be a pair [time_s, value]"));
            if (pair[0] < 0.0 || (!ref.setPoints.empty() && pair[0] <= ref.setPoints.back().first))
                r.fail(key, tr("times must be zero or positive and strictly increasing"));
            ref.setPoints.emplace_back(pair[0], pair[1]);
        }
    } else {
        r.fail(path + QStringLiteral(".kind"), tr("'%1' is not one of knob, steps, square, setpoints").arg(kind));
    }
    return ref;
}

ShaperSettings readShaper(const Reader& r, const QJsonObject& o)
{
    const QString path = QStringLiteral("shaper");
    r.onlyKeys(o, path, {"enabled", "method", "modes", "modeCount", "eiTolerance"});
    ShaperSettings s;
    s.enabled = true;
    r.boolean(o, path, "enabled", s.enabled);
    if (o.contains(QLatin1String("method"))) {
        const QString name = r.string(o, path, "method");
        const auto method = control::parseShaperMethod(name.toStdString());
        if (!method)
            r.fail(path + QStringLiteral(".method"),
                   tr("'%1' is not one of %2").arg(name, QString::fromStdString(control::shaperMethodNames())));
        s.method = *method;
    }
    const QJsonValue modes = o.value(QLatin1String("modes"));
    if (modes.isString() && modes.toString() == QLatin1String("model")) {
        s.modes = ModeSource::Model;
    } else if (modes.isString() && modes.toString() == QLatin1String("paper")) {
        s.modes = ModeSource::Paper;
    } else if (modes.isArray()) {
        s.modes = ModeSource::Custom;
        const QJsonArray a = modes.toArray();
        if (a.isEmpty() || std::size_t(a.size()) > kMaxShaperModes)
            r.fail(path + QStringLiteral(".modes"), tr("needs 1 to %1 modes").arg(kMaxShaperModes));
        for (int i = 0; i < a.size(); ++i) {
            const QString key = QStringLiteral("%1.modes[%2]").arg(path).arg(i);
            if (!a[i].isObject())
                r.fail(key, tr("must be an object {\"wn\": rad/s, \"zeta\": damping}"));
            const QJsonObject m = a[i].toObject();
            r.onlyKeys(m, key, {"wn", "zeta"});
            control::Mode mode{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
            r.number(m, key, "wn", mode.naturalFrequency, positive, QT_TRANSLATE_NOOP("posicast::engine", "must be positive [rad/s]"));
            r.number(m, key, "zeta", mode.damping, [](double v) { return v >= 0.0 && v < 1.0; },
                     QT_TRANSLATE_NOOP("posicast::engine", "must be in [0, 1)"));
            if (!std::isfinite(mode.naturalFrequency) || !std::isfinite(mode.damping))
                r.fail(key, tr("needs both wn and zeta"));
            s.customModes.push_back(mode);
        }
    } else if (!modes.isUndefined()) {
        r.fail(path + QStringLiteral(".modes"), tr("must be \"model\", \"paper\" or a list of {\"wn\", \"zeta\"}"));
    }
    int count = 0;
    r.integer(o, path, "modeCount", count, 0, int(kMaxShaperModes));
    s.modeCount = std::uint32_t(count);
    // The range is the registry's (one check for files, the command line and the designers).
    r.number(o, path, "eiTolerance", s.eiTolerance, nullptr, nullptr);
    if (!control::isValidShaperSpec({control::ShaperMethod::Ei, s.eiTolerance}))
        r.fail(path + QStringLiteral(".eiTolerance"), tr("must be in [%1, %2], the EI shapers' tolerable vibration (got %3)")
                                                          .arg(control::kTolerableVibration.min)
                                                          .arg(control::kTolerableVibration.max)
                                                          .arg(s.eiTolerance));
    return s;
}

AdaptiveSettings readAdaptive(const Reader& r, const QJsonObject& o)
{
    const QString path = QStringLiteral("adaptive");
    r.onlyKeys(o, path, {"enabled", "startS", "modelFrequencyRadS", "modelDamping", "initialA", "initialB", "memoryS",
                         "initialCovariance", "maximumTrace", "excitationThreshold", "minimumA", "maximumDamping"});
    AdaptiveSettings a;
    a.enabled = true;
    const char* mustBePositive = QT_TRANSLATE_NOOP("posicast::engine", "must be positive");
    r.boolean(o, path, "enabled", a.enabled);
    r.number(o, path, "startS", a.startS, nonNegative, QT_TRANSLATE_NOOP("posicast::engine", "must be zero or positive"));
    r.number(o, path, "modelFrequencyRadS", a.modelFrequencyRadS, positive, mustBePositive);
    r.number(o, path, "modelDamping", a.modelDamping, positive, mustBePositive);
    r.number(o, path, "initialA", a.initialA, nullptr, nullptr);
    r.number(o, path, "initialB", a.initialB, nullptr, nullptr);
    r.number(o, path, "memoryS", a.memoryS, positive, mustBePositive);
    r.number(o, path, "initialCovariance", a.initialCovariance, positive, mustBePositive);
    r.number(o, path, "maximumTrace", a.maximumTrace, nullptr, nullptr);
    r.number(o, path, "excitationThreshold", a.excitationThreshold, nonNegative,
             QT_TRANSLATE_NOOP("posicast::engine", "must be zero or positive"));
    r.number(o, path, "minimumA", a.minimumA, positive, mustBePositive);
    r.number(o, path, "maximumDamping", a.maximumDamping, unitOpen, QT_TRANSLATE_NOOP("posicast::engine", "must be in (0, 1)"));
    return a;
}

QString builtinPath(const QString& folder, const QString& nameOrPath)
{
    QString name = nameOrPath;
    if (name.startsWith(QLatin1String("builtin:")))
        name = name.mid(8);
    else if (name.contains(QLatin1Char('/')) || name.endsWith(QLatin1String(".json")))
        return nameOrPath;
    return QStringLiteral(":/%1/%2.json").arg(folder, name);
}

QByteArray readFile(const QString& path, const QString& shownAs)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw ConfigError(tr("%1: cannot be read: %2").arg(shownAs, f.errorString()).toStdString());
    return f.readAll();
}

QStringList listBuiltins(const QString& folder)
{
    QStringList names;
    for (const QFileInfo& info : QDir(QStringLiteral(":/") + folder).entryInfoList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
        names << info.completeBaseName();
    return names;
}

} // namespace

// "uncertain": [{"name": KEY, "min": A, "max": B, "nominal": N}, ...]; KEY a physical parameter of the rig,
// min <= nominal <= max; nominal defaults to the parameter's value and, when given, becomes it (a value
// under "parameters" too must equal it).
void readUncertain(const Reader& r, const QJsonValue& value, const QJsonObject& parameters, RigConfig& config)
{
    if (!value.isArray())
        r.fail(QStringLiteral("uncertain"), tr("must be an array of {name, min, max, nominal}"));
    const QJsonArray list = value.toArray();
    QStringList known;
    for (std::string_view n : uncertainParameterNames(config.kind))
        known << QString::fromLatin1(n.data(), qsizetype(n.size()));
    for (int i = 0; i < list.size(); ++i) {
        const QString path = QStringLiteral("uncertain[%1]").arg(i);
        if (!list[i].isObject())
            r.fail(path, tr("must be an object {name, min, max, nominal}"));
        const QJsonObject o = list[i].toObject();
        r.onlyKeys(o, path, {"name", "min", "max", "nominal"});
        qft::UncertainParameter p;
        const QString name = r.string(o, path, "name");
        p.name = name.toStdString();
        double* field = rigParameter(config, p.name);
        if (!field)
            r.fail(path + QStringLiteral(".name"), tr("'%1' is not an uncertain parameter of this rig (one of %2)")
                                                      .arg(name, known.join(QStringLiteral(", "))));
        for (const qft::UncertainParameter& earlier : config.uncertain)
            if (earlier.name == p.name)
                r.fail(path + QStringLiteral(".name"), tr("'%1' is declared twice").arg(name));
        if (!o.contains(QLatin1String("min")) || !o.contains(QLatin1String("max")))
            r.fail(path, tr("needs min and max"));
        p.min = r.number(o.value(QLatin1String("min")), path + QStringLiteral(".min"));
        p.max = r.number(o.value(QLatin1String("max")), path + QStringLiteral(".max"));
        p.nominal = *field;
        r.number(o, path, "nominal", p.nominal, nullptr, nullptr);
        if (!(p.min > 0.0 && p.min <= p.max))
            r.fail(path, tr("min %1 and max %2: need 0 < min <= max").arg(p.min).arg(p.max));
        if (!(p.nominal >= p.min && p.nominal <= p.max))
            r.fail(path + QStringLiteral(".nominal"), tr("%1 is outside [min, max] = [%2, %3]").arg(p.nominal).arg(p.min).arg(p.max));
        if (parameters.contains(name) && parameters.value(name).toDouble() != p.nominal)
            r.fail(path + QStringLiteral(".nominal"), tr("%1 differs from parameters.%2 = %3")
                                                         .arg(p.nominal).arg(name).arg(parameters.value(name).toDouble()));
        *field = p.nominal;
        config.uncertain.push_back(p);
    }
    std::vector<double> nominal;
    for (const qft::UncertainParameter& p : config.uncertain)
        nominal.push_back(p.nominal);
    try {
        rigSample(config, nominal); // the nominal values are a rig the simulation accepts
    } catch (const std::invalid_argument& e) {
        r.fail(QStringLiteral("uncertain"), QString::fromUtf8(e.what()));
    }
}

RigConfig parseRigConfig(const QByteArray& json, const QString& name)
{
    const Reader r(name);
    const QJsonObject root = r.document(json);
    r.onlyKeys(root, QString(), {"rig", "description", "parameters", "prefilter", "controller", "uncertain"});
    RigConfig config;
    config.source = name;
    const QString kind = r.string(root, QString(), "rig");
    const QJsonObject parameters = root.contains(QLatin1String("parameters")) ? r.object(root, QString(), "parameters") : QJsonObject();
    if (kind == QLatin1String("arm")) {
        config.kind = RigKind::Arm;
        readArm(r, parameters, config.arm);
        if (root.contains(QLatin1String("prefilter")) || root.contains(QLatin1String("controller")))
            r.fail(QStringLiteral("controller"), tr("the arm closes its own loop (PD): it takes no prefilter or controller"));
        try {
            config.arm.validate();
        } catch (const std::invalid_argument& e) {
            r.fail(QStringLiteral("parameters"), QString::fromUtf8(e.what()));
        }
    } else if (kind == QLatin1String("pendulum")) {
        config.kind = RigKind::Pendulum;
        readPendulum(r, parameters, config.pendulum);
        if (root.contains(QLatin1String("prefilter")))
            config.prefilter = readTf(r, root, QString(), "prefilter");
        if (root.contains(QLatin1String("controller")))
            config.controller = readTf(r, root, QString(), "controller");
        try {
            config.pendulum.validate();
        } catch (const std::invalid_argument& e) {
            r.fail(QStringLiteral("parameters"), QString::fromUtf8(e.what()));
        }
    } else {
        r.fail(QStringLiteral("rig"), tr("'%1' is not one of arm, pendulum").arg(kind));
    }
    if (root.contains(QLatin1String("uncertain")))
        readUncertain(r, root.value(QLatin1String("uncertain")), parameters, config);
    return config;
}

// How the worker runs in real time (rig/realtime.hpp), when it does.
rig::RealTimeSettings readRealTime(const Reader& r, const QJsonObject& o)
{
    const QString path = QStringLiteral("realtime");
    r.onlyKeys(o, path, {"policy", "priority", "cpu", "spinTailS", "lockMemory"});
    rig::RealTimeSettings s;
    if (o.contains(QLatin1String("policy"))) {
        const QString policy = r.string(o, path, "policy");
        if (policy != QLatin1String("fifo") && policy != QLatin1String("other"))
            r.fail(QStringLiteral("realtime.policy"), tr("must be \"fifo\" or \"other\" (got \"%1\")").arg(policy));
        s.fifo = policy == QLatin1String("fifo");
    }
    r.integer(o, path, "priority", s.priority, 1, 99);
    r.integer(o, path, "cpu", s.cpu, -1, 1023);
    r.number(o, path, "spinTailS", s.spinTailS, [](double v) { return v >= 0.0 && v <= 0.1; },
             QT_TRANSLATE_NOOP("posicast::engine", "must be from 0 to 0.1 s"));
    r.boolean(o, path, "lockMemory", s.lockMemory);
    return s;
}

ExperimentConfig parseExperimentConfig(const QByteArray& json, const QString& name)
{
    const Reader r(name);
    const QJsonObject root = r.document(json);
    r.onlyKeys(root, QString(), {"description", "rig", "durationS", "seed", "reference", "shaper", "adaptive", "realtime"});
    ExperimentConfig config;
    config.source = name;
    if (root.contains(QLatin1String("rig")))
        config.rig = r.string(root, QString(), "rig");
    r.number(root, QString(), "durationS", config.durationS, [](double v) { return v > 0.0 && v <= 1e6; },
             QT_TRANSLATE_NOOP("posicast::engine", "must be positive and at most 1e6 s"));
    int seed = int(config.seed);
    r.integer(root, QString(), "seed", seed, 0, std::numeric_limits<int>::max());
    config.seed = std::uint64_t(seed);
    if (root.contains(QLatin1String("reference")))
        config.reference = readReference(r, r.object(root, QString(), "reference"));
    if (root.contains(QLatin1String("shaper")))
        config.shaper = readShaper(r, r.object(root, QString(), "shaper"));
    if (root.contains(QLatin1String("adaptive")))
        config.adaptive = readAdaptive(r, r.object(root, QString(), "adaptive"));
    if (root.contains(QLatin1String("realtime")))
        config.realTime = readRealTime(r, r.object(root, QString(), "realtime"));
    if (config.adaptive.enabled && config.shaper.method == control::ShaperMethod::Off)
        r.fail(QStringLiteral("adaptive.enabled"), tr("adaptation tunes a shaper: set shaper.method too"));
    return config;
}

RigConfig loadRigConfig(const QString& pathOrBuiltin)
{
    const QString path = builtinPath(QStringLiteral("rigs"), pathOrBuiltin);
    return parseRigConfig(readFile(path, pathOrBuiltin), pathOrBuiltin);
}

ExperimentConfig loadExperimentConfig(const QString& pathOrBuiltin)
{
    const QString path = builtinPath(QStringLiteral("experiments"), pathOrBuiltin);
    return parseExperimentConfig(readFile(path, pathOrBuiltin), pathOrBuiltin);
}

QStringList builtinRigs() { return listBuiltins(QStringLiteral("rigs")); }
QStringList builtinExperiments() { return listBuiltins(QStringLiteral("experiments")); }

std::unique_ptr<rig::Rig> makeRig(const RigConfig& config, std::uint64_t seed)
{
    if (config.kind == RigKind::Arm)
        return std::make_unique<rig::FlexibleArm>(config.arm, seed);
    return std::make_unique<rig::Pendulum>(config.pendulum, seed);
}

} // namespace posicast::engine
