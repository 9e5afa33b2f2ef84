#include "core/io/identification_json.hpp"

#include "core/control/shaper_registry.hpp"
#include "core/io/mode_json.hpp"

#include <QCoreApplication>
#include <QJsonArray>

#include <numbers>
#include <stdexcept>

namespace posicast::io {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

} // namespace

QJsonObject identificationJson(const ident::Identification& id)
{
    QJsonArray modes;
    for (const ident::IdentifiedMode& m : id.fit.modes) {
        QJsonObject o{{QStringLiteral("naturalFrequency"), m.mode.naturalFrequency},
                      {QStringLiteral("naturalFrequencySigma"), m.naturalFrequencySigma},
                      {QStringLiteral("frequencyHz"), m.frequencyHz()},
                      {QStringLiteral("frequencyHzSigma"), m.naturalFrequencySigma / kTwoPi},
                      {QStringLiteral("damping"), m.mode.damping},
                      {QStringLiteral("dampingSigma"), m.dampingSigma},
                      {QStringLiteral("peakGain"), m.peakGain}};
        o.insert(QStringLiteral("halfPowerDamping"), m.halfPowerDamping ? QJsonValue(*m.halfPowerDamping) : QJsonValue());
        modes.append(o);
    }
    QJsonArray shapers;
    for (const ident::ShaperCandidate& c : id.ranking) {
        QJsonArray impulses;
        for (const control::Impulse& p : c.sequence.impulses())
            impulses.append(QJsonObject{{QStringLiteral("time"), p.time}, {QStringLiteral("amplitude"), p.amplitude}});
        QJsonObject o{{QStringLiteral("method"), QString::fromLatin1(control::shaperMethodName(c.spec.method).data())},
                      {QStringLiteral("modes"), modesJson(c.modes)},
                      {QStringLiteral("predictedVibration"), c.predictedVibration},
                      {QStringLiteral("durationS"), c.durationS},
                      {QStringLiteral("smoothingS"), c.smoothingS},
                      {QStringLiteral("reason"), QString::fromStdString(c.reason)},
                      {QStringLiteral("impulses"), impulses}};
        if (control::shaperMethodInfo(c.spec.method).usesTolerableVibration)
            o.insert(QStringLiteral("tolerableVibration"), c.spec.tolerableVibration);
        shapers.append(o);
    }
    return {{QStringLiteral("sampleRateHz"), id.spectra.sampleRateHz},
            {QStringLiteral("resolutionHz"), id.spectra.sampleRateHz / double(id.spectra.segmentLength)},
            {QStringLiteral("segments"), qint64(id.spectra.segments)},
            {QStringLiteral("points"), qint64(id.fit.points)},
            {QStringLiteral("polePairs"), id.fit.polePairs},
            {QStringLiteral("normalisedError"), id.fit.normalisedError},
            {QStringLiteral("modes"), modes},
            {QStringLiteral("shapers"), shapers}};
}

QString excitationName(ident::ExcitationKind kind)
{
    return QString::fromLatin1(ident::excitationKindName(kind));
}

QJsonObject excitationJson(const ident::ExcitationSettings& excitation)
{
    return {{QStringLiteral("excitation"), excitationName(excitation.kind)},
            {QStringLiteral("fromHz"), excitation.fromHz},
            {QStringLiteral("toHz"), excitation.toHz},
            {QStringLiteral("durationS"), excitation.durationS},
            {QStringLiteral("amplitude"), excitation.amplitude}};
}

ident::ExcitationSettings readExcitation(const JsonReader& reader, const QJsonObject& o, const QString& path,
                                         double sampleRateHz)
{
    reader.onlyKeys(o, path, {"excitation", "fromHz", "toHz", "durationS", "amplitude"});
    ident::ExcitationSettings settings;
    const QString kind = reader.string(o, path, "excitation");
    const std::optional<ident::ExcitationKind> known = ident::parseExcitationKind(kind.toStdString());
    if (!known)
        reader.fail(JsonReader::join(path, "excitation"),
                    QCoreApplication::translate("posicast::io", "unknown excitation '%1' (sweep, multisine or pulses)").arg(kind));
    settings.kind = *known;
    settings.fromHz = reader.number(reader.required(o, path, "fromHz"), JsonReader::join(path, "fromHz"));
    settings.toHz = reader.number(reader.required(o, path, "toHz"), JsonReader::join(path, "toHz"));
    settings.durationS = reader.number(reader.required(o, path, "durationS"), JsonReader::join(path, "durationS"));
    settings.amplitude = reader.number(reader.required(o, path, "amplitude"), JsonReader::join(path, "amplitude"));
    if (const control::Status s = settings.validate(sampleRateHz); !s)
        reader.fail(JsonReader::join(path, QString::fromStdString(s.error().key)), QString::fromStdString(s.error().why));
    return settings;
}

QJsonObject calibrationJson(const ident::Identification& id, const QString& rig, const ident::ExcitationSettings& excitation)
{
    QJsonObject result = identificationJson(id);
    result.insert(QStringLiteral("rig"), rig);
    const QJsonObject run = excitationJson(excitation);
    for (auto it = run.constBegin(); it != run.constEnd(); ++it)
        result.insert(it.key(), it.value());
    return result;
}

} // namespace posicast::io
