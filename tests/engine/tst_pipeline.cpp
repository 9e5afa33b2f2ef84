// The per-tick pipeline and the worker: step() and apply() never allocate (global operator new counted),
// commands take effect at tick boundaries, the same seed gives the same frames bit for bit, a run paced
// in real time at 1 kHz reports its period and jitter and never blocks on a full frame queue, and the
// emergency stop latches the rig's safe command.
#include "core/engine/engine.hpp"

#include <QTest>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <thread>

using namespace posicast;
using namespace posicast::engine;

namespace {
std::atomic<long> g_allocations{0};
thread_local bool t_counting = false;
std::vector<int>* volatile g_sink = nullptr;
} // namespace

// Every replaceable allocation function goes through the counter and malloc/free, so that no memory is
// ever allocated by one family and freed by another (AddressSanitizer reports that as a mismatch; Qt uses
// the nothrow forms).
namespace {
void* countedAllocation(std::size_t size, std::size_t alignment = 0) noexcept
{
    if (t_counting)
        g_allocations.fetch_add(1, std::memory_order_relaxed);
    if (alignment <= alignof(std::max_align_t))
        return std::malloc(size ? size : 1);
    return std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
}
void* orThrow(void* p)
{
    if (!p)
        throw std::bad_alloc();
    return p;
}
} // namespace

