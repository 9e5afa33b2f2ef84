#pragma once
// The lab library in `posicast-cli sessions` (app/cli/cmd_lab.cpp): `sessions publish` and every action
// given --server URL.

#include <QStringList>

#include <optional>

namespace posicast::cli {

// Runs `sessions publish` and `sessions list|show --server URL` and returns their exit status. For
// `sessions export|whatif ID --server URL` it fetches the session into the lab cache and rewrites args to
// read that copy (--db CACHE, the id it has there), returning nothing so that the local command runs on it.
// Without --server (and for any other action) it leaves args alone and returns nothing.
std::optional<int> runLabSessions(QStringList& args);

} // namespace posicast::cli
