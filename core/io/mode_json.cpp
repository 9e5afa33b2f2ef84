#include "core/io/mode_json.hpp"

namespace posicast::io {

QJsonObject modeJson(const control::Mode& mode)
{
    return QJsonObject{{QStringLiteral("naturalFrequency"), mode.naturalFrequency}, {QStringLiteral("damping"), mode.damping}};
}

QJsonArray modesJson(const std::vector<control::Mode>& modes)
{
    QJsonArray array;
    for (const control::Mode& m : modes)
        array.append(modeJson(m));
    return array;
}

control::Mode readMode(const JsonReader& reader, const QJsonValue& value, const QString& key)
{
    const QJsonObject o = reader.object(value, key);
    const bool older = JsonReader::has(o, "wn") || JsonReader::has(o, "zeta");
    const char* frequency = older ? "wn" : "naturalFrequency";
    const char* damping = older ? "zeta" : "damping";
    if (older)
        reader.onlyKeys(o, key, {"wn", "zeta"});
    else
        reader.onlyKeys(o, key, {"naturalFrequency", "damping"});
    control::Mode mode{};
    mode.naturalFrequency = reader.number(reader.required(o, key, frequency), JsonReader::join(key, frequency));
    mode.damping = reader.number(reader.required(o, key, damping), JsonReader::join(key, damping));
    return mode;
}

} // namespace posicast::io
