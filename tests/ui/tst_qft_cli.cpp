// posicast-cli qft bounds on designs small enough to solve by hand: a closed robust-stability bound and an
// empty intersection ("no LTI controller meets this here"), in text and JSON.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

namespace {
struct Result {
    int exitCode;
    QByteArray out;
    QString err;
};
Result bounds(const QByteArray& design, bool json)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("d.json"));
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        qFatal("cannot write the design");
    f.write(design);
    f.close();
    QStringList args{QStringLiteral("qft"), QStringLiteral("bounds"), QStringLiteral("--design"), path};
    if (json)
        args << QStringLiteral("--json");
    QProcess p;
    p.start(QStringLiteral(POSICAST_CLI_PATH), args);
    p.waitForFinished(60000);
    return {p.exitCode(), p.readAllStandardOutput(), QString::fromUtf8(p.readAllStandardError())};
}

// P = 1 (one plant, so the template is one point with r = 1) at 1 rad/s with the given specs
QByteArray onePointDesign(const QByteArray& specs)
{
    return R"({"format": "posicast-qft-design", "version": 1, "name": "one point",
        "plant": {"cases": [{"numerator": [1], "denominator": [1]}]},
        "frequencies": [1], "phaseStepDeg": 1, "specs": [)" + specs + R"(], "controller": [{"type": "gain", "k": 1}]})";
}
} // namespace

class TestQftCli : public QObject {
    Q_OBJECT
private slots:
    void closedRobustStabilityBound()
    {
        // |T| <= 1.2 = 1.5836 dB: at -180 deg |L0| <= 20 log10(6/11) = -5.26 dB or >= 20 log10 6 = 15.56 dB
        const QByteArray design = onePointDesign(
            R"({"kind": "robustStability", "limit": 1.2, "unit": "linear", "from": 1, "to": 1})");
        const Result r = bounds(design, true);
        QCOMPARE(r.exitCode, 0);
        const QJsonObject f = QJsonDocument::fromJson(r.out).object().value(QLatin1String("frequencies")).toArray()[0].toObject();
        const QJsonObject combined = f.value(QLatin1String("combined")).toObject();
        QCOMPARE(combined.value(QLatin1String("shape")).toString(), QStringLiteral("closed"));
        const QJsonArray at180 = combined.value(QLatin1String("allowedDb")).toArray()[180].toArray();
        QCOMPARE(at180.size(), 2);
        QVERIFY(at180[0].toArray()[0].isNull());  // -inf
        QVERIFY(std::abs(at180[0].toArray()[1].toDouble() - 20.0 * std::log10(6.0 / 11.0)) < 1e-9);
        QVERIFY(std::abs(at180[1].toArray()[0].toDouble() - 20.0 * std::log10(6.0)) < 1e-9);
        QVERIFY(at180[1].toArray()[1].isNull());  // +inf
        const Result text = bounds(design, false);
        QVERIFY2(text.out.contains("-180.0  [-inf, -5.26] U [15.56, +inf]"), text.out.constData());
    }

    void contradictorySpecsAreEmpty()
    {
        // P = 1: |S| <= 0.5 and |G S| = |T| <= 0.4 contradict, since |T| = |1 - S| >= 1 - |S| = 0.5
        const QByteArray design = onePointDesign(
            R"({"kind": "outputDisturbance", "limit": 0.5, "unit": "linear", "from": 1, "to": 1},
               {"kind": "controlEffort", "limit": 0.4, "unit": "linear", "from": 1, "to": 1})");
        const Result r = bounds(design, true);
        QCOMPARE(r.exitCode, 0);
        const QJsonObject f = QJsonDocument::fromJson(r.out).object().value(QLatin1String("frequencies")).toArray()[0].toObject();
        const QJsonObject combined = f.value(QLatin1String("combined")).toObject();
        QCOMPARE(combined.value(QLatin1String("shape")).toString(), QStringLiteral("empty"));
        for (const QJsonValue& phase : combined.value(QLatin1String("allowedDb")).toArray())
            QVERIFY(phase.toArray().isEmpty());
        const Result text = bounds(design, false);
        QVERIFY(text.out.contains("intersection: empty bound"));
        QVERIFY(text.out.contains("none (no LTI controller meets this here)"));
    }

    void pendulumPrefilterPassesTheCheck()
    {
        // the seed's F leaves [alpha, beta] above 10 rad/s; the shaped F keeps the whole family inside
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("F.json"));
        auto run = [](const QStringList& args) {
            QProcess p;
            p.start(QStringLiteral(POSICAST_CLI_PATH), args);
            p.waitForFinished(120000);
            return p.exitCode();
        };
        QCOMPARE(run({QStringLiteral("qft"), QStringLiteral("check"), QStringLiteral("--design"), QStringLiteral("builtin:pendulum")}), 1);
        QCOMPARE(run({QStringLiteral("qft"), QStringLiteral("prefilter"), QStringLiteral("--design"),
                      QStringLiteral("builtin:pendulum"), QStringLiteral("--out"), path}), 0);
        QCOMPARE(run({QStringLiteral("qft"), QStringLiteral("check"), QStringLiteral("--design"), path}), 0);
        QCOMPARE(run({QStringLiteral("qft"), QStringLiteral("check"), QStringLiteral("--design"), path,
                      QStringLiteral("--dense"), QStringLiteral("500")}), 0);
    }

    void pendulumShapeFromScratchPassesTheCheck()
    {
        // G from scratch with the seed's structure, then its own F: qft check passes, and G costs less
        // high-frequency gain than the seed's 1955.8 (6.2056 * 17.46 * 29.17 / 1.616)
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("G.json"));
        QProcess shape;
        shape.start(QStringLiteral(POSICAST_CLI_PATH), {QStringLiteral("qft"), QStringLiteral("shape"), QStringLiteral("--design"),
                                                        QStringLiteral("builtin:pendulum"), QStringLiteral("--out"), path,
                                                        QStringLiteral("--json")});
        shape.waitForFinished(300000);
        QCOMPARE(shape.exitCode(), 0);
        const QJsonObject r = QJsonDocument::fromJson(shape.readAllStandardOutput()).object();
        QCOMPARE(r.value(QLatin1String("structure")).toString(), QStringLiteral("z1p2"));
        QVERIFY(std::abs(r.value(QLatin1String("previousHighFrequencyGain")).toDouble() - 1955.8085) < 1e-3);
        QVERIFY(r.value(QLatin1String("highFrequencyGain")).toDouble() < 1955.8085);
        QProcess check;
        check.start(QStringLiteral(POSICAST_CLI_PATH), {QStringLiteral("qft"), QStringLiteral("check"), QStringLiteral("--design"), path});
        check.waitForFinished(60000);
        QVERIFY2(check.exitCode() == 0, check.readAllStandardOutput().constData());
    }
};

QTEST_GUILESS_MAIN(TestQftCli)
#include "tst_qft_cli.moc"
