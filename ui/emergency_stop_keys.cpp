#include "ui/emergency_stop_keys.hpp"

#include <QAbstractItemView>
#include <QAction>
#include <QApplication>
#include <QKeyEvent>

namespace posicast::ui {

namespace {

// QAbstractItemView::state() is protected: an open cell editor shows as the view's focused child.
bool editingACell(const QWidget* focus)
{
    for (const QWidget* w = focus ? focus->parentWidget() : nullptr; w; w = w->parentWidget())
        if (qobject_cast<const QAbstractItemView*>(w))
            return true;   // the focus is inside a view's viewport: an item editor
    return false;
}

} // namespace

EmergencyStopKeys::EmergencyStopKeys(QAction* emergencyStop, QWidget* window)
    : QObject(emergencyStop), m_action(emergencyStop), m_window(window)
{
    m_action->setShortcuts({QKeySequence(Qt::Key_F12), QKeySequence(Qt::Key_Escape)});
    m_action->setShortcutContext(Qt::ApplicationShortcut);
    qApp->installEventFilter(this);
}

bool EmergencyStopKeys::escapeIsTaken() const
{
    if (QApplication::activePopupWidget() || QApplication::activeModalWidget())
        return true;
    const QWidget* active = QApplication::activeWindow();
    if (active && active != m_window->window())
        return true;
    return editingACell(QApplication::focusWidget());
}

bool EmergencyStopKeys::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() != QEvent::ShortcutOverride && event->type() != QEvent::KeyPress)
        return QObject::eventFilter(watched, event);
    auto* key = static_cast<QKeyEvent*>(event);
    if (key->modifiers() != Qt::NoModifier)
        return false;
    if (key->key() == Qt::Key_F12) {
        // Taken here, before any widget or the shortcut map (which a modal dialog would block): once per
        // press, on the override that precedes the key press or, where none is sent (a popup has the
        // keyboard), on the press itself.
        const bool override = event->type() == QEvent::ShortcutOverride;
        if (!key->isAutoRepeat() && (override || !m_triggeredByOverride))
            m_action->trigger();
        m_triggeredByOverride = override;
        event->accept();
        return true;
    }
    if (key->key() == Qt::Key_Escape && event->type() == QEvent::ShortcutOverride && escapeIsTaken()) {
        event->accept();   // the focused popup, dialog or editor gets Esc; the shortcut does not fire
        return false;
    }
    return false;
}

} // namespace posicast::ui
