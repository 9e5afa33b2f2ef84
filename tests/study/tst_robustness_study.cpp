// The Monte-Carlo study: the Latin hypercube puts one sample in every stratum of every parameter; the
// result is the same for the same seed, different for another, and independent of the thread count
// (linear and nonlinear); the numbers it reports follow from its samples (each sample's closed-loop modes
// recomputed here from the pendulum's equations of motion linearised by hand, residual vibration by the
// closed form written here); the recommendation is the shortest shaper under V_tol.
#include "core/control/impulse_shapers.hpp"
#include "core/engine/experiment.hpp"
#include "core/engine/modal.hpp"
#include "core/engine/uncertainty.hpp"
#include "core/study/robustness_study.hpp"

#include <QTest>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <set>

using namespace posicast;

namespace {

double closedFormVibration(const control::ImpulseSequence& s, const control::Mode& m)
{
    const double wd = m.naturalFrequency * std::sqrt(1 - m.damping * m.damping);
    const double tn = s.duration();
    std::complex<double> sum = 0.0;
    for (const control::Impulse& p : s.impulses())
        sum += p.amplitude * std::exp(m.damping * m.naturalFrequency * (p.time - tn)) * std::polar(1.0, wd * p.time);
    return std::abs(sum);
}

study::StudyOptions linearOptions(std::size_t samples, std::uint64_t seed, unsigned threads)
{
    study::StudyOptions o;
    o.samples = samples;
    o.seed = seed;
    o.threads = threads;
    for (const auto method : {control::ShaperMethod::Zv, control::ShaperMethod::Zvd, control::ShaperMethod::Ei, control::ShaperMethod::Si})
        o.shapers.push_back({{method}, 1});
    o.shapers.push_back({{control::ShaperMethod::Zvd}, 3});
    return o;
}

bool sameResult(const study::StudyResult& a, const study::StudyResult& b)
{
    if (a.samples != b.samples || a.shapers.size() != b.shapers.size() || a.modes.size() != b.modes.size())
        return false;
    for (std::size_t i = 0; i < a.modes.size(); ++i)
        for (std::size_t k = 0; k < a.modes[i].size(); ++k)
            if (a.modes[i][k].naturalFrequency != b.modes[i][k].naturalFrequency || a.modes[i][k].damping != b.modes[i][k].damping)
                return false;
    for (std::size_t s = 0; s < a.shapers.size(); ++s) {
        const auto same = [](const std::vector<double>& x, const std::vector<double>& y) {
            return std::equal(x.begin(), x.end(), y.begin(), y.end(),
                              [](double p, double q) { return p == q || (std::isnan(p) && std::isnan(q)); });
        };
        if (!same(a.shapers[s].residualVibration, b.shapers[s].residualVibration)
            || !same(a.shapers[s].settlingTime, b.shapers[s].settlingTime)
            || !same(a.shapers[s].residualAcceleration, b.shapers[s].residualAcceleration))
            return false;
    }
    return a.recommended == b.recommended;
}

// The two-staged pendulum of seed 001 (Eq. 6; ../shared/reference/pendulum-model.md) linearised about rest
// by hand, for q = (x, theta1, theta2): M q'' + C q' + K q = e_x F, with
//   M = [[mt, -a, -b], [-a, J11, J12], [-b, J12, J22]],  mt = m + m1 + m2 + mp,
//       a = m1 l1/2 + (m2 + mp) l1,  b = m2 l2/2 + mp l2,
//       J11 = m1 l1^2/4 + J1 + (m2 + mp) l1^2 + J2 + Jp,  J12 = (m2/2 + mp) l1 l2 + J2 + Jp,
//       J22 = m2 l2^2/4 + mp l2^2 + J2 + Jp;
//   C = diag(c, c1, c2);  K = g [[0, 0, 0], [0, a + b, b], [0, b, b]]  (sin theta ~ theta),
// closed by the rig file's controller F = G(s) (r - x), G = (n1 s + n0) / (s^2 + d1 s + d0), in
// controllable canonical form. The parameters are the built-in rig file's; payload mass, slider mass and
// slider friction are the sample's (the rig file's "uncertain" list, in its order).
std::vector<control::Mode> pendulumModesByHand(double payloadMass, double sliderMass, double sliderFriction)
{
    const double m = sliderMass, m1 = 0.1, m2 = 0.2, mp = payloadMass;
    const double j1 = 7.5e-4, j2 = 0.0082, jp = 0.001, l1 = 0.3, l2 = 0.7, g = 9.81;
    const double c = sliderFriction, c1 = 0.01, c2 = 0.01;
    const double n1 = 1955.8085, n0 = 3160.5865, d1 = 46.63, d0 = 509.3082;
    const double a = m1 * l1 / 2 + (m2 + mp) * l1, b = m2 * l2 / 2 + mp * l2;
    Eigen::Matrix3d mass;
    mass << m + m1 + m2 + mp, -a, -b,
        -a, m1 * l1 * l1 / 4 + j1 + (m2 + mp) * l1 * l1 + j2 + jp, (m2 / 2 + mp) * l1 * l2 + j2 + jp,
        -b, (m2 / 2 + mp) * l1 * l2 + j2 + jp, m2 * l2 * l2 / 4 + mp * l2 * l2 + j2 + jp;
    Eigen::Matrix3d stiffness;
    stiffness << 0, 0, 0, 0, g * (a + b), g * b, 0, g * b, g * b;
    const Eigen::Matrix3d damping = Eigen::Vector3d(c, c1, c2).asDiagonal();
    const Eigen::Matrix3d massInverse = mass.inverse();
    const Eigen::Vector3d force = massInverse.col(0);   // M^-1 e_x
    // State (q, q', z1, z2): G's states z' = [[0, 1], [-d0, -d1]] z + [0, 1] e, F = n0 z1 + n1 z2, e = -x.
    Eigen::Matrix<double, 8, 8> closed = Eigen::Matrix<double, 8, 8>::Zero();
    closed.block<3, 3>(0, 3) = Eigen::Matrix3d::Identity();
    closed.block<3, 3>(3, 0) = -massInverse * stiffness;
    closed.block<3, 3>(3, 3) = -massInverse * damping;
    closed.block<3, 1>(3, 6) = n0 * force;
    closed.block<3, 1>(3, 7) = n1 * force;
    closed(6, 7) = 1.0;
    closed(7, 6) = -d0;
    closed(7, 7) = -d1;
    closed(7, 0) = -1.0;
    std::vector<control::Mode> modes;
    const Eigen::EigenSolver<Eigen::Matrix<double, 8, 8>> solver(closed);
    for (const std::complex<double>& e : solver.eigenvalues())
        if (e.imag() > 1e-9)
            modes.push_back({std::abs(e), -e.real() / std::abs(e)});
    std::sort(modes.begin(), modes.end(), [](const control::Mode& x, const control::Mode& y) { return x.naturalFrequency < y.naturalFrequency; });
    return modes;
}

} // namespace

