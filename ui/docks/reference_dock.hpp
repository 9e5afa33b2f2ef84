#pragma once
// Reference dock: the knob that stands for the operator's potentiometer (seed 000 §5, seed 001), step
// buttons, and the reference programs (steps, square wave, set points, and the excitations: sine sweep,
// multisine, pulse train) a run starts with, with an excitation's progress.

#include "core/engine/experiment.hpp"

#include <QDockWidget>

#include <utility>
#include <vector>

class QComboBox;
class QDial;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QProgressBar;
class QStackedWidget;
class QTimer;

namespace posicast::ui {

// A reference program as the dock describes it; the window turns it into the engine's ReferenceProgram.
struct ReferenceProgramChoice {
    enum class Kind { Knob, Steps, SquareWave, SetPoints, Sweep, Multisine, Pulses };
    Kind kind = Kind::Knob;
    double stepSize = 0.5;          // Steps: levels 0, +s, 0, -s, ... (rig units)
    double intervalS = 4.0;         // Steps [s]
    double amplitude = 0.5;         // SquareWave
    bool symmetric = false;         // SquareWave: -A <-> +A; otherwise 0 <-> A
    double periodS = 8.0;           // SquareWave [s]
    std::vector<std::pair<double, double>> setPoints;   // SetPoints: (time [s], value)
    // Sweep, Multisine, Pulses: band, amplitude, duration, pulse width and period (kind and offset are the
    // program's: toReferenceProgram sets them).
    ident::ExcitationSettings excitation;

    // As the engine runs it: steps, square waves and excitations begin 1 s after the start (or the change),
    // from initial; an excitation swings about initial (a change mid-run: about the r then commanded).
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
    // The excitation page's fields (band, amplitude, duration, pulse width and period; kind and offset unused).
    void setExcitation(const ident::ExcitationSettings& excitation);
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
    // The program the run started with, or changed to, at run time tS: an excitation's progress is shown
    // from it (showRunTime) until the run ends or another program takes over.
    void followProgram(const engine::ReferenceProgram& program, double tS);
    void showRunTime(double tS);
    QProgressBar* excitationProgress() const { return m_excitationProgress; }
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
    void showProgramPage();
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
    QDoubleSpinBox* m_excitationFrom;
    QDoubleSpinBox* m_excitationTo;
    QDoubleSpinBox* m_excitationAmplitude;
    QDoubleSpinBox* m_excitationDuration;
    QDoubleSpinBox* m_pulseWidth;
    QDoubleSpinBox* m_pulsePeriod;
    QFormLayout* m_excitationForm = nullptr;
    QProgressBar* m_excitationProgress;
    double m_excitationBeginS = 0.0;    // run time the followed excitation begins [s]
    double m_excitationLengthS = 0.0;   // its duration [s]; 0: no excitation followed
    QLabel* m_programStatus;
    QTimer* m_programEdits;
    bool m_running = false;
    double m_min = -1.0;
    double m_max = 1.0;
    QString m_unit;
    bool m_silent = false;
};

} // namespace posicast::ui
