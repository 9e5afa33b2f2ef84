#pragma once
// Reference data files beside a test (tests/<layer>/data/, POSICAST_TEST_DATA_DIR), read whole; the test
// stops with the file's name if it is missing. Header-only, shared by the test executables that need it.

#include <QByteArray>
#include <QFile>
#include <QList>
#include <QString>
#include <QtGlobal>

#include <vector>

namespace posicast::test {

// The bytes of data file `name`.
inline QByteArray testData(const char* name)
{
    QFile f(QStringLiteral(POSICAST_TEST_DATA_DIR "/") + QLatin1String(name));
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot read the test data file %s", name);
    return f.readAll();
}

// The non-empty lines of a comma-separated data file, each split into its fields (after skipping
// `headerLines` lines).
inline QList<QList<QByteArray>> csvRows(const char* name, int headerLines = 0)
{
    QList<QList<QByteArray>> rows;
    for (const QByteArray& line : testData(name).split('\n')) {
        if (headerLines > 0) {
            --headerLines;
            continue;
        }
        if (!line.trimmed().isEmpty())
            rows.append(line.trimmed().split(','));
    }
    return rows;
}

// The rows of a numeric comma-separated data file (after its header line).
inline std::vector<std::vector<double>> csvNumbers(const char* name, int headerLines = 1)
{
    std::vector<std::vector<double>> rows;
    for (const QList<QByteArray>& fields : csvRows(name, headerLines)) {
        std::vector<double>& row = rows.emplace_back();
        for (const QByteArray& f : fields)
            row.push_back(f.toDouble());
    }
    return rows;
}

} // namespace posicast::test
