#pragma once
// Rig dock: which rig, connect (and cancel a connect under way), start, stop, and the workbench's state.

#include "ui/workbench/workbench.hpp"

#include <QDockWidget>

class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace posicast::ui {

class RigDock : public QDockWidget {
    Q_OBJECT
public:
    enum class RigChoice { SimulatedArm, SimulatedPendulum, SerialPort };
    using State = Workbench::State;

    explicit RigDock(QWidget* parent = nullptr);

    RigChoice rigChoice() const;
    void setRigChoice(RigChoice choice);
    // The serial rig's port: a listed port's device path, or what the user typed (posicast-rigd's path).
    QString serialPort() const;
    void setSerialPort(const QString& path);
    int serialBaudRate() const;
    void setSerialBaudRate(int baud);
    // Lists the serial ports the system has now, keeping what the user typed.
    void refreshSerialPorts();
    State state() const { return m_state; }
    // The state and a line of detail (rig name and rate, or what went wrong).
    void setState(State state, const QString& detail);
    // What a serial rig answered to the STOP that ended (or emergency-stopped) the run, under the state;
    // empty hides the line. warning: no acknowledgement came.
    void showStopAcknowledgement(const QString& text, bool warning);
    QString stopAcknowledgementText() const;

    QPushButton* connectButton() const { return m_connect; }
    QPushButton* startButton() const { return m_start; }
    QPushButton* stopButton() const { return m_stop; }
    QPushButton* cancelButton() const { return m_cancel; }   // shown while connecting

signals:
    void connectRequested(posicast::ui::RigDock::RigChoice choice);
    void startRequested();
    void stopRequested();
    void cancelConnectRequested();

private:
    void showSerialControls();

    QComboBox* m_rig;
    QWidget* m_serialBox;
    QComboBox* m_port;
    QSpinBox* m_baud;
    QPushButton* m_connect;
    QPushButton* m_start;
    QPushButton* m_stop;
    QPushButton* m_cancel;
    QLabel* m_status;
    QLabel* m_detail;
    QLabel* m_stopAcknowledgement;
    State m_state = State::Disconnected;
};

} // namespace posicast::ui
