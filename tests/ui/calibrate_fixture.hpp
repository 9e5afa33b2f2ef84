#pragma once
// What the Calibrate window's tests share: the window opened as a user opens it (Tools ▸ Calibrate) and a
// logarithmic sweep's settings.

#include "core/ident/excitation.hpp"
#include "ui/calibrate/calibrate_window.hpp"
#include "ui/main_window.hpp"

#include <QAction>

namespace posicast::ui::testing {

inline CalibrateWindow* openCalibrate(MainWindow& w)
{
    w.findChild<QAction*>(QStringLiteral("actionCalibrate"))->trigger();
    return w.calibrateWindow();
}

// amplitude in the rig's position unit (0.1 m on the pendulum, 0.1 rad on the arm).
inline ident::ExcitationSettings sweep(double fromHz, double toHz, double durationS, double amplitude = 0.1)
{
    ident::ExcitationSettings s;
    s.kind = ident::ExcitationKind::Sweep;
    s.fromHz = fromHz;
    s.toHz = toHz;
    s.durationS = durationS;
    s.amplitude = amplitude;
    return s;
}

} // namespace posicast::ui::testing
