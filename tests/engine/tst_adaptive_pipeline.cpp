// Adaptation in the pipeline: the shaper stage is control's AdaptiveShaperTuner, so a multi-mode design
// keeps its fixed modes while the first is re-tuned, a held or refused redesign shows in the frame, and
// RLS learns only from valid ticks (no fault, no emergency stop, no saturation); the frame's command is
// the one the rig applied.
#include "core/control/impulse_shapers.hpp"
#include "core/control/response_metrics.hpp"
#include "core/engine/modal.hpp"
#include "core/engine/pipeline.hpp"

#include <QTest>

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

using namespace posicast;
using namespace posicast::engine;

namespace {

// A simulation with something changed: what a double does not override goes to the simulation inside.
class WrappedRig : public rig::Rig {
public:
    explicit WrappedRig(std::unique_ptr<rig::Rig> inner) : m_inner(std::move(inner)) {}
    const rig::RigInfo& info() const noexcept override { return m_inner->info(); }
    bool faulted() const noexcept override { return m_inner->faulted(); }
    std::string faultMessage() const override { return m_inner->faultMessage(); }
    double safeCommand() const noexcept override { return m_inner->safeCommand(); }
    void trip(const char* reason) noexcept override { m_inner->trip(reason); }

protected:
    std::unique_ptr<rig::Rig> m_inner;
};

// A simulation that can be told to fault or to report saturation on given ticks.
class ScriptedRig : public WrappedRig {
public:
    explicit ScriptedRig(std::unique_ptr<rig::Rig> inner) : WrappedRig(std::move(inner)) {}
    std::uint64_t tripAt = std::numeric_limits<std::uint64_t>::max();
    std::uint64_t saturatedFrom = std::numeric_limits<std::uint64_t>::max();
    std::uint64_t saturatedUntil = 0;

    void reset(std::uint64_t seed) override
    {
        m_inner->reset(seed);
        m_tick = 0;
    }
    bool exchange(double command, rig::Measurement& out) noexcept override
    {
        if (m_tick == tripAt)
            m_inner->trip("scripted fault");
        const bool ok = m_inner->exchange(command, out);
        if (m_tick >= saturatedFrom && m_tick < saturatedUntil)
            out.saturated = true;
        ++m_tick;
        return ok;
    }

private:
    std::uint64_t m_tick = 0;
};

// A simulation whose measurements come back `delay` ticks late, as from a rig with a delayed telemetry
// path: exchange k returns the measurement of exchange k - delay (the rest position before that). It says
// how old its answer is (Measurement::age), or, with tellsAge = false, claims every answer is fresh.
class DelayedRig : public WrappedRig {
public:
    DelayedRig(std::unique_ptr<rig::Rig> inner, std::uint32_t delay, bool tellsAge)
        : WrappedRig(std::move(inner)), m_delay(delay), m_tellsAge(tellsAge), m_queue(delay + 1)
    {
    }
    void reset(std::uint64_t seed) override
    {
        m_inner->reset(seed);
        m_count = 0;
    }
    bool exchange(double command, rig::Measurement& out) noexcept override
    {
        const bool ok = m_inner->exchange(command, m_queue[m_count % m_queue.size()]);
        ++m_count;
        if (m_count > m_delay) {
            out = m_queue[(m_count - 1 - m_delay) % m_queue.size()];
            out.age = m_tellsAge ? m_delay : 0;
        }
        return ok;
    }

private:
    std::uint32_t m_delay;
    bool m_tellsAge;
    std::vector<rig::Measurement> m_queue;
    std::uint64_t m_count = 0;
};

ExperimentConfig experiment(const char* name, double durationS)
{
    ExperimentConfig e = loadExperimentConfig(QLatin1String(name));
    e.durationS = durationS;
    return e;
}

std::vector<Frame> run(Pipeline& p, std::uint64_t ticks)
{
    std::vector<Frame> frames(ticks);
    for (Frame& f : frames)
        p.step(f);
    return frames;
}

// Seed 000 Eq. 13 for the default M = 144/(s + 12)^2.
constexpr double kWm = 12.0;
double eq13A(double wn) { return kWm * kWm / (wn * wn); }
double eq13B(double wn, double zeta) { return 2.0 * (zeta * wn - 1.0 * kWm) / (wn * wn); }

std::vector<double> channelOf(const std::vector<Frame>& frames, std::size_t index)
{
    std::vector<double> v;
    v.reserve(frames.size());
    for (const Frame& f : frames)
        v.push_back(f.values[index]);
    return v;
}

} // namespace

