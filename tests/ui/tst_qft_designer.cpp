// The QFT designer window, offscreen: it opens on the built-in pendulum, a gain edited in the element
// table updates the live margins (checked against a hand evaluation of the seed's loop), undo restores
// (one step per edit, one per drag, named in the Undo action), and Apply hands G and F on.
#include "core/qft/controller_structure.hpp"
#include "ui/qft/nichols_chart.hpp"
#include "ui/qft/qft_designer_window.hpp"

#include <QAction>
#include <QApplication>
#include <QMessageBox>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTimer>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>

#include "core/qft/design.hpp"

#include <QFile>

#include <array>
#include <cmath>
#include <complex>

using namespace posicast::ui::qft;

namespace {

// Types text into a cell of a table view, as the user's editor does when it commits.
void type(QTableView* view, int row, int column, const QString& text)
{
    view->model()->setData(view->model()->index(row, column), text, Qt::EditRole);
}

QString cell(QTableView* view, int row, int column)
{
    return view->model()->data(view->model()->index(row, column), Qt::DisplayRole).toString();
}

// Two controllers with the same frequency response at a few frequencies across the design range.
bool sameController(const posicast::qft::Controller& a, const posicast::qft::Controller& b)
{
    for (double w : {0.1, 1.0, 10.0, 100.0})
        if (std::abs(a.atFrequency(w) - b.atFrequency(w)) > 1e-12 * std::abs(b.atFrequency(w)))
            return false;
    return a.elements().size() == b.elements().size();
}

// The margins table's row of a quantity at a design frequency (failing rows come first, so rows move).
int marginRow(QTableWidget* margins, const QString& omega, const QString& quantity)
{
    for (int row = 0; row < margins->rowCount(); ++row)
        if (margins->item(row, 0)->text() == omega && margins->item(row, 1)->text().startsWith(quantity))
            return row;
    return -1;
}

// max over the 16 edge plants of |P/(1+PG)| [dB] at omega, G = scale * seed G (seed 001, by hand)
double worstInputDisturbanceDb(double omega, double scale)
{
    const std::complex<double> s(0.0, omega);
    const std::complex<double> g = scale * 1955.8085 * (s + 1.616) / ((s + 17.46) * (s + 29.17));
    double worst = 0.0;
    for (int i = 0; i < 5; ++i)
        for (int k = 0; k < 5; ++k) {
            if (!(i == 0 || i == 4 || k == 0 || k == 4))
                continue;
            const double m = 0.54 + 0.03 * i, c = 0.9 + 0.05 * k;
            const std::complex<double> p = 1.0 / (m * s * s + c * s);
            worst = std::max(worst, std::abs(p / (1.0 + p * g)));
        }
    return 20.0 * std::log10(worst);
}
} // namespace

