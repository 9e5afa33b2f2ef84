#pragma once
// What the main window's tests share: the window on screen and connected to a rig, as a user starts the
// workbench and picks a rig in the Rig dock.

#include "ui/docks/rig_dock.hpp"
#include "ui/main_window.hpp"

#include <QTest>

namespace posicast::ui::testing {

// false, with a warning saying which step failed, when the window does not come on screen or the rig
// does not connect.
[[nodiscard]] inline bool showOnRig(MainWindow& w, RigDock::RigChoice rig)
{
    w.show();
    if (!QTest::qWaitForWindowExposed(&w)) {
        qWarning("the main window did not come on screen");
        return false;
    }
    if (!w.connectRig(rig)) {
        qWarning("the main window did not connect the rig");
        return false;
    }
    return true;
}

} // namespace posicast::ui::testing
