#include "ui/docks/rig_dock.hpp"

#include "core/rig/serial_rig.hpp"
#include "ui/form_fields.hpp"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSerialPortInfo>
#include <QSpinBox>
#include <QVBoxLayout>

namespace posicast::ui {

RigDock::RigDock(QWidget* parent) : QDockWidget(tr("Rig"), parent)
{
    setObjectName(QStringLiteral("rigDock"));
    auto* body = new QWidget(this);
    m_rig = new QComboBox(body);
    m_rig->setObjectName(QStringLiteral("rigChoice"));
    m_rig->addItem(tr("Simulated flexible arm"), static_cast<int>(RigChoice::SimulatedArm));
    m_rig->addItem(tr("Simulated two-staged pendulum"), static_cast<int>(RigChoice::SimulatedPendulum));
    m_rig->addItem(tr("Rig on a serial port"), static_cast<int>(RigChoice::SerialPort));
    m_rig->setToolTip(tr("The rig to drive. Connecting builds it; starting runs it in real time."));

    // The serial rig's port and baud rate, shown when it is chosen.
    m_serialBox = new QWidget(body);
    m_port = new QComboBox(m_serialBox);
    m_port->setObjectName(QStringLiteral("serialPort"));
    m_port->setEditable(true);
    m_port->setInsertPolicy(QComboBox::NoInsert);
    m_port->setToolTip(tr("The serial port of the rig, or a device path to type, such as the one posicast-rigd prints."));
    auto* refresh = new QPushButton(tr("Refresh"), m_serialBox);
    refresh->setObjectName(QStringLiteral("serialRefresh"));
    refresh->setToolTip(tr("List the serial ports again"));
    m_baud = new QSpinBox(m_serialBox);
    m_baud->setObjectName(QStringLiteral("serialBaud"));
    m_baud->setRange(300, 12000000);
    m_baud->setValue(rig::SerialRigOptions{}.baudRate);
    m_baud->setSuffix(tr(" Bd"));
    m_baud->setToolTip(tr("Baud rate of a UART; USB-CDC and pseudo-terminals ignore it."));
    auto* portRow = new QHBoxLayout;
    portRow->setContentsMargins(0, 0, 0, 0);
    portRow->addWidget(m_port, 1);
    portRow->addWidget(refresh);
    auto* serialForm = new QFormLayout(m_serialBox);
    serialForm->setContentsMargins(0, 0, 0, 0);
    auto* portLabel = new QLabel(tr("&Port:"), m_serialBox);
    portLabel->setBuddy(m_port);
    serialForm->addRow(portLabel, portRow);
    serialForm->addRow(tr("&Baud rate:"), m_baud);
    refreshSerialPorts();
    connect(refresh, &QPushButton::clicked, this, &RigDock::refreshSerialPorts);
    connect(m_rig, &QComboBox::currentIndexChanged, this, &RigDock::showSerialControls);

    m_connect = new QPushButton(tr("&Connect"), body);
    m_connect->setObjectName(QStringLiteral("rigConnect"));
    m_connect->setToolTip(tr("Connect the chosen rig (Ctrl+K)"));
    m_start = new QPushButton(tr("Start"), body);
    m_start->setObjectName(QStringLiteral("rigStart"));
    m_start->setToolTip(tr("Start a run from where the rig stands (F5)"));
    m_stop = new QPushButton(tr("St&op"), body);
    m_stop->setObjectName(QStringLiteral("rigStop"));
    m_stop->setToolTip(tr("Stop the run; the rig is told to stop (Shift+F5)"));
    m_cancel = new QPushButton(tr("Cancel"), body);
    m_cancel->setObjectName(QStringLiteral("rigCancelConnect"));
    m_cancel->setToolTip(tr("Stop waiting for the rig to answer"));
    m_status = new QLabel(body);
    m_status->setObjectName(QStringLiteral("rigStatus"));
    m_detail = new QLabel(body);
    m_detail->setWordWrap(true);
    m_detail->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_detail->setMinimumHeight(2 * m_detail->fontMetrics().lineSpacing() + 4);   // two lines never clip
    m_stopAcknowledgement = new QLabel(body);
    m_stopAcknowledgement->setObjectName(QStringLiteral("rigStopAcknowledgement"));
    m_stopAcknowledgement->setWordWrap(true);
    m_stopAcknowledgement->setTextInteractionFlags(Qt::TextSelectableByMouse);
    // Three lines never clip (the longest, in German, wraps to three at the dock's default width).
    m_stopAcknowledgement->setMinimumHeight(3 * m_stopAcknowledgement->fontMetrics().lineSpacing() + 4);
    m_stopAcknowledgement->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    m_stopAcknowledgement->hide();

    connect(m_connect, &QPushButton::clicked, this, [this] { emit connectRequested(rigChoice()); });
    connect(m_start, &QPushButton::clicked, this, &RigDock::startRequested);
    connect(m_stop, &QPushButton::clicked, this, &RigDock::stopRequested);
    connect(m_cancel, &QPushButton::clicked, this, &RigDock::cancelConnectRequested);

    auto* form = new QFormLayout;
    form->addRow(tr("R&ig:"), m_rig);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_connect);
    buttons->addWidget(m_start);
    buttons->addWidget(m_stop);
    buttons->addWidget(m_cancel);
    auto* layout = new QVBoxLayout(body);
    layout->addLayout(form);
    layout->addWidget(m_serialBox);
    layout->addLayout(buttons);
    layout->addWidget(m_status);
    layout->addWidget(m_detail);
    layout->addWidget(m_stopAcknowledgement);
    layout->addStretch();
    setWidget(body);
    setState(State::Disconnected, tr("Choose a rig and connect."));
    showSerialControls();
}

