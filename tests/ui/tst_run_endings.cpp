// How a run ends at the workbench, on a serial rig (posicast-rigd on a pseudo-terminal) and on the
// simulations: every ending — the emergency stop, a fault, Stop, closing the window, Quit with tool
// windows open, SIGTERM and SIGINT to the posicast process — trips the rig, and on a serial rig the
// workbench then waits for the STOP acknowledgement (bounded by the rig's timeout_ms, docs/protocol.md
// §5.6) without blocking the GUI thread, and says which happened: "rig acknowledged STOP" or "no
// acknowledgement in N ms: the rig's watchdog makes it safe within M ms" (Rig dock, status bar, plots,
// the recorded session). The emergency stop's banner goes once the run it spoke of is stopped.
#include "core/rig/serial_rig.hpp"
#include "core/storage/session_reader.hpp"
#include "ui/docks/rig_dock.hpp"
#include "ui/main_window.hpp"
#include "ui/message_banner.hpp"
#include "ui/plots/live_plots.hpp"
#include "ui/plots/sample_history.hpp"
#include "ui/qft/qft_designer_window.hpp"
#include "ui/calibrate/calibrate_window.hpp"
#include "ui/sessions/replay_window.hpp"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QRegularExpression>
#include <QPointer>
#include <QProcess>
#include <QProcessEnvironment>
#include <QPushButton>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include "tests/common/event_loop.hpp"
#include "tests/common/own_settings.hpp"
#include "tests/common/processes.hpp"
#include "tests/ui/main_window_fixture.hpp"

#include <signal.h>

#include <algorithm>
#include <cmath>

using namespace posicast::ui;
namespace engine = posicast::engine;
namespace storage = posicast::storage;
using Ack = Workbench::StopAcknowledgement;

namespace {

constexpr int kRigdTimeoutMs = 300;   // posicast-rigd's default --timeout, its HELLO's timeout_ms

// posicast-rigd serving the simulated arm on a pseudo-terminal, and what it printed.
struct ServedArm {
    QTemporaryDir dir;
    QString link = dir.filePath(QStringLiteral("arm"));
    QProcess rigd;
    QByteArray log;

    bool start() { return posicast::test::startRigd(rigd, {QStringLiteral("--rig"), QStringLiteral("arm"), QStringLiteral("--link"), link}); }
    // rigd printed texts, in this order, after byte `from` of its log.
    bool says(const QList<QByteArray>& texts, qsizetype from = 0, int timeoutMs = 5000)
    {
        return posicast::test::rigdSays(rigd, log, texts, from, timeoutMs);
    }
    ~ServedArm()
    {
        ::kill(static_cast<pid_t>(rigd.processId()), SIGCONT);   // in case a test left it stopped
        posicast::test::stopProcess(rigd);
    }
};

// The window connected to the served arm over the serial line and running, frames arriving.
bool runOnServedArm(MainWindow& w, ServedArm& arm)
{
    w.show();
    w.rigDock()->setRigChoice(RigDock::RigChoice::SerialPort);
    w.rigDock()->setSerialPort(arm.link);
    if (!w.startRun())   // Start before Connect connects the rig the dock names, then runs
        return false;
    return QTest::qWaitFor([&] { return w.framesReceived() > 200; }, 10000) && arm.says({"running"});
}

bool hasPlotEvent(const MainWindow& w, const QString& text)
{
    const auto& events = w.livePlots()->events();
    return std::any_of(events.begin(), events.end(), [&](const PlotEvent& e) { return e.label.contains(text); });
}

const QString kAcknowledged = QStringLiteral("rig acknowledged STOP");
// "no acknowledgement in N ms: the rig's watchdog makes it safe within 300 ms", N at least 300.
bool saysNoAcknowledgement(const QString& text)
{
    static const QRegularExpression pattern(
        QStringLiteral("no acknowledgement in (\\d+) ms: the rig's watchdog makes it safe within %1 ms").arg(kRigdTimeoutMs));
    const QRegularExpressionMatch m = pattern.match(text);
    return m.hasMatch() && m.captured(1).toInt() >= kRigdTimeoutMs;
}

// The posicast program, offscreen, with settings and data of its own.
void preparePosicast(QProcess& gui, const QTemporaryDir& home, const QStringList& args)
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), home.filePath(QStringLiteral("config")));
    env.insert(QStringLiteral("XDG_DATA_HOME"), home.filePath(QStringLiteral("data")));
    gui.setProcessEnvironment(env);
    gui.setProgram(QStringLiteral(POSICAST_GUI_PATH));
    gui.setArguments(args);
}

} // namespace

