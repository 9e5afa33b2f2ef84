// The Calibrate window's graph, on a calibration of the simulated pendulum recorded by posicast-cli
// calibrate --record (a 40 s sweep over 0.2–5 Hz, its three modes) and re-opened from the window's list of
// recorded calibrations: it is identified over its own excitation (the CLI's modes to the last digit, the
// controls showing that excitation); the graph holds one curve per ranked shaper, each the measured |H|
// times the shaper's residual vibration V(f) computed here from its impulses by the closed form (and, for
// ZV, from impulses computed here from the ZV formulas), or S_yy V² on the PSD view; the legend names each
// shaper (its short title) with the ranking's predicted vibration and duration, in the ranking's order and
// colours; a selected row is emphasised and "Every shaper" off leaves only it, in the SVG too. A session
// that is not a calibration is not in the list; one recorded before the excitation was kept opens over the
// window's band.
#include "core/control/shaper_registry.hpp"
#include "core/ident/identification.hpp"
#include "core/storage/database.hpp"
#include "ui/calibrate/calibrate_window.hpp"
#include "ui/calibrate/frf_plot.hpp"
#include "ui/main_window.hpp"
#include "tests/common/processes.hpp"
#include "tests/ui/calibrate_fixture.hpp"
#include "tests/ui/sessions_fixture.hpp"
#include "tests/common/own_settings.hpp"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QPushButton>
#include <QSet>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

using posicast::ui::CalibrateWindow;
using posicast::ui::FrfPlot;
using posicast::ui::MainWindow;
using posicast::ui::testing::openCalibrate;
using posicast::ui::testing::sweep;

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct Impulse {
    double t, a;
};

// Residual vibration of impulses on a mode (ω [rad/s], ζ), Singhose's closed form:
// V = e^{-ζ ω t_N} |Σ A_j e^{ζ ω t_j} e^{i ω √(1-ζ²) t_j}| / Σ A_j.
double residual(const std::vector<Impulse>& impulses, double omega, double zeta)
{
    const double wd = omega * std::sqrt(1.0 - zeta * zeta), tn = impulses.back().t;
    std::complex<double> sum = 0.0;
    double total = 0.0;
    for (const Impulse& p : impulses) {
        sum += p.a * std::exp(zeta * omega * (p.t - tn)) * std::complex<double>(std::cos(wd * p.t), std::sin(wd * p.t));
        total += p.a;
    }
    return std::abs(sum) / total;
}

// The damping the window assumes at f: that of the identified mode nearest in log frequency (at most 0.99).
double dampingAt(double hz, const std::vector<posicast::ident::IdentifiedMode>& modes)
{
    const posicast::ident::IdentifiedMode* nearest = nullptr;
    for (const auto& m : modes)
        if (!nearest || std::abs(std::log(kTwoPi * hz / m.mode.naturalFrequency))
                            < std::abs(std::log(kTwoPi * hz / nearest->mode.naturalFrequency)))
            nearest = &m;
    return std::min(0.99, nearest->mode.damping);
}

std::vector<Impulse> impulsesOf(const posicast::ident::ShaperCandidate& c)
{
    std::vector<Impulse> out;
    for (const auto& p : c.sequence.impulses())
        out.push_back({p.time, p.amplitude});
    return out;
}

bool near(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

} // namespace

class TestCalibrateWindowGraph : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;
    QString m_library;
    QJsonObject m_cli;   // calibrate --json of the recorded calibration

