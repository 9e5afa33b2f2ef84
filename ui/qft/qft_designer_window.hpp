#pragma once
// The QFT designer: views and wiring of a DesignDocument (the design and its undo stack): plant and
// uncertainty editor, the spec and element tables (models over the document), the interactive Nichols
// chart, live margins from qft::evaluate, prefilter fit, |S| and family step responses.
// designApplied(G, F) hands a finished design to whoever runs the rig.

#include "core/qft/evaluation.hpp"
#include "ui/qft/design_document.hpp"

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
class QTableView;
class QTableWidget;

namespace posicast::ui::qft {

class ElementTableModel;
class NicholsChart;
class SpecTableModel;

class QftDesignerWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit QftDesignerWindow(QWidget* parent = nullptr);

    const posicast::qft::Design& design() const { return m_document->design(); }
    DesignDocument* document() const { return m_document; }
    ElementTableModel* elementModel() const { return m_elementModel; }
    SpecTableModel* specModel() const { return m_specModel; }
    // Replaces the design (validated first, one undo step); false and a message in the status line when
    // it is bad.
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
    void onDocumentChanged(DesignDocument::Change change);

    void recomputeBounds();
    void recomputeLoop();
    void fillPlantEditor();
    void fillMargins(const posicast::qft::Evaluation& evaluation);
    void updatePrefilterChart(const std::vector<posicast::qft::CheckRow>& dense);
    void updateSensitivityChart(const std::vector<posicast::qft::CheckRow>& dense);
    void updateStepChart(double durationS);

    void onPlantEdited();
    void addElement();
    void addElementTo(int target, posicast::qft::ElementKind kind, double omegaRadPerSec);
    void removeElement();
    void addSpec();
    void removeSpec();
    void onChartDragged(double deltaDb, double deltaPhaseDeg);
    void showError(const QString& message);

    DesignDocument* m_document = nullptr;
    ElementTableModel* m_elementModel = nullptr;
    SpecTableModel* m_specModel = nullptr;
    std::vector<posicast::qft::FrequencyBounds> m_bounds;
    bool m_filling = false;        // the plant editor is being filled: its change signals are not edits
    bool m_editingPlant = false;   // the plant editor's own edit is being applied
    double m_lastUpdateMs = 0.0;
    double m_lastUpdateCpuMs = 0.0;

    NicholsChart* m_chart = nullptr;
    QComboBox* m_target = nullptr;       // G or F
    QComboBox* m_newElement = nullptr;
    QTableView* m_elements = nullptr;
    QTableView* m_specs = nullptr;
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