class TestRobustnessStudy : public QObject {
    Q_OBJECT
private slots:
    void theLatinHypercubeFillsEveryStratumOnce()
    {
        const std::vector<qft::UncertainParameter> box{{"a", 0.15, 0.3, 0.2}, {"b", 0.9, 1.1, 1.0}, {"c", -1.0, 1.0, 0.0}};
        const std::size_t n = 50;
        const auto samples = study::latinHypercube(box, n, 7);
        QCOMPARE(samples.size(), n);
        for (std::size_t d = 0; d < box.size(); ++d) {
            std::set<std::size_t> strata;
            for (const auto& s : samples) {
                const double u = (s[d] - box[d].min) / (box[d].max - box[d].min);
                QVERIFY(u >= 0.0 && u < 1.0);
                strata.insert(static_cast<std::size_t>(u * n));
            }
            QCOMPARE(strata.size(), n); // n samples in n distinct strata
        }
        QVERIFY(study::latinHypercube(box, n, 7) == samples);
        QVERIFY(study::latinHypercube(box, n, 8) != samples);
    }

    void theRigFilesDeclareTheirUncertainParameters()
    {
        const engine::RigConfig pendulum = engine::loadRigConfig(QStringLiteral("pendulum"));
        QCOMPARE(pendulum.uncertain.size(), std::size_t(3));
        QCOMPARE(pendulum.uncertain[0].name, std::string("payloadMassKg")); // seed 001: 0.15 .. 0.3 kg
        QCOMPARE(pendulum.uncertain[0].min, 0.15);
        QCOMPARE(pendulum.uncertain[0].max, 0.3);
        const engine::RigConfig arm = engine::loadRigConfig(QStringLiteral("arm"));
        QVERIFY(!arm.uncertain.empty());
        // A sample sets exactly those parameters (the payload no longer drawn by the run's seed).
        const engine::RigConfig s = engine::rigSample(pendulum, std::vector<double>{0.25, 0.12, 0.95});
        QCOMPARE(s.pendulum.payloadMassKg, 0.25);
        QCOMPARE(s.pendulum.payloadMassMinKg, 0.25);
        QCOMPARE(s.pendulum.payloadMassMaxKg, 0.25);
        QCOMPARE(s.pendulum.sliderMassKg, 0.12);
        QCOMPARE(s.pendulum.sliderFrictionKgS, 0.95);
        QCOMPARE(s.pendulum.link2MassKg, pendulum.pendulum.link2MassKg);
        // Bad declarations are refused naming the key.
        const auto refuses = [](const char* json, const char* fragment) {
            try {
                engine::parseRigConfig(QByteArray(json), QStringLiteral("t.json"));
            } catch (const engine::ConfigError& e) {
                return QString::fromUtf8(e.what()).contains(QString::fromUtf8(fragment));
            }
            return false;
        };
        QVERIFY(refuses(R"({"rig": "pendulum", "uncertain": [{"name": "gravity", "min": 9, "max": 10}]})", "uncertain[0].name"));
        QVERIFY(refuses(R"({"rig": "pendulum", "uncertain": [{"name": "payloadMassKg", "min": 0.3, "max": 0.2}]})", "uncertain[0]"));
        QVERIFY(refuses(R"({"rig": "pendulum", "uncertain": [{"name": "payloadMassKg", "min": 0.1, "max": 0.2, "nominal": 0.5}]})",
                        "uncertain[0].nominal"));
        QVERIFY(refuses(R"({"rig": "arm", "uncertain": [{"name": "payloadMassKg", "min": 0.1, "max": 0.2}]})", "not an uncertain parameter"));
    }

