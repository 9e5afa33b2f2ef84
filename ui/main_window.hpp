#pragma once
// The main window: wiring and views of the Workbench (ui/workbench), which owns the rig, the engine's
// real-time worker, the recorder and the serial connection. The window turns the docks' controls into
// Workbench calls and engine commands, and draws the frames the Workbench drains (40 Hz, never per sample)
// into the live plots and the readouts.

#include "core/engine/commands.hpp"
#include "ui/docks/rig_dock.hpp"
#include "ui/workbench/workbench.hpp"

#include <QElapsedTimer>
#include <QMainWindow>
#include <QPointer>

#include <optional>
#include <vector>

class QAction;
class QLabel;
class QMenu;

namespace posicast::qft {
class Controller;
}
namespace posicast::ident {
struct ShaperCandidate;
}

namespace posicast::ui {

class CalibrateWindow;
class RobustnessWindow;

namespace qft {
class QftDesignerWindow;
}
class LivePlots;
class MessageBanner;
class RecordingDetailsBar;
class ReferenceDock;
class SessionBrowser;
class ShapingDock;
class StatsDock;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // What the window is a view of: the rig, the run, the recording.
    Workbench* workbench() const { return m_workbench; }
    // For tests, the workbench's: the running (or last) engine, what was received, the recording (if any).
    engine::Engine* engine() const { return m_workbench->engine(); }
    std::uint64_t framesReceived() const { return m_workbench->framesReceived(); }
    const engine::Frame& lastFrame() const { return m_workbench->lastFrame(); }
    std::optional<std::uint64_t> emergencyStopTick() const { return m_workbench->emergencyStopTick(); }
    const storage::Recorder* recorder() const { return m_workbench->recorder(); }
    LivePlots* livePlots() const { return m_plots; }
    RigDock* rigDock() const { return m_rigDock; }
    ShapingDock* shapingDock() const { return m_shapingDock; }
    ReferenceDock* referenceDock() const { return m_referenceDock; }
    StatsDock* statsDock() const { return m_statsDock; }
    MessageBanner* banner() const { return m_banner; }
    qft::QftDesignerWindow* qftDesigner() const;
    SessionBrowser* sessionBrowser() const;   // the one browser window, while open
    CalibrateWindow* calibrateWindow() const;   // the one Calibrate window, while open
    QLabel* recordingIndicator() const { return m_recIndicator; }
    RecordingDetailsBar* recordingDetails() const { return m_recordingDetails; }
    // The session library the Record action writes to and Sessions > Browse opens (the application-data
    // folder unless set); tests point it elsewhere.
    void setSessionLibrary(const QString& path) { m_workbench->setSessionLibrary(path); }
    QString sessionLibrary() const { return m_workbench->sessionLibrary(); }

public slots:
    // A simulation connects at once (true when it did); a serial rig connects off the GUI thread: true
    // means the attempt is under way (the Rig dock shows it, with Cancel).
    bool connectRig(posicast::ui::RigDock::RigChoice choice);
    // Starts a run from the docks' settings; true when it runs or will once a serial rig has answered.
    bool startRun();
    void stopRun();
    void emergencyStop();
    // File > Quit (Ctrl+Q), as closing this window: every tool window closes, the run ends with the rig
    // tripped, and the window closes once a serial rig's STOP acknowledgement is known (closeEvent); the
    // application then exits (no window is left).
    void quit();
    // SIGTERM or SIGINT: the recording (if any) notes the signal, then as quit() with the rig tripped
    // for kTripSignal.
    void quitOnSignal(int signalNumber, const QString& signalName);
    void toggleShaper(bool on);
    void refresh();   // drain the frames now (the workbench's refresh timer does it 40 times a second)
    void showAbout();
    void openQftDesigner();
    void openRobustness();
    void openCalibrate();
    // A calibration's shaper into the Shaping dock (method, modes, V_tol; adaptive off), designed and sent
    // as the dock's own changes are.
    void useCalibratedShaper(const posicast::ident::ShaperCandidate& candidate);
    void openSessionBrowser();
    void openLabBrowser();
    // Sends the designer's G and F to the running rig's outer loop (Tustin at the rig's rate).
    void applyLoopDesign(const posicast::qft::Controller& controller, const posicast::qft::Controller& prefilter);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void createDocks();
    void createActions();
    void createMenus();
    void restoreSettings();
    void saveSettings() const;
    void resetLayout();

    void connectWorkbench();
    std::optional<engine::ExperimentConfig> experimentFromControls();
    rig::SerialRigOptions serialOptions() const;
    bool post(const engine::Command& command) { return m_workbench->post(command); }
    engine::ShaperSpec shaperSpecFromDock() const;   // the Shaping dock's method, modes and EI tolerance
    void sendShaperDesign();
    void showShaperDesign(const engine::Command& setShaper);
    void updateInUse();
    void showConnectedRig();
    void changeProgram();   // the Reference dock's program, changed during a run, from the next tick
    void showRunStart();
    void showRunEnd();
    void markEvent(std::uint64_t tick, Workbench::RunEvent kind, const QString& text);
    void showRecordingState();
    void showDelayedInputPlot();
    void showFrames(const std::vector<engine::Frame>& frames);
    void showWorkbenchState(Workbench::State state, const QString& detail);
    void updateAdaptiveDisplay();
    void showError(const QString& text);
    void closeToolWindows();
    void showStopAcknowledgement(Workbench::StopAcknowledgement state, const QString& text);
    void showEmergencyStopBanner();

    Workbench* m_workbench = nullptr;
    QPointer<qft::QftDesignerWindow> m_qftDesigner;
    QPointer<SessionBrowser> m_sessionBrowser;
    QPointer<RobustnessWindow> m_robustness;
    QPointer<CalibrateWindow> m_calibrate;
    int m_batchesShown = 0;
    double m_displayedDesignFrequency = 0.0;   // [rad/s] mode the shown impulse sequence was designed for
    double m_displayedDesignDamping = 0.0;
    engine::Command m_shownDesign;   // the SetShaper the Shaping dock shows
    engine::Command m_sentDesign;    // the last SetShaper the worker was given (what adaptive off returns to)
    QString m_designText;            // that design in words
    QElapsedTimer m_retunedDesignShown;   // since the last redraw of a design retuned by adaptation

    // Widgets
    LivePlots* m_plots = nullptr;
    MessageBanner* m_banner = nullptr;
    RecordingDetailsBar* m_recordingDetails = nullptr;
    RigDock* m_rigDock = nullptr;
    ShapingDock* m_shapingDock = nullptr;
    ReferenceDock* m_referenceDock = nullptr;
    StatsDock* m_statsDock = nullptr;
    QMenu* m_viewMenu = nullptr;
    QAction* m_actConnect = nullptr;
    QAction* m_actStart = nullptr;
    QAction* m_actStop = nullptr;
    QAction* m_actShaper = nullptr;
    QAction* m_actEmergency = nullptr;
    QAction* m_actRecord = nullptr;
    QAction* m_actRecordEvery = nullptr;
    QAction* m_actLive = nullptr;
    QLabel* m_recIndicator = nullptr;
    QByteArray m_defaultState;   // the layout as built, for View > Reset layout
    bool m_emergencyBannerShown = false;
    const char* m_closeReason = Workbench::kTripShutDown;   // why closing trips the rig
    bool m_closeWhenAcknowledged = false;   // a close waits for a serial rig's STOP acknowledgement
};

} // namespace posicast::ui
