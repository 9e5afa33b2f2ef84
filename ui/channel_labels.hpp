#pragma once
// Channel labels and rig descriptions for people. Core emits stable keys (RigChannel::label, such as
// "tip_acceleration"); sessions store the keys; here they are translated into the interface's language.

#include "core/rig/rig.hpp"

#include <QString>

#include <string>

namespace posicast::ui {

// The translated text of a channel key; a key this table does not know (a serial rig's own label, a
// session from an older version) is shown as it is.
QString channelLabelText(const std::string& key);
// A recorded channel for people: its key's text, or its name when it has no key.
QString channelText(const std::string& key, const std::string& name);

// The description of a simulated rig in the interface's language; any other rig's as it announces it.
QString rigDescriptionText(const rig::RigInfo& info);

} // namespace posicast::ui
