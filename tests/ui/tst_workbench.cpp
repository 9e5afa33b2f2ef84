// The Workbench headless (no window, no widget: a QCoreApplication): connect, start, stop, emergency stop,
// record (the next run, or every run) and faults on the simulated rigs and on posicast-rigd over a pseudo-terminal. Every end of a run
// trips the rig; a serial connect runs off this thread, keeps the event loop going and can be cancelled.
#include "ui/workbench/workbench.hpp"

#include "core/control/shaper_registry.hpp"
#include "core/engine/pipeline.hpp"
#include "core/storage/session_store.hpp"

#include <QElapsedTimer>

#include <algorithm>

#include <QProcess>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include "tests/common/event_loop.hpp"
#include "tests/common/processes.hpp"
#include "tests/common/silent_pty.hpp"

using namespace posicast::ui;
namespace engine = posicast::engine;
using State = Workbench::State;

namespace {

using posicast::test::startRigd;
using posicast::test::SilentPty;
using posicast::test::stopProcess;

// A live experiment as the Reference dock makes one: steps 0.2, 0, -0.2, 0 every 0.5 s, again and again.
engine::ExperimentConfig repeatingSteps()
{
    engine::ReferenceProgram r;
    r.kind = engine::ReferenceProgram::Kind::Steps;
    r.startS = 0.2;
    r.intervalS = 0.5;
    r.levels = {0.2, 0.0, -0.2, 0.0};
    r.repeat = true;
    engine::ShaperSettings shaper;
    shaper.enabled = true;
    shaper.method = posicast::control::ShaperMethod::Zv;
    shaper.modes = engine::ModeSource::Model;
    shaper.modeCount = 1;
    return Workbench::liveExperiment(r, shaper, {});
}

posicast::rig::SerialRigOptions serialPort(const QString& path)
{
    posicast::rig::SerialRigOptions o;
    o.portName = path;
    return o;
}

// posicast-rigd serving the arm on a pseudo-terminal at dir/arm.
struct Rigd {
    QTemporaryDir dir;
    QProcess process;
    QString link;
    bool start()
    {
        link = dir.filePath(QStringLiteral("arm"));
        return dir.isValid()
               && startRigd(process, {QStringLiteral("--rig"), QStringLiteral("arm"), QStringLiteral("--link"), link});
    }
    ~Rigd() { stopProcess(process); }
};

// Connects w to rigd and starts a run; true once frames from the far side arrive.
bool runOnRigd(Workbench& w, const Rigd& rigd)
{
    if (!w.connectSerial(serialPort(rigd.link)))
        return false;
    if (!QTest::qWaitFor([&] { return w.state() == State::Connected; }, 8000))
        return false;
    if (!w.start(repeatingSteps()) || !w.isRunning())
        return false;
    return QTest::qWaitFor([&] { return w.framesReceived() > 300; }, 8000);
}

} // namespace

