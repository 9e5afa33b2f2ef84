#pragma once
// Tools ▸ Calibrate: identify the connected rig and take the shaper it calls for (docs/identification.md).
// The excitation (sweep, multisine or pulses over a band, with a duration and an amplitude; defaults per
// rig) runs as an ordinary run of the Workbench with the shaper off, so Stop, the emergency stop (F12) and
// closing this window end it as they end any run and leave the rig safe. Its frames (reference r_shaped in,
// acceleration out) are identified off the GUI thread by core/ident (Welch H1, modal fit, ranking); the
// window shows the measured response (or the acceleration PSD) with the fitted model, what every ranked
// shaper leaves of it, the coherence and the modes marked, the modes with their uncertainties (beside the
// model's, for a simulated rig), and the ranked shapers. "Use recommended shaper" hands the chosen candidate
// to the Shaping dock; the result exports as JSON (the schema of posicast-cli calibrate --json) and the
// graph as PNG or SVG. A recorded calibration keeps its excitation (core/storage/calibration_session.hpp)
// and re-opens from the window's list or the session browser over its own band.

#include "core/engine/frame.hpp"
#include "core/ident/excitation.hpp"
#include "core/ident/identification.hpp"

#include <QPointer>
#include <QWidget>

#include <memory>
#include <optional>
#include <thread>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace posicast::ui {

class FrfPlot;
class Workbench;

class CalibrateWindow : public QWidget {
    Q_OBJECT
public:
    enum class Phase { Idle, Exciting, Identifying };

    explicit CalibrateWindow(Workbench* workbench, QWidget* parent = nullptr);
    ~CalibrateWindow() override;

    // The excitation the next calibration runs (the controls' values).
    ident::ExcitationSettings excitation() const;
    void setExcitation(const ident::ExcitationSettings& settings);
    void setMaxModes(int modes);

    // Starts the excitation on the connected rig; false (and the status says why) when it cannot.
    bool runCalibration();
    // Identifies a recorded session (r_shaped to acc) of libraryPath (empty: the workbench's library), off
    // the GUI thread: a calibration that kept its excitation over its own band and samples (the controls
    // then show that excitation), any other session over the controls' band. false (and the status says
    // why) when a calibration is under way.
    bool identifySession(std::int64_t sessionId, const QString& libraryPath = QString());
    // Re-reads the list of recorded calibrations from the workbench's library.
    void refreshCalibrations();
    // Ends a calibration in progress: the run is stopped (the rig tripped, as by Stop), nothing identified.
    void cancel();
    Phase phase() const { return m_phase; }

    const std::optional<ident::Identification>& result() const { return m_result; }
    // The result as calibrate --json writes it, through the atomic write; false (and the status) on failure.
    bool exportJson(const QString& path);
    bool saveGraph(const QString& path);   // PNG or SVG by the suffix

    FrfPlot* plot() const { return m_plot; }
    QTableWidget* modesTable() const { return m_modes; }
    QTableWidget* rankingTable() const { return m_ranking; }
    QProgressBar* progressBar() const { return m_progress; }
    QPushButton* runButton() const { return m_run; }
    QPushButton* cancelButton() const { return m_cancel; }
    QPushButton* useShaperButton() const { return m_useShaper; }
    QPushButton* identifySessionButton() const { return m_identifySession; }
    QComboBox* calibrationList() const { return m_calibrations; }   // item data: the session id
    QPushButton* openCalibrationButton() const { return m_openCalibration; }
    QCheckBox* allShapersBox() const { return m_allShapers; }
    QComboBox* graphMagnitudeBox() const { return m_graphMagnitude; }
    QLabel* statusLabel() const { return m_status; }

signals:
    // "Use recommended shaper": the candidate (method, modes, V_tol) for the Shaping dock.
    void shaperChosen(const posicast::ident::ShaperCandidate& candidate);
    void calibrationFinished(bool identified);

protected:
    void closeEvent(QCloseEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    struct Job;

    void showRig();
    void applyRigDefaults();
    void collect(const std::vector<engine::Frame>& frames);
    // How an abandoned calibration leaves the run: stopped now, stopped from the event loop (from inside the
    // workbench's frame delivery), or as it is (the rig already went safe by itself).
    enum class RunEnd { StopNow, StopSoon, LeaveIt };
    void abandon(const QString& why, RunEnd end);
    void stopRunSoon();
    void startIdentification(std::shared_ptr<Job> job);
    void resetResult();
    void finishIdentification(const std::shared_ptr<Job>& job);
    void showResult();
    void showSelectedShaper();
    void setPhase(Phase phase);
    void exportJsonAs();
    void saveGraphAs();

    QPointer<Workbench> m_workbench;
    Phase m_phase = Phase::Idle;
    QString m_defaultsFor;              // the rig the controls' defaults were set for
    ident::ExcitationSettings m_running;   // the excitation of the calibration under way or shown
    QString m_rigName;                  // of that calibration
    double m_sampleRateHz = 0.0;
    std::size_t m_samples = 0;          // the excitation's length [samples]
    int m_inputIndex = -1, m_outputIndex = -1;
    std::uint64_t m_firstTick = 0;
    std::vector<double> m_input, m_output;
    std::vector<control::Mode> m_modelModes;   // the simulated rig's model, for comparison
    QString m_responseUnit;             // of |H|: the acceleration's unit per the reference's
    QString m_outputUnit;               // the acceleration's
    std::shared_ptr<Job> m_job;
    std::thread m_thread;
    std::optional<ident::Identification> m_result;

    QLabel* m_rig;
    QComboBox* m_kind;
    QDoubleSpinBox* m_from;
    QDoubleSpinBox* m_to;
    QDoubleSpinBox* m_duration;
    QDoubleSpinBox* m_amplitude;
    QSpinBox* m_maxModes;
    QCheckBox* m_record;
    QComboBox* m_calibrations;
    QPushButton* m_openCalibration;
    QSpinBox* m_session;
    QPushButton* m_identifySession;
    QPushButton* m_run;
    QPushButton* m_cancel;
    QProgressBar* m_progress;
    QLabel* m_status;
    FrfPlot* m_plot;
    QTableWidget* m_modes;
    QTableWidget* m_ranking;
    QPushButton* m_useShaper;
    QPushButton* m_export;
    QPushButton* m_saveGraph;
    QCheckBox* m_allShapers;
    QComboBox* m_graphMagnitude;
    QLabel* m_summary;
};

} // namespace posicast::ui
