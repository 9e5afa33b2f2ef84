#pragma once
// A mode as every Posicast JSON spells it, in output and in files: {"naturalFrequency": rad/s,
// "damping": zeta}, control::Mode's own names. Files written before this spelling used {"wn", "zeta"};
// readMode still reads them.

#include "core/control/mode.hpp"
#include "core/io/json_reader.hpp"

#include <QJsonArray>
#include <QJsonObject>

#include <vector>

namespace posicast::io {

QJsonObject modeJson(const control::Mode& mode);
QJsonArray modesJson(const std::vector<control::Mode>& modes);

// The mode at key (an object of the one spelling or the older one; nothing else), ranges unchecked
// (control::checkMode or the caller's validate() checks them).
control::Mode readMode(const JsonReader& reader, const QJsonValue& value, const QString& key);

} // namespace posicast::io
