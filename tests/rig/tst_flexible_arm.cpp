// The flexible-arm simulation: its closed inner loop's modes against an independent scipy assembly
// (data/make_arm_modes.py), the first mode near 2 Hz (half period near seed 000's tuned 0.25 s), the
// encoder's quantisation, the torque limit, the accelerometer noise, faults and bit-for-bit seeding.
#include "core/rig/flexible_arm.hpp"
#include "tests/common/error_message.hpp"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

using namespace posicast::rig;

namespace {
QJsonObject readJson(const char* name)
{
    QFile f(QStringLiteral(POSICAST_TEST_DATA_DIR "/") + QLatin1String(name));
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot open %s", name);
    return QJsonDocument::fromJson(f.readAll()).object();
}

// Underdamped eigenvalues (imag > 0) sorted by |lambda|.
std::vector<std::complex<double>> oscillatoryEigenvalues(const Eigen::MatrixXd& a)
{
    Eigen::EigenSolver<Eigen::MatrixXd> solver(a);
    std::vector<std::complex<double>> out;
    for (const auto& e : solver.eigenvalues())
        if (e.imag() > 1e-9)
            out.push_back(e);
    std::sort(out.begin(), out.end(), [](auto x, auto y) { return std::abs(x) < std::abs(y); });
    return out;
}
} // namespace

