// The Reference dock's excitation programs as a user meets them: the sine sweep, multisine and pulse
// train are selectable with their fields, run on the simulated arm with their progress shown (elapsed of
// total), are cancelled by choosing another program, are applied mid-run from the r then commanded, and
// an amplitude above the rig's excitation limit or a band above its Nyquist rate is refused naming it.
// With POSICAST_SCREENSHOT=path the main window is saved there during the sweep (docs/img/reference_sweep.png).
#include "ui/docks/reference_dock.hpp"
#include "ui/docks/shaping_dock.hpp"
#include "ui/main_window.hpp"
#include "ui/message_banner.hpp"
#include "ui/plots/live_plots.hpp"
#include "ui/plots/sample_history.hpp"
#include "tests/common/own_settings.hpp"
#include "tests/ui/main_window_fixture.hpp"

#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QProgressBar>
#include <QStackedWidget>
#include <QTest>

#include <cmath>

using namespace posicast::ui;
namespace engine = posicast::engine;
using posicast::ui::testing::showOnRig;
using posicast::ident::ExcitationKind;
using posicast::ident::ExcitationSettings;

namespace {
// 1 to 20 Hz over 4 s (four periods of 1 Hz), 0.1 rad.
ExcitationSettings shortSweep()
{
    return {ExcitationKind::Sweep, 1.0, 20.0, 4.0, 0.1, 0.0};
}

// The largest |r - about| in the plots' history from tick `from` on.
double largestSwing(const MainWindow& w, std::uint64_t from, double about)
{
    const SampleHistory& h = w.livePlots()->history();
    const auto r = static_cast<std::size_t>(w.engine()->layout().indexOf(engine::channel::kReference));
    double largest = 0.0;
    for (std::size_t i = 0; i < h.size(); ++i)
        if (h.ticks()[i] >= from)
            largest = std::max(largest, std::abs(h.channel(r)[i] - about));
    return largest;
}
} // namespace

