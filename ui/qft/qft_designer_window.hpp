#pragma once
// The QFT designer: views and wiring of a DesignDocument (the design and its undo stack): plant and
// uncertainty editor, the spec and element tables (models over the document), the interactive Nichols
// chart, live margins from qft::evaluate (failing rows first), the classical margins of the nominal and
// the worst plant, prefilter fit, |S| and family step responses, automatic shaping of G and F off the GUI
// thread (progress, cancel, one undo step), measured plants imported from CSV.
// designApplied(G, F) hands a design to whoever runs the rig (after a confirmation when it fails a spec
// and a rig runs); showApplyResult() shows what became of it.

#include "core/qft/analysis.hpp"
#include "core/qft/evaluation.hpp"
#include "ui/qft/design_document.hpp"

#include <QMainWindow>

#include <atomic>
#include <functional>
#include <optional>
#include <vector>

class QCheckBox;
class QChart;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineSeries;
class QLineEdit;
class QProgressDialog;
class QSpinBox;
class QTabWidget;
class QThread;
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
    ~QftDesignerWindow() override;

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

    // The verdict on the design as it is (nullopt while the design cannot be evaluated).
    const std::optional<posicast::qft::Evaluation>& evaluation() const { return m_evaluation; }
    // One line naming the failing specs, worst first, with frequency and margin (empty when all pass).
    QString failingSummary() const;

    // Apply: with a rig running, a design that fails a spec is sent only after the user confirms.
    void applyToRig();
    void setRigRunning(bool running) { m_rigRunning = running; }
    // What became of the last Apply (the rig's owner says), shown in the designer's status line.
    void showApplyResult(bool applied, const QString& text);
    QString applyResultText() const;

    // Automatic shaping of G (the structure box's structure, from scratch or the current G) or of F, on
    // a worker thread with a progress dialog; the result is one undo step. Refused while one runs.
    bool startControllerShaping();
    bool startPrefilterShaping();
    bool isShaping() const { return m_shapingThread != nullptr; }
    void cancelShaping() { m_cancelShaping = true; }
    // The optimiser's budget for G [evaluations]: global stage and local refinement.
    void setShapingBudget(int globalEvaluations, int localEvaluations);

    // Reads each CSV (frequency [rad/s], magnitude [dB], phase [deg] per row) as one measured plant named
    // after its file, as one undo step; false and the reason in the status line if one cannot be read.
    bool importMeasuredPlants(const QStringList& paths);

signals:
    void designApplied(const posicast::qft::Controller& controller, const posicast::qft::Controller& prefilter);
    // An automatic shaping ended: applied (one undo step), or not (cancelled, failed), with the reason.
    void shapingFinished(bool applied, const QString& text);

private:
    void buildUi();
    void openFile();
    void saveFile();
    void onDocumentChanged(DesignDocument::Change change);

    void recomputeBounds();
    void recomputeLoop();
    void fillPlantEditor();
    void fillMargins(const posicast::qft::Evaluation& evaluation);
    void fillStabilityMargins();
    // The analysis charts are drawn when their tab is in front: an edit marks them stale.
    void refreshAnalysisTab(int index);
    void updatePrefilterChart(const std::vector<posicast::qft::CheckRow>& dense);
    void updateSensitivityChart(const std::vector<posicast::qft::CheckRow>& dense);
    void updateStepChart(double durationS);
    void importMeasuredFiles();
    void removeMeasuredPlant();
    // Runs shape() on a worker thread behind a progress dialog; back on the GUI thread a failure is shown
    // and finish is given the result (cancelled or not).
    template <typename Result>
    void runShaping(const QString& title, std::function<Result()> shape, std::function<void(const Result&)> finish);
    // Runs work on a worker thread behind the progress dialog; finish runs on the GUI thread after it.
    void startShapingThread(const QString& title, std::function<void()> work, std::function<void()> finish);
    // The end of an automatic shaping: text in the status bar for shownMs, and shapingFinished.
    void endShaping(bool applied, const QString& text, int shownMs);
    void reportShapingProgress(int percent, const QString& text);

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
    std::optional<posicast::qft::Evaluation> m_evaluation;
    std::optional<posicast::qft::FamilyMargins> m_familyMargins;
    std::vector<bool> m_staleTabs;
    bool m_rigRunning = false;
    int m_globalEvaluations = 30000;
    int m_localEvaluations = 6000;
    QThread* m_shapingThread = nullptr;
    std::atomic<bool> m_cancelShaping = false;
    QProgressDialog* m_progress = nullptr;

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
    QLabel* m_stabilityMargins = nullptr;
    QTabWidget* m_analysis = nullptr;
    QLineEdit* m_structure = nullptr;     // of G for automatic shaping
    QCheckBox* m_fromCurrent = nullptr;
    QSpinBox* m_prefilterOrder = nullptr; // -1: the lowest sufficient
    QTableWidget* m_measured = nullptr;
    QCheckBox* m_templatesBox = nullptr;
    QChart* m_prefilterChart = nullptr;
    QChart* m_stepChart = nullptr;
    QChart* m_sensitivityChart = nullptr;
    std::vector<QLineSeries*> m_sensitivitySeries;  // owned by m_sensitivityChart
    std::vector<QLineSeries*> m_prefilterSeries;  // owned by m_prefilterChart
    std::vector<QLineSeries*> m_stepSeries;       // owned by m_stepChart
    QLabel* m_summary = nullptr;
    QLabel* m_error = nullptr;
    QLabel* m_applyResult = nullptr;
};

} // namespace posicast::ui::qft

Q_DECLARE_METATYPE(posicast::qft::Controller)
