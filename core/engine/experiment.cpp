#include "core/engine/experiment.hpp"

#include "core/control/enum_names.hpp"

#include "core/engine/modal.hpp"
#include "core/engine/uncertainty.hpp"
#include "core/io/mode_json.hpp"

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

using io::JsonReader;
// (unqualified, so that lupdate keeps the messages in this file's context)
using control::TransferFunction;

TransferFunction readTf(const JsonReader& r, const QJsonObject& o, const char* key)
{
    const QString full = QLatin1String(key);
    const QJsonObject tf = r.object(o, QString(), key);
    r.onlyKeys(tf, full, {"numerator", "denominator"});
    const std::vector<double> numerator = r.numbers(r.required(tf, full, "numerator"), full + QStringLiteral(".numerator"));
    const std::vector<double> denominator = r.numbers(r.required(tf, full, "denominator"), full + QStringLiteral(".denominator"));
    if (denominator.empty() || denominator.front() == 0.0)
        r.fail(full + QStringLiteral(".denominator"), tr("needs a nonzero leading coefficient (descending powers of s)"));
    if (numerator.empty() || numerator.size() > denominator.size())
        r.fail(full + QStringLiteral(".numerator"), tr("must not be longer than the denominator (a proper transfer function)"));
    if (denominator.size() - 1 > kMaxOuterLoopOrder)
        r.fail(full + QStringLiteral(".denominator"), tr("order above %1").arg(kMaxOuterLoopOrder));
    return TransferFunction::fromDescending(numerator, denominator);
}

void readArm(const JsonReader& r, const QJsonObject& o, rig::FlexibleArmParameters& p)
{
    const QString path = QStringLiteral("parameters");
    r.onlyKeys(o, path, {"sampleRateHz", "substeps", "hubInertiaKgM2", "hubFrictionNmS", "torqueLimitNm", "kpNmPerRad",
                         "kdNmSPerRad", "beamLengthM", "beamWidthM", "beamThicknessM", "youngsModulusPa",
                         "densityKgM3", "beamModalDamping", "beamModes", "encoderCountsPerRev",
                         "accelerometerPositionM", "accelerometerNoiseG", "gravity"});
    r.number(o, path, "sampleRateHz", p.sampleRateHz);
    r.integer(o, path, "substeps", p.substeps);
    r.number(o, path, "hubInertiaKgM2", p.hubInertiaKgM2);
    r.number(o, path, "hubFrictionNmS", p.hubFrictionNmS);
    r.number(o, path, "torqueLimitNm", p.torqueLimitNm);
    r.number(o, path, "kpNmPerRad", p.kpNmPerRad);
    r.number(o, path, "kdNmSPerRad", p.kdNmSPerRad);
    r.number(o, path, "beamLengthM", p.beamLengthM);
    r.number(o, path, "beamWidthM", p.beamWidthM);
    r.number(o, path, "beamThicknessM", p.beamThicknessM);
    r.number(o, path, "youngsModulusPa", p.youngsModulusPa);
    r.number(o, path, "densityKgM3", p.densityKgM3);
    r.number(o, path, "beamModalDamping", p.beamModalDamping);
    r.integer(o, path, "beamModes", p.beamModes);
    r.integer(o, path, "encoderCountsPerRev", p.encoderCountsPerRev);
    r.number(o, path, "accelerometerPositionM", p.accelerometerPositionM);
    r.number(o, path, "accelerometerNoiseG", p.accelerometerNoiseG);
    r.number(o, path, "gravity", p.gravity);
}

