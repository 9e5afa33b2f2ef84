// QFT designs as JSON: every element and spec kind survives a save and a load; bad members are named.
#include "core/io/qft_design_json.hpp"
#include "core/qft/step_specs.hpp"
#include "tests/common/error_message.hpp"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace posicast::qft;
using namespace posicast::io;

namespace {
QString errorOf(const QByteArray& json)
{
    return posicast::test::messageOf<std::invalid_argument>([&] { designFromJson(json); });
}
const QByteArray kMinimal = R"({"format": "posicast-qft-design", "version": 1,
    "plant": {"cases": [{"numerator": [1], "denominator": [1, 1, 0]}]},
    "frequencies": [1], "specs": [], "controller": []})";
} // namespace

class TestQftDesignJson : public QObject {
    Q_OBJECT
private slots:
    void roundTripKeepsEverything()
    {
        Design d = loadDesign(QStringLiteral("builtin:pendulum"));
        std::vector<Element> extra = d.controller.elements();
        Element e;
        e.kind = ElementKind::Notch, e.omega = 7, e.zeta = 0.05, e.zeta2 = 0.4;
        extra.push_back(e);
        e.kind = ElementKind::ComplexPole, e.omega = 40, e.zeta = 0.6;
        extra.push_back(e);
        e.kind = ElementKind::LeadLag, e.omega = 3, e.omega2 = 30;
        extra.push_back(e);
        e.kind = ElementKind::Integrator;
        extra.push_back(e);
        d.controller = Controller(extra);
        d.specs.push_back(robustStabilityFromMargins(6, 45, 0.1, 100));
        Specification effort;
        effort.kind = SpecKind::ControlEffort, effort.fromRadPerSec = 1, effort.toRadPerSec = 10;
        effort.weight = Rational::fromDescending({10, 0}, {1, 100});
        d.specs.push_back(effort);
        for (SpecKind kind : {SpecKind::InputDisturbanceEffort, SpecKind::SensorNoise, SpecKind::WeightedSensitivity}) {
            Specification s;
            s.kind = kind, s.fromRadPerSec = 0.1, s.toRadPerSec = 10, s.limit = 0.7;
            if (kind == SpecKind::WeightedSensitivity)
                s.weight = Rational::fromDescending({0.5, 2}, {1, 0.02});
            d.specs.push_back(s);
        }

        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("d.json"));
        saveDesign(d, path);
        const Design back = loadDesign(path);
        QCOMPARE(back.name, d.name);
        QCOMPARE(back.note, d.note);
        QVERIFY(QString::fromStdString(back.note).contains(QLatin1String("1955.8085")));
        QCOMPARE(back.frequencies, d.frequencies);
        QCOMPARE(back.controller.rational(), d.controller.rational());
        QCOMPARE(back.prefilter.rational(), d.prefilter.rational());
        QCOMPARE(back.specs.size(), d.specs.size());
        for (std::size_t i = 0; i < d.specs.size(); ++i) {
            QCOMPARE(back.specs[i].kind, d.specs[i].kind);
            for (double w : {0.3, 3.0})
                QVERIFY(std::abs(back.specs[i].limitAt(w) - d.specs[i].limitAt(w)) < 1e-12 * d.specs[i].limitAt(w));
        }
        QCOMPARE(back.plant.sample(back.sampling).size(), std::size_t{16});
        QCOMPARE(back.plant.nominal(), d.plant.nominal());
    }
    void stepFiguresBecomeModels()
    {
        // the file's step figures load as the models of core/qft/step_specs (checked there against
        // their step responses); here: the same models, and a step on the wrong kind is named
        QByteArray json = kMinimal;
        json.replace("\"specs\": []", R"("specs": [
            {"kind": "tracking", "from": 0.1, "to": 10, "step": {"overshoot": 0.1, "settlingTime": 1.5, "riseTime": 0.8}},
            {"kind": "outputDisturbance", "from": 0.1, "to": 10, "step": {"peak": 0.1, "settlingTime": 2}},
            {"kind": "inputDisturbance", "from": 0.1, "to": 10, "step": {"peak": 0.05, "settlingTime": 3}}])");
        const Design d = designFromJson(json);
        QCOMPARE(d.specs.size(), std::size_t{3});
        QCOMPARE(d.specs[0].beta, upperTrackingModel(0.1, 1.5));
        QCOMPARE(d.specs[0].alpha, lowerTrackingModel(0.8));
        QCOMPARE(*d.specs[1].weight, outputDisturbanceWeight(0.1, 2.0));
        QCOMPARE(*d.specs[2].weight, inputDisturbanceWeight(0.05, 3.0));
        QByteArray bad = kMinimal;
        bad.replace("\"specs\": []", R"("specs": [{"kind": "controlEffort", "from": 1, "to": 2, "step": {"peak": 1, "settlingTime": 1}}])");
        QVERIFY(errorOf(bad).contains(QLatin1String("design: specs[0].step")));
        bad = kMinimal;
        bad.replace("\"specs\": []", R"("specs": [{"kind": "tracking", "from": 1, "to": 2, "step": {"overshoot": 2, "settlingTime": 1, "riseTime": 1}}])");
        QVERIFY(errorOf(bad).contains(QLatin1String("overshoot must be in (0, 1)")));
    }

    void measuredPlantsFromCsvAndInline()
    {
        // a CSV beside the design file (read relative to it), saved inline, loaded back the same
        QTemporaryDir dir;
        QFile csv(dir.filePath(QStringLiteral("sweep.csv")));
        QVERIFY(csv.open(QIODevice::WriteOnly));
        csv.write("frequency [rad/s], magnitude [dB], phase [deg]\n0.5, 6, -100\n1, 0, -120\n2, -8, -150\n");
        csv.close();
        QByteArray json = kMinimal;
        json.replace("\"denominator\": [1, 1, 0]}]}", R"("denominator": [1, 1, 0]}],
            "measured": [{"name": "sweep", "csv": "sweep.csv"}]})");
        QFile file(dir.filePath(QStringLiteral("d.json")));
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(json);
        file.close();
        const Design d = loadDesign(file.fileName());
        QCOMPARE(d.measured.size(), std::size_t{1});
        QCOMPARE(d.measured[0].name, std::string("sweep"));
        QVERIFY(std::abs(d.measured[0].at(1.0) - std::polar(1.0, -120.0 * 3.141592653589793 / 180.0)) < 1e-12);
        QCOMPARE(designTemplates(d)[0].plants.size(), std::size_t{2});  // the case and the sweep
        const QString saved = dir.filePath(QStringLiteral("saved.json"));
        saveDesign(d, saved);
        const Design back = loadDesign(saved);
        QCOMPARE(back.measured.size(), std::size_t{1});
        for (std::size_t i = 0; i < 3; ++i)
            QVERIFY(std::abs(back.measured[0].response[i] - d.measured[0].response[i]) < 1e-12);
        json.replace("sweep.csv", "missing.csv");
        QVERIFY(errorOf(json).contains(QLatin1String("design: plant.measured[0].csv")));
    }

    void minimalDesignLoads()
    {
        const Design d = designFromJson(kMinimal);
        QCOMPARE(d.plant.sample(d.sampling).size(), std::size_t{1});
        QCOMPARE(d.phaseStepDeg, 1.0);
    }
    void badMembersAreNamed()
    {
        QVERIFY(errorOf("[1,2]").contains(QLatin1String("object")));
        QVERIFY(errorOf("{\"format\": 3").contains(QLatin1String("not valid JSON")));
        QVERIFY(errorOf(QByteArray(kMinimal).replace("\"frequencies\": [1]", "\"frequencies\": [1, \"x\"]"))
                    .contains(QLatin1String("design: frequencies[1]")));
        QVERIFY(errorOf(QByteArray(kMinimal).replace("\"frequencies\": [1]", "\"frequencies\": [2, 1]"))
                    .contains(QLatin1String("ascend")));
        QVERIFY(errorOf(QByteArray(kMinimal).replace("\"specs\": []", "\"specs\": [{\"kind\": \"tracking\", \"from\": 1, \"to\": 2}]"))
                    .contains(QLatin1String("design: specs[0].alpha: missing")));
        QVERIFY(errorOf(QByteArray(kMinimal).replace("\"controller\": []", "\"controller\": [{\"type\": \"realPole\", \"omega\": -2}]"))
                    .contains(QLatin1String("design: controller[0]: realPole")));
        QVERIFY(errorOf(QByteArray(kMinimal).replace("\"controller\": []", "\"controller\": [{\"type\": \"pid\"}]"))
                    .contains(QLatin1String("unknown element 'pid'")));
        QVERIFY(errorOf(QByteArray(kMinimal).replace("posicast-qft-design", "other")).contains(QLatin1String("design: format")));
        QVERIFY(errorOf(QByteArray(kMinimal).replace("\"cases\": [{\"numerator\": [1], \"denominator\": [1, 1, 0]}]",
                                                     "\"parameters\": [{\"name\": \"k\", \"min\": 1, \"max\": 2}], "
                                                     "\"numerator\": [\"k*\"], \"denominator\": [\"1\"]"))
                    .contains(QLatin1String("'k*'")));
    }
    // Values of the wrong type and keys the format does not know are refused, named by their path.
    void strictTypesAndKeys()
    {
        const QByteArray sampled = QByteArray(kMinimal).replace("\"frequencies\"", "\"sampling\": {\"interior\": \"yes\"}, \"frequencies\"");
        QVERIFY(errorOf(sampled).contains(QLatin1String("design: sampling.interior: must be true or false, not text")));
        const QByteArray tracking = QByteArray(kMinimal).replace(
            "\"specs\": []", "\"specs\": [{\"kind\": \"tracking\", \"from\": 1, \"to\": 2, \"limit\": 3, "
                             "\"alpha\": {\"numerator\": [1], \"denominator\": [1, 1]}, \"beta\": {\"numerator\": [2], \"denominator\": [1, 1]}}]");
        QVERIFY(errorOf(tracking).contains(QLatin1String("design: specs[0].limit: unknown key")));
        QVERIFY(errorOf(QByteArray(kMinimal).replace("\"version\": 1", "\"version\": 1, \"colour\": 1"))
                    .contains(QLatin1String("design: colour: unknown key")));
        QVERIFY(errorOf(QByteArray(kMinimal).replace("\"controller\": []", "\"controller\": [{\"type\": \"gain\", \"k\": 2, \"omega\": 1}]"))
                    .contains(QLatin1String("design: controller[0].omega: unknown key")));
    }
    // Work is bounded by the ranges: a phase step of 1e-6 deg would ask for 360 million phases per bound,
    // 1e-308 for more than a vector can hold; both are refused with the range.
    void phaseStepOutsideItsRangeIsRefused()
    {
        for (const char* step : {"1e-6", "1e-308", "0", "45"}) {
            const QString error = errorOf(QByteArray(kMinimal).replace("\"specs\"", QByteArray("\"phaseStepDeg\": ") + step + ", \"specs\""));
            QVERIFY2(error.contains(QLatin1String("design: phaseStepDeg: ")) && error.contains(QLatin1String("is outside [0.1, 10] deg")),
                     qPrintable(error));
        }
    }
    // 100 points on each of two parameters with the interior is 100^2 = 10000 plants per template, more
    // than the 2000 a template may hold; on the boundary only it is 100^2 - 98^2 = 396 plants, accepted.
    void samplingBeyondThePlantLimitIsRefused()
    {
        const QByteArray twoParameters = QByteArray(kMinimal).replace(
            "\"cases\": [{\"numerator\": [1], \"denominator\": [1, 1, 0]}]",
            "\"parameters\": [{\"name\": \"M\", \"min\": 1, \"max\": 2}, {\"name\": \"c\", \"min\": 1, \"max\": 2}], "
            "\"numerator\": [\"1\"], \"denominator\": [\"M\", \"c\", \"0\"]");
        const auto withSampling = [&](const char* sampling) {
            return QByteArray(twoParameters).replace("\"frequencies\"", QByteArray("\"sampling\": ") + sampling + ", \"frequencies\"");
        };
        const QString error = errorOf(withSampling(R"({"pointsPerParameter": 100, "interior": true})"));
        QVERIFY2(error.contains(QLatin1String("design: sampling: 100 points on each of 2 parameters with the interior give 10000 plants, more than 2000")),
                 qPrintable(error));
        QCOMPARE(designFromJson(withSampling(R"({"pointsPerParameter": 100, "interior": false})")).plant
                     .sample({100, false}).size(), std::size_t{396});
        QVERIFY(errorOf(withSampling(R"({"pointsPerParameter": 101})"))
                    .contains(QLatin1String("design: sampling.pointsPerParameter: 101 is outside [2, 100] points")));
    }
};

QTEST_GUILESS_MAIN(TestQftDesignJson)
#include "tst_qft_design_json.moc"