class TestAdaptivePipeline : public QObject {
    Q_OBJECT
private slots:
    void adaptiveZvdOnThePendulumKeepsModesTwoAndThree()
    {
        // Seed 001's 27-impulse shaper: ZVD (3 impulses per mode) on the three closed-loop modes, 3^3.
        // Adaptation starts from an estimate 10 % above mode 1: mode 1 is re-tuned to it, modes 2 and 3
        // stay, and so do the 27 impulses.
        const RigConfig rig = loadRigConfig(QStringLiteral("pendulum"));
        ExperimentConfig e = experiment("builtin:pendulum-square-zvd", 30.0);
        const std::vector<control::Mode> model = closedLoopModes(rig);
        QCOMPARE(model.size(), std::size_t{3});
        const control::Mode start{1.1 * model[0].naturalFrequency, model[0].damping + 0.02};
        e.adaptive.enabled = true;
        e.adaptive.initialA = eq13A(start.naturalFrequency);
        e.adaptive.initialB = eq13B(start.naturalFrequency, start.damping);
        Pipeline p(rig, e);
        QCOMPARE(p.initialShaper().impulses.size(), std::size_t{27});
        const auto modes = p.shaper().modes();
        QCOMPARE(modes.size(), std::size_t{3});
        QVERIFY(std::abs(modes[0].naturalFrequency - start.naturalFrequency) < 1e-9);
        QVERIFY(std::abs(modes[0].damping - start.damping) < 1e-9);
        QCOMPARE(modes[1].naturalFrequency, model[1].naturalFrequency);
        QCOMPARE(modes[2].naturalFrequency, model[2].naturalFrequency);
        QCOMPARE(control::designShaper({control::ShaperMethod::Zvd}, p.shaper().modes()).size(), std::size_t{27});

        Frame f;
        int retuned = 0;
        for (std::uint64_t k = 0; k < p.durationTicks(); ++k) {
            p.step(f);
            const auto now = p.shaper().modes();
            QCOMPARE(now.size(), std::size_t{3});
            QCOMPARE(now[1].naturalFrequency, model[1].naturalFrequency);
            QCOMPARE(now[2].damping, model[2].damping);
            retuned += p.shaper().lastOutcome() == control::RetuneOutcome::Retuned;
        }
        QVERIFY(retuned > 0);
        // The sampled taps in use leave modes 2 and 3 (nearly) unexcited.
        for (const control::Mode& m : {model[1], model[2]})
            QVERIFY(control::residualVibration(p.shaper().taps().sequence(), m) < 0.02);
    }

    void adaptivePendulumKeepsTheShapersBenefit()
    {
        // posicast-cli run --rig pendulum --adaptive: the estimate sits at zeta_max, so the 27-impulse ZVD
        // stays in use and every step is shaped as without adaptation (0 % overshoot, docs/adaptive.md);
        // unshaped, the payload overshoots by more than half the step.
        const RigConfig rig = loadRigConfig(QStringLiteral("pendulum"));
        const auto payload = [&](bool shaped, bool adaptive, std::uint32_t* heldTicks) {
            ExperimentConfig e = experiment("builtin:pendulum-square-zvd", 41.0);
            e.shaper.enabled = shaped;
            e.adaptive.enabled = adaptive;
            Pipeline p(rig, e);
            const std::vector<Frame> frames = run(p, p.durationTicks());
            if (heldTicks)
                for (const Frame& f : frames)
                    *heldTicks += (f.flags & kShaperHeld) != 0;
            control::MetricOptions o;
            o.settlingBand = 0.03;
            return control::stepMetrics(channelOf(frames, kChanReference), channelOf(frames, kChanOutput), 1000.0, o);
        };
        std::uint32_t held = 0;
        const auto fixed = payload(true, false, nullptr);
        const auto adaptive = payload(true, true, &held);
        const auto unshaped = payload(false, false, nullptr);
        QCOMPARE(adaptive.size(), std::size_t{2});
        QVERIFY(held > 40000);
        for (std::size_t k = 0; k < adaptive.size(); ++k) {
            qInfo("step %zu: adaptive %.2f %% %.3f s, fixed %.2f %% %.3f s, unshaped %.1f %%", k,
                  100 * adaptive[k].overshoot, adaptive[k].settlingTime, 100 * fixed[k].overshoot,
                  fixed[k].settlingTime, 100 * unshaped[k].overshoot);
            QVERIFY(unshaped[k].overshoot > 0.5);
            QVERIFY(adaptive[k].overshoot < 0.01);
            QVERIFY(std::abs(adaptive[k].settlingTime - fixed[k].settlingTime) < 0.05);
        }
    }