void readPendulum(const JsonReader& r, const QJsonObject& o, rig::PendulumParameters& p)
{
    const QString path = QStringLiteral("parameters");
    r.onlyKeys(o, path, {"sampleRateHz", "substeps", "sliderMassKg", "link1MassKg", "link2MassKg", "payloadMassKg",
                         "link1InertiaKgM2", "link2InertiaKgM2", "payloadInertiaKgM2", "link1LengthM",
                         "link2LengthM", "sliderFrictionKgS", "link1FrictionKgS", "link2FrictionKgS", "gravity",
                         "forceLimitN", "payloadMassMinKg", "payloadMassMaxKg", "coinForceN", "coinCorrelationS",
                         "accelerometerNoiseG"});
    r.number(o, path, "sampleRateHz", p.sampleRateHz);
    r.integer(o, path, "substeps", p.substeps);
    r.number(o, path, "sliderMassKg", p.sliderMassKg);
    r.number(o, path, "link1MassKg", p.link1MassKg);
    r.number(o, path, "link2MassKg", p.link2MassKg);
    r.number(o, path, "payloadMassKg", p.payloadMassKg);
    r.number(o, path, "link1InertiaKgM2", p.link1InertiaKgM2);
    r.number(o, path, "link2InertiaKgM2", p.link2InertiaKgM2);
    r.number(o, path, "payloadInertiaKgM2", p.payloadInertiaKgM2);
    r.number(o, path, "link1LengthM", p.link1LengthM);
    r.number(o, path, "link2LengthM", p.link2LengthM);
    r.number(o, path, "sliderFrictionKgS", p.sliderFrictionKgS);
    r.number(o, path, "link1FrictionKgS", p.link1FrictionKgS);
    r.number(o, path, "link2FrictionKgS", p.link2FrictionKgS);
    r.number(o, path, "gravity", p.gravity);
    r.number(o, path, "forceLimitN", p.forceLimitN);
    if (JsonReader::has(o, "payloadMassKg"))   // a fixed payload unless a range is given too
        p.payloadMassMinKg = p.payloadMassMaxKg = p.payloadMassKg;
    r.number(o, path, "payloadMassMinKg", p.payloadMassMinKg);
    r.number(o, path, "payloadMassMaxKg", p.payloadMassMaxKg);
    r.number(o, path, "coinForceN", p.coinForceN);
    r.number(o, path, "coinCorrelationS", p.coinCorrelationS);
    r.number(o, path, "accelerometerNoiseG", p.accelerometerNoiseG);
}

ReferenceProgram readReference(const JsonReader& r, const QJsonObject& o)
{
    const QString path = QStringLiteral("reference");
    ReferenceProgram ref;
    const QString kindName = r.string(o, path, "kind");
    r.number(o, path, "initial", ref.initial);
    r.number(o, path, "startS", ref.startS);
    // Only the file spelling here: the older event spellings are for recorded sessions.
    const auto kind = parseReferenceKind(kindName);
    if (!kind || kindName != QLatin1String(referenceKindName(*kind)))
        r.fail(path + QStringLiteral(".kind"),
               tr("'%1' is not one of knob, steps, square, setpoints, sweep, multisine, pulses").arg(kindName));
    ref.kind = *kind;
    switch (ref.kind) {
    case ReferenceProgram::Kind::Knob:
        r.onlyKeys(o, path, {"kind", "initial", "startS"});
        break;
    case ReferenceProgram::Kind::Steps:
        r.onlyKeys(o, path, {"kind", "initial", "startS", "intervalS", "levels", "repeat"});
        r.boolean(o, path, "repeat", ref.repeat);
        r.number(o, path, "intervalS", ref.intervalS);
        ref.levels = r.numbers(r.required(o, path, "levels"), path + QStringLiteral(".levels"));
        break;
    case ReferenceProgram::Kind::SquareWave:
        r.onlyKeys(o, path, {"kind", "initial", "startS", "amplitude", "periodS", "offset"});
        if (!JsonReader::has(o, "amplitude") || !JsonReader::has(o, "periodS"))
            r.fail(path, tr("a square wave needs amplitude and periodS"));
        r.number(o, path, "amplitude", ref.amplitude);
        r.number(o, path, "periodS", ref.periodS);
        r.number(o, path, "offset", ref.offset);
        break;
    case ReferenceProgram::Kind::SetPoints: {
        r.onlyKeys(o, path, {"kind", "initial", "startS", "points"});
        const QString key = path + QStringLiteral(".points");
        const QJsonArray a = r.array(r.required(o, path, "points"), key);
        for (qsizetype i = 0; i < a.size(); ++i) {
            const std::vector<double> pair = r.numbers(a[i], JsonReader::at(key, i));
            if (pair.size() != 2)
                r.fail(JsonReader::at(key, i), tr("must be a pair [time_s, value]"));
            ref.setPoints.emplace_back(pair[0], pair[1]);
        }
        break;
    }
    case ReferenceProgram::Kind::Sweep:
    case ReferenceProgram::Kind::Multisine:
    case ReferenceProgram::Kind::Pulses: {
        if (ref.kind == ReferenceProgram::Kind::Pulses)
            r.onlyKeys(o, path, {"kind", "initial", "startS", "fromHz", "toHz", "durationS", "amplitude", "offset",
                                 "pulseWidthS", "pulsePeriodS"});
        else
            r.onlyKeys(o, path, {"kind", "initial", "startS", "fromHz", "toHz", "durationS", "amplitude", "offset"});
        // The band, the length and the swing are the experimenter's to state: no defaults for them.
        for (const char* key : {"fromHz", "toHz", "durationS", "amplitude"})
            if (!JsonReader::has(o, key))
                r.fail(path, tr("an excitation (%1) needs fromHz, toHz, durationS and amplitude").arg(kindName));
        ident::ExcitationSettings& e = ref.excitation;
        e.kind = excitationKind(ref.kind);
        e.offset = ref.initial;   // it swings about, and rests at, where it starts unless told otherwise
        r.number(o, path, "fromHz", e.fromHz);
        r.number(o, path, "toHz", e.toHz);
        r.number(o, path, "durationS", e.durationS);
        r.number(o, path, "amplitude", e.amplitude);
        r.number(o, path, "offset", e.offset);
        r.number(o, path, "pulseWidthS", e.pulseWidthS);
        r.number(o, path, "pulsePeriodS", e.pulsePeriodS);
        break;
    }
    }
    return ref;
}