class TestReferenceDock : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { posicast::test::useOwnSettings(); }

    void theThreeExcitationsAreSelectableWithTheirFields()
    {
        ReferenceDock dock;
        dock.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dock));
        auto* combo = dock.findChild<QComboBox*>(QStringLiteral("referenceProgram"));
        QStringList items;
        for (int i = 0; i < combo->count(); ++i)
            items << combo->itemText(i);
        for (const char* item : {"Sine sweep", "Multisine", "Pulse train"})
            QVERIFY2(items.contains(QLatin1String(item)), qPrintable(items.join(QLatin1Char(','))));
        auto* from = dock.findChild<QWidget*>(QStringLiteral("referenceExcitationFrom"));
        QVERIFY(from && !from->isVisible());
        dock.setProgramKind(ReferenceProgramChoice::Kind::Sweep);
        QVERIFY(from->isVisible());
        dock.setExcitation({ExcitationKind::Sweep, 0.5, 12.0, 30.0, 0.2, 0.0, 0.05, 3.0});
        ReferenceProgramChoice choice;
        QString error;
        QVERIFY(dock.program(choice, error));
        QCOMPARE(choice.kind, ReferenceProgramChoice::Kind::Sweep);
        const engine::ReferenceProgram sweep = choice.toReferenceProgram(0.1);
        QCOMPARE(sweep.kind, engine::ReferenceProgram::Kind::Sweep);
        QCOMPARE(sweep.excitation.fromHz, 0.5);
        QCOMPARE(sweep.excitation.toHz, 12.0);
        QCOMPARE(sweep.excitation.durationS, 30.0);
        QCOMPARE(sweep.excitation.amplitude, 0.2);
        QCOMPARE(sweep.excitation.offset, 0.1);   // about the r it starts from
        QCOMPARE(sweep.startS, 1.0);
        // The pulses' width and period only where they mean something.
        QLabel* widthLabel = nullptr;
        for (QLabel* l : dock.findChildren<QLabel*>())
            if (l->text() == QStringLiteral("Pulse width:"))
                widthLabel = l;
        QVERIFY(widthLabel && !widthLabel->isVisible());
        dock.setProgramKind(ReferenceProgramChoice::Kind::Pulses);
        QVERIFY(widthLabel->isVisible());
        QVERIFY(dock.program(choice, error));
        const engine::ReferenceProgram pulses = choice.toReferenceProgram(0.0);
        QCOMPARE(pulses.kind, engine::ReferenceProgram::Kind::Pulses);
        QCOMPARE(pulses.excitation.pulseWidthS, 0.05);
        QCOMPARE(pulses.excitation.pulsePeriodS, 3.0);
        dock.setProgramKind(ReferenceProgramChoice::Kind::Multisine);
        QVERIFY(from->isVisible() && !widthLabel->isVisible());
        QVERIFY(dock.program(choice, error));
        QCOMPARE(choice.toReferenceProgram(0.0).kind, engine::ReferenceProgram::Kind::Multisine);
    }

    void aSweepRunsWithItsProgressAndAnotherProgramCancelsIt()
    {
        MainWindow w;
        QVERIFY(showOnRig(w, RigDock::RigChoice::SimulatedArm));
        w.shapingDock()->setShaperOn(false);   // as an identification runs: the rig sees the excitation itself
        w.shapingDock()->setAdaptiveOn(false);
        ReferenceDock* dock = w.referenceDock();
        dock->setProgramKind(ReferenceProgramChoice::Kind::Sweep);
        dock->setExcitation(shortSweep());
        QVERIFY(w.startRun());
        QProgressBar* progress = dock->excitationProgress();
        QTRY_VERIFY_WITH_TIMEOUT(progress->isVisible(), 5000);
        // Elapsed of total while it runs (it begins 1 s after the start), then it swings r by its amplitude.
        QTRY_VERIFY_WITH_TIMEOUT(progress->value() > 100 && progress->value() < 1000, 20000);
        QVERIFY2(progress->format().contains(QStringLiteral("of 4 s")), qPrintable(progress->format()));
        // With POSICAST_SCREENSHOT=path the window is saved there mid-sweep (docs/img/reference_sweep.png).
        if (const QByteArray shot = qgetenv("POSICAST_SCREENSHOT"); !shot.isEmpty()) {
            QTRY_VERIFY_WITH_TIMEOUT(progress->value() > 600, 20000);
            QVERIFY(w.grab().save(QString::fromLocal8Bit(shot)));
        }
        QTRY_VERIFY_WITH_TIMEOUT(progress->value() == 1000, 30000);
        QVERIFY2(progress->format().contains(QStringLiteral("done")), qPrintable(progress->format()));
        const double swing = largestSwing(w, 0, 0.0);
        QVERIFY2(swing > 0.09 && swing <= 0.1 + 1e-12, qPrintable(QString::number(swing)));
        // At rest after it: r = its offset (0).
        const auto r = static_cast<std::size_t>(w.engine()->layout().indexOf(engine::channel::kReference));
        QTRY_VERIFY_WITH_TIMEOUT(w.lastFrame().tick > 5.2 * 500, 10000);
        QCOMPARE(w.lastFrame().values[r], 0.0);

        // Mid-run, a new sweep starts from the r then commanded; choosing the knob cancels it.
        dock->setProgramKind(ReferenceProgramChoice::Kind::Knob);
        QTRY_VERIFY_WITH_TIMEOUT(dock->programStatus()->isVisible(), 5000);
        QVERIFY(!progress->isVisible());
        dock->setProgramKind(ReferenceProgramChoice::Kind::Sweep);
        QTRY_VERIFY_WITH_TIMEOUT(progress->isVisible(), 5000);
        const std::uint64_t sent = w.lastFrame().tick;
        QTRY_VERIFY_WITH_TIMEOUT(progress->value() > 100, 20000);
        QTRY_VERIFY_WITH_TIMEOUT(largestSwing(w, sent, 0.0) > 0.05, 10000);
        dock->setProgramKind(ReferenceProgramChoice::Kind::Knob);   // cancel: r holds what was commanded then
        QTRY_VERIFY_WITH_TIMEOUT(!progress->isVisible(), 5000);
        const std::uint64_t cancelled = w.lastFrame().tick + 100;
        QTRY_VERIFY_WITH_TIMEOUT(w.lastFrame().tick > cancelled + 250, 10000);
        const double held = w.lastFrame().values[r];
        QTRY_VERIFY_WITH_TIMEOUT(w.lastFrame().tick > cancelled + 500, 10000);
        QCOMPARE(w.lastFrame().values[r], held);
        w.stopRun();
        QVERIFY(!(w.lastFrame().flags & engine::kEmergencyStop));
    }

    void theRigsLimitsAreRefusedNamingThem()
    {
        MainWindow w;
        QVERIFY(showOnRig(w, RigDock::RigChoice::SimulatedArm));
        ReferenceDock* dock = w.referenceDock();
        dock->setProgramKind(ReferenceProgramChoice::Kind::Multisine);
        ExcitationSettings tooLarge = shortSweep();
        tooLarge.amplitude = 0.8;   // the arm's limit: 0.5 rad
        dock->setExcitation(tooLarge);
        QVERIFY(!w.startRun());
        QVERIFY2(w.banner()->text().contains(QStringLiteral("excitation limit 0.5")), qPrintable(w.banner()->text()));
        ExcitationSettings tooHigh = shortSweep();
        tooHigh.toHz = 300.0;   // the arm samples at 500 Hz
        dock->setExcitation(tooHigh);
        QVERIFY(!w.startRun());
        QVERIFY2(w.banner()->text().contains(QStringLiteral("below half the rig's sample rate (250 Hz")),
                 qPrintable(w.banner()->text()));
        QVERIFY(QApplication::activeModalWidget() == nullptr);
        // Mid-run the same refusal shows in the dock, and the run goes on.
        dock->setProgramKind(ReferenceProgramChoice::Kind::Knob);
        QVERIFY(w.startRun());
        dock->setExcitation(tooLarge);
        dock->setProgramKind(ReferenceProgramChoice::Kind::Sweep);
        QTRY_VERIFY_WITH_TIMEOUT(dock->programStatus()->text().contains(QStringLiteral("excitation limit 0.5")), 5000);
        QVERIFY(w.engine()->isRunning());
        w.stopRun();
    }
};

QTEST_MAIN(TestReferenceDock)
#include "tst_reference_dock.moc"