    void aRefusedRedesignIsFlagged()
    {
        // Adaptive EI on the arm from A = 1, B = -1/12: Eq. 17 gives wn = 12 rad/s and
        // zeta = (B wn^2 / 2 + zeta_m wm) / wn = (-6 + 12) / 12 = 0.5, inside the guard (0.9) but beyond
        // EI's 0.3: refused. Until RLS starts (1 s) every frame says so, and the shaper in use is the
        // starting design: r_shaped is that of the same run without adaptation.
        const RigConfig rig = loadRigConfig(QStringLiteral("arm"));
        ExperimentConfig e = experiment("builtin:arm-adaptive-zv", 2.0);
        e.shaper.method = control::ShaperMethod::Ei;
        e.adaptive.initialA = 1.0;
        e.adaptive.initialB = -1.0 / 12.0;
        e.adaptive.startS = 1.0;
        Pipeline adaptive(rig, e);
        QVERIFY(std::abs(adaptive.shaper().tuning().mode.damping - 0.5) < 1e-12);
        QCOMPARE(adaptive.shaper().lastOutcome(), control::RetuneOutcome::Refused);
        e.adaptive.enabled = false;
        Pipeline fixed(rig, e);
        const std::vector<Frame> a = run(adaptive, 500), b = run(fixed, 500);
        for (std::size_t k = 0; k < a.size(); ++k) {
            QVERIFY(a[k].flags & kShaperRefused);
            QVERIFY(!(a[k].flags & kShaperHeld));
            QVERIFY(!(b[k].flags & kShaperRefused));
            QCOMPARE(a[k].values[kChanShapedReference], b[k].values[kChanShapedReference]);
        }
    }

    void rlsStandsStillDuringAnEmergencyStop()
    {
        const RigConfig rig = loadRigConfig(QStringLiteral("arm"));
        const ExperimentConfig e = experiment("builtin:arm-adaptive-zv", 12.0);
        Pipeline stopped(rig, e), running(rig, e);
        run(stopped, 3000);
        run(running, 3000);
        stopped.apply(Command::of(Command::Kind::EmergencyStop));
        const std::vector<Frame> s = run(stopped, 1500), r = run(running, 1500);
        const double a = s.front().values[kChanEstimateA], b = s.front().values[kChanEstimateB];
        for (const Frame& f : s) {
            QVERIFY(f.flags & kEmergencyStop);
            QCOMPARE(f.values[kChanEstimateA], a);
            QCOMPARE(f.values[kChanEstimateB], b);
        }
        // Without the stop the same ticks do move the estimate (the test can fail).
        QVERIFY(std::abs(r.back().values[kChanEstimateA] - r.front().values[kChanEstimateA]) > 1e-4);
    }

    void rlsStandsStillDuringARigFaultAndTheFrameHasTheSafeCommand()
    {
        // The arm holds its shaft where it was when the fault came (docs/rigs.md): that hold angle is the
        // command of every frame after it, while the reference program keeps stepping.
        const RigConfig rig = loadRigConfig(QStringLiteral("arm"));
        const ExperimentConfig e = experiment("builtin:arm-adaptive-zv", 12.0);
        auto drive = std::make_unique<ScriptedRig>(makeRig(rig, e.seed));
        drive->tripAt = 3000;
        ScriptedRig* scripted = drive.get();
        Pipeline p(rig, e, std::move(drive));
        const std::vector<Frame> before = run(p, 3000);
        const std::vector<Frame> after = run(p, 2000);
        const double hold = scripted->safeCommand();
        const double a = before.back().values[kChanEstimateA], b = before.back().values[kChanEstimateB];
        bool referenceMoved = false;
        for (const Frame& f : after) {
            QVERIFY(f.flags & kRigFault);
            QCOMPARE(f.values[kChanEstimateA], a);
            QCOMPARE(f.values[kChanEstimateB], b);
            QCOMPARE(f.values[kChanCommand], hold);
            referenceMoved = referenceMoved || f.values[kChanShapedReference] != hold;
        }
        QVERIFY(referenceMoved);
        QVERIFY(std::abs(hold - before.back().values[kChanPosition]) < 0.01); // held near where it was
    }

