// The two-staged pendulum: Eq. 6 integrated by RK4 at 1 kHz against scipy's DOP853 at rtol 1e-12
// (data/make_pendulum_reference.py, equations typed independently from reference/pendulum-model.md),
// RK4's error against a 10x finer step, the mass matrix, the payload channels, the force limit and the
// uncertain payload.
#include "core/rig/pendulum.hpp"
#include "tests/common/error_message.hpp"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <cmath>

using namespace posicast::rig;

namespace {
QJsonObject reference()
{
    QFile f(QStringLiteral(POSICAST_TEST_DATA_DIR "/pendulum_reference.json"));
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot open pendulum_reference.json");
    return QJsonDocument::fromJson(f.readAll()).object();
}

// The reference's force program: 4 N for 0.3 s, -4 N for 0.3 s, then 0.
double force(int tick, int ticksPerSecond)
{
    const double t = double(tick) / ticksPerSecond;
    return t < 0.3 - 1e-12 ? 4.0 : (t < 0.6 - 1e-12 ? -4.0 : 0.0);
}

// Runs the program to time t [s] with `substeps` RK4 steps per 1 ms sample.
Pendulum::State run(double tEnd, int substeps)
{
    PendulumParameters p;
    p.substeps = substeps;
    Pendulum pendulum(p);
    Measurement m;
    const int n = int(std::lround(tEnd * 1000.0));
    for (int k = 0; k < n; ++k)
        pendulum.exchange(force(k, 1000), m);
    return pendulum.state();
}
} // namespace

class TestPendulum : public QObject {
    Q_OBJECT
private slots:
    void rk4AtOneKilohertzFollowsTheNonlinearModel()
    {
        const QJsonArray trajectory = reference()[QStringLiteral("trajectory")].toArray();
        QVERIFY(trajectory.size() >= 4);
        double worstAngle = 0.0;
        for (const auto& item : trajectory) {
            const QJsonObject o = item.toObject();
            const double t = o[QStringLiteral("t")].toDouble();
            const QJsonArray expected = o[QStringLiteral("state")].toArray();
            const Pendulum::State x = run(t, 1);
            for (int i = 0; i < 6; ++i) {
                const double error = std::abs(x(i) - expected[i].toDouble());
                QVERIFY2(error < 1e-7, qPrintable(QStringLiteral("t = %1 s, state %2: %3 vs %4")
                                                       .arg(t).arg(i).arg(x(i), 0, 'g', 12)
                                                       .arg(expected[i].toDouble(), 0, 'g', 12)));
                if (i == 1 || i == 2)
                    worstAngle = std::max(worstAngle, std::abs(expected[i].toDouble()));
            }
        }
        QVERIFY(worstAngle > 0.05);   // swings large enough for sin(theta) != theta to matter
    }
    void rk4ErrorAgainstAFinerStepIsFourthOrder()
    {
        const Pendulum::State fine = run(3.0, 10);     // h = 0.1 ms
        const Pendulum::State coarse = run(3.0, 1);    // h = 1 ms
        const Pendulum::State half = run(3.0, 2);      // h = 0.5 ms
        const double e1 = (coarse - fine).cwiseAbs().maxCoeff();
        const double e2 = (half - fine).cwiseAbs().maxCoeff();
        qInfo("RK4 max state error at t = 3 s: h = 1 ms %.3g, h = 0.5 ms %.3g (ratio %.1f, 16 for 4th order)",
              e1, e2, e1 / e2);
        QVERIFY(e1 < 1e-8);
        QVERIFY(e1 / e2 > 10.0 && e1 / e2 < 22.0);
    }
    void massMatrixIsSymmetricAndMatchesTheReference()
    {
        const Pendulum pendulum(PendulumParameters{});
        const PendulumLinearModel lin = pendulum.linearModel();
        QVERIFY((lin.mass - lin.mass.transpose()).cwiseAbs().maxCoeff() < 1e-15);
        const QJsonArray rows = reference()[QStringLiteral("mass_matrix")].toArray();
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                QVERIFY(std::abs(lin.mass(i, j) - rows[i].toArray()[j].toDouble()) < 1e-12);
        QCOMPARE(lin.mass(0, 0), 0.6);   // M = m + m1 + m2 + mp of Eq. 7
    }
    void payloadChannelsAreConsistent()
    {
        Pendulum pendulum(PendulumParameters{});
        Measurement m;
        std::vector<double> p, acc;
        for (int k = 0; k < 2000; ++k) {
            pendulum.exchange(force(k, 1000), m);
            QCOMPARE(m.values[3], m.values[0] - 0.3 * m.values[1] - 0.7 * m.values[2]);
            p.push_back(m.values[3]);
            acc.push_back(m.values[4]);
        }
        // acc = p'' / g: compare with the central second difference of p.
        for (std::size_t k = 100; k + 1 < p.size(); k += 97) {
            const double second = (p[k + 1] - 2.0 * p[k] + p[k - 1]) / 1e-6;
            QVERIFY2(std::abs(second / 9.81 - acc[k]) < 1e-3, qPrintable(QString::number(k)));
        }
    }
    void forceIsLimited()
    {
        PendulumParameters p;
        p.forceLimitN = 3.0;
        Pendulum pendulum(p);
        Measurement m;
        pendulum.exchange(10.0, m);
        QVERIFY(m.saturated);
        QCOMPARE(m.values[5], 3.0);
        pendulum.exchange(-2.0, m);
        QVERIFY(!m.saturated);
        QCOMPARE(m.values[5], -2.0);
    }
    void uncertainPayloadIsDrawnFromItsRangeBySeed()
    {
        PendulumParameters p;
        p.payloadMassMinKg = 0.15;
        p.payloadMassMaxKg = 0.25;
        Pendulum a(p, 1), b(p, 1), c(p, 2);
        QCOMPARE(a.payloadMassKg(), b.payloadMassKg());
        QVERIFY(a.payloadMassKg() != c.payloadMassKg());
        for (std::uint64_t seed = 1; seed < 50; ++seed) {
            a.reset(seed);
            QVERIFY(a.payloadMassKg() >= 0.15 && a.payloadMassKg() <= 0.25);
        }
    }
    void movingCoinsShakeThePayloadAtRest()
    {
        PendulumParameters p;
        p.coinForceN = 0.05;
        Pendulum pendulum(p, 5);
        Measurement m;
        double peak = 0.0;
        for (int k = 0; k < 5000; ++k) {
            pendulum.exchange(0.0, m);
            peak = std::max(peak, std::abs(m.values[3]));
        }
        QVERIFY(peak > 1e-4);
    }
    void badParametersAreRejectedByName()
    {
        PendulumParameters p;
        p.payloadMassMaxKg = 0.1;   // below the minimum
        const QString message = posicast::test::messageOf<std::invalid_argument>([&] { Pendulum pendulum(p); });
        QVERIFY2(!message.isEmpty(), "accepted max < min");
        QVERIFY2(message.contains(QStringLiteral("payloadMassMaxKg")), qPrintable(message));
    }
};

QTEST_GUILESS_MAIN(TestPendulum)
#include "tst_pendulum.moc"