class TestQftDesigner : public QObject {
    Q_OBJECT
private slots:
    void gainEditUpdatesMargins()
    {
        QftDesignerWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* margins = w.findChild<QTableWidget*>(QStringLiteral("marginsTable"));
        auto* elements = w.findChild<QTableView*>(QStringLiteral("elementsTable"));
        QVERIFY(margins && elements);
        // input disturbance at 0.1 rad/s, margin = -15 dB - worst |y/dI|
        const int row = marginRow(margins, QStringLiteral("0.1"), QStringLiteral("|y/dI|"));
        QVERIFY(row >= 0);
        QCOMPARE(margins->item(row, 4)->text(), QString::number(-15.0 - worstInputDisturbanceDb(0.1, 1.0), 'f', 2));
        QCOMPARE(margins->item(row, 4)->text(), QStringLiteral("0.87"));
        const QString summaryBefore = w.findChild<QLabel*>(QStringLiteral("summaryLabel"))->text();

        // double the gain element (row 0, column k): +6.02 dB of loop gain
        QCOMPARE(cell(elements, 0, 1), QStringLiteral("6.206"));   // four digits shown, all of them kept
        QCOMPARE(elements->model()->data(elements->model()->index(0, 1), Qt::EditRole).toDouble(), 6.205646279);
        type(elements, 0, 1, QString::number(2.0 * 6.2056462786187225, 'g', 17));
        QCOMPARE(w.design().controller.elements()[0].gain, 2.0 * 6.2056462786187225);
        const int doubled = marginRow(margins, QStringLiteral("0.1"), QStringLiteral("|y/dI|"));
        QCOMPARE(margins->item(doubled, 4)->text(), QString::number(-15.0 - worstInputDisturbanceDb(0.1, 2.0), 'f', 2));
        QVERIFY(margins->item(doubled, 4)->text().toDouble() > 6.0);  // about 0.87 + 6.02 dB at low frequency
        // CPU time, so that a loaded machine does not fail the test; the status line shows wall-clock time
        QVERIFY2(w.lastUpdateCpuMs() < 100.0, qPrintable(QString::number(w.lastUpdateCpuMs())));

        // a negative gain makes the constant coefficient of every characteristic polynomial negative while the
        // leading one stays positive: by the sign condition no plant of the family is closed-loop stable
        type(elements, 0, 1, QStringLiteral("-6.2"));
        QVERIFY2(w.findChild<QLabel*>(QStringLiteral("summaryLabel"))->text().startsWith(QLatin1String("0 of 16")),
                 qPrintable(w.findChild<QLabel*>(QStringLiteral("summaryLabel"))->text()));
        type(elements, 0, 1, QString::number(2.0 * 6.2056462786187225, 'g', 17));

        // a bad value is refused, named and leaves the design (and the undo history) alone
        const int steps = w.document()->undoStack()->count();
        type(elements, 0, 1, QStringLiteral("abc"));
        QCOMPARE(w.design().controller.elements()[0].gain, 2.0 * 6.2056462786187225);
        QCOMPARE(w.document()->undoStack()->count(), steps);
        QCOMPARE(cell(elements, 0, 1), QString::number(2.0 * 6.2056462786187225, 'g', 4));   // the table shows the design

        // dragging the chart up by 6 dB multiplies the gain by 10^(6/20)
        // (in two moves of 3 dB: one drag, one undo step)
        emit w.chart()->dragged(3.0, 0.0);
        emit w.chart()->dragged(3.0, 0.0);
        QVERIFY(std::abs(w.design().controller.elements()[0].gain - 2.0 * 6.2056462786187225 * std::pow(10.0, 0.3)) < 1e-9);
        emit w.chart()->dragFinished();
        QCOMPARE(w.document()->undoStack()->count(), steps + 1);
        QVERIFY(w.findChild<QAction*>(QStringLiteral("actionUndo"))->text().contains(QStringLiteral("Drag")));
        QCOMPARE(cell(elements, 0, 1), QString::number(2.0 * 6.2056462786187225 * std::pow(10.0, 0.3), 'g', 4));

        // four edits (double, negative, double again, drag); undo all four: back to the seed's gain and margins
        for (int i = 0; i < 4; ++i)
            QTest::keySequence(&w, QKeySequence::Undo);
        QCOMPARE(w.design().controller.elements()[0].gain, 6.2056462786187225);
        QCOMPARE(margins->item(marginRow(margins, QStringLiteral("0.1"), QStringLiteral("|y/dI|")), 4)->text(), QStringLiteral("0.87"));
        QTest::keySequence(&w, QKeySequence::Redo);
        QCOMPARE(w.design().controller.elements()[0].gain, 2.0 * 6.2056462786187225);
        QTest::keySequence(&w, QKeySequence::Undo);
        QCOMPARE(w.findChild<QLabel*>(QStringLiteral("summaryLabel"))->text().section(QLatin1Char('|'), 0, 1),
                 summaryBefore.section(QLatin1Char('|'), 0, 1));
    }

