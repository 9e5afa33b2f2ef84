#pragma once
// A recorded session's description for people: the rig (and its outer loop), the shaper method with the
// modes it was designed for, the reference program, adaptation, and the worker's timing, from the session's
// rig and experiment JSON (storage::describeRun) and its timing event. Older sessions that recorded less
// show what they have.

#include "core/storage/session_store.hpp"

#include <QString>

#include <vector>

namespace posicast::ui {

// Rich text (a small table), for the replay window's side panel.
QString sessionSummaryHtml(const storage::SessionSummary& session, const std::vector<storage::Event>& events);

// The shaper in one line: "ZVD on 3 modes (2.83, 6.82, 17.1 rad/s), on at start", "off".
QString shaperSummary(const storage::SessionSummary& session);
// The reference program in one line: "square wave 0.5 m, period 8 s, from 1 s".
QString programSummary(const storage::SessionSummary& session);

} // namespace posicast::ui
