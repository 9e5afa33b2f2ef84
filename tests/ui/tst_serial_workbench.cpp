// The workbench on a rig over a serial line: posicast-rigd serves the simulated arm on a pseudo-terminal,
// the Rig dock connects to its --link path (off the GUI thread, with "Connecting" and a Cancel button),
// frames arrive; Stop and closing the window trip the rig; killing posicast-rigd mid-run ends the run as a
// fault naming the port (banner and dock: the link is lost), the frames after it drawn as a gap, the
// program stopped, the moment marked on the plots; a bad path is a banner; a port that never answers can
// be cancelled.
#include "ui/docks/rig_dock.hpp"
#include "ui/main_window.hpp"
#include "ui/message_banner.hpp"
#include "ui/plots/live_plots.hpp"
#include "ui/plots/plot_timeline.hpp"
#include "ui/plots/sample_history.hpp"
#include "ui/plots/time_plot.hpp"
#include "core/engine/pipeline.hpp"

#include <QAction>
#include <QComboBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>

#include "tests/common/event_loop.hpp"
#include "tests/common/own_settings.hpp"
#include "tests/common/processes.hpp"
#include "tests/common/silent_pty.hpp"

#include <algorithm>
#include <cmath>

using namespace posicast::ui;
namespace engine = posicast::engine;

namespace {

using posicast::test::startRigd;
const auto stop = posicast::test::stopProcess;

// Chooses the serial rig in the dock with `path` typed in, as a user does, and presses Connect.
void connectSerial(MainWindow& w, const QString& path)
{
    w.rigDock()->setRigChoice(RigDock::RigChoice::SerialPort);
    auto* port = w.rigDock()->findChild<QComboBox*>(QStringLiteral("serialPort"));
    QVERIFY(port && port->isVisibleTo(w.rigDock()));
    port->setEditText(path);
    QCOMPARE(w.rigDock()->serialPort(), path);
    w.rigDock()->connectButton()->click();
}

} // namespace

