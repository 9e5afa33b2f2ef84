// Rig and experiment files: the built-ins parse; unknown keys, wrong types and values outside their
// physical range are rejected with a message naming the file, the key (as a dotted path) and why.
#include "core/engine/experiment.hpp"
#include "core/engine/modal.hpp"
#include "tests/common/error_message.hpp"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>

#include <QTest>

using namespace posicast::engine;

namespace {
// The message of the ConfigError that parsing json throws (empty if it does not throw).
QString experimentError(const char* json)
{
    return posicast::test::messageOf<ConfigError>(
        [&] { parseExperimentConfig(QByteArray(json), QStringLiteral("bad.json")); });
}
QString rigError(const char* json)
{
    return posicast::test::messageOf<ConfigError>(
        [&] { parseRigConfig(QByteArray(json), QStringLiteral("rig.json")); });
}
} // namespace

class TestExperimentConfig : public QObject {
    Q_OBJECT
private slots:
    void builtinsParse()
    {
        QVERIFY(builtinRigs().contains(QStringLiteral("arm")));
        QVERIFY(builtinRigs().contains(QStringLiteral("pendulum")));
        for (const QString& name : builtinRigs())
            loadRigConfig(QStringLiteral("builtin:") + name);
        QVERIFY(builtinExperiments().size() >= 3);
        for (const QString& name : builtinExperiments())
            loadExperimentConfig(QStringLiteral("builtin:") + name);
        const ExperimentConfig e = loadExperimentConfig(QStringLiteral("builtin:arm-adaptive-zv"));
        QCOMPARE(e.reference.kind, ReferenceProgram::Kind::Steps);
        QCOMPARE(e.shaper.method, posicast::control::ShaperMethod::Zv);
        QVERIFY(e.adaptive.enabled);
        QCOMPARE(e.adaptive.maximumDamping, 0.9);
        const RigConfig p = loadRigConfig(QStringLiteral("pendulum"));
        QCOMPARE(p.kind, RigKind::Pendulum);
        QCOMPARE(p.controller.denominator().degree(), 2);
        QCOMPARE(p.controller.denominator().coefficient(0), 17.46 * 29.17);   // (s + 17.46)(s + 29.17)
    }
    void readsEveryReferenceKind()
    {
        const ExperimentConfig sq = parseExperimentConfig(
            R"({"reference": {"kind": "square", "amplitude": 0.3, "periodS": 20, "offset": 0.1}})", QStringLiteral("x"));
        QCOMPARE(sq.reference.kind, ReferenceProgram::Kind::SquareWave);
        QCOMPARE(sq.reference.amplitude, 0.3);
        const ExperimentConfig sp = parseExperimentConfig(
            R"({"reference": {"kind": "setpoints", "points": [[0.5, 1], [2, -1]]}, "shaper": {"method": "ei", "modes": [{"naturalFrequency": 3, "damping": 0.1}]}})",
            QStringLiteral("x"));
        QCOMPARE(sp.reference.setPoints.size(), std::size_t(2));
        QCOMPARE(sp.reference.setPoints[1].second, -1.0);
        QCOMPARE(sp.shaper.modes, ModeSource::Custom);
        QCOMPARE(sp.shaper.customModes[0].naturalFrequency, 3.0);
        QCOMPARE(sp.shaper.customModes[0].damping, 0.1);
        // Files written before the one mode spelling say {"wn", "zeta"}: read as the same mode.
        const ExperimentConfig older = parseExperimentConfig(
            R"({"reference": {"kind": "knob"}, "shaper": {"method": "ei", "modes": [{"wn": 3, "zeta": 0.1}]}})", QStringLiteral("x"));
        QCOMPARE(older.shaper.customModes[0].naturalFrequency, 3.0);
        QCOMPARE(older.shaper.customModes[0].damping, 0.1);
    }
    void unknownKeysAreRejectedWithFileAndKey()
    {
        const QString top = experimentError(R"({"duration": 5})");
        QVERIFY2(top.startsWith(QStringLiteral("bad.json: duration: unknown key")), qPrintable(top));
        QVERIFY(top.contains(QStringLiteral("durationS")));   // says what is known
        const QString nested = experimentError(R"({"shaper": {"method": "zv", "mode": "model"}})");
        QVERIFY2(nested.startsWith(QStringLiteral("bad.json: shaper.mode: unknown key")), qPrintable(nested));
        const QString param = rigError(R"({"rig": "arm", "parameters": {"hubInertia": 1}})");
        QVERIFY2(param.startsWith(QStringLiteral("rig.json: parameters.hubInertia: unknown key")), qPrintable(param));
    }
    void badValuesAreRejectedWithWhy()
    {
        struct Case {
            const char* json;
            const char* key;
            const char* why;
        };
        const Case cases[] = {
            {R"({"durationS": -1})", "durationS", "-1 is outside [0.001, 86400] s"},
            {R"({"durationS": "ten"})", "durationS", "must be a number, not text"},
            {R"({"seed": 1.5})", "seed", "whole number"},
            {R"({"reference": {"kind": "ramp"}})", "reference.kind", "not one of knob, steps, square, setpoints"},
            {R"({"reference": {"kind": "steps", "levels": []}})", "reference.levels", "needs 1 to 10000 levels, got 0"},
            {R"({"reference": {"kind": "steps", "levels": [1, "x"]}})", "reference.levels[1]", "must be a number, not text"},
            {R"({"reference": {"kind": "square", "amplitude": 1, "periodS": 0}})", "reference.periodS", "0 is outside [0.001, 86400] s"},
            {R"({"reference": {"kind": "setpoints", "points": [[1, 0], [0.5, 1]]}})", "reference.points[1]", "strictly increasing"},
            {R"({"shaper": {"method": "zvdx"}})", "shaper.method", "not one of off, zv, zvd, zvdd, ei, mzv, 2hump_ei, 3hump_ei, si, pz"},
            {R"({"shaper": {"method": "zv", "modes": [{"naturalFrequency": 3, "damping": 1.2}]}})", "shaper.modes[0].damping", "1.2 is outside [0, 1)"},
            {R"({"shaper": {"method": "zv", "modes": [{"wn": 3, "damping": 0.1}]}})", "shaper.modes[0].damping", "unknown"},
            {R"({"shaper": {"method": "zv", "modes": "measured"}})", "shaper.modes", "\"model\", \"paper\""},
            {R"({"shaper": {"method": "ei", "eiTolerance": 0.5}})", "shaper.eiTolerance", "0.5 is outside [0, 0.15]"},
            {R"({"adaptive": {"enabled": true, "maximumDamping": 1}})", "adaptive.maximumDamping", "1 is outside (0, 1)"},
            {R"({"adaptive": {"enabled": true}})", "adaptive.enabled", "set shaper.method"},
            {R"({"adaptive": {"enabled": "yes"}})", "adaptive.enabled", "true or false"},
            {R"({"reference": {"kind": "steps", "levels": [1], "repeat": 1}})", "reference.repeat", "true or false"},
        };
        for (const Case& c : cases) {
            const QString message = experimentError(c.json);
            const QString prefix = QStringLiteral("bad.json: %1: ").arg(QLatin1String(c.key));
            QVERIFY2(message.startsWith(prefix) && message.contains(QLatin1String(c.why)),
                     qPrintable(QStringLiteral("%1 -> '%2'").arg(QLatin1String(c.json), message)));
        }
    }
    void badRigFilesAreRejected()
    {
        QVERIFY(rigError(R"({"rig": "crane"})").startsWith(QStringLiteral("rig.json: rig: 'crane' is not one of arm, pendulum")));
        QVERIFY(rigError(R"({"rig": "arm", "parameters": {"beamModes": 4}})")
                    .startsWith(QStringLiteral("rig.json: parameters.beamModes: 4 is outside [1, 3] modes")));
        QVERIFY(rigError(R"({"rig": "arm", "parameters": {"accelerometerPositionM": 0.5}})")
                    .contains(QStringLiteral("accelerometerPositionM")));   // beyond the 0.4 m beam
        QVERIFY(rigError(R"({"rig": "pendulum", "controller": {"numerator": [1, 2, 3], "denominator": [1, 2]}})")
                    .startsWith(QStringLiteral("rig.json: controller.numerator: must not be longer")));
        QVERIFY(rigError(R"({"rig": "pendulum", "parameters": {"payloadMassMinKg": 0.3, "payloadMassMaxKg": 0.2}})")
                    .startsWith(QStringLiteral("rig.json: parameters.payloadMassMaxKg")));
        QVERIFY(rigError(R"({"rig": "arm", "controller": {"numerator": [1], "denominator": [1]}})")
                    .startsWith(QStringLiteral("rig.json: controller: the arm closes its own loop")));
        QVERIFY(rigError("{not json").startsWith(QStringLiteral("rig.json: not valid JSON at byte")));
        QVERIFY(rigError("[1, 2]").startsWith(QStringLiteral("rig.json: the file must hold one JSON object")));
    }
    // Every parameter of every rig and experiment file has a physical range: a value of 1e9 or 1e308 (or
    // 0 where zero means nothing) is refused naming the file, the key and the range, before any work.
    void outOfRangeValuesNameFileKeyAndRange()
    {
        struct Case {
            const char* json;
            const char* message;   // the whole message
        };
        const Case rigCases[] = {
            {R"({"rig": "arm", "parameters": {"sampleRateHz": 1e9}})", "rig.json: parameters.sampleRateHz: 1e+09 is outside [10, 10000] Hz"},
            {R"({"rig": "arm", "parameters": {"hubFrictionNmS": 1e308}})", "rig.json: parameters.hubFrictionNmS: 1e+308 is outside [0, 10] N·m·s"},
            {R"({"rig": "arm", "parameters": {"gravity": 1e308}})", "rig.json: parameters.gravity: 1e+308 is outside [0.1, 30] m/s²"},
            {R"({"rig": "pendulum", "parameters": {"gravity": 1e308}})", "rig.json: parameters.gravity: 1e+308 is outside [0.1, 30] m/s²"},
            {R"({"rig": "pendulum", "parameters": {"substeps": 1000}})", "rig.json: parameters.substeps: 1000 is outside [1, 100] steps"},
            {R"({"rig": "pendulum", "parameters": {"link2MassKg": 1e-7}})", "rig.json: parameters.link2MassKg: 1e-07 is outside [0.001, 100] kg"},
        };
        for (const Case& c : rigCases)
            QCOMPARE(rigError(c.json), QString::fromUtf8(c.message));
        const Case experimentCases[] = {
            {R"({"reference": {"kind": "knob", "initial": 1e308}})", "bad.json: reference.initial: 1e+308 is outside [-1000, 1000] m or rad"},
            {R"({"reference": {"kind": "steps", "levels": [0, 1e9]}})", "bad.json: reference.levels[1]: 1e+09 is outside [-1000, 1000] m or rad"},
            {R"({"durationS": 1e9, "reference": {"kind": "knob"}})", "bad.json: durationS: 1e+09 is outside [0.001, 86400] s"},
            // a forgetting time, in seconds, as the file spells it (not the factor it becomes)
            {R"({"reference": {"kind": "knob"}, "shaper": {"method": "zv"}, "adaptive": {"memoryS": 0}})",
             "bad.json: adaptive.memoryS: 0 is outside [0.01, 3600] s"},
            {R"({"reference": {"kind": "knob"}, "shaper": {"method": "zv", "modes": [{"naturalFrequency": 1e-308, "damping": 0.1}]}})",
             "bad.json: shaper.modes[0].naturalFrequency: 1e-308 is outside [0.01, 100000] rad/s"},
            {R"({})", "bad.json: reference: missing: an experiment needs a reference program (knob, steps, square, setpoints, sweep, multisine or pulses)"},
        };
        for (const Case& c : experimentCases)
            QCOMPARE(experimentError(c.json), QString::fromUtf8(c.message));
    }
    // Each key of the built-in rig files at 1e308: refused, and the message names that key.
    void everyRigParameterIsBounded()
    {
        for (const QString& rig : {QStringLiteral("arm"), QStringLiteral("pendulum")}) {
            QFile file(QStringLiteral(":/rigs/%1.json").arg(rig));
            QVERIFY(file.open(QIODevice::ReadOnly));
            const QJsonObject root = QJsonDocument::fromJson(file.readAll()).object();
            const QJsonObject parameters = root.value(QStringLiteral("parameters")).toObject();
            QVERIFY(parameters.size() >= 15);
            for (const QString& key : parameters.keys()) {
                QJsonObject bad = root;
                QJsonObject p = parameters;
                p.insert(key, 1e308);
                bad.insert(QStringLiteral("parameters"), p);
                const QString message = rigError(QJsonDocument(bad).toJson().constData());
                QVERIFY2(message.startsWith(QStringLiteral("rig.json: parameters.%1: ").arg(key)), qPrintable(key + QStringLiteral(" -> ") + message));
            }
        }
    }
    // A derived check names its inputs: under G = -1 (no poles at all) the closed-loop polynomial is
    // den_P + num_P G; den_P has the free slider's root s = 0, so its constant term is -num_P(0), of the
    // sign opposite to its leading one: it has a positive real root whatever the masses.
    void anUnstableLoopIsRefusedNamingTheController()
    {
        const QString message = rigError(R"({"rig": "pendulum", "controller": {"numerator": [-1], "denominator": [1]}})");
        QVERIFY2(message.startsWith(QStringLiteral("rig.json: controller: the closed loop with this controller is unstable (pole at "))
                     && message.endsWith(QStringLiteral("numerator [-1], denominator [1]")),
                 qPrintable(message));
    }
    // F runs outside the loop: its own poles decide whether the reference it makes is bounded. F =
    // 6.0688/(-s + 6.069) has its pole at s = +6.069 (the loop itself is seed 001's, stable).
    void anUnstablePrefilterIsRefused()
    {
        QCOMPARE(rigError(R"({"rig": "pendulum", "prefilter": {"numerator": [6.0688], "denominator": [-1, 6.069]}})"),
                 QStringLiteral("rig.json: prefilter.denominator: [-1, 6.069] has a pole at 6.069 + 0i rad/s: F must be "
                                "stable (every pole in the left half-plane)"));
        // An integrator in F is no more bounded.
        QVERIFY(rigError(R"({"rig": "pendulum", "prefilter": {"numerator": [1], "denominator": [1, 0]}})")
                    .startsWith(QStringLiteral("rig.json: prefilter.denominator: [1, 0] has a pole at 0 + 0i rad/s")));
    }
    // Finite is not enough: each coefficient of F and G is bounded, and F(0) (where the output settles per
    // unit of reference) lies near 1: 60.688 / 6.069 = 9.99967.
    void outerLoopCoefficientsAreBounded()
    {
        QCOMPARE(rigError(R"({"rig": "pendulum", "prefilter": {"numerator": [1e308], "denominator": [1, 6.069]}})"),
                 QStringLiteral("rig.json: prefilter.numerator[0]: 1e+308 is outside [-1e+12, 1e+12]"));
        QCOMPARE(rigError(R"({"rig": "pendulum", "controller": {"numerator": [1955.8, 3160.6], "denominator": [1, 46.63, 1e13]}})"),
                 QStringLiteral("rig.json: controller.denominator[2]: 1e+13 is outside [-1e+12, 1e+12]"));
        QCOMPARE(rigError(R"({"rig": "pendulum", "prefilter": {"numerator": [60.688], "denominator": [1, 6.069]}})"),
                 QStringLiteral("rig.json: prefilter: F(0) = 9.99967 is outside [0.5, 2]: the output settles at F(0) times the reference"));
    }
    // G may hold integrators, where its denominator says so (trailing zero coefficients); any other pole
    // must be stable: G = 1/(s - 5) has one at +5.
    void controllerPolesAreStableButForDeclaredIntegrators()
    {
        QCOMPARE(rigError(R"({"rig": "pendulum", "controller": {"numerator": [1], "denominator": [1, -5]}})"),
                 QStringLiteral("rig.json: controller.denominator: [1, -5] has a pole at 5 + 0i rad/s: G's poles must lie in "
                                "the left half-plane, but for integrators (trailing zero coefficients, s = 0 exactly)"));
        // A PI controller (100 s + 10)/(s (s + 10)): its integrator is declared; with the pendulum's own
        // integrator the loop is type 2, and it closes stably (the rig loads).
        const RigConfig pi = parseRigConfig(R"({"rig": "pendulum", "controller": {"numerator": [100, 10], "denominator": [1, 10, 0]}})",
                                            QStringLiteral("pi.json"));
        QCOMPARE(pi.controller.denominator().coefficient(0), 0.0);
    }
    // Each end of an uncertain range is a rig the simulation accepts: refused where it is declared, by its
    // key and the parameter's own range, not by a sample drawn from it midway through a study.
    void uncertainRangesLieInTheParametersRanges()
    {
        QCOMPARE(rigError(R"({"rig": "pendulum", "uncertain": [{"name": "payloadMassKg", "min": 0.15, "max": 1e308}]})"),
                 QStringLiteral("rig.json: uncertain[0].max: 1e+308 is outside [0.001, 100] kg"));
        QCOMPARE(rigError(R"({"rig": "arm", "uncertain": [{"name": "beamModalDamping", "min": 0.01, "max": 1, "nominal": 0.02}]})"),
                 QStringLiteral("rig.json: uncertain[0].max: 1 is outside [0, 1)"));
    }
    // An experiment names the rig it is written for, or leaves the key out: "" is neither.
    void anEmptyRigNameIsRefused()
    {
        QVERIFY(experimentError(R"({"rig": "", "reference": {"kind": "knob"}})")
                    .startsWith(QStringLiteral("bad.json: rig: is empty")));
        QVERIFY(experimentError(R"({"rig": "  ", "reference": {"kind": "knob"}})")
                    .startsWith(QStringLiteral("bad.json: rig: is empty")));
    }
    // One seed range for files and the command line.
    void seedsLieInOneRange()
    {
        QCOMPARE(experimentError(R"({"seed": -1, "reference": {"kind": "knob"}})"),
                 QStringLiteral("bad.json: seed: -1 is outside [0, 1e+09]"));
        QCOMPARE(experimentError(R"({"seed": 3e9, "reference": {"kind": "knob"}})"),
                 QStringLiteral("bad.json: seed: 3e+09 is outside [0, 1e+09]"));
        QCOMPARE(parseExperimentConfig(R"({"seed": 1000000000, "reference": {"kind": "knob"}})", QStringLiteral("x")).seed,
                 std::uint64_t{1000000000});
    }
    // A rig's kind chooses the experiment it runs when none is named (a copy of a built-in rig file too).
    void aRigKindHasItsDefaultExperiment()
    {
        QCOMPARE(loadExperimentConfig(defaultExperiment(RigKind::Pendulum)).rig, QStringLiteral("pendulum"));
        QCOMPARE(loadExperimentConfig(defaultExperiment(RigKind::Arm)).rig, QStringLiteral("arm"));
    }
    // No damping anywhere is a marginal loop, not an unstable one: it loads, and its modes have zeta >= 0
    // (the eigen solver leaves about 1e-10 either side of zero).
    void anUndampedArmLoadsWithZeroDamping()
    {
        const RigConfig rig = parseRigConfig(
            R"({"rig": "arm", "parameters": {"hubFrictionNmS": 0, "kdNmSPerRad": 0, "beamModalDamping": 0}})", QStringLiteral("x"));
        const auto modes = closedLoopModes(rig);
        QVERIFY(modes.size() >= 2);
        for (const auto& m : modes)
            QVERIFY2(m.damping >= 0.0 && m.damping < 1e-6, qPrintable(QString::number(m.damping)));
    }
    void missingFileNamesTheFile()
    {
        try {
            loadExperimentConfig(QStringLiteral("/nonexistent/exp.json"));
            QFAIL("loaded a missing file");
        } catch (const ConfigError& e) {
            QVERIFY(QString::fromUtf8(e.what()).startsWith(QStringLiteral("/nonexistent/exp.json: cannot be read")));
        }
    }
};

QTEST_GUILESS_MAIN(TestExperimentConfig)
#include "tst_experiment_config.moc"
