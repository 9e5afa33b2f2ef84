// One recorded run, three readers of its metrics: `posicast-cli run --json` (measured online while it ran),
// `posicast-cli sessions show --json` (from the stored session) and the Compare window (offscreen). They
// use one metrics API, so they must report the same overshoot and settling time in the same stated band,
// step by step.
#include "tests/common/processes.hpp"
#include "ui/sessions/compare_window.hpp"

#include <QApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace posicast;

namespace {
bool same(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }
} // namespace

class TestMetricsAgree : public QObject {
    Q_OBJECT
private slots:
    void runShowAndCompareReportTheSameMetrics()
    {
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("lib.posicast"));
        // The unshaped pendulum rings: overshoot and a settling time that both depend on the band.
        const test::CliResult run = test::runCli({QStringLiteral("run"), QStringLiteral("--rig"), QStringLiteral("pendulum"),
                                                  QStringLiteral("--shaper"), QStringLiteral("off"), QStringLiteral("--duration"),
                                                  QStringLiteral("30"), QStringLiteral("--record"), QStringLiteral("--db"), db,
                                                  QStringLiteral("--json")});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        const QJsonObject ran = QJsonDocument::fromJson(run.out.toUtf8()).object();
        const QJsonArray ranSteps = ran.value(QStringLiteral("steps")).toArray();
        QVERIFY(ranSteps.size() >= 2);

        const test::CliResult show = test::runCli({QStringLiteral("sessions"), QStringLiteral("show"), QStringLiteral("1"),
                                                   QStringLiteral("--db"), db, QStringLiteral("--json")});
        QVERIFY2(show.exitCode == 0, qPrintable(show.err));
        const QJsonObject shown = QJsonDocument::fromJson(show.out.toUtf8()).object().value(QStringLiteral("metrics")).toObject();
        const QJsonArray shownSteps = shown.value(QStringLiteral("steps")).toArray();

        // The band is stated, and it is the same.
        QCOMPARE(ran.value(QStringLiteral("settlingBandPercent")).toDouble(), 3.0);
        QCOMPARE(shown.value(QStringLiteral("settlingBandPercent")).toDouble(), 3.0);
        QCOMPARE(ran.value(QStringLiteral("measuredChannel")).toString(), shown.value(QStringLiteral("measuredChannel")).toString());
        QCOMPARE(shownSteps.size(), ranSteps.size());
        for (qsizetype k = 0; k < ranSteps.size(); ++k) {
            const QJsonObject a = ranSteps[k].toObject();
            const QJsonObject b = shownSteps[k].toObject();
            for (const char* key : {"timeS", "overshootPercent", "settlingBandPercent", "settlingTimeS", "residualRms", "rmsAcceleration"})
                QVERIFY2(same(a.value(QLatin1String(key)).toDouble(), b.value(QLatin1String(key)).toDouble()),
                         qPrintable(QStringLiteral("step %1 %2: run %3, show %4").arg(k).arg(QLatin1String(key))
                                        .arg(a.value(QLatin1String(key)).toDouble()).arg(b.value(QLatin1String(key)).toDouble())));
        }
        const QJsonObject first = ranSteps[0].toObject();
        QVERIFY(first.value(QStringLiteral("overshootPercent")).toDouble() > 10.0); // unshaped: it does ring
        QVERIFY(first.value(QStringLiteral("settlingTimeS")).toDouble() > 1.0);

        // The Compare window measures the first step of the same session.
        ui::CompareWindow w(db, 1, 1);
        QVERIFY2(w.isValid(), qPrintable(w.errorText()));
        QVERIFY(w.metricsA().firstStep());
        const auto& m = *w.metricsA().firstStep();
        QVERIFY(same(100.0 * m.overshoot, first.value(QStringLiteral("overshootPercent")).toDouble()));
        QVERIFY(same(m.settlingTime, first.value(QStringLiteral("settlingTimeS")).toDouble()));
        QCOMPARE(100.0 * m.settlingBand, 3.0);
        QTableWidget* table = w.metricsTable();
        QCOMPARE(table->verticalHeaderItem(1)->text(), QStringLiteral("Settling time (3 % band) [s]"));
        QCOMPARE(table->item(0, 0)->text(), QString::number(first.value(QStringLiteral("overshootPercent")).toDouble(), 'f', 1));
        QCOMPARE(table->item(1, 0)->text(), QString::number(first.value(QStringLiteral("settlingTimeS")).toDouble(), 'f', 3));
    }
};

QTEST_MAIN(TestMetricsAgree)
#include "tst_metrics_agree.moc"
