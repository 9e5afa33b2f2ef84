#pragma once
// The live workbench: the engine's real-time worker runs the chosen rig; the window drains its frames on a
// refresh timer (40 Hz, never per sample) into the live plots and the readouts, and turns the docks'
// controls into engine commands that take effect at the next tick boundary.

#include "core/engine/engine.hpp"
#include "core/engine/experiment.hpp"
#include "core/rig/serial_rig.hpp"
#include "core/storage/recorder.hpp"
#include "ui/docks/rig_dock.hpp"

#include <QMainWindow>
#include <QPointer>

#include <memory>
#include <optional>

class QAction;
class QMenu;
class QTimer;

namespace posicast::qft {
class Controller;
}

namespace posicast::ui {

namespace qft {
class QftDesignerWindow;
}
class LivePlots;
class MessageBanner;
class ReferenceDock;
class ShapingDock;
class StatsDock;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    static constexpr int kRefreshIntervalMs = 25;   // 40 Hz redraw

    // For tests: the running engine (null when stopped), what was received, the recording (if any).
    engine::Engine* engine() const { return m_engine.get(); }
    std::uint64_t framesReceived() const { return m_framesReceived; }
    const engine::Frame& lastFrame() const { return m_lastFrame; }
    // The tick of the first frame that carried the emergency stop flag, once one has arrived.
    std::optional<std::uint64_t> emergencyStopTick() const { return m_emergencyStopTick; }
    LivePlots* livePlots() const { return m_plots; }
    RigDock* rigDock() const { return m_rigDock; }
    ShapingDock* shapingDock() const { return m_shapingDock; }
    ReferenceDock* referenceDock() const { return m_referenceDock; }
    StatsDock* statsDock() const { return m_statsDock; }
    MessageBanner* banner() const { return m_banner; }
    const storage::Recorder* recorder() const { return m_recorder.get(); }
    qft::QftDesignerWindow* qftDesigner() const;
    // The session library the Record action writes to and Sessions > Browse opens (the setting
    // storage/databasePath, else the application-data folder); tests point it elsewhere.
    void setSessionLibrary(const QString& path) { m_sessionLibrary = path; }
    QString sessionLibrary() const { return m_sessionLibrary; }

public slots:
    bool connectRig(posicast::ui::RigDock::RigChoice choice);
    bool startRun();
    void stopRun();
    void emergencyStop();
    void toggleShaper(bool on);
    void refresh();   // drain the frames, update plots and readouts (the refresh timer's slot)
    void showAbout();
    void openQftDesigner();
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

    engine::ExperimentConfig experimentFromControls(QString& error) const;
    bool post(const engine::Command& command);
    void sendShaperDesign();
    void showShaperDesign(const engine::Command& setShaper);
    void updateAdaptiveDisplay();
    void updateStatistics();
    void showError(const QString& text);
    void setRunning(bool running);
    void startRecording(const engine::ExperimentConfig& experiment);
    void finishRecording();

    // Engine and rig
    std::optional<engine::RigConfig> m_rigConfig;
    // A serial rig, connected and waiting for Start (which hands it to the Pipeline), and the one the
    // running (or last) engine drives, to name its fault. A run uses the rig up: the next Start reconnects.
    std::unique_ptr<rig::SerialRig> m_serialRig;
    rig::SerialRig* m_drivenSerialRig = nullptr;
    std::unique_ptr<engine::Engine> m_engine;
    std::unique_ptr<storage::Recorder> m_recorder;
    QString m_sessionLibrary;
    QPointer<qft::QftDesignerWindow> m_qftDesigner;
    bool m_emergencyStopped = false;
    bool m_faultReported = false;
    std::optional<std::uint64_t> m_emergencyStopTick;
    std::optional<std::uint64_t> m_resumeAdaptationAtTick;   // "Postpone" pressed: adaptation back on then
    engine::Frame m_lastFrame;
    std::uint64_t m_framesReceived = 0;
    int m_refreshCount = 0;
    double m_displayedDesignFrequency = 0.0;   // [rad/s] mode the shown impulse sequence was designed for
    double m_displayedDesignDamping = 0.0;

    // Widgets
    LivePlots* m_plots = nullptr;
    MessageBanner* m_banner = nullptr;
    RigDock* m_rigDock = nullptr;
    ShapingDock* m_shapingDock = nullptr;
    ReferenceDock* m_referenceDock = nullptr;
    StatsDock* m_statsDock = nullptr;
    QTimer* m_refreshTimer = nullptr;
    QMenu* m_viewMenu = nullptr;
    QAction* m_actConnect = nullptr;
    QAction* m_actStart = nullptr;
    QAction* m_actStop = nullptr;
    QAction* m_actShaper = nullptr;
    QAction* m_actEmergency = nullptr;
    QAction* m_actRecord = nullptr;
    QAction* m_actLive = nullptr;
    QByteArray m_defaultState;   // the layout as built, for View > Reset layout
};

} // namespace posicast::ui