class TestWorkbench : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void simulatedRunStartsStopsAndTripsTheRig()
    {
        Workbench w;
        QSignalSpy states(&w, &Workbench::stateChanged);
        QSignalSpy tripped(&w, &Workbench::rigTripped);
        QCOMPARE(w.state(), State::Disconnected);
        QVERIFY(!w.start(repeatingSteps()));   // nothing connected: said so, nothing runs
        QVERIFY(w.connectSimulated(Workbench::RigSource::SimulatedArm));
        QCOMPARE(w.state(), State::Connected);
        QCOMPARE(w.rigInfo().sampleRateHz, 500.0);
        QVERIFY(!w.closedLoopModes().empty());

        QVERIFY(w.start(repeatingSteps()));
        QCOMPARE(w.state(), State::Running);
        // The program runs as a program: four levels repeating, not a list as long as the run.
        const engine::ReferenceProgram& program = w.engine()->pipeline().experiment().reference;
        QCOMPARE(program.levels.size(), std::size_t{4});
        QVERIFY(program.repeat);
        // Frames come through the workbench's own refresh timer, with the program's r: after 2.2 s
        // (0.2 s + four steps of 0.5 s) the steps have started over at +0.2.
        QVERIFY(QTest::qWaitFor([&] { return w.lastFrame().tick > 1200; }, 10000));
        QVERIFY(w.framesReceived() > 0);
        QCOMPARE(tripped.count(), 0);
        w.stop();
        QVERIFY(!w.isRunning());
        QCOMPARE(w.state(), State::Connected);
        QCOMPARE(tripped.count(), 1);
        QCOMPARE(tripped.front().front().toString(), QString::fromLatin1(Workbench::kTripStopped));
        QVERIFY(!states.isEmpty());
        QVERIFY(w.drivenSerialRig() == nullptr);
        // A second run starts afresh on the same simulation.
        QVERIFY(w.start(repeatingSteps()));
        QVERIFY(QTest::qWaitFor([&] { return w.framesReceived() > 50; }, 5000));
        QVERIFY(w.lastFrame().tick < 5000);
        w.stop();
        QCOMPARE(tripped.count(), 2);
    }

    void simulatedEmergencyStopLatchesUntilStop()
    {
        Workbench w;
        QSignalSpy tripped(&w, &Workbench::rigTripped);
        QVERIFY(w.connectSimulated(Workbench::RigSource::SimulatedPendulum));
        QVERIFY(w.start(repeatingSteps()));
        QVERIFY(QTest::qWaitFor([&] { return w.framesReceived() > 100; }, 5000));
        w.emergencyStop();
        QCOMPARE(w.state(), State::EmergencyStopped);
        QVERIFY(QTest::qWaitFor([&] { return w.emergencyStopTick().has_value(); }, 5000));
        const std::uint64_t after = w.lastFrame().tick;
        QVERIFY(QTest::qWaitFor([&] { return w.lastFrame().tick > after + 20; }, 5000));
        QVERIFY(w.lastFrame().flags & engine::kEmergencyStop);
        QVERIFY(w.lastFrame().flags & engine::kRigFault);
        // Not a fault of the rig's own: the state stays the emergency stop's.
        QCOMPARE(w.state(), State::EmergencyStopped);
        w.stop();
        QCOMPARE(w.state(), State::Connected);
        QCOMPARE(tripped.count(), 1);
        QVERIFY(w.start(repeatingSteps()));
        QVERIFY(QTest::qWaitFor([&] { return w.framesReceived() > 20; }, 5000));
        QVERIFY(!(w.lastFrame().flags & engine::kEmergencyStop));
        QVERIFY(!w.emergencyStopTick().has_value());
    }

    void recordsASimulatedRunAsASimulation()
    {
        QTemporaryDir dir;
        const QString library = dir.filePath(QStringLiteral("library.posicast"));
        Workbench w;
        w.setSessionLibrary(library);
        w.setRecordNextRun(true);
        QVERIFY(w.connectSimulated(Workbench::RigSource::SimulatedArm));
        QVERIFY(w.start(repeatingSteps()));
        QVERIFY(w.recorder() != nullptr);
        QVERIFY(QTest::qWaitFor([&] { return w.framesReceived() > 300; }, 10000));
        w.stop();
        QVERIFY(w.recorder() == nullptr);
        posicast::storage::SessionStore store(library.toStdString());
        const auto sessions = store.list();
        QCOMPARE(sessions.size(), std::size_t{1});
        QVERIFY(!sessions.front().interrupted());
        QVERIFY2(QString::fromStdString(sessions.front().rigParamsJson).contains(QStringLiteral("\"drive\":\"simulation\"")),
                 sessions.front().rigParamsJson.c_str());
        QVERIFY(sessions.front().frameCount >= static_cast<std::int64_t>(w.framesReceived()));
        // "Record the next run" meant that run: the next one is not recorded ...
        QVERIFY(!w.recordNextRun());
        QVERIFY(w.start(repeatingSteps()));
        QVERIFY(w.recorder() == nullptr);
        w.stop();
        QCOMPARE(store.list().size(), std::size_t{1});
        // ... unless every run is to be recorded.
        w.setRecordEveryRun(true);
        for (int run = 0; run < 2; ++run) {
            QVERIFY(w.start(repeatingSteps()));
            QVERIFY(w.recorder() != nullptr);
            QVERIFY(QTest::qWaitFor([&] { return w.framesReceived() > 50; }, 10000));
            w.stop();
        }
        QCOMPARE(store.list().size(), std::size_t{3});
    }

    void stopOnRigdTripsTheSerialRigAndRecordsAsSerial()
    {
        Rigd rigd;
        QVERIFY(rigd.start());
        QTemporaryDir dir;
        const QString library = dir.filePath(QStringLiteral("library.posicast"));
        Workbench w;
        w.setSessionLibrary(library);
        w.setRecordNextRun(true);
        QVERIFY2(runOnRigd(w, rigd), qPrintable(w.stateDetail()));
        QVERIFY(w.drivenSerialRig() != nullptr);
        QVERIFY(!w.drivenSerialRig()->faulted());
        w.stop();
        // The serial rig was tripped: it latched the operator's stop, sent STOP and applies its safe value.
        QVERIFY(w.drivenSerialRig()->faulted());
        QVERIFY2(QString::fromStdString(w.drivenSerialRig()->faultMessage()).contains(QLatin1String(Workbench::kTripStopped)),
                 w.drivenSerialRig()->faultMessage().c_str());
        QCOMPARE(w.lastTripReason(), QString::fromLatin1(Workbench::kTripStopped));
        // The link is still up (rigd is alive): the state says connected, not a fault.
        QCOMPARE(w.state(), State::Connected);
        QVERIFY(w.stateDetail().contains(rigd.link));
        posicast::storage::SessionStore store(library.toStdString());
        const auto sessions = store.list();
        QCOMPARE(sessions.size(), std::size_t{1});
        QVERIFY2(QString::fromStdString(sessions.front().rigParamsJson).contains(QStringLiteral("\"drive\":\"serial\"")),
                 sessions.front().rigParamsJson.c_str());
        // Start again: a run used the rig up, so the workbench connects afresh first (Connecting), then runs.
        QVERIFY(w.start(repeatingSteps()));
        QCOMPARE(w.state(), State::Connecting);
        QVERIFY(QTest::qWaitFor([&] { return w.isRunning(); }, 8000));
        QVERIFY(QTest::qWaitFor([&] { return w.framesReceived() > 100; }, 8000));
        QVERIFY(!w.drivenSerialRig()->faulted());
        w.stop();
        QVERIFY(w.drivenSerialRig()->faulted());
    }

    void emergencyStopTripsTheSerialRigAtOnce()
    {
        Rigd rigd;
        QVERIFY(rigd.start());
        Workbench w;
        QVERIFY2(runOnRigd(w, rigd), qPrintable(w.stateDetail()));
        w.emergencyStop();
        // From this thread, before the worker has even read the command: the rig is safe already.
        QVERIFY(w.drivenSerialRig()->faulted());
        QCOMPARE(w.lastTripReason(), QString::fromLatin1(Workbench::kTripEmergencyStop));
        QCOMPARE(w.state(), State::EmergencyStopped);
        QVERIFY(QTest::qWaitFor([&] { return w.emergencyStopTick().has_value(); }, 5000));
        // The rig's fault is the workbench's own trip, not reported as a rig fault.
        const std::uint64_t after = w.framesReceived();
        QVERIFY(QTest::qWaitFor([&] { return w.framesReceived() > after + 20; }, 5000));
        QCOMPARE(w.state(), State::EmergencyStopped);
        w.stop();
        QCOMPARE(w.state(), State::Connected);
    }

    void startWhileConnectingRunsAndDestroyingTheWorkbenchTripsTheSerialRig()
    {
        Rigd rigd;
        QVERIFY(rigd.start());
        auto* w = new Workbench;
        // Start pressed while the rig is still being connected: the run begins once it answers.
        QVERIFY(w->connectSerial(serialPort(rigd.link)));
        QVERIFY(w->start(repeatingSteps()));
        QCOMPARE(w->state(), State::Connecting);
        QVERIFY(QTest::qWaitFor([&] { return w->isRunning(); }, 8000));
        QVERIFY(QTest::qWaitFor([&] { return w->framesReceived() > 300; }, 8000));
        QStringList reasons;
        bool faultedWhenTripped = false;
        connect(w, &Workbench::rigTripped, this, [&](const QString& reason) {
            reasons << reason;
            faultedWhenTripped = w->drivenSerialRig() && w->drivenSerialRig()->faulted();
        });
        delete w;   // as closing the window does
        QCOMPARE(reasons, QStringList{QString::fromLatin1(Workbench::kTripShutDown)});
        QVERIFY(faultedWhenTripped);
    }

    void rigdDyingEndsTheRunAndTheLinkIsLost()
    {
        Rigd rigd;
        QVERIFY(rigd.start());
        Workbench w;
        QSignalSpy problems(&w, &Workbench::problem);
        QSignalSpy events(&w, &Workbench::eventMarked);
        QSignalSpy ended(&w, &Workbench::runEnded);
        QVERIFY2(runOnRigd(w, rigd), qPrintable(w.stateDetail()));
        rigd.process.kill();
        rigd.process.waitForFinished();
        // Not "faulted, still running" nor "connected, stopped": the run ended and the rig is gone.
        QVERIFY(QTest::qWaitFor([&] { return w.state() == State::LinkLost; }, 5000));
        QVERIFY(!w.isRunning());
        QCOMPARE(ended.count(), 1);
        QVERIFY2(w.stateDetail().contains(rigd.link), qPrintable(w.stateDetail()));
        QVERIFY(!problems.isEmpty());
        QCOMPARE(w.lastTripReason(), QString::fromLatin1(Workbench::kTripFault));
        QVERIFY(w.faultTick().has_value());
        QVERIFY(std::any_of(events.begin(), events.end(), [&](const QList<QVariant>& e) {
            return e.at(1).value<Workbench::RunEvent>() == Workbench::RunEvent::RigFault
                   && e.at(0).value<std::uint64_t>() == *w.faultTick();
        }));
        w.stop();   // nothing runs: no change
        QCOMPARE(w.state(), State::LinkLost);
    }

    void aRunStartsAtTheRigsOutputNotAtTheProgramsInitialValue()
    {
        // The knob program at 0.5 rad, the simulated arm at rest at 0: the first frames command 0.
        engine::ExperimentConfig e = repeatingSteps();
        e.reference = {};
        e.reference.kind = engine::ReferenceProgram::Kind::Knob;
        e.reference.initial = 0.5;
        Workbench w;
        QSignalSpy frames(&w, &Workbench::framesArrived);
        QVERIFY(w.connectSimulated(Workbench::RigSource::SimulatedArm));
        QCOMPARE(w.restingOutput(), 0.0);
        QVERIFY(w.start(e));
        QVERIFY(QTest::qWaitFor([&] { return w.framesReceived() > 50; }, 5000));
        const auto first = frames.first().first().value<std::vector<engine::Frame>>();
        QCOMPARE(first.front().tick, std::uint64_t{0});
        for (const engine::Frame& f : first) {
            QCOMPARE(f.values[engine::kChanReference], 0.0);
            QCOMPARE(f.values[engine::kChanShapedReference], 0.0);
            QCOMPARE(f.values[engine::kChanCommand], 0.0);
        }
        w.stop();
    }

    void connectingToASilentPortKeepsTheEventLoopRunningAndCancels()
    {
        SilentPty pty;
        QVERIFY(pty.open());
        Workbench w;
        QSignalSpy failed(&w, &Workbench::connectFailed);
        QElapsedTimer clock;
        clock.start();
        QVERIFY(w.connectSerial(serialPort(pty.slave)));   // the default 5 s connect timeout
        QVERIFY2(clock.elapsed() < 500, qPrintable(QString::number(clock.elapsed())));
        QCOMPARE(w.state(), State::Connecting);
        QVERIFY(w.stateDetail().contains(pty.slave));
        QVERIFY(w.isConnecting());
        // The event loop runs meanwhile: a 20 ms timer keeps firing for a second.
        const int ticks = posicast::test::timerTicksDuring(1000);
        QVERIFY2(ticks >= 25, qPrintable(QString::number(ticks)));
        QCOMPARE(w.state(), State::Connecting);
        QVERIFY(!pty.slaveClosed());   // the attempt holds the port open
        // Cancel: back to Disconnected at once, and the attempt lets go of the port long before the timeout.
        clock.restart();
        w.cancelConnect();
        QCOMPARE(w.state(), State::Disconnected);
        QVERIFY(!w.isConnecting());
        QVERIFY(QTest::qWaitFor([&] { return pty.slaveClosed(); }, 2000));
        QVERIFY2(clock.elapsed() < 2000, qPrintable(QString::number(clock.elapsed())));
        QTest::qWait(100);
        QCOMPARE(failed.count(), 0);                  // a cancel is not a failure
        QCOMPARE(w.state(), State::Disconnected);
        QVERIFY(!w.isConnected());
    }

    void aPortThatNeverAnswersFailsAfterTheTimeoutWithoutBlocking()
    {
        SilentPty pty;
        QVERIFY(pty.open());
        Workbench w;
        QSignalSpy failed(&w, &Workbench::connectFailed);
        posicast::rig::SerialRigOptions options = serialPort(pty.slave);
        options.connectTimeoutS = 0.5;
        QVERIFY(w.connectSerial(options));
        QVERIFY(QTest::qWaitFor([&] { return !failed.isEmpty(); }, 5000));
        QVERIFY2(failed.front().front().toString().contains(pty.slave), qPrintable(failed.front().front().toString()));
        QCOMPARE(w.state(), State::Disconnected);
    }
};

QTEST_GUILESS_MAIN(TestWorkbench)
#include "tst_workbench.moc"