    void specAndPlantEditsRecomputeTheBounds()
    {
        QftDesignerWindow w;
        auto* margins = w.findChild<QTableWidget*>(QStringLiteral("marginsTable"));
        auto* specs = w.findChild<QTableView*>(QStringLiteral("specsTable"));
        auto* parameters = w.findChild<QTableWidget*>(QStringLiteral("parametersTable"));
        // delta_dI from -15 to -14 dB: the worst |y/dI| at 0.1 rad/s stays, the margin grows by 1 dB
        type(specs, 0, 1, QStringLiteral("-14"));
        const int row = marginRow(margins, QStringLiteral("0.1"), QStringLiteral("|y/dI|"));
        QCOMPARE(margins->item(row, 4)->text(), QString::number(-14.0 - worstInputDisturbanceDb(0.1, 1.0), 'f', 2));
        QCOMPARE(margins->item(row, 4)->text(), QStringLiteral("1.87"));
        // M up to 0.72 kg: the family grows, the bounds are recomputed from it
        QCOMPARE(parameters->item(0, 0)->text(), QStringLiteral("M"));
        parameters->item(0, 2)->setText(QStringLiteral("0.72"));
        QCOMPARE(w.design().plant.parameters()[0].max, 0.72);
        // samples run over M first: the second plant has M = 0.54 + (0.72 - 0.54)/4 = 0.585
        QVERIFY(std::abs(w.design().plant.sample(w.design().sampling)[1].denominator().coefficient(2) - 0.585) < 1e-12);
        // a min above the nominal is refused and named
        parameters->item(0, 1)->setText(QStringLiteral("0.65"));
        QCOMPARE(w.design().plant.parameters()[0].min, 0.54);
        // Undo the plant edit and the spec edit: the plant editor and the margins follow the document.
        w.document()->undoStack()->undo();
        QCOMPARE(parameters->item(0, 2)->text().toDouble(), w.design().plant.parameters()[0].max);
        QVERIFY(w.design().plant.parameters()[0].max < 0.72);
        w.document()->undoStack()->undo();
        QCOMPARE(cell(specs, 0, 1), QStringLiteral("-15"));
        QCOMPARE(margins->item(marginRow(margins, QStringLiteral("0.1"), QStringLiteral("|y/dI|")), 4)->text(), QStringLiteral("0.87"));
    }

    void phaseStepOfTheBoundsIsSettable()
    {
        QftDesignerWindow w;
        auto* step = w.findChild<QDoubleSpinBox*>(QStringLiteral("phaseStep"));
        QVERIFY(step);
        QCOMPARE(step->value(), 1.0);
        step->setValue(2.5);
        QCOMPARE(w.design().phaseStepDeg, 2.5);
        step->setValue(0.5);
        QCOMPARE(w.design().phaseStepDeg, 0.5);
    }

    void trackingBandIsEditedInTheSpecTable()
    {
        QftDesignerWindow w;
        auto* specs = w.findChild<QTableView*>(QStringLiteral("specsTable"));
        int row = -1;
        for (int r = 0; r < static_cast<int>(w.design().specs.size()); ++r)
            if (w.design().specs[static_cast<std::size_t>(r)].kind == posicast::qft::SpecKind::Tracking)
                row = r;
        QVERIFY(row >= 0);
        // The seed's band as typed (pendulum-model.md): alpha = 24.75/(s^2+10s+25), beta = 101/(s^2+14s+100).
        QCOMPARE(cell(specs, row, 1), QStringLiteral("24.75 / 1 10 25 ; 101 / 1 14 100"));
        // Widen beta to 121/(s^2+16s+121): at 1 rad/s |beta| = 121/|120 + 16j| = 121/121.062 = 0.99949 (by hand).
        type(specs, row, 1, QStringLiteral("24.75 / 1 10 25 ; 121 / 1 16 121"));
        const auto& beta = w.design().specs[static_cast<std::size_t>(row)].beta;
        QVERIFY(std::abs(std::abs(beta.frequencyResponse(1.0)) - 121.0 / std::hypot(120.0, 16.0)) < 1e-12);
        // A malformed entry is refused, named, and the design kept.
        type(specs, row, 1, QStringLiteral("24.75 / 1 10 x ; 121 / 1 16 121"));
        QVERIFY(std::abs(std::abs(w.design().specs[static_cast<std::size_t>(row)].beta.frequencyResponse(1.0)) - 121.0 / std::hypot(120.0, 16.0)) < 1e-12);
        QCOMPARE(cell(specs, row, 1), QStringLiteral("24.75 / 1 10 25 ; 121 / 1 16 121"));
    }

    void chartAddsAndMovesElements()
    {
        QftDesignerWindow w;
        w.resize(1400, 860);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        // the right-click frequency is that of the L0 point under the mouse: at the 3 rad/s marker, 3 rad/s
        const auto markers = posicast::qft::nominalLoop(w.design(), {3.0});
        const QPointF at = w.chart()->toPixel(markers[0].phaseDeg, markers[0].gainDb);
        QVERIFY(std::abs(std::log10(w.chart()->nearestLoopFrequency(at) / 3.0)) < 0.01);
        w.addElementAt(posicast::qft::ElementKind::RealZero, 3.0);
        QCOMPARE(w.design().controller.elements().size(), std::size_t{5});
        QCOMPARE(w.design().controller.elements().back().omega, 3.0);
        // dragging right by 10 deg moves the selected zero down by 10^(-10/100)
        emit w.chart()->dragged(0.0, 10.0);
        emit w.chart()->dragFinished();
        QVERIFY(std::abs(w.design().controller.elements().back().omega - 3.0 * std::pow(10.0, -0.1)) < 1e-12);
    }

