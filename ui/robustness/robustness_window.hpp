#pragma once
// Tools ▸ Robustness: how the shapers of the registry hold up over the rig's uncertain family
// (core/study, docs/robustness.md). A Monte-Carlo of the linearised closed loop over the rig file's
// uncertain parameters; the sensitivity curves of every shaper on the first mode with the family's spread
// of that mode shaded; a map of the chosen shaper's residual vibration over (frequency error, damping);
// histograms of each shaper's residual vibration over the samples; the recommendation (the shortest shaper
// whose p95 stays under V_tol). Each view exports as PNG or SVG.

#include "core/engine/experiment.hpp"
#include "core/study/robustness_study.hpp"

#include <QWidget>

#include <optional>

class QChart;
class QChartView;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QTabWidget;

namespace posicast::ui {

// The residual vibration of one shaper over frequency error x damping, drawn as an image with the family's
// spread as a box and the V_tol contour.
class VibrationMap : public QWidget {
    Q_OBJECT
public:
    explicit VibrationMap(QWidget* parent = nullptr);
    // sequence on omega_n (1 + e), e in [-0.5, 0.5], zeta in [0, 0.3]; the box: the family's spread of the mode.
    void setData(const control::ImpulseSequence& sequence, const control::Mode& nominal, double tolerableVibration,
                 double frequencyLow, double frequencyHigh, double dampingLow, double dampingHigh);
    QSize sizeHint() const override { return {640, 420}; }
    static constexpr double kMaxError = 0.5;   // frequency error shown, +- [-]
    static constexpr double kMaxDamping = 0.3; // zeta shown [-]

protected:
    void paintEvent(QPaintEvent*) override;

private:
    QImage m_image;
    QRectF m_box; // (error, zeta) of the family's spread
    double m_tolerance = 0.05;
    QString m_title;
};

class RobustnessWindow : public QWidget {
    Q_OBJECT
public:
    explicit RobustnessWindow(QWidget* parent = nullptr);

    // Runs the study on the rig (a built-in name or a file) with the window's samples, seed and V_tol.
    void runStudy();
    void setRig(const QString& rigName);
    void setSamples(int samples);

    // The current view as a PNG or SVG file; false (and a message) when it cannot be written.
    bool exportView(const QString& path);

    const std::optional<study::StudyResult>& result() const { return m_result; }
    QTabWidget* views() const { return m_tabs; }
    QChart* sensitivityChart() const { return m_sensitivity; }
    QChart* histogramChart() const { return m_histogram; }
    QComboBox* mapShaper() const { return m_mapShaper; }
    QLabel* recommendation() const { return m_recommendation; }

private:
    void showSensitivity();
    void showHistograms();
    void showMap();
    void exportAs(const char* suffix);

    QComboBox* m_rig;
    QSpinBox* m_samples;
    QSpinBox* m_seed;
    QDoubleSpinBox* m_tolerance;
    QTabWidget* m_tabs;
    QChart* m_sensitivity;
    QChartView* m_sensitivityView;
    QChart* m_histogram;
    QChartView* m_histogramView;
    VibrationMap* m_map;
    QComboBox* m_mapShaper;
    QLabel* m_recommendation;
    QLabel* m_status;
    std::optional<study::StudyResult> m_result;
};

} // namespace posicast::ui