private slots:
    void initTestCase()
    {
        posicast::test::useOwnSettings();
        m_library = m_dir.filePath(QStringLiteral("sessions.sqlite"));
        const posicast::test::CliResult cli = posicast::test::runCli(
            {QStringLiteral("calibrate"), QStringLiteral("--rig"), QStringLiteral("pendulum"), QStringLiteral("--to"),
             QStringLiteral("5"), QStringLiteral("--duration"), QStringLiteral("40"), QStringLiteral("--record"),
             QStringLiteral("--db"), m_library, QStringLiteral("--json")});
        QVERIFY2(cli.exitCode == 0, qPrintable(cli.err));
        m_cli = QJsonDocument::fromJson(cli.out.toUtf8()).object();
        QVERIFY(m_cli[QStringLiteral("modes")].toArray().size() >= 2);   // multi-mode candidates too
        // A run that is not a calibration, in the same library (session 2).
        QCOMPARE(posicast::ui::testing::recordStep(m_library.toStdString(), "step", false), std::int64_t(2));
    }

    void theGraphDrawsWhatEveryRankedShaperLeaves()
    {
        MainWindow w;
        w.setSessionLibrary(m_library);
        CalibrateWindow* window = openCalibrate(w);
        QVERIFY(QTest::qWaitForWindowExposed(window));
        // The list holds the calibration only.
        QComboBox* list = window->calibrationList();
        QCOMPARE(list->count(), 1);
        QCOMPARE(list->itemData(0).toLongLong(), qint64(1));
        // Other controls than the calibration's: re-opening sets them to its own.
        posicast::ident::ExcitationSettings other;
        other.kind = posicast::ident::ExcitationKind::Pulses;
        other.fromHz = 1.0;
        other.toHz = 20.0;
        other.durationS = 30.0;
        other.amplitude = 0.05;
        window->setExcitation(other);
        QVERIFY(window->openCalibrationButton()->isEnabled());
        window->openCalibrationButton()->click();
        QTRY_VERIFY_WITH_TIMEOUT(window->phase() == CalibrateWindow::Phase::Idle, 60000);
        QVERIFY2(window->result().has_value(), qPrintable(window->statusLabel()->text()));
        QVERIFY2(window->statusLabel()->text().contains(QStringLiteral("its own excitation")),
                 qPrintable(window->statusLabel()->text()));
        const posicast::ident::ExcitationSettings shown = window->excitation();
        QCOMPARE(int(shown.kind), int(posicast::ident::ExcitationKind::Sweep));
        QCOMPARE(shown.fromHz, m_cli[QStringLiteral("fromHz")].toDouble());
        QCOMPARE(shown.toHz, m_cli[QStringLiteral("toHz")].toDouble());
        QCOMPARE(shown.durationS, m_cli[QStringLiteral("durationS")].toDouble());
        QCOMPARE(shown.amplitude, m_cli[QStringLiteral("amplitude")].toDouble());

        const posicast::ident::Identification& id = *window->result();
        const QJsonArray cliModes = m_cli[QStringLiteral("modes")].toArray();
        QCOMPARE(qsizetype(id.fit.modes.size()), cliModes.size());
        for (std::size_t i = 0; i < id.fit.modes.size(); ++i)
            QCOMPARE(id.fit.modes[i].mode.naturalFrequency, cliModes[qsizetype(i)].toObject()[QStringLiteral("naturalFrequency")].toDouble());

        // One curve per ranked shaper, each |H| V with V from the closed form.
        FrfPlot* plot = window->plot();
        const posicast::ui::FrfCurves& curves = plot->curves();
        QTableWidget* ranking = window->rankingTable();
        QCOMPARE(curves.shapers.size(), id.ranking.size());
        QCOMPARE(ranking->rowCount(), int(id.ranking.size()));
        QCOMPARE(plot->shownShapers().size(), id.ranking.size());
        QVERIFY(!curves.frequencyHz.empty());
        for (std::size_t i = 0; i < id.ranking.size(); ++i) {
            const std::vector<Impulse> impulses = impulsesOf(id.ranking[i]);
            const std::vector<double> drawn = plot->shaperCurve(i);
            QCOMPARE(drawn.size(), curves.frequencyHz.size());
            for (std::size_t k = 0; k < drawn.size(); ++k) {
                const double f = curves.frequencyHz[k];
                const double expected = std::abs(curves.measured[k]) * residual(impulses, kTwoPi * f, dampingAt(f, id.fit.modes));
                QVERIFY2(near(drawn[k], expected), qPrintable(QStringLiteral("shaper %1 at %2 Hz: %3 against %4")
                                                                  .arg(i).arg(f).arg(drawn[k]).arg(expected)));
            }
        }

        // ZV on the dominant mode from its own formulas: A = [1, K] / (1 + K) at [0, π / ωd],
        // K = e^{-ζ π / √(1-ζ²)}: the candidate is that sequence, and its curve is |H| V of those impulses.
        const auto zv = std::find_if(id.ranking.begin(), id.ranking.end(), [](const posicast::ident::ShaperCandidate& c) {
            return c.spec.method == posicast::control::ShaperMethod::Zv && c.modes.size() == 1;
        });
        QVERIFY(zv != id.ranking.end());
        const double wn = zv->modes.front().naturalFrequency, zeta = zv->modes.front().damping;
        const double K = std::exp(-zeta * std::numbers::pi / std::sqrt(1.0 - zeta * zeta));
        const std::vector<Impulse> zvImpulses{{0.0, 1.0 / (1.0 + K)}, {std::numbers::pi / (wn * std::sqrt(1.0 - zeta * zeta)), K / (1.0 + K)}};
        const std::vector<Impulse> designed = impulsesOf(*zv);
        QCOMPARE(designed.size(), std::size_t(2));
        for (std::size_t j = 0; j < 2; ++j)
            QVERIFY(near(designed[j].t, zvImpulses[j].t) && near(designed[j].a, zvImpulses[j].a));
        QVERIFY(residual(zvImpulses, wn, zeta) < 1e-12);   // the notch on its mode
        const std::vector<double> zvCurve = plot->shaperCurve(std::size_t(zv - id.ranking.begin()));
        for (std::size_t k = 0; k < curves.frequencyHz.size(); ++k) {
            const double f = curves.frequencyHz[k];
            QVERIFY(near(zvCurve[k], std::abs(curves.measured[k]) * residual(zvImpulses, kTwoPi * f, dampingAt(f, id.fit.modes))));
        }

        // The legend: the ranking's order, its numbers, its colours (one per method, distinct), dashed for the
        // candidates designed for every mode.
        QSet<QRgb> colours;
        for (const posicast::control::ShaperMethodInfo& info : posicast::control::shaperMethods())
            if (info.kind == posicast::control::ShaperKind::Impulse)
                colours.insert(FrfPlot::shaperColour(info.method).rgb());
        int impulseMethods = 0;
        for (const posicast::control::ShaperMethodInfo& info : posicast::control::shaperMethods())
            impulseMethods += info.kind == posicast::control::ShaperKind::Impulse ? 1 : 0;
        QCOMPARE(colours.size(), impulseMethods);
        bool anyAllModes = false;
        for (int row = 0; row < ranking->rowCount(); ++row) {
            const posicast::ui::ShaperCurve& curve = curves.shapers[std::size_t(row)];
            const QString label = curve.label;
            const std::string_view title = posicast::control::shaperMethodInfo(id.ranking[std::size_t(row)].spec.method).title;
            QVERIFY2(label.startsWith(QString::fromUtf8(title.data(), qsizetype(title.size())) + QLatin1Char(' ')), qPrintable(label));
            QVERIFY2(label.contains(ranking->item(row, 2)->text() + QStringLiteral(" %")), qPrintable(label));
            QVERIFY2(label.contains(ranking->item(row, 3)->text() + QStringLiteral(" s")), qPrintable(label));
            QCOMPARE(curve.colour, FrfPlot::shaperColour(id.ranking[std::size_t(row)].spec.method));
            QCOMPARE(curve.allModes, id.ranking[std::size_t(row)].modes.size() > 1);
            anyAllModes = anyAllModes || curve.allModes;
            QVERIFY(!ranking->item(row, 0)->icon().isNull());   // the swatch of its line
        }
        QVERIFY(anyAllModes);

        // The recommended shaper is emphasised; selecting a row emphasises its curve instead.
        QCOMPARE(plot->selectedShaper(), 0);
        ranking->selectRow(2);
        QCOMPARE(plot->selectedShaper(), 2);
        const QString svgAll = m_dir.filePath(QStringLiteral("all.svg"));
        QVERIFY(window->saveGraph(svgAll));
        window->allShapersBox()->setChecked(false);
        QCOMPARE(plot->shownShapers(), std::vector<std::size_t>{2});
        const QString svgOne = m_dir.filePath(QStringLiteral("one.svg"));
        QVERIFY(window->saveGraph(svgOne));
        QVERIFY(window->saveGraph(m_dir.filePath(QStringLiteral("one.png"))));
        window->allShapersBox()->setChecked(true);
        QCOMPARE(plot->shownShapers().size(), id.ranking.size());
        const auto text = [](const QString& path) {
            QFile file(path);
            return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
        };
        const QString all = text(svgAll), one = text(svgOne);
        const QString selected = curves.shapers[2].label.toHtmlEscaped(), first = curves.shapers[0].label.toHtmlEscaped();
        QVERIFY2(all.contains(selected) && all.contains(first), qPrintable(selected));
        QVERIFY(one.contains(selected));
        QVERIFY(!one.contains(first));

        // The acceleration PSD view: S_yy V² at the same bins.
        window->graphMagnitudeBox()->setCurrentIndex(window->graphMagnitudeBox()->findData(int(FrfPlot::Magnitude::OutputPsd)));
        QCOMPARE(plot->magnitude(), FrfPlot::Magnitude::OutputPsd);
        for (std::size_t i = 0; i < id.ranking.size(); ++i) {
            const std::vector<Impulse> impulses = impulsesOf(id.ranking[i]);
            const std::vector<double> drawn = plot->shaperCurve(i);
            for (std::size_t k = 0; k < drawn.size(); ++k) {
                const double f = curves.frequencyHz[k];
                const auto bin = std::find(id.spectra.frequencyHz.begin(), id.spectra.frequencyHz.end(), f);
                QVERIFY(bin != id.spectra.frequencyHz.end());
                const double v = residual(impulses, kTwoPi * f, dampingAt(f, id.fit.modes));
                QVERIFY(near(drawn[k], id.spectra.outputPsd[std::size_t(bin - id.spectra.frequencyHz.begin())] * v * v));
            }
        }
        window->close();
    }

    void otherSessionsOpenOverTheWindowsBand()
    {
        MainWindow w;
        w.setSessionLibrary(m_library);
        CalibrateWindow* window = openCalibrate(w);
        // Not a calibration: identified over the band set in the window, and said so.
        window->setExcitation(sweep(0.5, 10.0, 20.0));
        QVERIFY(window->identifySession(2));
        QTRY_VERIFY_WITH_TIMEOUT(window->phase() == CalibrateWindow::Phase::Idle, 60000);
        QVERIFY2(window->result().has_value(), qPrintable(window->statusLabel()->text()));   // a step: no mode, but a result
        QVERIFY2(window->statusLabel()->text().contains(QStringLiteral("not a calibration")),
                 qPrintable(window->statusLabel()->text()));
        QCOMPARE(window->excitation().fromHz, 0.5);

        // A calibration recorded before the excitation was kept (its event removed): over the window's band.
        posicast::storage::Database(m_library.toStdString()).exec("DELETE FROM event WHERE kind = 'excitation'");
        window->setExcitation(sweep(0.3, 5.0, 40.0));
        QVERIFY(window->identifySession(1));
        QTRY_VERIFY_WITH_TIMEOUT(window->phase() == CalibrateWindow::Phase::Idle, 60000);
        QVERIFY2(window->result().has_value(), qPrintable(window->statusLabel()->text()));
        QVERIFY2(window->statusLabel()->text().contains(QStringLiteral("without its excitation")),
                 qPrintable(window->statusLabel()->text()));
        QCOMPARE(window->excitation().fromHz, 0.3);
        QVERIFY(window->plot()->curves().frequencyHz.front() >= 0.3);
        window->close();
    }
};

QTEST_MAIN(TestCalibrateWindowGraph)
#include "tst_calibrate_window_graph.moc"