class TestSerialWorkbench : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { posicast::test::useOwnSettings(); }

    void serialChoiceShowsPortControls()
    {
        RigDock dock;
        dock.show();
        auto* port = dock.findChild<QComboBox*>(QStringLiteral("serialPort"));
        QVERIFY(port && dock.findChild<QPushButton*>(QStringLiteral("serialRefresh")));
        QVERIFY(!port->isVisibleTo(&dock));
        dock.setRigChoice(RigDock::RigChoice::SerialPort);
        QCOMPARE(dock.rigChoice(), RigDock::RigChoice::SerialPort);
        QVERIFY(port->isVisibleTo(&dock));
        QCOMPARE(dock.serialBaudRate(), 921600);   // SerialRigOptions' default
        dock.setSerialPort(QStringLiteral("/tmp/typed-port"));
        dock.refreshSerialPorts();                  // a refresh keeps what was typed
        QCOMPARE(dock.serialPort(), QStringLiteral("/tmp/typed-port"));
    }

    void badPathIsABannerNamingIt()
    {
        MainWindow w;
        w.show();
        const QString bad = QStringLiteral("/nonexistent/posicast-no-such-port");
        QElapsedTimer clock;
        clock.start();
        connectSerial(w, bad);
        QVERIFY(clock.elapsed() < 500);              // the click returns at once; the attempt runs elsewhere
        QTRY_VERIFY_WITH_TIMEOUT(w.banner()->text().contains(bad), 6000);
        QCOMPARE(w.rigDock()->state(), RigDock::State::Disconnected);
        w.banner()->hide();
        QVERIFY(w.startRun());                       // Start tries again, and says so again
        QTRY_VERIFY_WITH_TIMEOUT(w.banner()->isVisible() && w.banner()->text().contains(bad), 6000);
        QCOMPARE(w.rigDock()->state(), RigDock::State::Disconnected);
        QVERIFY(w.engine() == nullptr || !w.engine()->isRunning());
    }

    void runsOnRigdAndReportsItsDeath()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString link = dir.filePath(QStringLiteral("arm"));
        QProcess rigd;
        QVERIFY(startRigd(rigd, {QStringLiteral("--rig"), QStringLiteral("arm"), QStringLiteral("--link"), link}));

        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        connectSerial(w, link);
        QTRY_VERIFY_WITH_TIMEOUT(w.rigDock()->state() == RigDock::State::Connected, 8000);

        // Start: frames arrive at the rig's rate, the position is a finite measurement from the far side.
        w.rigDock()->startButton()->click();
        QVERIFY2(w.engine() && w.engine()->isRunning(), qPrintable(w.banner()->text()));
        QCOMPARE(w.rigDock()->state(), RigDock::State::Running);
        QVERIFY(QTest::qWaitFor([&] { return w.framesReceived() > 500; }, 5000));
        const int position = w.engine()->layout().indexOf(engine::channel::kPosition);
        QVERIFY(position >= 0);
        QVERIFY(std::isfinite(w.lastFrame().values[static_cast<std::size_t>(position)]));
        QVERIFY((w.lastFrame().flags & engine::kRigFault) == 0);
        w.rigDock()->stopButton()->click();
        QVERIFY(!w.engine()->isRunning());
        QVERIFY(w.workbench()->drivenSerialRig()->faulted());   // tripped: STOP sent, the rig holds its safe value
        QCOMPARE(w.rigDock()->state(), RigDock::State::Connected);

        // Start again (the rig is connected afresh), then posicast-rigd dies without a word.
        w.rigDock()->startButton()->click();
        QTRY_VERIFY_WITH_TIMEOUT(w.engine() && w.engine()->isRunning(), 8000);
        const std::uint64_t before = w.framesReceived();
        QVERIFY(QTest::qWaitFor([&] { return w.framesReceived() > before + 200; }, 5000));
        rigd.kill();
        rigd.waitForFinished();
        // The fault ends the run: no frame after it is drawn as data, the program stops, the dock says the
        // link is down (not "connected, stopped"), and every plot marks the moment.
        QElapsedTimer clock;
        clock.start();
        QVERIFY(QTest::qWaitFor([&] { return w.rigDock()->state() == RigDock::State::LinkLost; }, 5000));
        QVERIFY(clock.elapsed() < 5000);
        QVERIFY(!w.engine()->isRunning());
        QVERIFY2(w.banner()->text().contains(link), qPrintable(w.banner()->text()));
        const QList<QLabel*> dockLabels = w.rigDock()->findChildren<QLabel*>();
        QVERIFY2(std::any_of(dockLabels.begin(), dockLabels.end(), [&](const QLabel* l) { return l->text().contains(link); }),
                 "the dock names the port that went down");
        const std::optional<std::uint64_t> faultTick = w.workbench()->faultTick();
        QVERIFY(faultTick.has_value());
        const SampleHistory& h = w.livePlots()->history();
        const auto ticks = h.ticks();
        const auto flags = h.flags();
        std::size_t after = 0;
        double heldReference = std::nan("");
        for (std::size_t i = 0; i < ticks.size(); ++i) {
            if (ticks[i] < *faultTick)
                continue;
            ++after;
            QVERIFY(flags[i] & engine::kRigFault);
            QVERIFY(!(flags[i] & engine::kShaperOn));   // no "shaper on" shading either
            for (std::size_t ch : {std::size_t{engine::kChanPosition}, std::size_t{engine::kChanAcceleration},
                                   std::size_t{engine::kChanOutput}})
                QVERIFY2(std::isnan(h.channel(ch)[i]), qPrintable(QStringLiteral("tick %1 drawn as data").arg(ticks[i])));
            const double r = h.channel(engine::kChanReference)[i];
            if (std::isnan(heldReference))
                heldReference = r;
            QCOMPARE(r, heldReference);   // the Steps program stopped
        }
        QVERIFY(after >= 1);
        for (TimePlot* plot : w.livePlots()->plots())
            QVERIFY(plot->isHidden() || w.livePlots()->events().size() >= 1);
        QVERIFY(std::any_of(w.livePlots()->events().begin(), w.livePlots()->events().end(),
                            [&](const PlotEvent& e) { return e.tick == *faultTick; }));
        // A frame after the fault reads "n/a" under the crosshair, not a value.
        w.livePlots()->timeline()->setLive(false);
        w.livePlots()->timeline()->setCursorTick(*faultTick);
        QVERIFY2(w.livePlots()->plots()[0]->readoutText().contains(QStringLiteral("n/a")),
                 qPrintable(w.livePlots()->plots()[0]->readoutText()));
        stop(rigd);
    }

    void closingTheWindowTripsTheRig()
    {
        QTemporaryDir dir;
        const QString link = dir.filePath(QStringLiteral("arm"));
        QProcess rigd;
        QVERIFY(startRigd(rigd, {QStringLiteral("--rig"), QStringLiteral("arm"), QStringLiteral("--link"), link}));
        MainWindow w;
        w.show();
        connectSerial(w, link);
        QTRY_VERIFY_WITH_TIMEOUT(w.rigDock()->state() == RigDock::State::Connected, 8000);
        QVERIFY(w.startRun());
        QTRY_VERIFY_WITH_TIMEOUT(w.framesReceived() > 200, 8000);
        QVERIFY(!w.workbench()->drivenSerialRig()->faulted());
        w.close();
        QVERIFY(!w.engine()->isRunning());
        QVERIFY(w.workbench()->drivenSerialRig()->faulted());
        QCOMPARE(w.workbench()->lastTripReason(), QString::fromLatin1(Workbench::kTripShutDown));
        stop(rigd);
    }

    void connectingShowsProgressKeepsTheWindowResponsiveAndCancels()
    {
        posicast::test::SilentPty pty;
        QVERIFY(pty.open());
        const QString silent = pty.slave;
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QElapsedTimer clock;
        clock.start();
        connectSerial(w, silent);
        QVERIFY(clock.elapsed() < 500);
        QCOMPARE(w.rigDock()->state(), RigDock::State::Connecting);
        QVERIFY(w.rigDock()->cancelButton()->isVisible());
        QVERIFY(!w.rigDock()->connectButton()->isEnabled());
        const QList<QLabel*> detail = w.rigDock()->findChildren<QLabel*>();
        bool saysConnecting = false;
        for (QLabel* label : detail)
            saysConnecting = saysConnecting || label->text().contains(QStringLiteral("Connecting to %1").arg(silent));
        QVERIFY(saysConnecting);
        // The window keeps working: its event loop runs and F2 toggles the shaper at once.
        const int ticks = posicast::test::timerTicksDuring(800);
        QVERIFY2(ticks >= 20, qPrintable(QString::number(ticks)));
        const bool shaperWasOn = w.findChild<QAction*>(QStringLiteral("actionShaper"))->isChecked();
        QTest::keyClick(&w, Qt::Key_F2);
        QCOMPARE(w.findChild<QAction*>(QStringLiteral("actionShaper"))->isChecked(), !shaperWasOn);
        QCOMPARE(w.rigDock()->state(), RigDock::State::Connecting);
        // Cancel ends the attempt: the dock is back to Disconnected at once, Connect is enabled again.
        w.rigDock()->cancelButton()->click();
        QCOMPARE(w.rigDock()->state(), RigDock::State::Disconnected);
        QVERIFY(!w.rigDock()->cancelButton()->isVisible());
        QVERIFY(w.rigDock()->connectButton()->isEnabled());
        QVERIFY(!w.workbench()->isConnecting());
        QTRY_VERIFY_WITH_TIMEOUT(pty.slaveClosed(), 2000);   // the attempt let go of the port
    }
};

QTEST_MAIN(TestSerialWorkbench)
#include "tst_serial_workbench.moc"
