// Tools ▸ Calibrate on the simulated pendulum: the menu opens it; Cancel, closing the window and the
// emergency stop end the excitation as a run's Stop does; a calibration (a 60 s sweep over 0.2–5 Hz, in real
// time) finds the first mode the pendulum's linearised model has — derived here from Table 1 of the seed
// and its controller G, independently of the product's modal analysis —, fills the modes and the ranking,
// exports the JSON of posicast-cli calibrate --json, and "Use recommended shaper" changes the Shaping
// dock's design in use; a calibration recorded by posicast-cli calibrate --record is identified again from
// the session library to the last digit.
// With POSICAST_SCREENSHOT=path the window is saved there after the calibration (docs/img/calibrate.png,
// taken under Xvfb: see docs/identification.md).
#include "core/ident/identification.hpp"
#include "ui/calibrate/calibrate_window.hpp"
#include "ui/calibrate/frf_plot.hpp"
#include "ui/docks/shaping_dock.hpp"
#include "ui/main_window.hpp"
#include "tests/common/processes.hpp"
#include "tests/ui/calibrate_fixture.hpp"
#include "tests/common/own_settings.hpp"

#include <Eigen/Dense>

#include <QAction>
#include <QApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <complex>

using posicast::ui::CalibrateWindow;
using posicast::ui::MainWindow;
using posicast::ui::Workbench;
using posicast::ui::testing::openCalibrate;
using posicast::ui::testing::sweep;

namespace {

struct ModalPair {
    double naturalFrequency; // [rad/s]
    double damping;
};

// The lowest underdamped mode of the pendulum's loop closed by G, from reference/pendulum-model.md
// linearised at rest (sin θ ≈ θ): M q̈ + C q̇ + K q = [F 0 0]ᵀ, q = (x, θ1, θ2), F = G(s)(−x) for the loop's
// poles (the prefilter sits outside the loop). Table 1: J1, J2, Jp = 7.5e-4, 0.0082, 0.001 kg m²;
// m, m1, m2, mp = 0.1, 0.1, 0.2, 0.2 kg; l1, l2 = 0.3, 0.7 m; c, c1, c2 = 1, 0.01, 0.01 kg/s.
// G(s) = 1955.8085 (s + 1.616) / ((s + 17.46)(s + 29.17)).
ModalPair pendulumFirstMode()
{
    const double J1 = 7.5e-4, J2 = 0.0082, Jp = 0.001, m = 0.1, m1 = 0.1, m2 = 0.2, mp = 0.2, l1 = 0.3, l2 = 0.7;
    const double c = 1.0, c1 = 0.01, c2 = 0.01, g = 9.81;
    using Row = Eigen::RowVector3d;
    const Row A1(1.0, -l1 / 2, 0.0), A2(1.0, -l1, -l2 / 2), Ap(1.0, -l1, -l2); // a1, a2, ap over q̈
    const Row e1(1, 0, 0), e2(0, 1, 0), e12(0, 1, 1);
    Eigen::Matrix3d M;
    M.row(0) = m * e1 + m1 * A1 + m2 * A2 + mp * Ap;
    M.row(1) = -m1 * (l1 / 2) * A1 + J1 * e2 - m2 * l1 * A2 + J2 * e12 - mp * l1 * Ap + Jp * e12;
    M.row(2) = -m2 * (l2 / 2) * A2 + J2 * e12 - mp * l2 * Ap + Jp * e12;
    const double k12 = m2 * g * l2 / 2 + mp * g * l2; // the sin(θ1 + θ2) terms
    Eigen::Matrix3d K = Eigen::Matrix3d::Zero();
    K(1, 1) = m1 * g * l1 / 2 + m2 * g * l1 + mp * g * l1 + k12;
    K(1, 2) = k12;
    K(2, 1) = k12;
    K(2, 2) = k12;
    const Eigen::Matrix3d C = Eigen::Vector3d(c, c1, c2).asDiagonal();
    // G in controllable canonical form: x_g' = [0 1; -a0 -a1] x_g + [0 1]ᵀ e, u = [b0 b1] x_g.
    const double gain = 1955.8085, a0 = 17.46 * 29.17, a1 = 17.46 + 29.17, b0 = gain * 1.616, b1 = gain;
    Eigen::Matrix<double, 8, 8> A = Eigen::Matrix<double, 8, 8>::Zero();
    const Eigen::Matrix3d Minv = M.inverse();
    A.block<3, 3>(0, 3) = Eigen::Matrix3d::Identity();
    A.block<3, 3>(3, 0) = -Minv * K;
    A.block<3, 3>(3, 3) = -Minv * C;
    A.block<3, 1>(3, 6) = Minv.col(0) * b0; // F = u on the slider's row
    A.block<3, 1>(3, 7) = Minv.col(0) * b1;
    A(6, 7) = 1.0;
    A(7, 6) = -a0;
    A(7, 7) = -a1;
    A(7, 0) = -1.0; // e = -x
    const Eigen::VectorXcd poles = A.eigenvalues();
    ModalPair lowest{1e300, 0.0};
    for (const std::complex<double>& s : poles)
        if (s.imag() > 1e-9 && std::abs(s) < lowest.naturalFrequency)
            lowest = {std::abs(s), -s.real() / std::abs(s)};
    return lowest;
}

} // namespace

class TestCalibrateWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { posicast::test::useOwnSettings(); }

    void theToolsMenuOpensItWithItsShortcut()
    {
        MainWindow w;
        QAction* action = w.findChild<QAction*>(QStringLiteral("actionCalibrate"));
        QVERIFY(action);
        QCOMPARE(action->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_I));
        action->trigger();
        QTRY_VERIFY(w.calibrateWindow() && w.calibrateWindow()->isVisible());
        // Without a rig it says what to do instead of starting.
        QVERIFY(!w.calibrateWindow()->runCalibration());
        QVERIFY(w.calibrateWindow()->statusLabel()->text().contains(QStringLiteral("Connect")));
        w.calibrateWindow()->close();
        QTRY_VERIFY(!w.calibrateWindow());
    }

    void cancelClosingAndTheEmergencyStopEndTheExcitation()
    {
        QTemporaryDir dir;
        MainWindow w;
        w.setSessionLibrary(dir.filePath(QStringLiteral("sessions.sqlite")));
        QVERIFY(w.connectRig(posicast::ui::RigDock::RigChoice::SimulatedPendulum));
        Workbench* bench = w.workbench();

        // Cancel: the run stops as on Stop (the rig tripped), nothing is identified.
        CalibrateWindow* window = openCalibrate(w);
        window->setExcitation(sweep(0.2, 5.0, 30.0));
        QVERIFY(window->runCalibration());
        QVERIFY(bench->isRunning());
        QCOMPARE(window->phase(), CalibrateWindow::Phase::Exciting);
        QTRY_VERIFY(window->progressBar()->value() > 0);
        QVERIFY(window->cancelButton()->isEnabled());
        window->cancelButton()->click();
        QVERIFY(!bench->isRunning());
        QCOMPARE(bench->lastTripReason(), QString::fromLatin1(Workbench::kTripStopped));
        QCOMPARE(window->phase(), CalibrateWindow::Phase::Idle);
        QVERIFY(!window->result().has_value());
        QVERIFY(window->runButton()->isEnabled());

        // Closing the window during the excitation stops it too.
        QVERIFY(window->runCalibration());
        QTRY_VERIFY(window->progressBar()->value() > 0);
        window->close();
        QVERIFY(!bench->isRunning());
        QCOMPARE(bench->lastTripReason(), QString::fromLatin1(Workbench::kTripStopped));
        QTRY_VERIFY(!w.calibrateWindow());

        // F12: the rig goes to its safe state as in any run, the calibration is abandoned; Stop ends the run.
        window = openCalibrate(w);
        QVERIFY(window->runCalibration());
        QTRY_VERIFY(window->progressBar()->value() > 0);
        w.findChild<QAction*>(QStringLiteral("actionEmergencyStop"))->trigger();
        QCOMPARE(bench->state(), Workbench::State::EmergencyStopped);
        QCOMPARE(window->phase(), CalibrateWindow::Phase::Idle);
        QVERIFY(window->statusLabel()->text().contains(QStringLiteral("Emergency stop")));
        QTRY_VERIFY(bench->emergencyStopTick().has_value());
        w.stopRun();
        QVERIFY(!bench->isRunning());
        QVERIFY(!window->result().has_value());
        window->close();
    }

    void aRecordedCalibrationIsIdentifiedAgain()
    {
        QTemporaryDir dir;
        const QString library = dir.filePath(QStringLiteral("sessions.sqlite"));
        const posicast::test::CliResult cli = posicast::test::runCli(
            {QStringLiteral("calibrate"), QStringLiteral("--rig"), QStringLiteral("pendulum"), QStringLiteral("--to"),
             QStringLiteral("5"), QStringLiteral("--duration"), QStringLiteral("40"), QStringLiteral("--record"),
             QStringLiteral("--db"), library, QStringLiteral("--json")});
        QVERIFY2(cli.exitCode == 0, qPrintable(cli.err));
        const QJsonArray expected = QJsonDocument::fromJson(cli.out.toUtf8()).object()[QStringLiteral("modes")].toArray();
        QVERIFY(!expected.isEmpty());

        MainWindow w;
        w.setSessionLibrary(library);
        CalibrateWindow* window = openCalibrate(w);
        window->setExcitation(sweep(0.2, 5.0, 40.0)); // the band of the analysis
        QVERIFY(window->identifySession(1));
        QTRY_VERIFY_WITH_TIMEOUT(window->phase() == CalibrateWindow::Phase::Idle, 30000);
        QVERIFY2(window->result().has_value(), qPrintable(window->statusLabel()->text()));
        const auto& modes = window->result()->fit.modes;
        QCOMPARE(qsizetype(modes.size()), expected.size());
        for (std::size_t i = 0; i < modes.size(); ++i)
            QCOMPARE(modes[i].mode.naturalFrequency, expected[qsizetype(i)].toObject()[QStringLiteral("naturalFrequency")].toDouble());
        QCOMPARE(window->modesTable()->rowCount(), int(modes.size()));
        QVERIFY(window->modesTable()->item(0, 4)->text() != QStringLiteral("—")); // the pendulum's model beside
        // A session that is not there says so.
        QVERIFY(window->identifySession(99));
        QTRY_VERIFY_WITH_TIMEOUT(window->phase() == CalibrateWindow::Phase::Idle, 30000);
        QVERIFY(!window->result().has_value());
        QVERIFY(window->statusLabel()->text().contains(QStringLiteral("99")));
        window->close();
    }

    void aCalibrationOnThePendulumFindsItsFirstModeAndItsShaper()
    {
        const ModalPair model = pendulumFirstMode();
        // posicast-cli modes --rig pendulum prints 3.220 rad/s, ζ 0.1238 for the same model.
        QVERIFY2(std::abs(model.naturalFrequency - 3.220) < 0.005, qPrintable(QString::number(model.naturalFrequency)));

        QTemporaryDir dir;
        MainWindow w;
        w.setSessionLibrary(dir.filePath(QStringLiteral("sessions.sqlite")));
        w.resize(1200, 800);
        QVERIFY(w.connectRig(posicast::ui::RigDock::RigChoice::SimulatedPendulum));
        CalibrateWindow* window = openCalibrate(w);
        QVERIFY(QTest::qWaitForWindowExposed(window));
        // The band holds the three modes (0.51, 1.86, 3.16 Hz); 60 s give Welch segments of 15 s, 0.067 Hz
        // apart: three bins across the first mode's half-power band (2 ζ f = 0.13 Hz).
        window->setExcitation(sweep(0.2, 5.0, 60.0));
        QVERIFY(window->runCalibration());
        QTRY_VERIFY_WITH_TIMEOUT(window->phase() == CalibrateWindow::Phase::Idle, 240000);
        QVERIFY2(window->result().has_value(), qPrintable(window->statusLabel()->text()));
        QVERIFY(!w.workbench()->isRunning()); // the run ended with the excitation
        QCOMPARE(w.workbench()->lastTripReason(), QString::fromLatin1(Workbench::kTripStopped));

        if (const QByteArray shot = qgetenv("POSICAST_SCREENSHOT"); !shot.isEmpty()) {
            QTest::qWait(300);
            QVERIFY(window->grab().save(QString::fromLocal8Bit(shot)));
        }
        const posicast::ident::Identification& id = *window->result();
        QVERIFY(!id.fit.modes.empty());
        const posicast::ident::IdentifiedMode& first = id.fit.modes.front();
        // The simulation keeps its sines and its payload swings through 0.1 m: its first mode lies within
        // about 1 % of the linearised one (docs/identification.md); 60 s give σ(ωn) ≈ 2 %, σ(ζ) ≈ 15 %.
        // Tolerances: 5 % in ωn, 40 % in ζ.
        QVERIFY2(std::abs(first.mode.naturalFrequency / model.naturalFrequency - 1.0) < 0.05,
                 qPrintable(QStringLiteral("ωn %1 against %2").arg(first.mode.naturalFrequency).arg(model.naturalFrequency)));
        QVERIFY2(std::abs(first.mode.damping / model.damping - 1.0) < 0.4,
                 qPrintable(QStringLiteral("ζ %1 against %2").arg(first.mode.damping).arg(model.damping)));
        QVERIFY(first.naturalFrequencySigma > 0.0 && first.dampingSigma > 0.0);

        // The tables: one row per mode with the model beside it, one row per ranked shaper.
        QTableWidget* modes = window->modesTable();
        QCOMPARE(modes->rowCount(), int(id.fit.modes.size()));
        QVERIFY(modes->item(0, 1)->text().contains(QStringLiteral("±")));
        QCOMPARE(modes->item(0, 4)->text(), QLocale().toString(model.naturalFrequency, 'f', 3));
        QVERIFY(modes->item(0, 5)->text().endsWith(QStringLiteral("%")));
        QTableWidget* ranking = window->rankingTable();
        QVERIFY(!id.ranking.empty());
        QCOMPARE(ranking->rowCount(), int(id.ranking.size()));
        QCOMPARE(ranking->currentRow(), 0);
        QVERIFY(ranking->item(0, 5)->text().startsWith(QStringLiteral("recommended")));
        QVERIFY(!window->plot()->curves().frequencyHz.empty());
        QCOMPARE(window->plot()->curves().shapers.size(), id.ranking.size()); // every candidate's curve (tst_calibrate_window_graph)

        // The JSON has calibrate --json's schema.
        const QString jsonPath = dir.filePath(QStringLiteral("calibration.json"));
        QVERIFY(window->exportJson(jsonPath));
        QFile file(jsonPath);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
        QCOMPARE(json[QStringLiteral("rig")].toString(), QStringLiteral("pendulum"));
        QCOMPARE(json[QStringLiteral("excitation")].toString(), QStringLiteral("sweep"));
        QCOMPARE(json[QStringLiteral("durationS")].toDouble(), 60.0);
        const QJsonObject firstJson = json[QStringLiteral("modes")].toArray().at(0).toObject();
        QCOMPARE(firstJson[QStringLiteral("naturalFrequency")].toDouble(), first.mode.naturalFrequency);
        QCOMPARE(firstJson[QStringLiteral("frequencyHz")].toDouble(), first.frequencyHz());
        QCOMPARE(json[QStringLiteral("shapers")].toArray().size(), qsizetype(id.ranking.size()));
        QVERIFY(window->saveGraph(dir.filePath(QStringLiteral("frf.svg"))));
        QVERIFY(window->saveGraph(dir.filePath(QStringLiteral("frf.png"))));

        // "Use recommended shaper": the Shaping dock designs it and says so.
        posicast::ui::ShapingDock* dock = w.shapingDock();
        const QString before = dock->inUseText();
        const posicast::ident::ShaperCandidate& best = id.ranking.front();
        QVERIFY(window->useShaperButton()->isEnabled());
        window->useShaperButton()->click();
        QCOMPARE(dock->method(), best.spec.method);
        QVERIFY(!dock->adaptiveOn());
        QVERIFY(dock->shaperOn());
        const std::vector<posicast::ui::ModeEntry> entries = dock->modes();
        QCOMPARE(entries.size(), std::min<std::size_t>(best.modes.size(), posicast::ui::ShapingDock::kMaxModes));
        QVERIFY(std::abs(entries[0].naturalFrequencyRadS - best.modes[0].naturalFrequency) < 0.01);
        QCOMPARE(dock->impulsesShown(), best.sequence.size());
        QVERIFY(dock->inUseText() != before);
        const QString title = QCoreApplication::translate(
            "posicast::control", posicast::control::shaperMethodInfo(best.spec.method).label.data());
        QVERIFY2(dock->inUseText().contains(title), qPrintable(dock->inUseText()));
        window->close();
    }
};

QTEST_MAIN(TestCalibrateWindow)
#include "tst_calibrate_window.moc"
