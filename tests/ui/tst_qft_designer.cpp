// The QFT designer window, offscreen: it opens on the built-in pendulum, a gain edited in the element
// table updates the live margins (checked against a hand evaluation of the seed's loop), undo restores
// (one step per edit, one per drag, named in the Undo action), and Apply hands G and F on.
#include "ui/qft/nichols_chart.hpp"
#include "ui/qft/qft_designer_window.hpp"

#include <QAction>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>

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
        // row 0: input disturbance at 0.1 rad/s, margin = -15 dB - worst |y/dI|
        QCOMPARE(margins->item(0, 0)->text(), QStringLiteral("0.1"));
        QCOMPARE(margins->item(0, 4)->text(), QString::number(-15.0 - worstInputDisturbanceDb(0.1, 1.0), 'f', 2));
        QCOMPARE(margins->item(0, 4)->text(), QStringLiteral("0.87"));
        const QString summaryBefore = w.findChild<QLabel*>(QStringLiteral("summaryLabel"))->text();

        // double the gain element (row 0, column k): +6.02 dB of loop gain
        QCOMPARE(cell(elements, 0, 1).toDouble(), 6.2056463);
        type(elements, 0, 1, QString::number(2.0 * 6.2056462786187225, 'g', 17));
        QCOMPARE(w.design().controller.elements()[0].gain, 2.0 * 6.2056462786187225);
        QCOMPARE(margins->item(0, 4)->text(), QString::number(-15.0 - worstInputDisturbanceDb(0.1, 2.0), 'f', 2));
        QVERIFY(margins->item(0, 4)->text().toDouble() > 6.0);  // about 0.87 + 6.02 dB at low frequency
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
        QCOMPARE(cell(elements, 0, 1), QString::number(2.0 * 6.2056462786187225, 'g', 8));   // the table shows the design

        // dragging the chart up by 6 dB multiplies the gain by 10^(6/20)
        // (in two moves of 3 dB: one drag, one undo step)
        emit w.chart()->dragged(3.0, 0.0);
        emit w.chart()->dragged(3.0, 0.0);
        QVERIFY(std::abs(w.design().controller.elements()[0].gain - 2.0 * 6.2056462786187225 * std::pow(10.0, 0.3)) < 1e-9);
        emit w.chart()->dragFinished();
        QCOMPARE(w.document()->undoStack()->count(), steps + 1);
        QVERIFY(w.findChild<QAction*>(QStringLiteral("actionUndo"))->text().contains(QStringLiteral("Drag")));
        QCOMPARE(cell(elements, 0, 1), QString::number(2.0 * 6.2056462786187225 * std::pow(10.0, 0.3), 'g', 8));

        // four edits (double, negative, double again, drag); undo all four: back to the seed's gain and margins
        for (int i = 0; i < 4; ++i)
            QTest::keySequence(&w, QKeySequence::Undo);
        QCOMPARE(w.design().controller.elements()[0].gain, 6.2056462786187225);
        QCOMPARE(margins->item(0, 4)->text(), QStringLiteral("0.87"));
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
        QCOMPARE(margins->item(0, 4)->text(), QString::number(-14.0 - worstInputDisturbanceDb(0.1, 1.0), 'f', 2));
        QCOMPARE(margins->item(0, 4)->text(), QStringLiteral("1.87"));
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
        QCOMPARE(margins->item(0, 4)->text(), QStringLiteral("0.87"));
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
    // tab); skipped otherwise.
    void showForScreenshot()
    {
        const int waitMs = qEnvironmentVariableIntValue("POSICAST_SCREENSHOT_WAIT_MS");
        if (waitMs <= 0)
            QSKIP("set POSICAST_SCREENSHOT_WAIT_MS to keep the window up for a screenshot");
        QftDesignerWindow w;
        for (QCheckBox* box : w.findChildren<QCheckBox*>())
            if (box->objectName() == QLatin1String("showContours") || box->objectName() == QLatin1String("showTemplates"))
                box->setChecked(true);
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
};

QTEST_MAIN(TestQftDesigner)
#include "tst_qft_designer.moc"
