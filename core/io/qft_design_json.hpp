#pragma once
// QFT designs as JSON files (Qt Core only, shared by posicast-cli and the designer window), read strictly
// by the JsonReader. The format is described in docs/qft.md; transfer functions are written with
// descending coefficients, as on paper.

#include "core/qft/design.hpp"

#include <QByteArray>
#include <QJsonArray>
#include <QString>
#include <QStringList>

namespace posicast::io {

// Parses a design; throws FileError (a std::invalid_argument) reading "FILE: KEY: why" with KEY the
// member at fault ("specs[1].limit"), or the JSON syntax error and its offset. file names the source.
// Measured plants given as CSV files are read relative to baseDir (the current directory when empty).
qft::Design designFromJson(const QByteArray& json, const QString& file = QStringLiteral("design"),
                           const QString& baseDir = {});
QByteArray designToJson(const qft::Design& design);
// G or F as the file's element array (as in "controller" and "prefilter").
QJsonArray controllerToJson(const qft::Controller& controller);

// "builtin:NAME" or a file path; throws FileError for a missing file or unknown built-in.
qft::Design loadDesign(const QString& source);
// Writes the file; throws std::runtime_error naming the file if it cannot be written.
void saveDesign(const qft::Design& design, const QString& path);

QStringList builtinDesigns();  // {"pendulum"}

} // namespace posicast::io