ShaperSettings readShaper(const JsonReader& r, const QJsonObject& o)
{
    const QString path = QStringLiteral("shaper");
    r.onlyKeys(o, path, {"enabled", "method", "modes", "modeCount", "eiTolerance", "insensitivity"});
    ShaperSettings s;
    s.enabled = true;
    r.boolean(o, path, "enabled", s.enabled);
    if (JsonReader::has(o, "method")) {
        const QString name = r.string(o, path, "method");
        const auto method = control::parseShaperMethod(name.toStdString());
        if (!method)
            r.fail(path + QStringLiteral(".method"),
                   tr("'%1' is not one of %2").arg(name, QString::fromStdString(control::shaperMethodNames())));
        s.method = *method;
    }
    const QJsonValue modes = o.value(QLatin1String("modes"));
    const auto named = modes.isString() ? parseModeSource(modes.toString()) : std::nullopt;
    if (named && *named != ModeSource::Custom) {
        s.modes = *named;
    } else if (modes.isArray()) {
        s.modes = ModeSource::Custom;
        const QJsonArray a = modes.toArray();
        for (qsizetype i = 0; i < a.size(); ++i)
            s.customModes.push_back(io::readMode(r, a[i], JsonReader::at(path + QStringLiteral(".modes"), i)));
    } else if (!modes.isUndefined()) {
        r.fail(path + QStringLiteral(".modes"), tr("must be \"model\", \"paper\" or a list of {\"naturalFrequency\", \"damping\"}"));
    }
    int count = 0;
    r.integer(o, path, "modeCount", count);
    if (count < 0)
        r.fail(path + QStringLiteral(".modeCount"), tr("must not be negative (got %1)").arg(count));
    s.modeCount = std::uint32_t(count);
    r.number(o, path, "eiTolerance", s.eiTolerance);
    r.number(o, path, "insensitivity", s.insensitivity);
    return s;
}