    void theSameSeedGivesTheSameResultOnAnyNumberOfThreads()
    {
        const engine::RigConfig rig = engine::loadRigConfig(QStringLiteral("pendulum"));
        const study::StudyResult one = study::runStudy(rig, linearOptions(60, 3, 1));
        const study::StudyResult two = study::runStudy(rig, linearOptions(60, 3, 2));
        const study::StudyResult four = study::runStudy(rig, linearOptions(60, 3, 4));
        QCOMPARE(one.threads, 1u);
        QCOMPARE(four.threads, 4u);
        QVERIFY(sameResult(one, two));
        QVERIFY(sameResult(one, four));
        QVERIFY(!sameResult(one, study::runStudy(rig, linearOptions(60, 4, 2))));
    }

    void nonlinearRunsAreIndependentOfTheThreadCount()
    {
        const engine::RigConfig rig = engine::loadRigConfig(QStringLiteral("pendulum"));
        study::StudyOptions o;
        o.samples = 4;
        o.seed = 5;
        o.shapers = {{{control::ShaperMethod::Off}, 1}, {{control::ShaperMethod::Zvd}, 1}};
        engine::ExperimentConfig e = engine::loadExperimentConfig(QStringLiteral("pendulum-square-zvd"));
        e.durationS = 12.0; // one step and its settling
        o.experiment = e;
        o.threads = 1;
        const study::StudyResult a = study::runStudy(rig, o);
        o.threads = 3;
        const study::StudyResult b = study::runStudy(rig, o);
        QVERIFY(sameResult(a, b));
        for (std::size_t i = 0; i < o.samples; ++i) {
            QVERIFY(std::isfinite(a.shapers[1].settlingTime[i]));
            // ZVD on the first mode settles the payload with less swing than the raw square wave.
            QVERIFY(a.shapers[1].residualAcceleration[i] < a.shapers[0].residualAcceleration[i]);
        }
    }