class TestFlexibleArm : public QObject {
    Q_OBJECT
private slots:
    void modesMatchIndependentModel()
    {
        const FlexibleArm arm(FlexibleArmParameters{});
        const auto ev = oscillatoryEigenvalues(arm.linearModel().a);
        const QJsonArray ref = readJson("arm_modes.json")[QStringLiteral("modes")].toArray();
        QCOMPARE(ev.size(), std::size_t(ref.size()));
        for (std::size_t i = 0; i < ev.size(); ++i) {
            const QJsonObject m = ref[int(i)].toObject();
            QVERIFY2(std::abs(std::abs(ev[i]) - m[QStringLiteral("wn")].toDouble()) < 1e-6 * std::abs(ev[i]),
                     qPrintable(QStringLiteral("mode %1: wn %2").arg(i).arg(std::abs(ev[i]))));
            QVERIFY(std::abs(-ev[i].real() / std::abs(ev[i]) - m[QStringLiteral("zeta")].toDouble()) < 1e-6);
        }
    }
    void firstModeNearTwoHertz()
    {
        const FlexibleArm arm(FlexibleArmParameters{});
        const auto ev = oscillatoryEigenvalues(arm.linearModel().a);
        QVERIFY(ev.size() >= 2);                      // "far more complex than a second-order system"
        const double fd = ev[0].imag() / (2.0 * std::numbers::pi);
        const double zeta = -ev[0].real() / std::abs(ev[0]);
        const double halfPeriod = std::numbers::pi / ev[0].imag();
        qInfo("first mode %.3f Hz damped, zeta %.4f, half period %.4f s", fd, zeta, halfPeriod);
        QVERIFY(std::abs(fd - 2.0) < 0.1);
        QVERIFY(zeta > 0.02 && zeta < 0.15);          // poorly damped
        QVERIFY(std::abs(halfPeriod - 0.25) < 0.02);  // seed 000 Fig. 6: T converges to 0.25 s
        QVERIFY(ev[1].imag() > 4.0 * ev[0].imag());   // a separate higher mode
    }
    void stepResponseOvershootsAndSettlesOnTheSetPoint()
    {
        // Linear response from the same model: the peak of a poorly damped 2 Hz mode, then the set-point.
        FlexibleArm arm(FlexibleArmParameters{}, 7);
        Measurement m;
        double peak = 0.0;
        for (int k = 0; k < 500 * 8; ++k) {
            QVERIFY(arm.exchange(0.5, m));
            peak = std::max(peak, m.values[4]);
        }
        QVERIFY(peak > 0.5 * 1.2);                    // seed 000 Fig. 2: overshoot from the beam
        QVERIFY(std::abs(m.values[4] - 0.5) < 1e-3);  // PD holds the set-point at rest
        // Encoder: floor to 2 pi / 2000.
        const double count = 2.0 * std::numbers::pi / 2000.0;
        QCOMPARE(m.values[0], std::floor(m.values[4] / count) * count);
    }
    void torqueIsLimited()
    {
        FlexibleArmParameters p;
        p.torqueLimitNm = 0.2;
        FlexibleArm arm(p);
        Measurement m;
        QVERIFY(arm.exchange(1.0, m));
        QVERIFY(m.saturated);
        QCOMPARE(m.values[2], 0.2);
    }
    void accelerometerNoiseHasItsStandardDeviation()
    {
        FlexibleArmParameters p;
        p.accelerometerNoiseG = 0.05;
        FlexibleArm arm(p, 3);
        Measurement m;
        double sum = 0.0, sum2 = 0.0;
        const int n = 20000;
        for (int k = 0; k < n; ++k) {
            arm.exchange(0.0, m);   // at rest: acceleration is the noise alone
            sum += m.values[1];
            sum2 += m.values[1] * m.values[1];
        }
        const double sd = std::sqrt(sum2 / n - (sum / n) * (sum / n));
        QVERIFY(std::abs(sd - 0.05) < 0.05 * 0.03);   // 3 % (the estimate's own spread is 0.5 %)
        QVERIFY(std::abs(sum / n) < 0.002);
    }
    void sameSeedSameRunBitForBit()
    {
        FlexibleArmParameters p;
        FlexibleArm a(p, 42), b(p, 42), c(p, 43);
        Measurement ma, mb, mc;
        bool differs = false;
        for (int k = 0; k < 1000; ++k) {
            const double u = k < 500 ? 0.3 : -0.2;
            a.exchange(u, ma);
            b.exchange(u, mb);
            c.exchange(u, mc);
            QCOMPARE(ma.values, mb.values);
            differs = differs || ma.values[1] != mc.values[1];
        }
        QVERIFY(differs);
        a.reset(42);
        b.reset(42);
        a.exchange(0.1, ma);
        b.exchange(0.1, mb);
        QCOMPARE(ma.values, mb.values);
    }
    void nonFiniteCommandFaultsAndHolds()
    {
        FlexibleArm arm(FlexibleArmParameters{});
        Measurement m;
        for (int k = 0; k < 5000; ++k)   // 10 s: the beam's ringing has died out
            arm.exchange(0.4, m);
        const double held = m.values[4];
        QVERIFY(!arm.exchange(std::nan(""), m));
        QVERIFY(arm.faulted());
        QVERIFY(!arm.faultMessage().empty());
        for (int k = 0; k < 100; ++k)
            QVERIFY(!arm.exchange(5.0, m));           // ignored while faulted: the safe command holds
        QVERIFY(std::abs(m.values[4] - held) < 1e-3);
        arm.reset(1);
        QVERIFY(!arm.faulted());
    }
    // The arm driven by torque (posicast-hil's plant) under a PD loop closed outside it, with the torque
    // recomputed every 50 us, follows the arm that closes the same PD inside its RK4: the mechanics are one.
    void torqueDrivenArmUnderAnOuterPdFollowsTheArm()
    {
        FlexibleArmParameters p;
        p.accelerometerNoiseG = 0.0;
        FlexibleArm arm(p);
        TorqueDrivenArm plant(p);
        Measurement m;
        double worst = 0.0;
        for (int k = 0; k < 1000; ++k) {                 // 2 s of a 0.5 rad step
            arm.exchange(0.5, m);
            for (int j = 0; j < 40; ++j) {               // 40 x 50 us per 2 ms sample
                const double torque = p.kpNmPerRad * (0.5 - plant.shaftAngle()) - p.kdNmSPerRad * plant.shaftRate();
                plant.advance(torque, 50e-6);
            }
            worst = std::max(worst, std::abs(plant.shaftAngle() - m.values[4]));
        }
        // The outer loop holds the torque for 50 us (a zero-order hold): about kd * 0.5 rad/s * 25 us of lag.
        QVERIFY2(worst < 2e-3, qPrintable(QStringLiteral("largest difference %1 rad").arg(worst)));
    }
    // Without friction and with no spring to the ground, a constant torque tau changes the arm's total
    // angular momentum (hub and beam, M's first row times the rates) by exactly tau t, however the beam
    // vibrates: the internal bending forces cancel.
    void torqueDrivenArmGainsTheAngularImpulse()
    {
        FlexibleArmParameters p;
        p.hubFrictionNmS = 0.0;
        p.torqueLimitNm = 10.0;
        TorqueDrivenArm plant(p);
        const ArmMechanics mechanics(p);
        const Eigen::Matrix4d mass = mechanics.massInverse().inverse();
        const double tau = 0.2;
        for (int k = 0; k < 100; ++k)
            plant.advance(tau, 1e-3);                    // 0.1 s
        // The state's rates are not public; the momentum follows from the hub's rate and the beam's, which the
        // mechanics' derivative gives back as its first half.
        ArmMechanics::State x = ArmMechanics::State::Zero();
        for (int k = 0; k < 100; ++k) {                  // the same run, integrated here by RK4 on the mechanics
            const double h = 1e-3 / 2.0;
            for (int j = 0; j < 2; ++j) {
                const ArmMechanics::State k1 = mechanics.derivative(x, tau);
                const ArmMechanics::State k2 = mechanics.derivative(x + 0.5 * h * k1, tau);
                const ArmMechanics::State k3 = mechanics.derivative(x + 0.5 * h * k2, tau);
                const ArmMechanics::State k4 = mechanics.derivative(x + h * k3, tau);
                x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            }
        }
        const double momentum = mass.row(0).dot(x.tail<4>());
        QVERIFY2(std::abs(momentum - tau * 0.1) < 1e-9 * tau, qPrintable(QStringLiteral("H = %1").arg(momentum, 0, 'g', 12)));
        QCOMPARE(plant.shaftAngle(), x(0));
        QCOMPARE(plant.shaftRate(), x(4));
        QCOMPARE(plant.appliedTorque(), tau);
    }
    void torqueDrivenArmLimitsTheTorque()
    {
        TorqueDrivenArm plant(FlexibleArmParameters{});
        plant.advance(-9.0, 1e-3);
        QCOMPARE(plant.appliedTorque(), -FlexibleArmParameters{}.torqueLimitNm);
        QVERIFY(plant.shaftAngle() < 0.0);
    }
    void badParametersAreRejectedByName()
    {
        FlexibleArmParameters p;
        p.beamModes = 5;
        const QString message = posicast::test::messageOf<std::invalid_argument>([&] { FlexibleArm arm(p); });
        QVERIFY2(!message.isEmpty(), "accepted 5 beam modes");
        QVERIFY2(message.contains(QStringLiteral("beamModes")), qPrintable(message));
    }
};

QTEST_GUILESS_MAIN(TestFlexibleArm)
#include "tst_flexible_arm.moc"