AdaptiveSettings readAdaptive(const JsonReader& r, const QJsonObject& o)
{
    const QString path = QStringLiteral("adaptive");
    r.onlyKeys(o, path, {"enabled", "startS", "modelFrequencyRadS", "modelDamping", "initialA", "initialB", "memoryS",
                         "initialCovariance", "maximumTrace", "excitationThreshold", "minimumA", "maximumDamping"});
    AdaptiveSettings a;
    a.enabled = true;
    r.boolean(o, path, "enabled", a.enabled);
    r.number(o, path, "startS", a.startS);
    r.number(o, path, "modelFrequencyRadS", a.modelFrequencyRadS);
    r.number(o, path, "modelDamping", a.modelDamping);
    r.number(o, path, "initialA", a.initialA);
    r.number(o, path, "initialB", a.initialB);
    r.number(o, path, "memoryS", a.memoryS);
    r.number(o, path, "initialCovariance", a.initialCovariance);
    r.number(o, path, "maximumTrace", a.maximumTrace);
    r.number(o, path, "excitationThreshold", a.excitationThreshold);
    r.number(o, path, "minimumA", a.minimumA);
    r.number(o, path, "maximumDamping", a.maximumDamping);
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

QStringList listBuiltins(const QString& folder)
{
    QStringList names;
    for (const QFileInfo& info : QDir(QStringLiteral(":/") + folder).entryInfoList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
        names << info.completeBaseName();
    return names;
}

} // namespace

namespace {
using K = ReferenceProgram::Kind;
constexpr control::EnumName<K> kReferenceKindNames[] = {
    {K::Knob, "knob"}, {K::Steps, "steps"}, {K::SquareWave, "square"}, {K::SetPoints, "setpoints"},
    {K::Sweep, "sweep"}, {K::Multisine, "multisine"}, {K::Pulses, "pulses"}};
// Sessions recorded before the spellings were one.
constexpr control::EnumName<K> kOlderReferenceKindNames[] = {{K::SquareWave, "square_wave"}, {K::SetPoints, "set_points"}};

constexpr control::EnumName<ModeSource> kModeSourceNames[] = {
    {ModeSource::Model, "model"}, {ModeSource::Paper, "paper"}, {ModeSource::Custom, "custom"}};
} // namespace

const char* referenceKindName(ReferenceProgram::Kind kind)
{
    return control::enumName(kReferenceKindNames, kind, "knob");
}

std::optional<ReferenceProgram::Kind> parseReferenceKind(const QString& name)
{
    const std::string text = name.toStdString();
    if (const auto kind = control::enumFromName(kReferenceKindNames, text))
        return kind;
    return control::enumFromName(kOlderReferenceKindNames, text);
}

const char* modeSourceName(ModeSource source)
{
    return control::enumName(kModeSourceNames, source, "model");
}

std::optional<ModeSource> parseModeSource(const QString& name)
{
    return control::enumFromName(kModeSourceNames, name.toStdString());
}

control::Status ReferenceProgram::validate() const
{
    using control::checkRange;
    using control::Status;
    if (Status s = control::firstFailure({checkRange("initial", initial, kReferenceValue),
                                          checkRange("startS", startS, kProgramTimeS)});
        !s)
        return s;
    switch (kind) {
    case Kind::Knob: return {};
    case Kind::Steps:
        if (levels.empty() || levels.size() > kMaxProgramPoints)
            return Status::failure("levels", control::message("needs 1 to ", kMaxProgramPoints, " levels, got ", levels.size()));
        for (std::size_t i = 0; i < levels.size(); ++i)
            if (Status s = checkRange(control::message("levels[", i, "]").c_str(), levels[i], kReferenceValue); !s)
                return s;
        return checkRange("intervalS", intervalS, kIntervalS);
    case Kind::SquareWave:
        return control::firstFailure({checkRange("amplitude", amplitude, kReferenceValue),
                                      checkRange("periodS", periodS, kPeriodS),
                                      checkRange("offset", offset, kReferenceValue)});
    case Kind::SetPoints:
        if (setPoints.empty() || setPoints.size() > kMaxProgramPoints)
            return Status::failure("points", control::message("needs 1 to ", kMaxProgramPoints, " [time_s, value] pairs, got ",
                                                              setPoints.size()));
        for (std::size_t i = 0; i < setPoints.size(); ++i) {
            const std::string key = control::message("points[", i, "]");
            if (Status s = control::firstFailure({checkRange(key.c_str(), setPoints[i].first, kProgramTimeS),
                                                  checkRange(key.c_str(), setPoints[i].second, kReferenceValue)});
                !s)
                return s;
            if (i > 0 && setPoints[i].first <= setPoints[i - 1].first)
                return Status::failure(key, control::message("times must be strictly increasing (", setPoints[i].first,
                                                             " s follows ", setPoints[i - 1].first, " s)"));
        }
        return {};
    case Kind::Sweep:
    case Kind::Multisine:
    case Kind::Pulses:
        return excitationSettings().validate(0.0);   // the band against the rig's rate: validateOn
    }
    return {};
}

bool ReferenceProgram::isExcitation(Kind kind) noexcept
{
    return kind == Kind::Sweep || kind == Kind::Multisine || kind == Kind::Pulses;
}

std::string stepsNotMeasured(ReferenceProgram::Kind kind)
{
    return ReferenceProgram::isExcitation(kind) ? std::string(referenceKindName(kind)) : std::string();
}

control::Status ReferenceProgram::validateOn(const ExcitationBounds& rig) const
{
    using control::Status;
    if (!isExcitation())
        return {};
    if (!(rig.sampleRateHz > 0.0 && rig.peakDeviation > 0.0))
        return Status::failure("kind", control::message("an excitation (", referenceKindName(kind),
                                                        ") is designed for the rig it runs on: its sample rate and "
                                                        "excitation limit are needed"));
    const ident::ExcitationSettings e = excitationSettings();
    if (Status s = e.validate(rig.sampleRateHz); !s)
        return s;
    if (e.amplitude > rig.peakDeviation)
        return Status::failure("amplitude", control::message(e.amplitude, " is above the rig's excitation limit ", rig.peakDeviation,
                                                             " (the largest peak deviation it may be swung by: excitationLimit in "
                                                             "the rig file)"));
    return {};
}

ident::ExcitationSettings ReferenceProgram::excitationSettings() const
{
    ident::ExcitationSettings e = excitation;
    e.kind = excitationKind(kind);
    return e;
}

ident::ExcitationKind excitationKind(ReferenceProgram::Kind kind)
{
    switch (kind) {
    case ReferenceProgram::Kind::Multisine: return ident::ExcitationKind::Multisine;
    case ReferenceProgram::Kind::Pulses: return ident::ExcitationKind::Pulses;
    default: return ident::ExcitationKind::Sweep;
    }
}

ReferenceProgram::Kind referenceKind(ident::ExcitationKind kind)
{
    switch (kind) {
    case ident::ExcitationKind::Sweep: return ReferenceProgram::Kind::Sweep;
    case ident::ExcitationKind::Multisine: return ReferenceProgram::Kind::Multisine;
    case ident::ExcitationKind::Pulses: return ReferenceProgram::Kind::Pulses;
    }
    return ReferenceProgram::Kind::Sweep;
}

ReferenceProgram excitationProgram(const ident::ExcitationSettings& excitation)
{
    ReferenceProgram p;
    p.kind = referenceKind(excitation.kind);
    p.initial = excitation.offset;
    p.startS = 0.0;
    p.excitation = excitation;
    return p;
}

ExcitationBounds excitationBounds(const RigConfig& rig, double sampleRateHz)
{
    return {sampleRateHz, rig.peakExcitation()};
}

control::Status ShaperSettings::validate() const
{
    using control::checkRange;
    using control::Status;
    if (modes == ModeSource::Custom) {
        if (customModes.empty() || customModes.size() > kMaxShaperModes)
            return Status::failure("modes", control::message("needs 1 to ", kMaxShaperModes, " modes, got ", customModes.size()));
        for (std::size_t i = 0; i < customModes.size(); ++i) {
            const std::string key = control::message("modes[", i, "]");
            if (Status s = control::firstFailure({checkRange("naturalFrequency", customModes[i].naturalFrequency, control::Mode::kNaturalFrequencyRadS),
                                                  checkRange("damping", customModes[i].damping, control::Mode::kDampingRatio)});
                !s)
                return s.within(key);
        }
    }
    if (modeCount > kMaxShaperModes)
        return Status::failure("modeCount", control::message(modeCount, " is outside [0, ", kMaxShaperModes, "] modes"));
    const control::Range tolerableVibration{control::kTolerableVibration.min, control::kTolerableVibration.max, ""};
    const control::Range insensitivityRange{control::kInsensitivity.min, control::kInsensitivity.max, ""};
    return control::firstFailure({checkRange("eiTolerance", eiTolerance, tolerableVibration),
                                  checkRange("insensitivity", insensitivity, insensitivityRange)});
}

control::Status AdaptiveSettings::validate() const
{
    using control::checkRange;
    return control::firstFailure({
        checkRange("startS", startS, kProgramTimeS),
        checkRange("modelFrequencyRadS", modelFrequencyRadS, kModelFrequencyRadS),
        checkRange("modelDamping", modelDamping, kModelDamping),
        checkRange("initialA", initialA, kInitialA),
        checkRange("initialB", initialB, kInitialB),
        checkRange("memoryS", memoryS, kMemoryS),
        checkRange("initialCovariance", initialCovariance, kInitialCovariance),
        checkRange("maximumTrace", maximumTrace, kMaximumTrace),
        checkRange("excitationThreshold", excitationThreshold, kExcitationThreshold),
        checkRange("minimumA", minimumA, kMinimumA),
        checkRange("maximumDamping", maximumDamping, kMaximumDamping),
    });
}

control::Status ExperimentConfig::validate() const
{
    using control::Status;
    if (Status s = control::firstFailure({control::checkRange("durationS", durationS, kDurationS),
                                          reference.validate().within("reference"), shaper.validate().within("shaper"),
                                          adaptive.validate().within("adaptive")});
        !s)
        return s;
    if (Status s = realTime.validate().within("realtime"); !s)
        return s;
    if (adaptive.enabled && shaper.method == control::ShaperMethod::Off)
        return Status::failure("adaptive.enabled", "adaptation tunes a shaper: set shaper.method too");
    return {};
}

double RigConfig::sampleRateHz() const
{
    return kind == RigKind::Arm ? arm.sampleRateHz : pendulum.sampleRateHz;
}

double RigConfig::peakExcitation() const
{
    if (excitationLimit > 0.0)
        return excitationLimit;
    return kind == RigKind::Arm ? kArmExcitationLimitRad : kPendulumExcitationLimitM;
}

namespace {
// Descending powers of s, as the file writes them.
std::string coefficientsText(const control::Polynomial& p)
{
    const std::vector<double>& c = p.ascending();
    std::string out = "[";
    for (std::size_t i = c.size(); i-- > 0;)
        out += control::message(i + 1 < c.size() ? ", " : "", c[i]);
    return out + "]";
}
} // namespace

namespace {
// "6.069 + 0i rad/s"
std::string poleText(std::complex<double> p)
{
    return control::message(p.real(), p.imag() < 0 ? " - " : " + ", std::abs(p.imag()), "i rad/s");
}

// A pole that is not in the open left half-plane (the tolerance is the root finder's).
bool unstable(std::complex<double> p) { return p.real() >= -1e-9 * std::max(1.0, std::abs(p)); }

// F or G of the file's key: each coefficient in kOuterLoopCoefficient ("prefilter.numerator[0]"), then
// every pole stable but for the integrators the denominator declares (its trailing zero coefficients, kept
// only when integrators are allowed).
control::Status checkOuterLoop(const char* key, const TransferFunction& tf, bool integrators)
{
    using control::Status;
    for (const auto& [part, p] : {std::pair{"numerator", &tf.numerator()}, std::pair{"denominator", &tf.denominator()}}) {
        const std::vector<double>& c = p->ascending();
        for (std::size_t i = 0; i < c.size(); ++i)
            if (Status s = control::checkRange(control::message(key, ".", part, "[", c.size() - 1 - i, "]").c_str(), c[i],
                                               RigConfig::kOuterLoopCoefficient);
                !s)
                return s;
    }
    std::vector<double> rest = tf.denominator().ascending();
    while (integrators && rest.size() > 1 && rest.front() == 0.0)
        rest.erase(rest.begin());
    for (const std::complex<double>& p : control::Polynomial(rest).roots())
        if (unstable(p))
            return Status::failure(control::message(key, ".denominator"),
                                   control::message(coefficientsText(tf.denominator()), " has a pole at ", poleText(p),
                                                    integrators ? ": G's poles must lie in the left half-plane, but for "
                                                                  "integrators (trailing zero coefficients, s = 0 exactly)"
                                                                : ": F must be stable (every pole in the left half-plane)"));
    return {};
}
} // namespace

control::Status RigConfig::validate() const
{
    using control::Status;
    if (Status s = control::checkRange("excitationLimit", excitationLimit, kExcitationLimit); !s)
        return s;
    if (Status s = (kind == RigKind::Arm ? arm.validate() : pendulum.validate()).within("parameters"); !s)
        return s;
    if (kind == RigKind::Pendulum) {
        if (Status s = control::firstFailure({checkOuterLoop("prefilter", prefilter, false), checkOuterLoop("controller", controller, true)});
            !s)
            return s;
        const double dcGain = prefilter(0.0).real();   // finite: F is stable
        if (!kPrefilterDcGain.contains(dcGain))
            return Status::failure("prefilter", control::message("F(0) = ", dcGain, " is outside ", control::rangeText(kPrefilterDcGain),
                                                                 ": the output settles at F(0) times the reference"));
    }
    // Derived: the closed loop the pipeline runs must be stable, or no shaper or estimate means anything.
    // Marginal modes (no damping anywhere) are allowed; the tolerance is the eigen solver's.
    const Eigen::VectorXcd poles = closedLoopStateMatrix(*this).eigenvalues();
    for (const std::complex<double>& p : poles) {
        if (p.real() <= 1e-9 * std::max(1.0, std::abs(p)))
            continue;
        const std::string pole = poleText(p);
        if (kind == RigKind::Arm)
            return Status::failure("parameters", control::message("the arm's PD loop is unstable (closed-loop pole at ", pole,
                                                                  ") with kpNmPerRad ", arm.kpNmPerRad, ", kdNmSPerRad ",
                                                                  arm.kdNmSPerRad, ", hubFrictionNmS ", arm.hubFrictionNmS,
                                                                  ", hubInertiaKgM2 ", arm.hubInertiaKgM2));
        return Status::failure("controller", control::message("the closed loop with this controller is unstable (pole at ", pole,
                                                              "): numerator ", coefficientsText(controller.numerator()),
                                                              ", denominator ", coefficientsText(controller.denominator())));
    }
    return {};
}

namespace {
// "uncertain": [{"name": KEY, "min": A, "max": B, "nominal": N}, ...]; KEY a physical parameter of the rig,
// min <= nominal <= max; nominal defaults to the parameter's value and, when given, becomes it (a value
// under "parameters" too must equal it).
void readUncertain(const JsonReader& r, const QJsonValue& value, const QJsonObject& parameters, RigConfig& config)
{
    const QJsonArray list = r.array(value, QStringLiteral("uncertain"));
    QStringList known;
    for (std::string_view n : uncertainParameterNames(config.kind))
        known << QString::fromLatin1(n.data(), qsizetype(n.size()));
    for (int i = 0; i < list.size(); ++i) {
        const QString path = JsonReader::at(QStringLiteral("uncertain"), i);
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
        r.number(o, path, "nominal", p.nominal);
        if (!(p.min > 0.0 && p.min <= p.max))
            r.fail(path, tr("min %1 and max %2: need 0 < min <= max").arg(p.min).arg(p.max));
        if (!(p.nominal >= p.min && p.nominal <= p.max))
            r.fail(path + QStringLiteral(".nominal"), tr("%1 is outside [min, max] = [%2, %3]").arg(p.nominal).arg(p.min).arg(p.max));
        // Each end is a rig the simulation accepts (the parameter's own range), named by its key here rather
        // than as a sample drawn from it later.
        for (const auto& [end, endValue] : {std::pair{"min", p.min}, std::pair{"max", p.max}}) {
            RigConfig atEnd = config;
            *rigParameter(atEnd, p.name) = endValue;
            const control::Status valid = atEnd.kind == RigKind::Arm ? atEnd.arm.validate() : atEnd.pendulum.validate();
            if (!valid)
                r.fail(path + QLatin1Char('.') + QLatin1String(end),
                       valid.error().key == p.name ? QString::fromStdString(valid.error().why)
                                                   : QString::fromStdString(valid.within("parameters").error().text()));
        }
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
} // namespace

RigConfig parseRigConfig(const QByteArray& json, const QString& name)
{
    const JsonReader r(name);
    const QJsonObject root = r.document(json);
    r.onlyKeys(root, QString(), {"rig", "description", "parameters", "prefilter", "controller", "uncertain", "excitationLimit"});
    RigConfig config;
    config.source = name;
    r.number(root, QString(), "excitationLimit", config.excitationLimit);
    const QString kind = r.string(root, QString(), "rig");
    const QJsonObject parameters = JsonReader::has(root, "parameters") ? r.object(root, QString(), "parameters") : QJsonObject();
    if (kind == QLatin1String("arm")) {
        config.kind = RigKind::Arm;
        readArm(r, parameters, config.arm);
        if (JsonReader::has(root, "prefilter") || JsonReader::has(root, "controller"))
            r.fail(QStringLiteral("controller"), tr("the arm closes its own loop (PD): it takes no prefilter or controller"));
    } else if (kind == QLatin1String("pendulum")) {
        config.kind = RigKind::Pendulum;
        readPendulum(r, parameters, config.pendulum);
        if (JsonReader::has(root, "prefilter"))
            config.prefilter = readTf(r, root, "prefilter");
        if (JsonReader::has(root, "controller"))
            config.controller = readTf(r, root, "controller");
    } else {
        r.fail(QStringLiteral("rig"), tr("'%1' is not one of arm, pendulum").arg(kind));
    }
    r.check(config.validate());
    if (JsonReader::has(root, "uncertain")) {   // on a valid rig, so that a failure here is the family's
        readUncertain(r, root.value(QLatin1String("uncertain")), parameters, config);
        r.check(config.validate());              // the nominal values it set
    }
    return config;
}

// How the worker runs in real time (rig/realtime.hpp), when it does.
rig::RealTimeSettings readRealTime(const JsonReader& r, const QJsonObject& o)
{
    const QString path = QStringLiteral("realtime");
    r.onlyKeys(o, path, {"policy", "priority", "cpu", "spinTailS", "lockMemory", "holdCpuLatency"});
    rig::RealTimeSettings s;
    if (JsonReader::has(o, "policy")) {
        const QString policy = r.string(o, path, "policy");
        if (policy != QLatin1String("fifo") && policy != QLatin1String("other"))
            r.fail(QStringLiteral("realtime.policy"), tr("must be \"fifo\" or \"other\" (got \"%1\")").arg(policy));
        s.fifo = policy == QLatin1String("fifo");
    }
    r.integer(o, path, "priority", s.priority);
    r.integer(o, path, "cpu", s.cpu);
    r.number(o, path, "spinTailS", s.spinTailS);
    r.boolean(o, path, "lockMemory", s.lockMemory);
    r.boolean(o, path, "holdCpuLatency", s.holdCpuLatency);
    return s;
}

ExperimentConfig parseExperimentConfig(const QByteArray& json, const QString& name)
{
    const JsonReader r(name);
    const QJsonObject root = r.document(json);
    r.onlyKeys(root, QString(), {"description", "rig", "durationS", "seed", "reference", "shaper", "adaptive", "realtime"});
    ExperimentConfig config;
    config.source = name;
    if (JsonReader::has(root, "rig")) {
        config.rig = r.string(root, QString(), "rig");
        if (config.rig.trimmed().isEmpty())
            r.fail(QStringLiteral("rig"), tr("is empty: name the rig file or built-in rig (arm, pendulum) the experiment is "
                                             "written for, or leave the key out"));
    }
    r.number(root, QString(), "durationS", config.durationS);
    double seed = double(config.seed);
    r.number(root, QString(), "seed", seed);
    r.check(control::checkRange("seed", seed, kSeed));
    if (seed != std::floor(seed))
        r.fail(QStringLiteral("seed"), tr("must be a whole number (got %1)").arg(seed));
    config.seed = std::uint64_t(seed);
    if (JsonReader::has(root, "reference"))
        config.reference = readReference(r, r.object(root, QString(), "reference"));
    if (JsonReader::has(root, "shaper"))
        config.shaper = readShaper(r, r.object(root, QString(), "shaper"));
    if (JsonReader::has(root, "adaptive"))
        config.adaptive = readAdaptive(r, r.object(root, QString(), "adaptive"));
    if (JsonReader::has(root, "realtime"))
        config.realTime = readRealTime(r, r.object(root, QString(), "realtime"));
    r.check(config.validate());
    // An experiment says what drives it: "{}" is not a run.
    if (!JsonReader::has(root, "reference"))
        r.fail(QStringLiteral("reference"), tr("missing: an experiment needs a reference program (knob, steps, square, setpoints, sweep, multisine or pulses)"));
    return config;
}

QString defaultExperiment(RigKind kind)
{
    return kind == RigKind::Pendulum ? QStringLiteral("builtin:pendulum-square-zvd") : QStringLiteral("builtin:arm-adaptive-zv");
}

RigConfig loadRigConfig(const QString& pathOrBuiltin)
{
    const QString path = builtinPath(QStringLiteral("rigs"), pathOrBuiltin);
    return parseRigConfig(io::readFile(path, pathOrBuiltin), pathOrBuiltin);
}

ExperimentConfig loadExperimentConfig(const QString& pathOrBuiltin)
{
    const QString path = builtinPath(QStringLiteral("experiments"), pathOrBuiltin);
    return parseExperimentConfig(io::readFile(path, pathOrBuiltin), pathOrBuiltin);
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