class TestRunEndings : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { posicast::test::useOwnSettings(); }

    void emergencyStopWaitsForTheAcknowledgementAndSaysSo()
    {
        ServedArm arm;
        QVERIFY(arm.start());
        MainWindow w;
        QVERIFY(runOnServedArm(w, arm));
        const qsizetype before = arm.log.size();
        w.findChild<QAction*>(QStringLiteral("actionEmergencyStop"))->trigger();
        QCOMPARE(w.workbench()->state(), Workbench::State::EmergencyStopped);
        // The rig answers within milliseconds: said in the dock, the banner and on the plots.
        QTRY_COMPARE_WITH_TIMEOUT(w.workbench()->stopAcknowledgement(), Ack::Acknowledged, 3000);
        QVERIFY2(w.rigDock()->stopAcknowledgementText().contains(kAcknowledged), qPrintable(w.rigDock()->stopAcknowledgementText()));
        QVERIFY2(w.banner()->text().contains(QStringLiteral("EMERGENCY STOP")) && w.banner()->text().contains(kAcknowledged),
                 qPrintable(w.banner()->text()));
        QVERIFY(hasPlotEvent(w, QStringLiteral("STOP acknowledged")));
        QVERIFY2(arm.says({"STOP received", "safe value applied"}, before), arm.log.constData());
        // Tripped, the rig is sent no COMMAND and answers none: what follows is a gap on the plots, not the
        // last measurement drawn on as if the rig still reported it.
        const std::uint64_t stopTick = *w.workbench()->emergencyStopTick();
        QTRY_VERIFY_WITH_TIMEOUT(w.lastFrame().tick > stopTick + 100, 5000);
        const SampleHistory& h = w.livePlots()->history();
        std::size_t after = 0;
        for (std::size_t i = 0; i < h.ticks().size(); ++i) {
            if (!(h.flags()[i] & engine::kRigFault))
                continue;
            ++after;
            for (std::size_t ch : {std::size_t{engine::kChanPosition}, std::size_t{engine::kChanAcceleration}})
                QVERIFY2(std::isnan(h.channel(ch)[i]), qPrintable(QStringLiteral("tick %1 drawn as data").arg(h.ticks()[i])));
        }
        QVERIFY(after > 100);
        // Stop ends the run: the emergency stop's banner goes with it.
        w.findChild<QAction*>(QStringLiteral("actionStop"))->trigger();
        QVERIFY(!w.engine()->isRunning());
        QVERIFY2(w.banner()->text().isEmpty(), qPrintable(w.banner()->text()));
    }

    void theWorkbenchAloneDeliversTheAnswerFromItsEventLoop()
    {
        ServedArm arm;
        QVERIFY(arm.start());
        Workbench bench;
        posicast::rig::SerialRigOptions options;
        options.portName = arm.link;
        engine::ExperimentConfig experiment = Workbench::liveExperiment({}, {}, {});
        QVERIFY(bench.connectSerial(options, experiment));
        QTRY_VERIFY_WITH_TIMEOUT(bench.isRunning() && bench.framesReceived() > 100, 10000);
        QList<Ack> seen;
        connect(&bench, &Workbench::stopAcknowledgementChanged, this, [&seen](Ack state, const QString&) { seen << state; });
        bench.emergencyStop();
        QCOMPARE(seen, QList<Ack>{Ack::Waiting});   // the call only starts the wait
        QTRY_COMPARE_WITH_TIMEOUT(seen, (QList<Ack>{Ack::Waiting, Ack::Acknowledged}), 3000);
        QVERIFY2(bench.stopAcknowledgementText().startsWith(kAcknowledged), qPrintable(bench.stopAcknowledgementText()));
        // Stop: the worker's own STOP at the run's end finds the rig IDLE; the answer already given stands.
        bench.stop();
        QCOMPARE(bench.stopAcknowledgement(), Ack::Acknowledged);
        QCOMPARE(seen.size(), 2);
    }

    void anEmergencyStopTheRigDoesNotAnswerIsSaidToBeUnanswered()
    {
        ServedArm arm;
        QVERIFY(arm.start());
        MainWindow w;
        QVERIFY(runOnServedArm(w, arm));
        QVERIFY(::kill(static_cast<pid_t>(arm.rigd.processId()), SIGSTOP) == 0);   // the rig hangs
        QElapsedTimer clock;
        clock.start();
        w.findChild<QAction*>(QStringLiteral("actionEmergencyStop"))->trigger();
        const qint64 callMs = clock.elapsed();
        QVERIFY2(callMs < kRigdTimeoutMs / 2, qPrintable(QString::number(callMs)));   // nothing waited on this thread
        QCOMPARE(w.workbench()->stopAcknowledgement(), Ack::Waiting);
        QVERIFY2(w.rigDock()->stopAcknowledgementText().contains(QStringLiteral("waiting up to 300 ms")),
                 qPrintable(w.rigDock()->stopAcknowledgementText()));
        // The event loop runs on through the wait, then the dock, the banner and the status bar say it.
        const int ticks = posicast::test::timerTicksDuring(150);
        QVERIFY2(ticks >= 3, qPrintable(QString::number(ticks)));
        QTRY_COMPARE_WITH_TIMEOUT(w.workbench()->stopAcknowledgement(), Ack::Missing, 5000);
        QVERIFY(clock.elapsed() >= kRigdTimeoutMs);
        QVERIFY2(saysNoAcknowledgement(w.rigDock()->stopAcknowledgementText()), qPrintable(w.rigDock()->stopAcknowledgementText()));
        QVERIFY2(saysNoAcknowledgement(w.banner()->text()), qPrintable(w.banner()->text()));
        QVERIFY2(saysNoAcknowledgement(w.statusBar()->currentMessage()), qPrintable(w.statusBar()->currentMessage()));
        QVERIFY(::kill(static_cast<pid_t>(arm.rigd.processId()), SIGCONT) == 0);
        w.stopRun();
        // Stop sent STOP again (the worker's own at the run's end): the rig, running again, answers it.
        QTRY_COMPARE_WITH_TIMEOUT(w.workbench()->stopAcknowledgement(), Ack::Acknowledged, 5000);
    }

    void aFaultEndsTheRunAndSaysWhetherTheRigAnswered()
    {
        ServedArm arm;
        QVERIFY(arm.start());
        MainWindow w;
        QVERIFY(runOnServedArm(w, arm));
        arm.rigd.kill();   // the line closes: a fault, and nobody is left to answer STOP
        arm.rigd.waitForFinished();
        QTRY_VERIFY_WITH_TIMEOUT(w.rigDock()->state() == RigDock::State::LinkLost, 5000);
        QTRY_COMPARE_WITH_TIMEOUT(w.workbench()->stopAcknowledgement(), Ack::Missing, 5000);
        QVERIFY2(saysNoAcknowledgement(w.rigDock()->stopAcknowledgementText()), qPrintable(w.rigDock()->stopAcknowledgementText()));
        QVERIFY(hasPlotEvent(w, QStringLiteral("no STOP acknowledgement")));
    }

    void stopIsAcknowledgedAndRecordedInTheSession()
    {
        QTemporaryDir library;
        ServedArm arm;
        QVERIFY(arm.start());
        MainWindow w;
        w.setSessionLibrary(library.filePath(QStringLiteral("lib.posicast")));
        w.workbench()->setRecordNextRun(true);
        QVERIFY(runOnServedArm(w, arm));
        QVERIFY(w.recorder() != nullptr);
        const qint64 id = w.recorder()->sessionId();
        const qsizetype before = arm.log.size();
        w.rigDock()->stopButton()->click();
        QVERIFY(!w.engine()->isRunning());
        // Until the rig has answered, nothing says it holds its safe state.
        for (const QLabel* label : w.rigDock()->findChildren<QLabel*>())
            QVERIFY2(!label->text().contains(QStringLiteral("safe")), qPrintable(label->text()));
        QTRY_COMPARE_WITH_TIMEOUT(w.workbench()->stopAcknowledgement(), Ack::Acknowledged, 3000);
        QVERIFY2(w.rigDock()->stopAcknowledgementText().contains(kAcknowledged), qPrintable(w.rigDock()->stopAcknowledgementText()));
        QVERIFY(arm.says({"STOP received", "safe value applied"}, before));
        // The session is closed once the answer is in, with it as an event.
        QTRY_VERIFY_WITH_TIMEOUT(w.recorder() == nullptr, 3000);
        const storage::SessionReader session(library.filePath(QStringLiteral("lib.posicast")).toStdString(), id);
        QVERIFY(!session.summary().interrupted());
        const std::vector<storage::Event> events = session.events();
        const auto ack = std::find_if(events.begin(), events.end(), [](const storage::Event& e) {
            return e.kind == Workbench::kStopAcknowledgementEvent;
        });
        QVERIFY(ack != events.end());
        QVERIFY2(QByteArray::fromStdString(ack->payloadJson).contains("\"acknowledged\":true"), ack->payloadJson.c_str());
        QVERIFY2(QByteArray::fromStdString(ack->payloadJson).contains("\"timeoutMs\":300"), ack->payloadJson.c_str());
    }

    void closingTheWindowWaitsForTheAcknowledgementThenCloses()
    {
        ServedArm arm;
        QVERIFY(arm.start());
        MainWindow w;
        QVERIFY(runOnServedArm(w, arm));
        const qsizetype before = arm.log.size();
        QVERIFY(::kill(static_cast<pid_t>(arm.rigd.processId()), SIGSTOP) == 0);   // the answer comes late
        QElapsedTimer clock;
        clock.start();
        QVERIFY(!w.close());   // the run ended, the rig tripped; the window stays until the rig answers
        QVERIFY(clock.elapsed() < kRigdTimeoutMs / 2);
        QVERIFY(!w.engine()->isRunning());
        QCOMPARE(w.workbench()->lastTripReason(), QString::fromLatin1(Workbench::kTripShutDown));
        QVERIFY(w.isVisible());
        QTest::qWait(50);
        QVERIFY(::kill(static_cast<pid_t>(arm.rigd.processId()), SIGCONT) == 0);
        QTRY_VERIFY_WITH_TIMEOUT(!w.isVisible(), 5000);
        QVERIFY2(arm.says({"STOP received", "safe value applied"}, before), arm.log.constData());
        QVERIFY2(w.workbench()->stopAcknowledgement() == Ack::Acknowledged
                     || saysNoAcknowledgement(w.workbench()->stopAcknowledgementText()),
                 qPrintable(w.workbench()->stopAcknowledgementText()));
    }

    void emergencyStopBannerGoesWithStopOnASimulation()
    {
        MainWindow w;
        QVERIFY(posicast::ui::testing::showOnRig(w, RigDock::RigChoice::SimulatedArm));
        QVERIFY(w.startRun());
        QTRY_VERIFY_WITH_TIMEOUT(w.framesReceived() > 50, 5000);
        w.emergencyStop();
        QVERIFY(w.banner()->text().contains(QStringLiteral("EMERGENCY STOP")));
        QCOMPARE(w.workbench()->stopAcknowledgement(), Ack::None);   // nothing to wait for on a simulation
        w.stopRun();
        QVERIFY2(w.banner()->text().isEmpty(), qPrintable(w.banner()->text()));
        QVERIFY(w.rigDock()->findChild<QLabel*>(QStringLiteral("rigStopAcknowledgement"))->isHidden());
    }

    void quitClosesEveryToolWindowAndExits()
    {
        QTemporaryDir library;
        const QString path = library.filePath(QStringLiteral("lib.posicast"));
        auto* w = new MainWindow;
        w->setAttribute(Qt::WA_DeleteOnClose);
        QPointer<MainWindow> window(w);
        w->setSessionLibrary(path);
        QVERIFY(posicast::ui::testing::showOnRig(*w, RigDock::RigChoice::SimulatedArm));
        // A recorded run to replay.
        w->workbench()->setRecordNextRun(true);
        QVERIFY(w->startRun());
        QTRY_VERIFY_WITH_TIMEOUT(w->framesReceived() > 100, 5000);
        const qint64 id = w->recorder()->sessionId();
        w->stopRun();
        QVERIFY(w->startRun());   // the run Quit has to end
        w->findChild<QAction*>(QStringLiteral("actionQftDesigner"))->trigger();
        w->findChild<QAction*>(QStringLiteral("actionCalibrate"))->trigger();
        QPointer<QWidget> designer(w->qftDesigner());
        QPointer<QWidget> calibrate(w->calibrateWindow());
        QPointer<QWidget> replay(ReplayWindow::open(path, id));
        QVERIFY(designer && calibrate && replay);
        QVERIFY(designer->isVisible() && calibrate->isVisible() && replay->isVisible());
        QString tripped;
        connect(w->workbench(), &Workbench::rigTripped, this, [&tripped](const QString& why) { tripped = why; });
        bool ranStopped = false;
        connect(w->workbench(), &Workbench::runEnded, this, [&ranStopped] { ranStopped = true; });

        // Ctrl+Q in the designer, as a user presses it there; the application's event loop must end.
        designer->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(designer));
        QTimer::singleShot(0, designer, [designer] { QTest::keyClick(designer, Qt::Key_Q, Qt::ControlModifier); });
        QTimer stillRunning;   // the process would keep running
        stillRunning.setSingleShot(true);
        connect(&stillRunning, &QTimer::timeout, qApp, [] { QCoreApplication::exit(3); });
        stillRunning.start(10000);
        const int status = QCoreApplication::exec();
        stillRunning.stop();
        QCOMPARE(status, 0);
        QVERIFY(ranStopped);
        QCOMPARE(tripped, QString::fromLatin1(Workbench::kTripShutDown));
        QTRY_VERIFY(!designer && !calibrate && !replay && !window);   // closed and deleted
    }

    void sigtermTripsTheRigBeforePosicastExits_data()
    {
        QTest::addColumn<int>("signalNumber");
        QTest::newRow("SIGTERM") << int(SIGTERM);
        QTest::newRow("SIGINT") << int(SIGINT);
    }

    void sigtermTripsTheRigBeforePosicastExits()
    {
        QFETCH(int, signalNumber);
        ServedArm arm;
        QVERIFY(arm.start());
        QTemporaryDir home;
        QProcess gui;
        preparePosicast(gui, home, {QStringLiteral("--rig"), QStringLiteral("serial:") + arm.link});
        gui.start();
        QVERIFY(gui.waitForStarted(5000));
        QVERIFY2(arm.says({"host connected", "running"}, 0, 20000), arm.log.constData());
        const qsizetype before = arm.log.size();
        QTest::qWait(300);   // a run under way
        QVERIFY(::kill(static_cast<pid_t>(gui.processId()), signalNumber) == 0);
        QVERIFY(gui.waitForFinished(10000));
        const QByteArray err = gui.readAllStandardError();
        QCOMPARE(gui.exitStatus(), QProcess::NormalExit);
        QCOMPARE(gui.exitCode(), 128 + signalNumber);   // app/common/termination_signals.hpp, docs/gui.md
        QVERIFY2(arm.says({"STOP received", "safe value applied"}, before), arm.log.constData());
        QVERIFY2(err.contains(": the run was stopped and the rig tripped; rig acknowledged STOP"), err.constData());
    }

    void aSignalNotesTheInterruptionInTheRecording()
    {
        QTemporaryDir library;
        const QString path = library.filePath(QStringLiteral("lib.posicast"));
        MainWindow w;
        w.setSessionLibrary(path);
        QVERIFY(posicast::ui::testing::showOnRig(w, RigDock::RigChoice::SimulatedArm));
        w.workbench()->setRecordNextRun(true);
        QVERIFY(w.startRun());
        QTRY_VERIFY_WITH_TIMEOUT(w.framesReceived() > 100, 5000);
        const qint64 id = w.recorder()->sessionId();
        w.quitOnSignal(SIGTERM, QStringLiteral("SIGTERM"));
        QVERIFY(!w.isVisible());
        QVERIFY(!w.engine()->isRunning());
        QCOMPARE(w.workbench()->lastTripReason(), QString::fromLatin1(Workbench::kTripSignal));
        QVERIFY(w.recorder() == nullptr);
        const storage::SessionReader session(path.toStdString(), id);
        const std::vector<storage::Event> events = session.events();
        QVERIFY(std::any_of(events.begin(), events.end(), [](const storage::Event& e) {
            return e.kind == storage::event_kind::kNote && e.payloadJson.find("interrupted") != std::string::npos
                   && e.payloadJson.find("SIGTERM") != std::string::npos;
        }));
    }
};

QTEST_MAIN(TestRunEndings)
#include "tst_run_endings.moc"
