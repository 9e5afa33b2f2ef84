#pragma once
// The one strict JSON reader of Posicast's files (rigs, experiments, QFT designs): every key must be
// known, every value of the right type; ranges are not checked here but by each parameter struct's
// validate(), whose Status the reader reports. Every failure is a FileError reading "FILE: KEY: why", KEY a
// dotted path into the file ("parameters.hubFrictionNmS", "reference.levels[2]", "specs[1].limit").

#include "core/control/status.hpp"

#include <QByteArray>
#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace posicast::io {

class FileError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;   // message: "FILE: KEY: why"
};

class JsonReader {
public:
    explicit JsonReader(QString file) : m_file(std::move(file)) {}
    const QString& file() const { return m_file; }

    [[noreturn]] void fail(const QString& key, const QString& why) const;
    // A failed validate(): its key is seen from path ("parameters" + "gravity").
    [[noreturn]] void fail(const control::Status& failed, const QString& path) const;
    void check(const control::Status& status, const QString& path = QString()) const
    {
        if (!status.ok())
            fail(status, path);
    }

    // The file's one top-level object.
    QJsonObject document(const QByteArray& json) const;
    // Refuses any key of o not in allowed, naming it and the keys known there.
    void onlyKeys(const QJsonObject& o, const QString& path, std::initializer_list<const char*> allowed) const;

    static QString join(const QString& path, const QString& key);   // "a" + "b" -> "a.b"
    static QString join(const QString& path, const char* key) { return join(path, QLatin1String(key)); }
    static QString at(const QString& path, qsizetype index);        // "a[2]"

    static bool has(const QJsonObject& o, const char* key) { return o.contains(QLatin1String(key)); }
    QJsonValue required(const QJsonObject& o, const QString& path, const char* key) const;

    // Values by type. The forms taking (o, path, key, target) leave target alone when key is absent.
    double number(const QJsonValue& v, const QString& key) const;   // a finite number
    void number(const QJsonObject& o, const QString& path, const char* key, double& target) const;
    void integer(const QJsonObject& o, const QString& path, const char* key, int& target) const;   // a whole number
    void boolean(const QJsonObject& o, const QString& path, const char* key, bool& target) const;
    QString string(const QJsonValue& v, const QString& key) const;
    QString string(const QJsonObject& o, const QString& path, const char* key) const { return string(required(o, path, key), join(path, key)); }
    QJsonObject object(const QJsonValue& v, const QString& key) const;
    QJsonObject object(const QJsonObject& o, const QString& path, const char* key) const { return object(required(o, path, key), join(path, key)); }
    QJsonArray array(const QJsonValue& v, const QString& key) const;
    std::vector<double> numbers(const QJsonValue& v, const QString& key) const;

private:
    QString m_file;
};

// The bytes of a file; FileError "shownAs: cannot be read: why", or for a file larger than kMaxFileBytes.
inline constexpr qint64 kMaxFileBytes = qint64{64} << 20;
QByteArray readFile(const QString& path, const QString& shownAs);

// One line of JSON, as session descriptions and event payloads store it.
std::string compactJson(const QJsonObject& object);

} // namespace posicast::io