    void applyEmitsTheDesign()
    {
        QftDesignerWindow w;
        QSignalSpy spy(&w, &QftDesignerWindow::designApplied);
        w.findChild<QAction*>(QStringLiteral("actionApplyDesign"))->trigger();
        QCOMPARE(spy.count(), 1);
        const auto g = spy.at(0).at(0).value<posicast::qft::Controller>();
        QCOMPARE(g.elements().size(), std::size_t{4});
        const auto f = spy.at(0).at(1).value<posicast::qft::Controller>();
        QVERIFY(std::abs(f.atFrequency(0.0) - 0.9999670456417862) < 1e-12);
    }

    // For docs/img/qft-designer.png: POSICAST_SCREENSHOT_WAIT_MS=4000 on a real (Xvfb) display keeps the
    // window up while `import -window root` takes the picture (POSICAST_SCREENSHOT_TAB picks the analysis
    // tab; POSICAST_SCREENSHOT_FAILING=1 halves G's gain so that specs fail); skipped otherwise.
    void showForScreenshot()
    {
        const int waitMs = qEnvironmentVariableIntValue("POSICAST_SCREENSHOT_WAIT_MS");
        if (waitMs <= 0)
            QSKIP("set POSICAST_SCREENSHOT_WAIT_MS to keep the window up for a screenshot");
        QftDesignerWindow w;
        for (QCheckBox* box : w.findChildren<QCheckBox*>())
            if (box->objectName() == QLatin1String("showContours") || box->objectName() == QLatin1String("showTemplates"))
                box->setChecked(true);
        if (qEnvironmentVariableIntValue("POSICAST_SCREENSHOT_FAILING") == 1) {
            posicast::qft::Design d = w.design();
            d.controller.scaleGain(0.5);
            QVERIFY(w.setDesign(d));
        }
        if (auto* tabs = w.findChild<QTabWidget*>(QStringLiteral("analysisTabs")))
            tabs->setCurrentIndex(qEnvironmentVariableIntValue("POSICAST_SCREENSHOT_TAB"));
        w.move(0, 0);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        emit w.chart()->dragged(0.0, 0.0);  // the status line then shows the time of an edit, not of the first fill
        QTest::qWait(waitMs);
    }

    void badFileKeepsTheDesign()
    {
        QftDesignerWindow w;
        QVERIFY(!w.loadDesignFrom(QStringLiteral("/no/such/file.json")));
        QCOMPARE(w.design().frequencies.size(), std::size_t{12});
    }

    void failingSpecsComeFirstWithFrequencyAndMargin()
    {
        QftDesignerWindow w;
        auto* margins = w.findChild<QTableWidget*>(QStringLiteral("marginsTable"));
        // half the seed's gain: |y/dI| at 0.1 rad/s exceeds -15 dB by about 6.02 - 0.87 dB (by hand)
        posicast::qft::Design d = w.design();
        d.controller.scaleGain(0.5);
        QVERIFY(w.setDesign(d));
        const double expected = -15.0 - worstInputDisturbanceDb(0.1, 0.5);
        QVERIFY(expected < -5.0);
        const int row = marginRow(margins, QStringLiteral("0.1"), QStringLiteral("|y/dI|"));
        QCOMPARE(margins->item(row, 4)->text(), QString::number(expected, 'f', 2));
        // every failing row precedes every passing one, worst first
        int failing = 0;
        while (failing < margins->rowCount() && margins->item(failing, 4)->text().toDouble() < 0.0)
            ++failing;
        QVERIFY(failing > row);
        for (int r = 1; r < failing; ++r)
            QVERIFY(margins->item(r - 1, 4)->text().toDouble() <= margins->item(r, 4)->text().toDouble());
        for (int r = failing; r < margins->rowCount(); ++r)
            QVERIFY2(margins->item(r, 4)->text().toDouble() >= 0.0, qPrintable(margins->item(r, 1)->text()));
        // the status line names the worst failing specs with frequency and margin
        const QString summary = w.findChild<QLabel*>(QStringLiteral("summaryLabel"))->text();
        QVERIFY2(summary.contains(QStringLiteral("FAIL: ")), qPrintable(summary));
        const QString worst = QStringLiteral("spec %1 ").arg(margins->item(0, 1)->text().section(QStringLiteral("(spec "), 1).chopped(1));
        QVERIFY2(summary.contains(worst) && summary.contains(QStringLiteral(" rad/s by ")), qPrintable(summary + " / " + worst));
        QCOMPARE(w.failingSummary(), summary.section(QStringLiteral(" | "), 1, 1));
    }