    void itReportsWhatItsSamplesGive()
    {
        const engine::RigConfig rig = engine::loadRigConfig(QStringLiteral("pendulum"));
        study::StudyOptions o = linearOptions(40, 11, 2);
        o.evaluatedModes = 2;
        const study::StudyResult r = study::runStudy(rig, o);
        QCOMPARE(r.nominalModes.size(), engine::closedLoopModes(rig).size());
        for (std::size_t i = 0; i < o.samples; i += 7) {
            const std::vector<double>& p = r.samples[i];   // payload mass, slider mass, slider friction
            const std::vector<control::Mode> modes = pendulumModesByHand(p[0], p[1], p[2]);
            QCOMPARE(modes.size(), std::size_t(3));
            QCOMPARE(r.modes[i].size(), modes.size());
            for (std::size_t k = 0; k < modes.size(); ++k) {
                QVERIFY2(std::abs(r.modes[i][k].naturalFrequency - modes[k].naturalFrequency) < 1e-6 * modes[k].naturalFrequency,
                         qPrintable(QStringLiteral("sample %1 mode %2: %3 rad/s, by hand %4").arg(i).arg(k)
                                        .arg(r.modes[i][k].naturalFrequency, 0, 'g', 10).arg(modes[k].naturalFrequency, 0, 'g', 10)));
                QVERIFY(std::abs(r.modes[i][k].damping - modes[k].damping) < 1e-6);
            }
            // The worst of the two evaluated modes, by the closed form, on the modes just checked.
            const std::vector<control::Mode>& m = r.modes[i];
            for (const study::ShaperOutcome& s : r.shapers) {
                const double expected = std::max(closedFormVibration(s.sequence, m[0]), closedFormVibration(s.sequence, m[1]));
                QVERIFY(std::abs(s.residualVibration[i] - expected) < 1e-12);
            }
        }
        for (const study::ShaperOutcome& s : r.shapers) {
            std::vector<double> v = s.residualVibration;
            std::sort(v.begin(), v.end());
            QCOMPARE(s.vibration.worst, v.back());
            QCOMPARE(s.vibration.median, 0.5 * (v[19] + v[20]));
            QCOMPARE(s.vibration.p95, v[37]); // nearest rank: ceil(0.95 * 40) = 38th
            QCOMPARE(s.residualVibration[s.vibration.worstSample], v.back());
        }
        // SI over the family's spread of mode 1 keeps every sample's first mode under V_tol ...
        o.evaluatedModes = 1;
        const study::StudyResult one = study::runStudy(rig, o);
        const study::ShaperOutcome& si = one.shapers[3];
        QCOMPARE(si.shaper.spec.method, control::ShaperMethod::Si);
        QVERIFY2(si.vibration.worst <= o.tolerableVibration + 1e-9, qPrintable(QString::number(si.vibration.worst)));
        // ... and the recommendation is the shortest of those whose p95 is under V_tol.
        QVERIFY(one.recommended.has_value());
        for (const study::ShaperOutcome& s : one.shapers)
            if (s.vibration.p95 <= o.tolerableVibration)
                QVERIFY(one.shapers[*one.recommended].sequence.duration() <= s.sequence.duration());
        QVERIFY(one.shapers[*one.recommended].vibration.p95 <= o.tolerableVibration);
    }

    void badOptionsAreRefused()
    {
        const engine::RigConfig rig = engine::loadRigConfig(QStringLiteral("pendulum"));
        study::StudyOptions o = linearOptions(0, 1, 1);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, study::runStudy(rig, o));
        o = linearOptions(10, 1, 1);
        o.shapers.push_back({{control::ShaperMethod::PoleZero}, 1});
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, study::runStudy(rig, o));
        engine::RigConfig certain = rig;
        certain.uncertain.clear();
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, study::runStudy(certain, linearOptions(10, 1, 1)));
        o = linearOptions(10, 1, 1);
        o.experiment = engine::loadExperimentConfig(QStringLiteral("builtin:pendulum-sweep"));   // no steps to measure
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, study::runStudy(rig, o));
    }
};

QTEST_GUILESS_MAIN(TestRobustnessStudy)
#include "tst_robustness_study.moc"