    void rlsStandsStillWhileSaturated()
    {
        // Ticks [3000, 3500) report saturation: the estimate is the same from the first of them to the one
        // after (its y still comes from a saturated tick), and moves in the same ticks of a clean run.
        const RigConfig rig = loadRigConfig(QStringLiteral("arm"));
        const ExperimentConfig e = experiment("builtin:arm-adaptive-zv", 12.0);
        auto drive = std::make_unique<ScriptedRig>(makeRig(rig, e.seed));
        drive->saturatedFrom = 3000;
        drive->saturatedUntil = 3500;
        Pipeline p(rig, e, std::move(drive));
        Pipeline clean(rig, e);
        const std::vector<Frame> frames = run(p, 4000), reference = run(clean, 4000);
        const double a = frames[2999].values[kChanEstimateA], b = frames[2999].values[kChanEstimateB];
        for (std::size_t k = 3000; k <= 3500; ++k) {
            QVERIFY(k == 3500 || (frames[k].flags & kSaturated));
            QVERIFY(!(frames[k].flags & kAdaptiveOn));
            QCOMPARE(frames[k].values[kChanEstimateA], a);
            QCOMPARE(frames[k].values[kChanEstimateB], b);
        }
        QVERIFY(frames[3501].flags & kAdaptiveOn);
        QVERIFY(std::abs(reference[3500].values[kChanEstimateA] - reference[2999].values[kChanEstimateA]) > 1e-5);
    }

    void rlsPairsADelayedMeasurementWithTheCommandThatProducedIt()
    {
        // The same run with every measurement 10 ticks (20 ms) late: paired by its age, RLS sees the
        // undelayed run's samples (10 ticks later, so its retunes and with them the commands lag a little)
        // and ends within 0.5 % of it; paired with the newest command instead, it learns a plant 10 samples
        // slower and ends 6.6 % off in A (measured: clean 0.8677, aligned 0.8654, skewed 0.9253).
        const RigConfig rig = loadRigConfig(QStringLiteral("arm"));
        const ExperimentConfig e = experiment("builtin:arm-adaptive-zv", 12.0);
        Pipeline clean(rig, e);
        Pipeline aligned(rig, e, std::make_unique<DelayedRig>(makeRig(rig, e.seed), 10, true));
        Pipeline skewed(rig, e, std::make_unique<DelayedRig>(makeRig(rig, e.seed), 10, false));
        const std::uint64_t ticks = clean.durationTicks();
        const Frame c = run(clean, ticks).back(), a = run(aligned, ticks).back(), s = run(skewed, ticks).back();
        const auto relative = [&](const Frame& f, std::uint32_t ch) {
            return std::abs(f.values[ch] - c.values[ch]) / std::abs(c.values[ch]);
        };
        qInfo("A: clean %.5f aligned %.5f skewed %.5f; B: clean %.5f aligned %.5f skewed %.5f", c.values[kChanEstimateA],
              a.values[kChanEstimateA], s.values[kChanEstimateA], c.values[kChanEstimateB], a.values[kChanEstimateB],
              s.values[kChanEstimateB]);
        QVERIFY(relative(a, kChanEstimateA) < 0.005);
        QVERIFY(relative(a, kChanEstimateB) < 0.005);
        QVERIFY(relative(s, kChanEstimateA) > 0.03);   // the pairing matters (the test can fail)
    }

    void theFrameHasTheSaturatedForce()
    {
        // The pendulum clamps its force to +-forceLimitN (docs/rigs.md); the 0.3 m step asks the outer loop
        // for up to 0.31 N, so with a 0.15 N limit the frame shows the clamped force.
        RigConfig rig = loadRigConfig(QStringLiteral("pendulum"));
        rig.pendulum.forceLimitN = 0.15;
        ExperimentConfig e = experiment("builtin:pendulum-square-zvd", 4.0);
        e.adaptive.enabled = true;
        Pipeline p(rig, e);
        int saturated = 0;
        for (const Frame& f : run(p, p.durationTicks())) {
            QVERIFY(std::abs(f.values[kChanCommand]) <= 0.15);
            if (f.flags & kSaturated) {
                ++saturated;
                QCOMPARE(std::abs(f.values[kChanCommand]), 0.15);
                QVERIFY(!(f.flags & kAdaptiveOn));
            }
        }
        QVERIFY(saturated > 10);
    }
};

QTEST_GUILESS_MAIN(TestAdaptivePipeline)
#include "tst_adaptive_pipeline.moc"