    void aFailingDesignAsksBeforeItGoesToARunningRig()
    {
        QftDesignerWindow w;
        posicast::qft::Design d = w.design();
        d.controller.scaleGain(0.5);
        QVERIFY(w.setDesign(d));
        QVERIFY(!w.evaluation()->pass());
        QSignalSpy spy(&w, &QftDesignerWindow::designApplied);
        auto answer = [](QMessageBox::StandardButton button, bool* asked) {
            QTimer::singleShot(0, [button, asked] {
                auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
                if (box && box->objectName() == QLatin1String("confirmFailingApply")) {
                    *asked = true;
                    box->button(button)->click();
                }
            });
        };
        // no rig running: nothing to protect, no question
        w.applyToRig();
        QCOMPARE(spy.count(), 1);
        // a running rig: the user is asked; No keeps the rig's loop and says so in the designer
        w.setRigRunning(true);
        bool asked = false;
        answer(QMessageBox::No, &asked);
        w.applyToRig();
        QVERIFY(asked);
        QCOMPARE(spy.count(), 1);
        QVERIFY(w.applyResultText().startsWith(QStringLiteral("Not applied")));
        // Yes sends it
        asked = false;
        answer(QMessageBox::Yes, &asked);
        w.applyToRig();
        QVERIFY(asked);
        QCOMPARE(spy.count(), 2);
        // the rig's owner reports the result into the designer
        w.showApplyResult(true, QStringLiteral("Applied"));
        QCOMPARE(w.applyResultText(), QStringLiteral("Applied"));
    }

    void automaticShapingIsOneUndoStepAndCancels()
    {
        QftDesignerWindow w;
        const posicast::qft::Controller before = w.design().controller;
        const int steps = w.document()->undoStack()->count();
        w.setShapingBudget(400, 200);   // a short run: the test checks the plumbing, bench/ the optimiser
        QSignalSpy finished(&w, &QftDesignerWindow::shapingFinished);
        QVERIFY(w.startControllerShaping());
        QVERIFY(w.isShaping());
        QVERIFY(!w.startControllerShaping());   // one at a time
        QVERIFY(finished.wait(120000));
        QVERIFY(!w.isShaping());
        QCOMPARE(finished.at(0).at(0).toBool(), true);
        QCOMPARE(w.document()->undoStack()->count(), steps + 1);
        QCOMPARE(w.document()->undoStack()->undoText(), QStringLiteral("Shape G automatically"));
        QVERIFY(!sameController(w.design().controller, before));
        QCOMPARE(posicast::qft::ControllerStructure::of(w.design().controller).text(), std::string("z1p2"));
        w.document()->undoStack()->undo();
        QVERIFY(sameController(w.design().controller, before));

        // cancelled at once: G stays, no undo step
        QVERIFY(w.startControllerShaping());
        w.cancelShaping();
        QVERIFY(finished.wait(120000));
        QCOMPARE(finished.at(1).at(0).toBool(), false);
        QVERIFY(sameController(w.design().controller, before));
        QCOMPARE(w.document()->undoStack()->index(), steps);
    }

