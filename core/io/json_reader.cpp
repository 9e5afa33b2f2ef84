#include "core/io/json_reader.hpp"

#include <QCoreApplication>
#include <QFile>
#include <QJsonDocument>
#include <QStringList>

#include <cmath>
#include <limits>

namespace posicast::io {
namespace {

QString typeName(const QJsonValue& v)
{
    switch (v.type()) {
    case QJsonValue::Null: return QCoreApplication::translate("posicast::io", "null");
    case QJsonValue::Bool: return QCoreApplication::translate("posicast::io", "true or false");
    case QJsonValue::Double: return QCoreApplication::translate("posicast::io", "a number");
    case QJsonValue::String: return QCoreApplication::translate("posicast::io", "text");
    case QJsonValue::Array: return QCoreApplication::translate("posicast::io", "an array");
    case QJsonValue::Object: return QCoreApplication::translate("posicast::io", "an object");
    case QJsonValue::Undefined: break;
    }
    return QCoreApplication::translate("posicast::io", "nothing");
}

} // namespace

void JsonReader::fail(const QString& key, const QString& why) const
{
    throw FileError((key.isEmpty() ? QStringLiteral("%1: %2").arg(m_file, why)
                                   : QStringLiteral("%1: %2: %3").arg(m_file, key, why)).toStdString());
}

void JsonReader::fail(const control::Status& failed, const QString& path) const
{
    const control::Status seen = failed.within(path.toStdString());
    fail(QString::fromStdString(seen.error().key), QString::fromStdString(seen.error().why));
}

QJsonObject JsonReader::document(const QByteArray& json) const
{
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
    if (error.error != QJsonParseError::NoError)
        fail(QString(), QCoreApplication::translate("posicast::io", "not valid JSON at byte %1: %2").arg(error.offset).arg(error.errorString()));
    if (!doc.isObject())
        fail(QString(), QCoreApplication::translate("posicast::io", "the file must hold one JSON object"));
    return doc.object();
}

void JsonReader::onlyKeys(const QJsonObject& o, const QString& path, std::initializer_list<const char*> allowed) const
{
    for (auto it = o.begin(); it != o.end(); ++it) {
        bool known = false;
        for (const char* a : allowed)
            known = known || it.key() == QLatin1String(a);
        if (!known) {
            QStringList names;
            for (const char* a : allowed)
                names << QLatin1String(a);
            fail(join(path, it.key()), QCoreApplication::translate("posicast::io", "unknown key (known here: %1)").arg(names.join(QStringLiteral(", "))));
        }
    }
}

QString JsonReader::join(const QString& path, const QString& key)
{
    return path.isEmpty() ? key : path + QLatin1Char('.') + key;
}

QString JsonReader::at(const QString& path, qsizetype index)
{
    return QStringLiteral("%1[%2]").arg(path).arg(index);
}

QJsonValue JsonReader::required(const QJsonObject& o, const QString& path, const char* key) const
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined())
        fail(join(path, key), QCoreApplication::translate("posicast::io", "missing"));
    return v;
}

double JsonReader::number(const QJsonValue& v, const QString& key) const
{
    // Qt reads 1e999 as infinity and gives NaN no JSON spelling: both are refused here.
    if (!v.isDouble())
        fail(key, QCoreApplication::translate("posicast::io", "must be a number, not %1").arg(typeName(v)));
    if (!std::isfinite(v.toDouble()))
        fail(key, QCoreApplication::translate("posicast::io", "must be a finite number"));
    return v.toDouble();
}

void JsonReader::number(const QJsonObject& o, const QString& path, const char* key, double& target) const
{
    if (has(o, key))
        target = number(o.value(QLatin1String(key)), join(path, key));
}

void JsonReader::integer(const QJsonObject& o, const QString& path, const char* key, int& target) const
{
    if (!has(o, key))
        return;
    const QString full = join(path, key);
    const double v = number(o.value(QLatin1String(key)), full);
    if (v != std::floor(v) || v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
        fail(full, QCoreApplication::translate("posicast::io", "must be a whole number (got %1)").arg(v));
    target = static_cast<int>(v);
}

void JsonReader::boolean(const QJsonObject& o, const QString& path, const char* key, bool& target) const
{
    if (!has(o, key))
        return;
    const QJsonValue v = o.value(QLatin1String(key));
    if (!v.isBool())
        fail(join(path, key), QCoreApplication::translate("posicast::io", "must be true or false, not %1").arg(typeName(v)));
    target = v.toBool();
}

QString JsonReader::string(const QJsonValue& v, const QString& key) const
{
    if (!v.isString())
        fail(key, QCoreApplication::translate("posicast::io", "must be text, not %1").arg(typeName(v)));
    return v.toString();
}

QJsonObject JsonReader::object(const QJsonValue& v, const QString& key) const
{
    if (!v.isObject())
        fail(key, QCoreApplication::translate("posicast::io", "must be an object { ... }, not %1").arg(typeName(v)));
    return v.toObject();
}

QJsonArray JsonReader::array(const QJsonValue& v, const QString& key) const
{
    if (!v.isArray())
        fail(key, QCoreApplication::translate("posicast::io", "must be an array [ ... ], not %1").arg(typeName(v)));
    return v.toArray();
}

std::vector<double> JsonReader::numbers(const QJsonValue& v, const QString& key) const
{
    const QJsonArray a = array(v, key);
    std::vector<double> out;
    out.reserve(static_cast<std::size_t>(a.size()));
    for (qsizetype i = 0; i < a.size(); ++i)
        out.push_back(number(a[i], at(key, i)));
    return out;
}

QByteArray readFile(const QString& path, const QString& shownAs)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw FileError(QCoreApplication::translate("posicast::io", "%1: cannot be read: %2").arg(shownAs, f.errorString()).toStdString());
    // Read up to one byte past the limit, so that a device without an end (/dev/zero) is refused too.
    QByteArray bytes = f.read(kMaxFileBytes + 1);
    if (bytes.size() > kMaxFileBytes)
        throw FileError(QCoreApplication::translate("posicast::io", "%1: larger than %2 MB, more than a rig, experiment or "
                                                                    "design file holds")
                            .arg(shownAs).arg(kMaxFileBytes >> 20)
                            .toStdString());
    return bytes;
}

std::string compactJson(const QJsonObject& object)
{
    return QJsonDocument(object).toJson(QJsonDocument::Compact).toStdString();
}

} // namespace posicast::io
