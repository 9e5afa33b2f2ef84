#pragma once
// QFT designs as JSON files (Qt Core only, shared by posicast-cli and the designer window). The format is
// described in docs/qft.md; transfer functions are written with descending coefficients, as on paper.

#include "core/qft/design.hpp"

#include <QByteArray>
#include <QJsonArray>
#include <QString>
#include <QStringList>

namespace posicast::ui::qft {

// Parses a design; throws std::invalid_argument with a translated one-line message naming the bad
// member ("specs[1].limit: ...") or the JSON syntax error and its offset. Measured plants given as CSV
// files are read relative to baseDir (the current directory when empty).
posicast::qft::Design designFromJson(const QByteArray& json, const QString& baseDir = {});
QByteArray designToJson(const posicast::qft::Design& design);
// G or F as the file's element array (as in "controller" and "prefilter").
QJsonArray controllerToJson(const posicast::qft::Controller& controller);

// "builtin:NAME" or a file path; throws std::invalid_argument for a missing file or unknown built-in.
posicast::qft::Design loadDesign(const QString& source);
// Writes the file; throws std::runtime_error naming the file if it cannot be written.
void saveDesign(const posicast::qft::Design& design, const QString& path);

QStringList builtinDesigns();  // {"pendulum"}

} // namespace posicast::ui::qft