void* operator new(std::size_t size) { return orThrow(countedAllocation(size)); }
void* operator new[](std::size_t size) { return orThrow(countedAllocation(size)); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return countedAllocation(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return countedAllocation(size); }
void* operator new(std::size_t size, std::align_val_t a) { return orThrow(countedAllocation(size, std::size_t(a))); }
void* operator new[](std::size_t size, std::align_val_t a) { return orThrow(countedAllocation(size, std::size_t(a))); }
void* operator new(std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept
{
    return countedAllocation(size, std::size_t(a));
}
void* operator new[](std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept
{
    return countedAllocation(size, std::size_t(a));
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

namespace {
ExperimentConfig experiment(const char* name, double durationS)
{
    ExperimentConfig e = loadExperimentConfig(QLatin1String(name));
    e.durationS = durationS;
    return e;
}

// The arm's adaptive ZV experiment on steps 0.2, 0, -0.2, 0 every 0.5 s from 1 s, repeating.
ExperimentConfig armSteps(double durationS)
{
    ExperimentConfig e = experiment("builtin:arm-adaptive-zv", durationS);
    e.reference = {};
    e.reference.kind = ReferenceProgram::Kind::Steps;
    e.reference.startS = 1.0;
    e.reference.intervalS = 0.5;
    e.reference.levels = {0.2, 0.0, -0.2, 0.0};
    e.reference.repeat = true;
    return e;
}

// Allocations made by n steps (and the commands given) on this thread.
long allocationsDuring(Pipeline& p, int n, const std::vector<Command>& commands)
{
    Frame f;
    g_allocations = 0;
    t_counting = true;
    for (int k = 0; k < n; ++k) {
        if (k % 500 == 250)
            for (const Command& c : commands)
                p.apply(c);
        p.step(f);
    }
    t_counting = false;
    return g_allocations.load();
}
} // namespace

class TestPipeline : public QObject {
    Q_OBJECT
private slots:
    void countingCatchesAnAllocation()
    {
        g_allocations = 0;
        t_counting = true;
        g_sink = new std::vector<int>(100);   // kept in a volatile global: the compiler may not elide it
        t_counting = false;
        delete g_sink;
        QVERIFY(g_allocations.load() >= 2);   // the counter itself works
    }
    void stepNeverAllocates_data()
    {
        QTest::addColumn<QString>("rig");
        QTest::addColumn<QString>("experiment");
        QTest::newRow("arm adaptive zv") << "arm" << "builtin:arm-adaptive-zv";
        QTest::newRow("arm adaptive pz") << "arm" << "builtin:arm-adaptive-pz";
        QTest::newRow("pendulum 27-impulse zvd") << "pendulum" << "builtin:pendulum-square-zvd";
        QTest::newRow("pendulum with coins") << "pendulum-coins" << "builtin:pendulum-square-zvd";
    }
    void stepNeverAllocates()
    {
        QFETCH(QString, rig);
        QFETCH(QString, experiment);
        ExperimentConfig e = loadExperimentConfig(experiment);
        const RigConfig r = loadRigConfig(rig);
        Pipeline p(r, e);
        ShaperSpec spec;
        spec.method = posicast::control::ShaperMethod::Zvd;
        spec.modeCount = 1;
        spec.modes[0] = {5.0, 0.1};
        const std::vector<Command> commands = {
            Command::of(Command::Kind::ShaperOff), Command::of(Command::Kind::ShaperOn), Command::setShaper(spec),
            Command::of(Command::Kind::AdaptiveOn), Command::of(Command::Kind::Freeze),
            Command::of(Command::Kind::Unfreeze), Command::of(Command::Kind::ResetEstimates),
            Command::of(Command::Kind::SetReference, 0.2), Command::of(Command::Kind::ResumeProgram),
            Command::setOuterLoop(r.prefilter, r.controller, p.sampleRateHz()),
            Command::of(Command::Kind::AdaptiveOff), Command::setProgram(armSteps(1.0).reference)};
        QCOMPARE(allocationsDuring(p, 3000, commands), 0L);
    }
    void excitationTicksNeverAllocate()
    {
        // Each excitation in the tick, from the experiment and sent mid-run (designed before the count).
        const RigConfig arm = loadRigConfig(QStringLiteral("arm"));
        using K = ReferenceProgram::Kind;
        using EK = posicast::ident::ExcitationKind;
        for (const auto& [kind, excitation] : {std::pair{K::Sweep, EK::Sweep}, std::pair{K::Multisine, EK::Multisine},
                                               std::pair{K::Pulses, EK::Pulses}}) {
            ExperimentConfig e = loadExperimentConfig(QStringLiteral("builtin:arm-sweep"));
            e.reference.kind = kind;
            e.reference.startS = 0.0;
            e.reference.excitation = {excitation, 1.0, 20.0, 5.0, 0.1, 0.0};
            Pipeline p(arm, e);
            const std::vector<Command> commands = {Command::setProgram(e.reference, excitationBounds(arm, p.sampleRateHz()))};
            QCOMPARE(allocationsDuring(p, 4000, commands), 0L);
        }
    }
    void commandsTakeEffectAtATickBoundary()
    {
        // The worker runs ahead of this thread by at most the queue's 4 frames; the knob command lands
        // between two ticks: every frame before it has the program's r, every frame from it the knob's.
        EngineOptions o;
        o.pacing = Pacing::AsFastAsPossible;
        o.uiQueueCapacity = 4;
        Engine engine(std::make_unique<Pipeline>(loadRigConfig(QStringLiteral("arm")), experiment("builtin:arm-adaptive-zv", 2.0)), o);
        engine.start();
        Frame f;
        std::vector<Frame> frames;
        while (frames.size() < 1000) {
            if (!engine.uiFrames().pop(f))
                continue;
            frames.push_back(f);
            if (frames.size() == 100)
                QVERIFY(engine.post(Command::of(Command::Kind::SetReference, 0.123)));
        }
        engine.waitUntilFinished();
        // Not paced, the worker waited for room in the 4-frame queue: every frame came, none counts as dropped.
        QCOMPARE(engine.statistics().uiDropped, std::uint64_t(0));
        std::size_t first = frames.size();
        for (std::size_t i = 0; i < frames.size(); ++i)
            if (frames[i].values[kChanReference] == 0.123) {
                first = i;
                break;
            }
        QVERIFY(first >= 100 && first <= 106);
        for (std::size_t i = 0; i < frames.size(); ++i) {
            QCOMPARE(frames[i].tick, std::uint64_t(i));
            const bool knob = (frames[i].flags & kKnob) != 0;
            QCOMPARE(knob, i >= first);
            QCOMPARE(frames[i].values[kChanReference] == 0.123, i >= first);
        }
        QCOMPARE(engine.statistics().commandsApplied, std::uint64_t(1));
        // Run again from tick 0.
        QVERIFY(engine.resetPipeline());
        QVERIFY(!engine.statistics().finished);
        engine.start();
        Frame again;
        while (!engine.uiFrames().pop(again)) {
        }
        QCOMPARE(again.tick, std::uint64_t(0));
        QCOMPARE(again.values[kChanReference], frames[0].values[kChanReference]);
        engine.stop();
        QVERIFY(!engine.isRunning());
    }
    void sameSeedSameRunBitForBit()
    {
        const RigConfig r = loadRigConfig(QStringLiteral("pendulum-coins"));
        const auto run = [&](std::uint64_t seed) {
            ExperimentConfig e = experiment("builtin:pendulum-square-zvd", 5.0);
            e.seed = seed;
            EngineOptions o;
            o.pacing = Pacing::AsFastAsPossible;
            o.uiQueueCapacity = 64;
            Engine engine(std::make_unique<Pipeline>(r, e), o);
            engine.start();
            std::vector<Frame> frames;
            Frame f;
            while (engine.isRunning() || engine.uiFrames().sizeApprox() > 0)
                if (engine.uiFrames().pop(f))
                    frames.push_back(f);
            return frames;
        };
        const std::vector<Frame> a = run(7), b = run(7), c = run(8);
        QCOMPARE(a.size(), std::size_t(5000));
        QCOMPARE(b.size(), a.size());
        QVERIFY(std::memcmp(a.data(), b.data(), a.size() * sizeof(Frame)) == 0);
        QVERIFY(std::memcmp(a.data(), c.data(), a.size() * sizeof(Frame)) != 0);
        // Pipeline::reset gives the same run again.
        ExperimentConfig e = experiment("builtin:pendulum-square-zvd", 5.0);
        e.seed = 7;
        Pipeline p(r, e);
        Frame f;
        for (int k = 0; k < 100; ++k)
            p.step(f);
        p.reset();
        for (std::size_t k = 0; k < 1000; ++k) {
            p.step(f);
            QVERIFY(std::memcmp(&f, &a[k], sizeof(Frame)) == 0);
        }
    }
    void realTimeAtOneKilohertzReportsJitterAndNeverBlocks()
    {
        // Nobody drains the UI queue (16 frames): in real time the worker drops and counts, and keeps time.
        EngineOptions o;
        o.pacing = Pacing::RealTime;
        o.uiQueueCapacity = 16;
        o.recorderQueueCapacity = 16;
        Engine engine(std::make_unique<Pipeline>(loadRigConfig(QStringLiteral("pendulum")),
                                                 experiment("builtin:pendulum-square-zvd", 0.5)), o);
        const auto begin = std::chrono::steady_clock::now();
        engine.start();
        engine.waitUntilFinished();
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        const EngineStatistics s = engine.statistics();
        qInfo("1 kHz real time: %llu ticks in %.3f s, period %.4f ms, jitter %.1f us, max deviation %.1f us, "
              "overruns %llu, dropped %llu + %llu", static_cast<unsigned long long>(s.ticks), wall, s.meanPeriodS * 1e3,
              s.jitterS * 1e6, s.maxDeviationS * 1e6, static_cast<unsigned long long>(s.overruns),
              static_cast<unsigned long long>(s.uiDropped), static_cast<unsigned long long>(s.recorderDropped));
        QCOMPARE(s.ticks, std::uint64_t(500));
        QVERIFY(s.finished);
        // Paced: never faster than the nominal period on average (absolute deadlines), and the measured
        // period accounts for the wall time the run took (on a loaded machine it may be late, not early).
        QVERIFY(wall > 0.45);
        QVERIFY(s.meanPeriodS > 0.98e-3);
        QVERIFY(std::abs(s.meanPeriodS * double(s.ticks - 1) - wall) < 0.25 * wall + 0.05); // start/stop included
        if (s.overruns == 0)
            QVERIFY(std::abs(s.meanPeriodS - 1e-3) < 0.1e-3);
        QVERIFY(s.jitterS > 0.0 && std::isfinite(s.jitterS));
        QCOMPARE(s.uiDropped, std::uint64_t(500 - 16));        // never blocked: every frame beyond 16 dropped
        QCOMPARE(s.recorderDropped, std::uint64_t(500 - 16));
    }
    void emergencyStopLatchesTheSafeCommand()
    {
        Pipeline p(loadRigConfig(QStringLiteral("pendulum")), experiment("builtin:pendulum-square-zvd", 10.0));
        Frame f;
        for (int k = 0; k < 2000; ++k)
            p.step(f);
        QVERIFY((f.flags & kRigFault) == 0);
        p.apply(Command::of(Command::Kind::EmergencyStop));
        p.step(f);
        QVERIFY(f.flags & kEmergencyStop);
        QVERIFY(f.flags & kRigFault);
        QCOMPARE(f.values[kFirstRigChannel + 3], 0.0);          // the applied force: the pendulum's safe 0 N
        QVERIFY(p.emergencyStopped());
        p.reset();
        p.step(f);
        QVERIFY((f.flags & (kEmergencyStop | kRigFault)) == 0);
    }
    void retuningAtRestDoesNotMoveTheCommand()
    {
        // Adaptive ZV retunes every tick; once r has been constant for longer than any delay it uses
        // (T <= 0.6 s here), the shaped reference equals r exactly: the retune is bumpless.
        Pipeline p(loadRigConfig(QStringLiteral("arm")), experiment("builtin:arm-adaptive-zv", 20.0));
        Frame f;
        double last = std::nan("");
        int constantTicks = 0, checked = 0;
        while (!p.finished()) {
            p.step(f);
            const double r = f.values[kChanReference];
            constantTicks = r == last ? constantTicks + 1 : 0;
            last = r;
            QVERIFY(f.flags & kAdaptiveOn);
            if (constantTicks > 400) {   // 0.8 s at 500 Hz
                QVERIFY2(std::abs(f.values[kChanShapedReference] - r) < 1e-12, qPrintable(QString::number(f.tick)));
                ++checked;
            }
        }
        QVERIFY(checked > 3000);
    }
    void freezeHoldsTheTuningAndAdaptiveOffRestoresTheDesign()
    {
        Pipeline p(loadRigConfig(QStringLiteral("arm")), experiment("builtin:arm-adaptive-zv", 30.0));
        Frame f;
        while (f.tick < 2500)   // two steps: converged
            p.step(f);
        p.apply(Command::of(Command::Kind::Freeze));
        p.step(f);
        const double frozenT = f.values[kChanDelay];
        const double frozenA = f.values[kChanEstimateA];
        QVERIFY(f.flags & kEstimatesFrozen);
        QVERIFY((f.flags & kAdaptiveOn) == 0);
        for (int k = 0; k < 4000; ++k) {   // two more steps: nothing moves
            p.step(f);
            QCOMPARE(f.values[kChanDelay], frozenT);
            QCOMPARE(f.values[kChanEstimateA], frozenA);
        }
        p.apply(Command::of(Command::Kind::ResetEstimates));
        p.step(f);
        QCOMPARE(f.values[kChanEstimateA], 1.0);   // back to seed 000's start, A = 1 ...
        QVERIFY(std::abs(f.values[kChanDelay] - 0.6006) < 1e-3);   // ... and T = 0.6 s again
        p.apply(Command::of(Command::Kind::Unfreeze));
        for (int k = 0; k < 2000; ++k)
            p.step(f);
        QVERIFY(f.flags & kAdaptiveOn);
        QVERIFY(std::abs(f.values[kChanDelay] - frozenT) < 0.02);   // learnt again
        p.apply(Command::of(Command::Kind::AdaptiveOff));
        p.step(f);
        const double offA = f.values[kChanEstimateA];
        for (int k = 0; k < 2000; ++k) {
            p.step(f);
            QVERIFY((f.flags & kAdaptiveOn) == 0);
            QCOMPARE(f.values[kChanEstimateA], offA);   // RLS stopped
        }
    }
    void repeatingStepsCycleTheirLevels()
    {
        // Arm at 500 Hz, steps from 1 s every 0.5 s through {0.2, 0, -0.2, 0}: by hand, r at time t >= 1 s is
        // levels[floor((t - 1) / 0.5) mod 4], so t = 3.1 s (k = 4) is back at 0.2 and t = 3.6 s (k = 5) at 0.
        ExperimentConfig e = armSteps(4.0);
        Pipeline p(loadRigConfig(QStringLiteral("arm")), e);
        const std::vector<std::pair<double, double>> expected = {
            {0.5, 0.0}, {1.1, 0.2}, {1.6, 0.0}, {2.1, -0.2}, {2.6, 0.0}, {3.1, 0.2}, {3.6, 0.0}, {3.9, 0.0}};
        Frame f;
        std::size_t next = 0;
        for (int k = 0; k < 2000 && next < expected.size(); ++k) {
            p.step(f);
            if (k == static_cast<int>(std::lround(expected[next].first * 500.0))) {
                QCOMPARE(f.values[kChanReference], expected[next].second);
                ++next;
            }
        }
        QCOMPARE(next, expected.size());
        // Without repeat the program holds its last level, -0.2 from t = 2 s on (k = 2), where the repeating
        // program would be back at 0.2 by t = 3 s.
        e.reference.repeat = false;
        e.reference.levels = {0.2, 0.0, -0.2};
        Pipeline held(loadRigConfig(QStringLiteral("arm")), e);
        for (int k = 0; k < 2000; ++k) {
            held.step(f);
            if (k >= 1250)
                QCOMPARE(f.values[kChanReference], -0.2);
        }
    }
    void methodSwitchWhileHoldingMovesNeitherShapedRNorY_data()
    {
        QTest::addColumn<bool>("adaptive");
        QTest::newRow("fixed design") << false;
        QTest::newRow("adaptive on") << true;
    }
    void methodSwitchWhileHoldingMovesNeitherShapedRNorY()
    {
        // The arm held at r = -0.5 rad by the knob under a two-mode ZVD (its closed loop's first two modes),
        // then switched to pole/zero cancellation, then to ZV: at rest every shaper's output is its input,
        // so shaped r stays -0.5 exactly and y moves by no more than the encoder's noise. The noise bound:
        // 2000 counts/rev quantise y to 2 pi / 2000 = 3.14 mrad; two counts are allowed.
        QFETCH(bool, adaptive);
        ExperimentConfig e = experiment("builtin:arm-adaptive-zv", 30.0);
        e.adaptive.enabled = adaptive;
        Pipeline p(loadRigConfig(QStringLiteral("arm")), e);
        ShaperSpec multiMode;
        multiMode.method = posicast::control::ShaperMethod::Zvd;
        multiMode.modeCount = 2;
        multiMode.modes[0] = p.initialShaper().shaper.modes[0];
        multiMode.modes[1] = {5.0 * multiMode.modes[0].naturalFrequency, 0.05};
        p.apply(Command::setShaper(multiMode));
        p.apply(Command::of(Command::Kind::ShaperOn));
        p.apply(Command::of(Command::Kind::SetReference, -0.5));
        Frame f;
        for (int k = 0; k < 4000; ++k)   // 8 s: settled
            p.step(f);
        const double held = f.values[kChanPosition];
        QVERIFY2(std::abs(held + 0.5) < 0.02, qPrintable(QString::number(held)));
        const double encoderStep = 2.0 * M_PI / 2000.0;
        ShaperSpec poleZero = multiMode;
        poleZero.method = posicast::control::ShaperMethod::PoleZero;
        poleZero.modeCount = 1;
        ShaperSpec zv = poleZero;
        zv.method = posicast::control::ShaperMethod::Zv;
        for (const ShaperSpec& next : {poleZero, zv}) {
            p.apply(Command::setShaper(next));
            for (int k = 0; k < 1500; ++k) {   // 3 s after the switch
                p.step(f);
                QVERIFY2(std::abs(f.values[kChanShapedReference] + 0.5) < 1e-9,
                         qPrintable(QStringLiteral("tick %1: r_shaped %2").arg(f.tick).arg(f.values[kChanShapedReference])));
                QVERIFY2(std::abs(f.values[kChanPosition] - held) <= 2.0 * encoderStep + 1e-12,
                         qPrintable(QStringLiteral("tick %1: y %2").arg(f.tick).arg(f.values[kChanPosition])));
            }
        }
    }
    void shaperSwitchedOnAfterAStepTakesOverFromR()
    {
        // With the shaper off the knob steps r to 0.4 rad; 0.1 s later (shorter than the ZV delay) the shaper
        // is switched on. It starts at rest under what the loop was given, so the loop's input stays 0.4
        // instead of falling back to the shaper's unfinished staircase.
        ExperimentConfig e = experiment("builtin:arm-adaptive-zv", 10.0);
        e.adaptive.enabled = false;
        e.shaper.enabled = false;
        Pipeline p(loadRigConfig(QStringLiteral("arm")), e);
        Frame f;
        p.step(f);
        p.apply(Command::of(Command::Kind::SetReference, 0.4));
        for (int k = 0; k < 50; ++k)
            p.step(f);
        QVERIFY(std::abs(f.values[kChanShapedReference] - 0.4) > 0.05);   // the staircase is under way
        p.apply(Command::of(Command::Kind::ShaperOn));
        for (int k = 0; k < 500; ++k) {
            p.step(f);
            QVERIFY(f.flags & kShaperOn);
            QCOMPARE(f.values[kChanShapedReference], 0.4);
        }
    }
    void programChangedMidRunStartsFromTheCommandedR()
    {
        // Arm at 500 Hz, fixed ZV design, steps 0.2, 0, -0.2, 0 every 2 s from 1 s. At t0 = 2.5 s (r = 0.2,
        // the shaper long at rest) the program becomes a square wave -0.3 <-> +0.3 (offset -0.3, amplitude
        // 0.6), period 2 s, starting 1 s after the change. By hand: r holds 0.2 on [2.5, 3.5) s (the old
        // program would have stepped to 0 at 3 s), then is +0.3 on [3.5, 4.5), -0.3 on [4.5, 5.5), +0.3 on
        // [5.5, 6.5). The shaped r never jumps by more than the shaper lets a step through in one tick:
        // its largest impulse times the largest step of r (0.6), and it settles on r within each half period.
        ExperimentConfig e = armSteps(10.0);
        e.reference.intervalS = 2.0;
        e.adaptive.enabled = false;
        Pipeline p(loadRigConfig(QStringLiteral("arm")), e);
        Frame f;
        for (int k = 0; k < 1250; ++k)
            p.step(f);
        QCOMPARE(f.values[kChanReference], 0.2);
        const double before = f.values[kChanShapedReference];
        QCOMPARE(before, 0.2);
        ReferenceProgram square;
        square.kind = ReferenceProgram::Kind::SquareWave;
        square.startS = 1.0;
        square.offset = -0.3;
        square.amplitude = 0.6;
        square.periodS = 2.0;
        p.apply(Command::setProgram(square));
        double largestImpulse = 0.0;
        for (const posicast::control::Impulse& i : p.initialShaper().impulses.impulses())
            largestImpulse = std::max(largestImpulse, std::abs(i.amplitude));
        QVERIFY(largestImpulse > 0.0 && largestImpulse < 1.0);   // a real shaper, not the identity
        double previousShaped = before;
        for (int k = 1250; k < 3250; ++k) {
            p.step(f);
            const double t = k / 500.0;
            const double expected = t < 3.5 ? 0.2 : t < 4.5 ? 0.3 : t < 5.5 ? -0.3 : 0.3;
            QVERIFY2(f.values[kChanReference] == expected,
                     qPrintable(QStringLiteral("t %1: r %2, expected %3").arg(t).arg(f.values[kChanReference]).arg(expected)));
            const double shaped = f.values[kChanShapedReference];
            QVERIFY2(std::abs(shaped - previousShaped) <= largestImpulse * 0.6 + 1e-12,
                     qPrintable(QStringLiteral("t %1: r_shaped jumped from %2 to %3").arg(t).arg(previousShaped).arg(shaped)));
            if (t < 3.5 || std::abs(t - 4.4) < 1e-9 || std::abs(t - 5.4) < 1e-9)
                QVERIFY2(std::abs(shaped - expected) < 1e-9, qPrintable(QStringLiteral("t %1: r_shaped %2").arg(t).arg(shaped)));
            previousShaped = shaped;
        }
        // A program change also hands r back from the knob.
        p.apply(Command::of(Command::Kind::SetReference, 0.1));
        p.step(f);
        QCOMPARE(f.values[kChanReference], 0.1);
        ReferenceProgram knob;   // "knob only": holds the r commanded
        p.apply(Command::setProgram(knob));
        p.step(f);
        QVERIFY((f.flags & kKnob) == 0);
        QCOMPARE(f.values[kChanReference], 0.1);
    }
    void setProgramRefusesWhatItCannotHold()
    {
        ReferenceProgram steps;
        steps.kind = ReferenceProgram::Kind::Steps;
        steps.intervalS = 0.0;
        steps.levels = {1.0};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Command::setProgram(steps));
        steps.intervalS = 1.0;
        steps.levels.assign(kMaxLiveProgramLevels + 1, 0.1);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Command::setProgram(steps));
        ReferenceProgram points;
        points.kind = ReferenceProgram::Kind::SetPoints;
        points.setPoints = {{1.0, 0.1}, {1.0, 0.2}};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Command::setProgram(points));
        points.setPoints = {{0.0, 0.1}, {1.0, std::nan("")}};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Command::setProgram(points));
    }
    void aRigFaultStopsTheProgramAndTheShadedLoop()
    {
        // Steps 0.2, 0, -0.2, 0 every 0.5 s from 1 s; the rig faults (tripped from outside, as a dead serial
        // line does) at 1.2 s while r = 0.2: r is held there from then on and no frame says the shaped
        // reference drove the loop.
        ExperimentConfig e = armSteps(10.0);
        Pipeline p(loadRigConfig(QStringLiteral("arm")), e);
        Frame f;
        for (int k = 0; k < 600; ++k)
            p.step(f);
        QVERIFY(f.flags & kShaperOn);
        QCOMPARE(f.values[kChanReference], 0.2);
        p.rig().trip("line lost");
        for (int k = 0; k < 1500; ++k) {
            p.step(f);
            QVERIFY(f.flags & kRigFault);
            QVERIFY((f.flags & (kShaperOn | kEmergencyStop)) == 0);
            QCOMPARE(f.values[kChanReference], 0.2);
        }
        QVERIFY(p.faulted());
        QVERIFY(!p.emergencyStopped());
    }
    void layoutNamesEveryChannel()
    {
        Pipeline p(loadRigConfig(QStringLiteral("pendulum")), experiment("builtin:pendulum-square-zvd", 1.0));
        const FrameLayout& l = p.layout();
        QCOMPARE(l.sampleRateHz, 1000.0);
        QCOMPARE(l.indexOf(channel::kReference), int(kChanReference));
        QCOMPARE(l.indexOf(channel::kOutput), int(kChanOutput));
        QCOMPARE(l.indexOf("x"), -1);                          // the slider is the position channel "y"
        QCOMPARE(l.indexOf("theta1"), int(kFirstRigChannel));
        QCOMPARE(l.indexOf("p"), int(kFirstRigChannel) + 2);   // also "out", what the operator positions
        QCOMPARE(l.indexOf("force"), -1);                      // the applied force is u: not recorded twice
        QCOMPARE(l.channels.size(), std::size_t(kFirstRigChannel) + 3);   // theta1, theta2, p
        Frame f;
        p.step(f);
        QCOMPARE(std::size_t(f.channelCount), l.channels.size());
    }
};

QTEST_GUILESS_MAIN(TestPipeline)
#include "tst_pipeline.moc"
