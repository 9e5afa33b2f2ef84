#pragma once
// Reference dock: the knob that stands for the operator's potentiometer (seed 000 §5, seed 001), step
// buttons, and the reference programs (steps, square wave, set points) a run starts with.

#include "core/engine/experiment.hpp"

#include <QDockWidget>

#include <utility>
#include <vector>

class QComboBox;
class QDial;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QStackedWidget;
class QTimer;

namespace posicast::ui {

// A reference program as the dock describes it; the window turns it into the engine's ReferenceProgram.
struct ReferenceProgramChoice {
    enum class Kind { Knob, Steps, SquareWave, SetPoints };
    Kind kind = Kind::Knob;
    double stepSize = 0.5;          // Steps: levels 0, +s, 0, -s, ... (rig units)
    double intervalS = 4.0;         // Steps [s]
    double amplitude = 0.5;         // SquareWave
    bool symmetric = false;         // SquareWave: -A <-> +A; otherwise 0 <-> A
    double periodS = 8.0;           // SquareWave [s]
    std::vector<std::pair<double, double>> setPoints;   // SetPoints: (time [s], value)

    // As the engine runs it: steps and square waves begin 1 s after the start (or the change), from initial.
    engine::ReferenceProgram toReferenceProgram(double initial) const;
};

class ReferenceDock : public QDockWidget {
    Q_OBJECT
public:
    explicit ReferenceDock(QWidget* parent = nullptr);

    // The range the knob spans and the unit of the rig's position ("rad", "m").
    void setRange(double minimum, double maximum, const QString& unit);
    double knobValue() const;
    ReferenceProgramChoice::Kind programKind() const;
    void setProgramKind(ReferenceProgramChoice::Kind kind);
    void setSetPointsText(const QString& text);
    // The program chosen; false (and error says what is wrong, naming the entry) if it cannot run.
    bool program(ReferenceProgramChoice& out, QString& error) const;
    // Parses set points "t:v, t:v, ..." (times [s] ascending); false and error naming the bad entry.
    static bool parseSetPoints(const QString& text, std::vector<std::pair<double, double>>& out, QString& error);

    QDial* knob() const { return m_knob; }

    // The r the rig is given now (the knob's or the program's), in the readout; the knob follows it unless
    // the operator is turning it.
    void showCommandedReference(double r);
    // A run is on: a program change is sent (programChanged) and applied from the next tick.
    void setRunning(bool running);
    // What became of the last change made during the run: applied (at run time tS), or why not.
    void showProgramApplied(double tS);
    void showProgramRefused(const QString& why);
    QLabel* programStatus() const { return m_programStatus; }

public slots:
    void setKnobValue(double value);   // moves the knob without sending a reference

signals:
    void referenceSet(double value);   // the operator moved the knob or pressed a step button
    void programResumed();             // hand r back to the program
    // During a run, the program or one of its settings was changed (edits are gathered for a moment, so
    // that typing 10 sends 10, not 1 and then 10): the window sends the new program to the worker.
    void programChanged();

private:
    void updateKnobLabel();
    void showReadout(double r);
    void programEdited();
    int toKnob(double value) const;
    double fromKnob(int position) const;

    QDial* m_knob;
    QLabel* m_knobValue;
    QDoubleSpinBox* m_stepSize;
    QComboBox* m_program;
    QStackedWidget* m_programPages;
    QDoubleSpinBox* m_stepsInterval;
    QDoubleSpinBox* m_squareAmplitude;
    QDoubleSpinBox* m_squarePeriod;
    QLineEdit* m_setPoints;
    QComboBox* m_squareShape;
    QLabel* m_programStatus;
    QTimer* m_programEdits;
    bool m_running = false;
    double m_min = -1.0;
    double m_max = 1.0;
    QString m_unit;
    bool m_silent = false;
};

} // namespace posicast::ui
