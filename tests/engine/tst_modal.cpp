// Closed-loop modal analysis: the pendulum linearised with the seed's G against scipy
// (tests/rig/data/make_pendulum_reference.py), the arm against tests/rig/data/make_arm_modes.py, the
// paper's preset beside them, and the 3 modes x 3 impulses shaper designed from them in one step.
#include "core/control/impulse_shapers.hpp"
#include "core/engine/commands.hpp"
#include "core/engine/modal.hpp"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <cmath>
#include <numbers>

using namespace posicast;
using namespace posicast::engine;

namespace {
QJsonArray referenceModes(const char* file, const char* key)
{
    QFile f(QStringLiteral(POSICAST_SOURCE_DIR "/tests/rig/data/") + QLatin1String(file));
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot open %s", file);
    return QJsonDocument::fromJson(f.readAll()).object()[QLatin1String(key)].toArray();
}

void compareModes(const std::vector<control::Mode>& computed, const QJsonArray& expected)
{
    QCOMPARE(computed.size(), std::size_t(expected.size()));
    for (std::size_t i = 0; i < computed.size(); ++i) {
        const QJsonObject m = expected[int(i)].toObject();
        qInfo("mode %zu: wn %.5f rad/s (reference %.5f), zeta %.5f (reference %.5f)", i, computed[i].naturalFrequency,
              m[QStringLiteral("wn")].toDouble(), computed[i].damping, m[QStringLiteral("zeta")].toDouble());
        QVERIFY(std::abs(computed[i].naturalFrequency - m[QStringLiteral("wn")].toDouble()) < 1e-6 * computed[i].naturalFrequency);
        QVERIFY(std::abs(computed[i].damping - m[QStringLiteral("zeta")].toDouble()) < 1e-6);
    }
}
} // namespace

class TestModal : public QObject {
    Q_OBJECT
private slots:
    void pendulumModesWithGMatchScipy()
    {
        const RigConfig rig = loadRigConfig(QStringLiteral("pendulum"));
        compareModes(closedLoopModes(rig), referenceModes("pendulum_reference.json", "closed_loop_modes"));
    }
    void armModesMatchItsModel()
    {
        compareModes(closedLoopModes(loadRigConfig(QStringLiteral("arm"))), referenceModes("arm_modes.json", "modes"));
    }
    void paperPresetIsTheSeeds()
    {
        const std::vector<control::Mode> p = paperModes(RigKind::Pendulum);
        QCOMPARE(p.size(), std::size_t(3));
        QCOMPARE(p[0].naturalFrequency, 2.83);
        QCOMPARE(p[1].damping, 0.215);
        QCOMPARE(p[2].naturalFrequency, 17.1);
        QVERIFY(paperModes(RigKind::Arm).empty());
    }
    void twentySevenImpulsesFromTheModesInOneStep()
    {
        const RigConfig rig = loadRigConfig(QStringLiteral("pendulum"));
        ShaperSettings settings;
        settings.method = posicast::control::ShaperMethod::Zvd;
        const std::vector<control::Mode> modes = designModes(rig, settings);
        ShaperSpec spec;
        spec.method = posicast::control::ShaperMethod::Zvd;
        spec.modeCount = 3;
        std::copy(modes.begin(), modes.end(), spec.modes.begin());
        const Command c = Command::setShaper(spec);
        QCOMPARE(c.impulses.size(), std::size_t(27));
        // Seed 001 Eq. 1-2 per mode, convolved: the duration is the sum of 2 pi / omega_d, the sum is 1.
        double duration = 0.0;
        for (const control::Mode& m : modes)
            duration += 2.0 * std::numbers::pi / (m.naturalFrequency * std::sqrt(1.0 - m.damping * m.damping));
        QVERIFY(std::abs(c.impulses.duration() - duration) < 1e-9);
        QVERIFY(std::abs(c.impulses.amplitudeSum() - 1.0) < 1e-12);
        // The first impulse: prod over modes of 1 / (1 + K)^2 (ZVD normalised), K = exp(-zeta pi / sqrt(1 - zeta^2)).
        double first = 1.0;
        for (const control::Mode& m : modes) {
            const double k = std::exp(-m.damping * std::numbers::pi / std::sqrt(1.0 - m.damping * m.damping));
            first /= (1.0 + k) * (1.0 + k);
        }
        QVERIFY(std::abs(c.impulses[0].amplitude - first) < 1e-12);
        for (const control::Mode& m : modes)
            QVERIFY(control::residualVibration(c.impulses, m) < 1e-9);
        // The paper's modes give the paper's 27 impulses, over a longer span (lower first mode).
        settings.modes = ModeSource::Paper;
        QCOMPARE(designModes(rig, settings)[0].naturalFrequency, 2.83);
        settings.modeCount = 1;
        QCOMPARE(designModes(rig, settings).size(), std::size_t(1));
    }
};

QTEST_GUILESS_MAIN(TestModal)
#include "tst_modal.moc"