void RigDock::showSerialControls() { m_serialBox->setVisible(rigChoice() == RigChoice::SerialPort); }

QString RigDock::serialPort() const
{
    const int i = m_port->currentIndex();
    if (i >= 0 && m_port->currentText() == m_port->itemText(i))
        return m_port->itemData(i).toString();
    return m_port->currentText().trimmed();
}

void RigDock::setSerialPort(const QString& path)
{
    if (!selectItemWithData(m_port, path))
        m_port->setEditText(path);
}

int RigDock::serialBaudRate() const { return m_baud->value(); }

void RigDock::setSerialBaudRate(int baud) { m_baud->setValue(baud); }

void RigDock::refreshSerialPorts()
{
    const QString typed = serialPort();
    m_port->clear();
    for (const QSerialPortInfo& port : QSerialPortInfo::availablePorts()) {
        const QString text = port.description().isEmpty()
                                 ? port.systemLocation()
                                 : tr("%1 (%2)").arg(port.systemLocation(), port.description());
        m_port->addItem(text, port.systemLocation());
    }
    if (!typed.isEmpty())
        setSerialPort(typed);
}

RigDock::RigChoice RigDock::rigChoice() const { return static_cast<RigChoice>(m_rig->currentData().toInt()); }

void RigDock::setRigChoice(RigChoice choice)
{
    selectItemWithData(m_rig, static_cast<int>(choice));
}

void RigDock::setState(State state, const QString& detail)
{
    m_state = state;
    QString text;
    QString colour;
    switch (state) {
    case State::Disconnected: text = tr("Not connected"); break;
    case State::Connecting: text = tr("Connecting ..."); colour = QStringLiteral("#8a6d00"); break;
    case State::Connected: text = tr("Connected, stopped"); break;
    case State::LinkLost: text = tr("Link lost: the rig does not answer"); colour = QStringLiteral("#b00020"); break;
    case State::Running: text = tr("Running"); colour = QStringLiteral("#007a4d"); break;
    case State::EmergencyStopped: text = tr("EMERGENCY STOP: rig tripped"); colour = QStringLiteral("#b00020"); break;
    case State::Faulted: text = tr("Rig fault: the run was stopped"); colour = QStringLiteral("#b00020"); break;
    }
    m_status->setText(text);
    m_status->setStyleSheet(colour.isEmpty() ? QString()
                                             : QStringLiteral("font-weight: bold; color: %1;").arg(colour));
    m_detail->setText(detail);
    const bool connecting = state == State::Connecting;
    const bool connected = state == State::Connected || state == State::LinkLost || state == State::Faulted;
    const bool running = state == State::Running || state == State::EmergencyStopped;
    m_rig->setEnabled(!running && !connecting);
    m_serialBox->setEnabled(!running && !connecting);
    m_connect->setEnabled(!running && !connecting);
    m_start->setEnabled(connected && !running);
    m_stop->setEnabled(running);
    m_cancel->setVisible(connecting);
}

void RigDock::showStopAcknowledgement(const QString& text, bool warning)
{
    m_stopAcknowledgement->setText(text);
    m_stopAcknowledgement->setStyleSheet(warning ? QStringLiteral("font-weight: bold; color: #b00020;") : QString());
    m_stopAcknowledgement->setVisible(!text.isEmpty());
}

QString RigDock::stopAcknowledgementText() const { return m_stopAcknowledgement->text(); }

} // namespace posicast::ui
