#pragma once
// The QFT designer: plant and uncertainty editor, spec table, the interactive Nichols chart, the
// controller/prefilter element tables, live margins, prefilter fit, |S| and family step responses.
// designApplied(G, F) hands a finished design to whoever runs the rig.

#include "core/qft/analysis.hpp"

#include <QMainWindow>

#include <vector>

class QCheckBox;
class QChart;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineSeries;
class QLineEdit;
class QSpinBox;
class QTableWidget;
class QTableWidgetItem;

namespace posicast::ui::qft {

class NicholsChart;

class QftDesignerWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit QftDesignerWindow(QWidget* parent = nullptr);

    const posicast::qft::Design& design() const { return m_design; }
    // Replaces the design (validated first); false and a message in the status line when it is bad.
    bool setDesign(const posicast::qft::Design& design);
    // "builtin:NAME" or a JSON file; false and a message when it cannot be loaded.
    bool loadDesignFrom(const QString& source);
    bool saveDesignTo(const QString& path);
    // Wall-clock and CPU time of the last redraw after an edit (loop, margins, checks, plots) [ms].
    double lastUpdateMs() const { return m_lastUpdateMs; }
    double lastUpdateCpuMs() const { return m_lastUpdateCpuMs; }
    NicholsChart* chart() const { return m_chart; }
    // Adds an element of G at omega [rad/s] (what the chart's right-click menu does) and selects it.
    void addElementAt(posicast::qft::ElementKind kind, double omegaRadPerSec);

signals:
    void designApplied(const posicast::qft::Controller& controller, const posicast::qft::Controller& prefilter);

private:
    void buildUi();
    void openFile();
    void saveFile();
    void undo();
    void redo();
    void remember();  // the current design onto the undo stack, before an edit
    bool tryEdit(const posicast::qft::Design& edited, bool boundsChange);

    void recomputeBounds();
    void recomputeLoop();
    void fillElementTable();
    void fillSpecTable();
    void fillPlantEditor();
    void fillMargins(const std::vector<posicast::qft::CheckRow>& rows,
                     const std::vector<posicast::qft::BoundMargin>& margins,
                     const std::vector<posicast::qft::CheckRow>& dense);
    void updatePrefilterChart(const std::vector<posicast::qft::CheckRow>& dense);
    void updateSensitivityChart(const std::vector<posicast::qft::CheckRow>& dense);
    void updateStepChart(double durationS);

    posicast::qft::Controller& editedController(posicast::qft::Design& d) const;
    void onElementEdited(QTableWidgetItem* item);
    void onSpecEdited(QTableWidgetItem* item);
    void onPlantEdited();
    void addElement();
    void addElementTo(int target, posicast::qft::ElementKind kind, double omegaRadPerSec);
    void removeElement();
    void addSpec();
    void removeSpec();
    void onChartDragged(double deltaDb, double deltaPhaseDeg);
    void showError(const QString& message);

    posicast::qft::Design m_design;
    std::vector<posicast::qft::FrequencyBounds> m_bounds;
    std::vector<posicast::qft::Design> m_undo;
    std::vector<posicast::qft::Design> m_redo;
    bool m_filling = false;        // tables are being filled: their change signals are not edits
    bool m_dragRemembered = false; // one undo step per drag
    double m_lastUpdateMs = 0.0;
    double m_lastUpdateCpuMs = 0.0;

    NicholsChart* m_chart = nullptr;
    QComboBox* m_target = nullptr;       // G or F
    QComboBox* m_newElement = nullptr;
    QTableWidget* m_elements = nullptr;
    QTableWidget* m_specs = nullptr;
    QComboBox* m_newSpec = nullptr;
    QTableWidget* m_parameters = nullptr;
    QLineEdit* m_numerator = nullptr;
    QLineEdit* m_denominator = nullptr;
    QLineEdit* m_frequencies = nullptr;
    QSpinBox* m_points = nullptr;
    QCheckBox* m_interior = nullptr;
    QDoubleSpinBox* m_phaseStep = nullptr;
    QTableWidget* m_margins = nullptr;
    QChart* m_prefilterChart = nullptr;
    QChart* m_stepChart = nullptr;
    QChart* m_sensitivityChart = nullptr;
    std::vector<QLineSeries*> m_sensitivitySeries;  // owned by m_sensitivityChart
    std::vector<QLineSeries*> m_prefilterSeries;  // owned by m_prefilterChart
    std::vector<QLineSeries*> m_stepSeries;       // owned by m_stepChart
    QLabel* m_summary = nullptr;
    QLabel* m_error = nullptr;
};

} // namespace posicast::ui::qft

Q_DECLARE_METATYPE(posicast::qft::Controller)
