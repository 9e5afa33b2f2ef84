#pragma once
// Shaping dock: the method, the large shaper on/off toggle (F2), adaptive tuning (on/off, freeze, reset,
// postpone), live readouts of the estimates (A, B, omega_n, zeta, T, K1), manual mode entry, and the
// shaper's impulse sequence and sensitivity curve with the estimated mode marked.

#include "core/control/shaper_registry.hpp"

#include <QDockWidget>
#include <QPointF>

#include <array>
#include <vector>

class QCheckBox;
class QChart;
class QChartView;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineSeries;
class QPushButton;
class QScatterSeries;
class QSpinBox;
class QValueAxis;

namespace posicast::ui {

// One residual-vibration curve for the sensitivity view: V [-] against omega [rad/s].
struct SensitivityCurve {
    QString name;
    std::vector<QPointF> points;
};

struct ModeEntry {
    double naturalFrequencyRadS = 0.0;   // omega_n [rad/s]
    double damping = 0.0;                // zeta
};

class ShapingDock : public QDockWidget {
    Q_OBJECT
public:
    static constexpr int kMaxModes = 4;

    struct Estimates {
        double a = 1.0, b = 0.0;          // seed 000 Eq. 13
        double naturalFrequencyRadS = 0.0, damping = 0.0;
        double delayS = 0.0, gainK1 = 1.0;   // seed 000 Eq. 18
    };

    explicit ShapingDock(QWidget* parent = nullptr);

    // The methods of control's shaper registry, listed in its order.
    control::ShaperMethod method() const;
    void setMethod(control::ShaperMethod method);
    double eiTolerance() const;           // tolerable residual vibration V (fraction)
    void setEiTolerance(double fraction);
    // The modes entered (enabled rows): an impulse method shapes all of them (multi-mode), the first is
    // the one adaptation re-tunes; pole/zero cancellation uses the first.
    std::vector<ModeEntry> modes() const;
    void setModes(const std::vector<ModeEntry>& modes);

    bool shaperOn() const;
    bool adaptiveOn() const;
    bool frozen() const;
    double postponeS() const;

    // Live values, at the UI's refresh rate.
    void showEstimates(const Estimates& e);
    QString readoutText() const;          // "A = ..." one a line (tests)

    // The running shaper: its impulses (time [s], amplitude) and the sensitivity view: curves[0] is the
    // shaper in use, the others drawn lighter for comparison (omega [rad/s] to above the highest mode,
    // residual vibration V), the modes it shapes marked, the tolerable vibration V as a line, the
    // current estimate marked.
    void showShaper(const std::vector<QPointF>& impulses, const std::vector<SensitivityCurve>& curves,
                    const std::vector<double>& modeFrequenciesRadS, double toleranceV, double estimatedFrequencyRadS);
    // What runs and why, in words (the design in use, adaptation's outcome); warning: drawn as one.
    void showInUse(const QString& text, bool warning);
    QString inUseText() const;
    // A shaper that is not an impulse sequence (off, pole/zero cancellation): empty charts that say why.
    void showNoSequence(const QString& why);
    std::size_t impulsesShown() const { return m_impulseCount; }

    QPushButton* toggleButton() const { return m_toggle; }

public slots:
    void setShaperOn(bool on);            // reflects the state without emitting
    void setAdaptiveOn(bool on);

signals:
    void shaperToggled(bool on);
    void shaperDesignRequested();          // method, tolerance or modes changed: design and send
    void adaptiveToggled(bool on);
    void freezeToggled(bool frozen);
    void resetRequested();
    void postponeRequested(double seconds);
    void robustnessRequested();           // open Tools > Robustness (the shapers over the rig's family)

private:
    void updateToggleText();
    void updateModeRows();
    void markEstimate(double estimatedFrequencyRadS);

    QPushButton* m_toggle;
    QComboBox* m_method;
    QDoubleSpinBox* m_eiTolerance;
    QCheckBox* m_adaptive;
    QCheckBox* m_freeze;
    QDoubleSpinBox* m_postpone;
    std::array<QLabel*, 6> m_readouts{};
    QSpinBox* m_modeCount;
    std::array<QDoubleSpinBox*, kMaxModes> m_modeFrequency{};
    std::array<QDoubleSpinBox*, kMaxModes> m_modeDamping{};
    QPushButton* m_useEstimate;
    Estimates m_last;

    QChart* m_impulseChart;
    QLineSeries* m_stems;
    QScatterSeries* m_tips;
    QValueAxis* m_impulseTime;
    QValueAxis* m_impulseAmplitude;
    QChart* m_sensitivityChart;
    QLineSeries* m_sensitivity;
    QLineSeries* m_estimateMarker;
    QLineSeries* m_toleranceLine;
    QLineSeries* m_modeMarkers;
    std::vector<QLineSeries*> m_comparisons;
    QValueAxis* m_sensitivityFrequency;
    QValueAxis* m_sensitivityHz;
    QLabel* m_inUse;
    QValueAxis* m_sensitivityLevel;
    std::vector<QPointF> m_sensitivityPoints;
    std::size_t m_impulseCount = 0;
};

} // namespace posicast::ui
