// Calibrations in the session library, end to end on the simulated arm: a short calibration recorded from
// Tools ▸ Calibrate (a 20 s sweep over 1–10 Hz, in real time, "Record the run as a session" on) finds the
// arm's first mode; the session browser marks it as a calibration, describes its excitation and offers
// "Open in Calibrate" for it — not for a run that is not a calibration, whose button says why —; opening it
// from there shows in the Calibrate window the modes of the original result, identified from the
// recorded samples over the recorded band although the window's controls were changed in between.
#include "core/ident/identification.hpp"
#include "ui/calibrate/calibrate_window.hpp"
#include "ui/main_window.hpp"
#include "ui/sessions/session_browser.hpp"
#include "tests/ui/calibrate_fixture.hpp"
#include "tests/ui/sessions_fixture.hpp"
#include "tests/common/own_settings.hpp"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using posicast::ui::CalibrateWindow;
using posicast::ui::MainWindow;
using posicast::ui::SessionBrowser;
using posicast::ui::Workbench;
using posicast::ui::testing::openCalibrate;
using posicast::ui::testing::sweep;

namespace {

int rowOf(QTableWidget* table, qint64 session)
{
    for (int row = 0; row < table->rowCount(); ++row)
        if (table->item(row, 0)->data(Qt::UserRole).toLongLong() == session)
            return row;
    return -1;
}

} // namespace

class TestCalibrateWindowSessions : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { posicast::test::useOwnSettings(); }

    void aRecordedCalibrationReopensFromTheSessionBrowser()
    {
        QTemporaryDir dir;
        const QString library = dir.filePath(QStringLiteral("sessions.sqlite"));
        MainWindow w;
        w.setSessionLibrary(library);
        QVERIFY(w.connectRig(posicast::ui::RigDock::RigChoice::SimulatedArm));
        Workbench* bench = w.workbench();
        CalibrateWindow* window = openCalibrate(w);
        QVERIFY(window);
        QCOMPARE(window->calibrationList()->count(), 0);

        // 20 s give Welch segments of 5 s (0.2 Hz apart) and the 2 Hz mode four bins across its half-power band
        // (2 ζ f = 0.34 Hz for ζ 0.084).
        const posicast::ident::ExcitationSettings recorded = sweep(1.0, 10.0, 20.0);
        window->setExcitation(recorded);
        window->findChild<QCheckBox*>(QStringLiteral("recordCalibration"))->setChecked(true);
        QVERIFY(window->runCalibration());
        QTRY_VERIFY_WITH_TIMEOUT(window->phase() == CalibrateWindow::Phase::Idle, 180000);
        QVERIFY2(window->result().has_value(), qPrintable(window->statusLabel()->text()));
        QTRY_VERIFY_WITH_TIMEOUT(!bench->isRunning() && !bench->recorder(), 30000);   // the session is written
        const std::vector<posicast::ident::IdentifiedMode> original = window->result()->fit.modes;
        QVERIFY(!original.empty());
        qInfo("first mode: %.3f ± %.3f rad/s, zeta %.4f ± %.4f", original.front().mode.naturalFrequency,
              original.front().naturalFrequencySigma, original.front().mode.damping, original.front().dampingSigma);
        // The arm's first mode: 12.709 rad/s in its model (posicast-cli modes --rig arm, docs/identification.md);
        // a 20 s sweep finds it within 5 %.
        QVERIFY2(std::abs(original.front().mode.naturalFrequency / 12.709 - 1.0) < 0.05,
                 qPrintable(QString::number(original.front().mode.naturalFrequency)));
        // The window lists it among the recorded calibrations.
        QTRY_COMPARE(window->calibrationList()->count(), 1);
        const qint64 calibration = window->calibrationList()->itemData(0).toLongLong();
        // A run that is not a calibration, in the same library.
        const qint64 step = posicast::ui::testing::recordStep(library.toStdString(), "step", false);

        // Other controls in the window now: the re-opened calibration must not need them.
        window->setExcitation(sweep(3.0, 30.0, 12.0));

        w.openSessionBrowser();
        SessionBrowser* browser = w.sessionBrowser();
        QVERIFY(browser);
        browser->reload();
        QTableWidget* table = browser->table();
        const int calibrationRow = rowOf(table, calibration), stepRow = rowOf(table, step);
        QVERIFY(calibrationRow >= 0 && stepRow >= 0);
        const int kindColumn = 5;
        QCOMPARE(table->horizontalHeaderItem(kindColumn)->text(), QStringLiteral("Kind"));
        QCOMPARE(table->item(calibrationRow, kindColumn)->text(), QStringLiteral("calibration"));
        QCOMPARE(table->item(stepRow, kindColumn)->text(), QString());
        QVERIFY(table->item(calibrationRow, 0)->text().contains(QStringLiteral("calibration")));   // its default name

        // Not a calibration: not offered, and the button says why.
        browser->selectSessions({step});
        QVERIFY(!browser->openInCalibrateButton()->isEnabled());
        QVERIFY(browser->openInCalibrateButton()->toolTip().contains(QStringLiteral("Only a calibration")));

        browser->selectSessions({calibration});
        QVERIFY(browser->openInCalibrateButton()->isEnabled());
        const QLabel* details = nullptr;
        for (const QLabel* label : browser->findChildren<QLabel*>())
            if (label->text().contains(QStringLiteral("Calibration:")))
                details = label;
        QVERIFY(details);
        QVERIFY2(details->text().contains(QStringLiteral("sine sweep, 1 to 10 Hz, 20 s")), qPrintable(details->text()));

        browser->openInCalibrateButton()->click();
        QCOMPARE(w.calibrateWindow(), window);
        QTRY_VERIFY_WITH_TIMEOUT(window->phase() == CalibrateWindow::Phase::Idle, 60000);
        QVERIFY2(window->result().has_value(), qPrintable(window->statusLabel()->text()));
        // The same samples over the same band: the same modes, to the last digit.
        const std::vector<posicast::ident::IdentifiedMode>& reopened = window->result()->fit.modes;
        QCOMPARE(reopened.size(), original.size());
        for (std::size_t i = 0; i < original.size(); ++i) {
            QCOMPARE(reopened[i].mode.naturalFrequency, original[i].mode.naturalFrequency);
            QCOMPARE(reopened[i].mode.damping, original[i].mode.damping);
        }
        QCOMPARE(window->modesTable()->rowCount(), int(original.size()));
        const posicast::ident::ExcitationSettings shown = window->excitation();
        QCOMPARE(shown.fromHz, recorded.fromHz);
        QCOMPARE(shown.toHz, recorded.toHz);
        QCOMPARE(shown.durationS, recorded.durationS);
        QCOMPARE(shown.amplitude, recorded.amplitude);
        browser->close();
        window->close();
    }
};

QTEST_MAIN(TestCalibrateWindowSessions)
#include "tst_calibrate_window_sessions.moc"
