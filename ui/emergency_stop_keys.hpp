#pragma once
// The emergency stop's keys, so that no popup, dialog or editor can swallow them and none of them trips
// the rig by accident:
//  - F12 always works: the application's event filter sees it before any widget, whatever has the
//    keyboard (a drop-down's list, a modal dialog, a cell being edited), and triggers the action.
//  - Esc trips the rig only when nothing else would use it: while a popup is open, a modal dialog is up,
//    another window has the focus, or an item view is editing a cell, Esc goes to that (closing it).
// The action carries both shortcuts, so that the menu and its tooltip show them.

#include <QObject>

class QAction;

namespace posicast::ui {

class EmergencyStopKeys : public QObject {
    Q_OBJECT
public:
    // Installs itself on the application; window: the main window, where Esc is the emergency stop.
    EmergencyStopKeys(QAction* emergencyStop, QWidget* window);

    // true when Esc pressed now belongs to something other than the emergency stop.
    bool escapeIsTaken() const;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QAction* m_action;
    QWidget* m_window;
    bool m_triggeredByOverride = false;   // this press of F12 was handled on its ShortcutOverride
};

} // namespace posicast::ui