    void measuredTemplateIsImportedAndShown()
    {
        QftDesignerWindow w;
        // one corner plant of the seed's family (M = 0.54 kg, c = 0.9 N s/m) as a measured FRF, with rows at
        // every design frequency: it is already a member of the sampled template, so the bounds stay
        // exactly as they are, and the chart shows its loop points at each design frequency.
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("corner.csv"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Text));
        QByteArray csv = "frequency_rad_s,magnitude_db,phase_deg\n";
        std::vector<double> omegas = w.design().frequencies;
        omegas.insert(omegas.begin(), 0.05);
        omegas.push_back(200.0);
        for (double omega : omegas) {
            const std::complex<double> p = 1.0 / std::complex<double>(-0.54 * omega * omega, 0.9 * omega);
            csv += QByteArray::number(omega, 'g', 17) + ',' + QByteArray::number(20.0 * std::log10(std::abs(p)), 'g', 17) + ','
                   + QByteArray::number(std::arg(p) * 180.0 / M_PI, 'g', 17) + '\n';
        }
        file.write(csv);
        file.close();
        const auto boundsBefore = posicast::qft::computeBounds(w.design());
        const int steps = w.document()->undoStack()->count();
        QVERIFY(w.importMeasuredPlants({path}));
        QCOMPARE(w.design().measured.size(), std::size_t{1});
        QCOMPARE(w.design().measured[0].name, std::string("corner"));
        QCOMPARE(w.document()->undoStack()->count(), steps + 1);
        QCOMPARE(w.findChild<QTableWidget*>(QStringLiteral("measuredTable"))->rowCount(), 1);
        const auto boundsAfter = posicast::qft::computeBounds(w.design());
        for (std::size_t f = 0; f < boundsBefore.size(); ++f)
            for (std::size_t k = 0; k < boundsBefore[f].combined.allowed.size(); ++k) {
                const auto& a = boundsBefore[f].combined.allowed[k];
                const auto& b = boundsAfter[f].combined.allowed[k];
                QCOMPARE(a.size(), b.size());
                for (std::size_t i = 0; i < a.size(); ++i)
                    QVERIFY(std::abs(a[i].loDb - b[i].loDb) < 1e-6 || a[i].loDb == b[i].loDb);
            }
        const auto& shown = w.chart()->measuredTemplates();
        QCOMPARE(shown.size(), w.design().frequencies.size());
        const std::complex<double> s(0.0, 3.0);
        const std::complex<double> l = w.design().controller.atFrequency(3.0) / (0.54 * s * s + 0.9 * s);
        const auto at3 = static_cast<std::size_t>(std::find(w.design().frequencies.begin(), w.design().frequencies.end(), 3.0)
                                                  - w.design().frequencies.begin());
        QCOMPARE(shown[at3].size(), std::size_t{1});
        QVERIFY(std::abs(shown[at3][0].gainDb - 20.0 * std::log10(std::abs(l))) < 1e-9);
        // a file that is not a frequency response is refused and named; the design keeps one measured plant
        const QString bad = dir.filePath(QStringLiteral("bad.csv"));
        QFile badFile(bad);
        QVERIFY(badFile.open(QIODevice::WriteOnly | QIODevice::Text));
        badFile.write("1,2,3\n2,x,4\n");
        badFile.close();
        QVERIFY(!w.importMeasuredPlants({bad}));
        QCOMPARE(w.design().measured.size(), std::size_t{1});
        w.document()->undoStack()->undo();
        QVERIFY(w.design().measured.empty());
    }

    void boundColoursAreDistinctAndLabelsApart()
    {
        // neighbouring frequencies differ by CIE76 Delta E >= 25 (about "clearly different"), and each colour
        // reads as text on white with a WCAG contrast of at least 3:1
        auto lab = [](const QColor& c) {
            auto lin = [](double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
            const double r = lin(c.redF()), g = lin(c.greenF()), b = lin(c.blueF());
            const double x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047, y = 0.2126 * r + 0.7152 * g + 0.0722 * b,
                         z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
            auto f = [](double t) { return t > 216.0 / 24389.0 ? std::cbrt(t) : (24389.0 / 27.0 * t + 16.0) / 116.0; };
            return std::array<double, 4>{116.0 * f(y) - 16.0, 500.0 * (f(x) - f(y)), 200.0 * (f(y) - f(z)), y};
        };
        for (std::size_t i = 0; i < 12; ++i) {
            const auto a = lab(NicholsChart::frequencyColour(i));
            QVERIFY2(1.05 / (a[3] + 0.05) >= 3.0, qPrintable(QString::number(i)));
            if (i > 0) {
                const auto b = lab(NicholsChart::frequencyColour(i - 1));
                QVERIFY2(std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) >= 25.0, qPrintable(QString::number(i)));
            }
        }
        // the seed's loop markers crowd at high frequency: their labels still do not overlap each other
        QftDesignerWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const std::vector<QRectF> labels = w.chart()->markerLabelRects();
        int placed = 0;
        for (std::size_t i = 0; i < labels.size(); ++i) {
            if (labels[i].isEmpty())
                continue;
            ++placed;
            for (std::size_t k = 0; k < i; ++k)
                QVERIFY(!labels[i].intersects(labels[k]));
        }
        QVERIFY(placed >= 8);
        // the classical margins are shown for the nominal and the worst plant
        const QString readout = w.findChild<QLabel*>(QStringLiteral("stabilityMarginsLabel"))->text();
        const auto m = posicast::qft::familyMargins(w.design());
        QVERIFY2(readout.contains(QString::number(m.nominal.phaseMarginDeg, 'f', 1)) && readout.contains(QStringLiteral("Worst plant")),
                 qPrintable(readout));
    }

    void stepResponseSpecIsEditedAndRoundTrips()
    {
        QftDesignerWindow w;
        auto* specs = w.findChild<QTableView*>(QStringLiteral("specsTable"));
        auto* add = w.findChild<QComboBox*>();
        QVERIFY(specs);
        // add "tracking from a step response" through the add box
        QComboBox* box = nullptr;
        for (QComboBox* c : w.findChildren<QComboBox*>())
            if (c->findText(QStringLiteral("tracking from a step response (Mp, tr, ts)")) >= 0)
                box = c;
        QVERIFY(box && add);
        box->setCurrentIndex(box->findText(QStringLiteral("tracking from a step response (Mp, tr, ts)")));
        const int row = static_cast<int>(w.design().specs.size());
        for (QPushButton* b : w.findChildren<QPushButton*>())
            if (b->text() == QStringLiteral("Add") && b->parentWidget()->isAncestorOf(specs))
                b->click();
        QCOMPARE(static_cast<int>(w.design().specs.size()), row + 1);
        QCOMPARE(cell(specs, row, 1), QStringLiteral("Mp 10 %, tr 0.8 s, ts 1.5 s"));
        // typed: 5 % overshoot, 1 s rise, 3 s settling. beta's damping from the overshoot by hand:
        // zeta = -ln 0.05 / sqrt(pi^2 + ln^2 0.05) = 0.6901; alpha = s3^3/(s + s3)^3 with s3 = 4.2202/tr
        type(specs, row, 1, QStringLiteral("Mp 5 %, tr 1 s, ts 3 s"));
        const posicast::qft::Specification& s = w.design().specs[static_cast<std::size_t>(row)];
        QVERIFY(s.step);
        QCOMPARE(s.step->overshoot, 0.05);
        const double zeta = -std::log(0.05) / std::sqrt(M_PI * M_PI + std::log(0.05) * std::log(0.05));
        const auto& den = s.beta.denominator();   // s^2 + 2 zeta wn s + wn^2 (monic or not: the ratio)
        QVERIFY(std::abs(den.coefficient(1) / (2.0 * std::sqrt(den.coefficient(0) * den.coefficient(2))) - zeta) < 1e-9);
        const double sigma = s.alpha.denominator().coefficient(2) / (3.0 * s.alpha.denominator().coefficient(3));
        QVERIFY(std::abs(sigma - 4.2202) < 1e-3);
        // a figure out of range is refused and named; the spec stays
        type(specs, row, 1, QStringLiteral("Mp 150 %, tr 1 s, ts 3 s"));
        QCOMPARE(w.design().specs[static_cast<std::size_t>(row)].step->overshoot, 0.05);
        type(specs, row, 1, QStringLiteral("Mp 5 %, ts 3 s"));
        QCOMPARE(cell(specs, row, 1), QStringLiteral("Mp 5 %, tr 1 s, ts 3 s"));
        // saved and opened again: the figures, and the same models from them
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("step.json"));
        QVERIFY(w.saveDesignTo(path));
        QftDesignerWindow again;
        QVERIFY(again.loadDesignFrom(path));
        const posicast::qft::Specification& back = again.design().specs[static_cast<std::size_t>(row)];
        QVERIFY(back.step);
        QCOMPARE(back.step->riseTimeS, 1.0);
        QCOMPARE(back.step->settlingTimeS, 3.0);
        QVERIFY(std::abs(back.beta.frequencyResponse(2.0) - s.beta.frequencyResponse(2.0)) < 1e-12);
        QVERIFY(std::abs(back.alpha.frequencyResponse(2.0) - s.alpha.frequencyResponse(2.0)) < 1e-12);
        QCOMPARE(cell(again.findChild<QTableView*>(QStringLiteral("specsTable")), row, 1), QStringLiteral("Mp 5 %, tr 1 s, ts 3 s"));
    }
};

QTEST_MAIN(TestQftDesigner)
#include "tst_qft_designer.moc"
