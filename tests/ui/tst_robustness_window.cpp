// Tools ▸ Robustness: reachable from the menu and from the Shaping dock; a study fills the three views with
// what the study computed (a curve per shaper and the family's spread, histograms counting every sample,
// a map), recommends the study's shortest shaper under V_tol, and exports each view as PNG and SVG.
// With POSICAST_SCREENSHOT=path the window is saved there (docs/img/robustness.png, taken under Xvfb).
#include "core/control/impulse_shapers.hpp"
#include "ui/docks/shaping_dock.hpp"
#include "ui/main_window.hpp"
#include "ui/robustness/robustness_window.hpp"
#include "tests/common/own_settings.hpp"

#include <QAction>
#include <QApplication>
#include <QAreaSeries>
#include <QChart>
#include <QComboBox>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using posicast::ui::RobustnessWindow;

class TestRobustnessWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { posicast::test::useOwnSettings(); }

    void theMenuAndTheShapingDockOpenIt()
    {
        posicast::ui::MainWindow w;
        const auto shown = [] {
            for (QWidget* top : QApplication::topLevelWidgets())
                if (qobject_cast<RobustnessWindow*>(top) && top->isVisible())
                    return true;
            return false;
        };
        w.findChild<QAction*>(QStringLiteral("actionRobustness"))->trigger();
        QTRY_VERIFY(shown());
        for (QWidget* top : QApplication::topLevelWidgets())
            if (qobject_cast<RobustnessWindow*>(top))
                top->close();
        QTRY_VERIFY(!shown());
        w.findChild<posicast::ui::ShapingDock*>()->findChild<QPushButton*>(QStringLiteral("robustnessButton"))->click();
        QTRY_VERIFY(shown());
        for (QWidget* top : QApplication::topLevelWidgets())
            if (top != &w)
                top->close();
    }

    void aStudyFillsTheViewsAndExports()
    {
        RobustnessWindow window;
        window.setRig(QStringLiteral("pendulum"));
        window.setSamples(100);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.runStudy();
        QVERIFY(window.result().has_value());
        const auto& r = *window.result();
        // Sensitivity: the family's spread, the V_tol line and one curve per shaper, each the closed form.
        const QList<QAbstractSeries*> curves = window.sensitivityChart()->series();
        QCOMPARE(curves.size(), qsizetype(2 + r.shapers.size()));
        QVERIFY(qobject_cast<QAreaSeries*>(curves[0]) != nullptr);
        auto* zvd = qobject_cast<QLineSeries*>(curves[2 + 1]);
        QVERIFY(zvd->name().startsWith(QStringLiteral("ZVD")));
        const QPointF p = zvd->at(150); // the middle of 0.5 .. 1.5 omega_n: the nominal mode, where ZVD is zero
        QVERIFY(std::abs(p.x() - r.nominalModes[0].naturalFrequency) < 1e-9);
        QVERIFY(p.y() < 1e-6);
        // Histograms: every sample counted once per shaper.
        const QList<QAbstractSeries*> bars = window.histogramChart()->series();
        QCOMPARE(bars.size(), qsizetype(r.shapers.size()));
        for (QAbstractSeries* s : bars) {
            const auto* steps = qobject_cast<QLineSeries*>(s);
            double total = 0.0;
            for (int i = 0; i < steps->count(); i += 2)
                total += steps->at(i).y();
            QCOMPARE(total, 100.0);
        }
        // The recommendation names the study's.
        QVERIFY(r.recommended.has_value());
        QVERIFY(window.recommendation()->text().contains(QString::fromStdString(r.shapers[*r.recommended].title)));
        QCOMPARE(window.mapShaper()->count(), int(r.shapers.size()));

        QTemporaryDir dir;
        for (int tab = 0; tab < window.views()->count(); ++tab) {
            window.views()->setCurrentIndex(tab);
            const QString png = dir.filePath(QStringLiteral("view%1.png").arg(tab));
            const QString svg = dir.filePath(QStringLiteral("view%1.svg").arg(tab));
            QVERIFY(window.exportView(png));
            QVERIFY(window.exportView(svg));
            QVERIFY(!QImage(png).isNull());
            QFile file(svg);
            QVERIFY(file.open(QIODevice::ReadOnly));
            QVERIFY(file.readAll().contains("<svg"));
        }
        if (const QByteArray shot = qgetenv("POSICAST_SCREENSHOT"); !shot.isEmpty()) {
            window.views()->setCurrentIndex(0);
            QTest::qWait(200);
            QVERIFY(window.grab().save(QString::fromLocal8Bit(shot)));
        }
    }
};

QTEST_MAIN(TestRobustnessWindow)
#include "tst_robustness_window.moc"
