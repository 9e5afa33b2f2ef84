// Rig and experiment files: the built-ins parse; unknown keys and bad values are rejected with a message
// naming the file, the key (as a dotted path) and why.
#include "core/engine/experiment.hpp"

#include <QTest>

using namespace posicast::engine;

namespace {
// The message of the ConfigError that parsing json throws (empty if it does not throw).
QString experimentError(const char* json)
{
    try {
        parseExperimentConfig(QByteArray(json), QStringLiteral("bad.json"));
    } catch (const ConfigError& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}
QString rigError(const char* json)
{
    try {
        parseRigConfig(QByteArray(json), QStringLiteral("rig.json"));
    } catch (const ConfigError& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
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
            R"({"reference": {"kind": "setpoints", "points": [[0.5, 1], [2, -1]]}, "shaper": {"method": "ei", "modes": [{"wn": 3, "zeta": 0.1}]}})",
            QStringLiteral("x"));
        QCOMPARE(sp.reference.setPoints.size(), std::size_t(2));
        QCOMPARE(sp.reference.setPoints[1].second, -1.0);
        QCOMPARE(sp.shaper.modes, ModeSource::Custom);
        QCOMPARE(sp.shaper.customModes[0].naturalFrequency, 3.0);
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
            {R"({"durationS": -1})", "durationS", "must be positive"},
            {R"({"durationS": "ten"})", "durationS", "must be a finite number"},
            {R"({"seed": 1.5})", "seed", "whole number"},
            {R"({"reference": {"kind": "ramp"}})", "reference.kind", "not one of knob, steps, square, setpoints"},
            {R"({"reference": {"kind": "steps", "levels": []}})", "reference.levels", "at least one level"},
            {R"({"reference": {"kind": "steps", "levels": [1, "x"]}})", "reference.levels[1]", "finite number"},
            {R"({"reference": {"kind": "square", "amplitude": 1, "periodS": 0}})", "reference.periodS", "must be positive"},
            {R"({"reference": {"kind": "setpoints", "points": [[1, 0], [0.5, 1]]}})", "reference.points[1]", "strictly increasing"},
            {R"({"shaper": {"method": "zvdx"}})", "shaper.method", "not one of off, zv, zvd, zvdd, ei, mzv, 2hump_ei, 3hump_ei, si, pz"},
            {R"({"shaper": {"method": "zv", "modes": [{"wn": 3, "zeta": 1.2}]}})", "shaper.modes[0].zeta", "[0, 1)"},
            {R"({"shaper": {"method": "zv", "modes": "measured"}})", "shaper.modes", "\"model\", \"paper\""},
            {R"({"shaper": {"method": "ei", "eiTolerance": 0.5}})", "shaper.eiTolerance", "tolerable vibration"},
            {R"({"adaptive": {"enabled": true, "maximumDamping": 1}})", "adaptive.maximumDamping", "(0, 1)"},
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
                    .startsWith(QStringLiteral("rig.json: parameters.beamModes: must be a whole number from 1 to 3")));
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
