// The Monte-Carlo study: the Latin hypercube puts one sample in every stratum of every parameter; the
// result is the same for the same seed, different for another, and independent of the thread count
// (linear and nonlinear); the numbers it reports follow from its samples (modes recomputed here, residual
// vibration by the closed form written here); the recommendation is the shortest shaper under V_tol.
#include "core/control/impulse_shapers.hpp"
#include "core/engine/experiment.hpp"
#include "core/engine/modal.hpp"
#include "core/engine/uncertainty.hpp"
#include "core/study/robustness_study.hpp"

#include <QTest>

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
            const std::vector<control::Mode> modes = engine::closedLoopModes(engine::rigSample(rig, r.samples[i]));
            QCOMPARE(r.modes[i][0].naturalFrequency, modes[0].naturalFrequency);
            for (const study::ShaperOutcome& s : r.shapers) {
                const double expected = std::max(closedFormVibration(s.sequence, modes[0]), closedFormVibration(s.sequence, modes[1]));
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
