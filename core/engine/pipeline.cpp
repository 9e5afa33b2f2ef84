#include "core/engine/pipeline.hpp"

#include "core/control/adaptive_tuner.hpp"
#include "core/control/estimator.hpp"
#include "core/control/reference_model.hpp"
#include "core/engine/modal.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <span>

namespace posicast::engine {
namespace {

// The longest impulse sequence the streaming shaper holds [s] (a ZVDD on a 0.3 Hz mode, or seed 001's 27
// impulses many times over).
constexpr double kMaxShaperDurationS = 10.0;

// The outer loop's F and G: second-order sections on fixed arrays (control::SosFilter), so that
// Command::SetOuterLoop swaps coefficients in the worker without allocation. A new design with as many
// sections keeps the state (no jump at rest); another one starts from rest.
using OuterLoopFilter = control::SosFilter<kMaxOuterLoopSections>;

control::EstimatorOptions estimatorOptions(const AdaptiveSettings& a, double rateHz)
{
    control::EstimatorOptions o;
    o.model = {a.modelFrequencyRadS, a.modelDamping};
    o.samplePeriod = 1.0 / rateHz;
    o.startDelay = a.startS;
    o.memory = a.memoryS;
    o.initialCovariance = a.initialCovariance;
    o.maxTrace = a.maximumTrace;
    o.initialA = a.initialA;
    o.initialB = a.initialB;
    o.excitationThreshold = a.excitationThreshold;
    o.validate();
    return o;
}

control::AdaptiveTunerOptions tunerOptions(const ExperimentConfig& e, double rateHz)
{
    control::AdaptiveTunerOptions o;
    o.spec = {control::ShaperMethod::Off, e.shaper.eiTolerance, e.shaper.insensitivity};
    o.sampleRate = rateHz;
    o.maxDuration = kMaxShaperDurationS;
    o.model = {e.adaptive.modelFrequencyRadS, e.adaptive.modelDamping};
    o.guards = {e.adaptive.minimumA, e.adaptive.maximumDamping};
    return o;
}

// The rig channels the pipeline's own channels already carry (y, acc, u): not repeated in the frame.
bool carriedByPipeline(const rig::RigInfo& info, std::size_t channel) noexcept
{
    const int i = static_cast<int>(channel);
    return i == info.positionChannel || i == info.accelerationChannel || i == info.appliedCommandChannel;
}

// The running reference program, over the experiment's vectors or a LiveProgram's arrays.
struct ProgramView {
    ReferenceProgram::Kind kind = ReferenceProgram::Kind::Knob;
    double startS = 0.0;
    double intervalS = 1.0;
    std::span<const double> levels;
    bool repeat = false;
    double amplitude = 0.0;
    double periodS = 1.0;
    double offset = 0.0;
    std::span<const std::pair<double, double>> setPoints;
    const ident::ExcitationWaveform* excitation = nullptr;   // Sweep, Multisine, Pulses
};

} // namespace

struct Pipeline::State {
    State(const RigConfig& rigConfig, const ExperimentConfig& e, double rateHz, std::unique_ptr<rig::Rig> drive)
        : rig(drive ? std::move(drive) : makeRig(rigConfig, e.seed)),
          shaper(tunerOptions(e, rateHz)),
          estimator(estimatorOptions(e.adaptive, rateHz)),
          desiredAcceleration(control::ReferenceModel{e.adaptive.modelFrequencyRadS, e.adaptive.modelDamping},
                              1.0 / rateHz, control::Discretisation::zoh)
    {
    }

    std::unique_ptr<rig::Rig> rig;
    rig::Measurement measurement{};
    // Reference: the program running (the experiment's, or one changed mid-run held in liveProgram), the
    // run time its own time counts from and the r it holds before it starts; or the knob.
    bool knob = false;
    double knobValue = 0.0;
    double reference = 0.0;
    ProgramView program;
    ident::ExcitationWaveform experimentExcitation;   // the experiment's excitation, designed at construction
    LiveProgram liveProgram;
    double programOriginS = 0.0;
    double programHeld = 0.0;
    std::size_t setPointCursor = 0;
    // Shaper: the method in use, its design and its adaptation (control/adaptive_tuner.hpp)
    Command design;                             // the last SetShaper (what AdaptiveOff returns to)
    bool shaperOn = false;
    control::AdaptiveShaperTuner shaper;
    // Outer loop
    OuterLoopFilter prefilter, controller;
    // Estimator (seed 000 §4)
    control::Estimator estimator;
    bool adaptiveOn = false;
    bool frozen = false;
    control::DelayedInputTuning tuning{};       // the estimate's map, shown in the frame
    control::RetuneOutcome retune = control::RetuneOutcome::Unchanged; // of the last adaptive update
    bool lastSampleValid = true;                // the previous exchange was healthy and not saturated
    // The estimator's input of the last kInputHistory ticks: a measurement that answers an older command
    // (rig::Measurement::age) is paired with the input of its own tick, not the newest one.
    static constexpr std::size_t kInputHistory = 64;
    std::array<double, kInputHistory> inputs{};
    std::uint32_t positionAge = 0;              // the age of position's measurement
    std::int64_t pairedTick = -1;               // the tick whose input the estimator was last fed
    // Desired tip acceleration (Eq. 19)
    control::ModelFilter desiredAcceleration;
    double desiredGain = 0.0;                   // L / g [s^2 ... ]
    double loopInput = 0.0;                     // u_k into the closed loop
    double position = 0.0;                      // y_k, measured at the start of tick k
};

Pipeline::Pipeline(const RigConfig& rig, const ExperimentConfig& experiment, std::unique_ptr<rig::Rig> drive)
    : m_rigConfig(rig), m_experiment(experiment)
{
    m_rateHz = drive ? drive->info().sampleRateHz : rig.sampleRateHz();
    m_durationTicks = static_cast<std::uint64_t>(std::llround(experiment.durationS * m_rateHz));
    // An excitation must suit the rig (its band, its swing): refused here, before anything runs.
    experiment.reference.validateOn(excitationBounds(rig, m_rateHz)).within("reference").orThrow();
    m_s = std::make_unique<State>(rig, experiment, m_rateHz, std::move(drive));
    if (experiment.reference.isExcitation())
        m_s->experimentExcitation = ident::designExcitation(experiment.reference.excitationSettings(), m_rateHz);
    const rig::RigInfo& info = m_s->rig->info();

    // The layout: the pipeline's channels (frame.hpp), then the rig's other channels.
    // Labels are stable keys, the same in every language (sessions store them; the interface translates).
    const rig::RigChannel& pos = info.channels[static_cast<std::size_t>(info.positionChannel)];
    const rig::RigChannel& out = info.channels[static_cast<std::size_t>(info.outputChannel)];
    m_layout.sampleRateHz = m_rateHz;
    m_layout.channels = {
        {channel::kReference, out.unit, "reference"},
        {channel::kShapedReference, out.unit, "shaped_reference"},
        {channel::kCommand, info.command.unit, info.command.label},
        {channel::kPosition, pos.unit, pos.label},
        {channel::kAcceleration, "g", info.channels[static_cast<std::size_t>(info.accelerationChannel)].label},
        {channel::kDesiredAcceleration, "g", "desired_acceleration"},
        {channel::kEstimateA, "", "estimate_a"},
        {channel::kEstimateB, "s", "estimate_b"},
        {channel::kNaturalFrequency, "rad/s", "estimated_natural_frequency"},
        {channel::kDamping, "", "estimated_damping"},
        {channel::kDelay, "s", "delay_t"},
        {channel::kGainK1, "", "gain_k1"},
        {channel::kOutput, out.unit, out.label},
    };
    for (std::size_t i = 0; i < info.channels.size(); ++i)
        if (!carriedByPipeline(info, i))
            m_layout.channels.push_back({info.channels[i].name, info.channels[i].unit, info.channels[i].label});

    // Eq. 19: a_d = (L/g) s^2 M r. For the pendulum r is already a length: L = 1 m.
    const double lever = rig.kind == RigKind::Arm ? rig.arm.accelerometerPositionM : 1.0;
    const double g = rig.kind == RigKind::Arm ? rig.arm.gravity : rig.pendulum.gravity;
    m_s->desiredGain = lever / g;

    // The starting shaper, designed from the experiment's modes.
    ShaperSpec spec;
    spec.method = experiment.shaper.method;
    spec.eiTolerance = experiment.shaper.eiTolerance;
    spec.insensitivity = experiment.shaper.insensitivity;
    spec.modelFrequencyRadS = experiment.adaptive.modelFrequencyRadS;
    spec.modelDamping = experiment.adaptive.modelDamping;
    if (spec.method != control::ShaperMethod::Off) {
        const std::vector<control::Mode> modes = designModes(rig, experiment.shaper);
        spec.modeCount = static_cast<std::uint32_t>(modes.size());
        std::copy(modes.begin(), modes.end(), spec.modes.begin());
    }
    m_initialShaper = Command::setShaper(spec);
    if (!info.closesInnerLoop)
        m_outerLoop = Command::setOuterLoop(rig.prefilter, rig.controller, m_rateHz);
    reset();
}

Pipeline::~Pipeline() = default;

const rig::RigInfo& Pipeline::rigInfo() const
{
    return m_s->rig->info();
}

const control::AdaptiveShaperTuner& Pipeline::shaper() const
{
    return m_s->shaper;
}

rig::Rig& Pipeline::rig() noexcept
{
    return *m_s->rig;
}

const rig::Rig& Pipeline::rig() const noexcept
{
    return *m_s->rig;
}

void Pipeline::reset()
{
    State& s = *m_s;
    s.rig->reset(m_experiment.seed);
    s.measurement = {};
    s.knob = false;
    s.knobValue = s.reference = m_experiment.reference.initial;
    const ReferenceProgram& program = m_experiment.reference;
    s.program = {program.kind, program.startS, program.intervalS, program.levels, program.repeat,
                 program.amplitude, program.periodS, program.offset, program.setPoints, &s.experimentExcitation};
    s.programOriginS = 0.0;
    s.programHeld = program.initial;
    s.setPointCursor = 0;
    s.shaper.reset(s.reference);
    s.prefilter.reset();
    s.controller.reset();
    s.estimator.restart(s.reference, 0.0);
    s.estimator.freeze(!m_experiment.adaptive.enabled);
    s.adaptiveOn = m_experiment.adaptive.enabled;
    s.frozen = false;
    s.tuning = s.shaper.map()(m_experiment.adaptive.initialA, m_experiment.adaptive.initialB);
    s.retune = control::RetuneOutcome::Unchanged;
    s.lastSampleValid = true;
    s.inputs.fill(s.reference);   // at rest under the starting reference
    s.positionAge = 0;
    s.pairedTick = -1;
    s.desiredAcceleration.reset(s.reference);
    s.loopInput = s.reference;
    s.position = s.reference;   // the run starts where the rig is: at rest under its starting reference
    m_tick = 0;
    m_emergencyStop = false;
    m_faulted = false;
    apply(m_initialShaper);
    if (!s.rig->info().closesInnerLoop)
        apply(m_outerLoop);
    s.shaperOn = m_experiment.shaper.enabled && m_experiment.shaper.method != control::ShaperMethod::Off;
    if (s.adaptiveOn)
        retune();
}

double Pipeline::programValue(double runTimeS) noexcept
{
    const ProgramView& p = m_s->program;
    const double t = runTimeS - m_s->programOriginS;   // the program's own time
    if (t < p.startS && p.kind != ReferenceProgram::Kind::SetPoints)
        return m_s->programHeld;
    switch (p.kind) {
    case ReferenceProgram::Kind::Knob:
        return m_s->programHeld;
    case ReferenceProgram::Kind::Steps: {
        const auto k = static_cast<std::size_t>(std::floor((t - p.startS) / p.intervalS));
        return p.levels[p.repeat ? k % p.levels.size() : std::min(k, p.levels.size() - 1)];
    }
    case ReferenceProgram::Kind::SquareWave:
        return std::fmod(t - p.startS, p.periodS) < 0.5 * p.periodS ? p.offset + p.amplitude : p.offset;
    case ReferenceProgram::Kind::SetPoints: {
        std::size_t& i = m_s->setPointCursor;
        while (i < p.setPoints.size() && p.setPoints[i].first <= t)
            ++i;
        return i == 0 ? m_s->programHeld : p.setPoints[i - 1].second;
    }
    case ReferenceProgram::Kind::Sweep:
    case ReferenceProgram::Kind::Multisine:
    case ReferenceProgram::Kind::Pulses:
        return p.excitation->value(t - p.startS);   // closed form; its offset once it has run
    }
    return m_s->programHeld;
}

void Pipeline::applyDesign(const Command& c) noexcept
{
    const ShaperSpec& spec = c.shaper;
    m_s->shaper.adopt({spec.method, spec.eiTolerance, spec.insensitivity}, {spec.modes.data(), spec.modeCount}, c.impulses,
                      {c.poleZeroA, c.poleZeroB});
}

// Bumpless retune from the current estimate (the tuner keeps the shaper's input history and the
// pole/zero filter's state; only coefficients change), keeping the fixed modes of the design in use.
void Pipeline::retune() noexcept
{
    State& s = *m_s;
    s.retune = s.shaper.update(s.estimator.a(), s.estimator.b());
    s.tuning = s.shaper.tuning();
}

void Pipeline::apply(const Command& c) noexcept
{
    State& s = *m_s;
    switch (c.kind) {
    case Command::Kind::ShaperOn:
        if (!s.shaperOn)
            s.shaper.reset(s.loopInput);   // the shaper takes over from r at rest: no step at the switch
        s.shaperOn = s.shaper.spec().method != control::ShaperMethod::Off;
        break;
    case Command::Kind::ShaperOff:
        s.shaperOn = false;
        break;
    case Command::Kind::SetShaper:
        s.design = c;
        applyDesign(c);
        s.shaper.reset(s.loopInput);   // the new shaper starts at rest under what the loop was given
        if (c.shaper.method == control::ShaperMethod::Off)
            s.shaperOn = false;
        if (s.adaptiveOn && !s.frozen)
            retune();
        break;
    case Command::Kind::AdaptiveOn:
        s.adaptiveOn = true;
        s.estimator.freeze(s.frozen);
        break;
    case Command::Kind::AdaptiveOff:
        s.adaptiveOn = false;
        s.estimator.freeze(true);
        applyDesign(s.design);
        s.shaper.reset(s.loopInput);
        break;
    case Command::Kind::Freeze:
        s.frozen = true;
        s.estimator.freeze(true);
        break;
    case Command::Kind::Unfreeze:
        s.frozen = false;
        s.estimator.freeze(!s.adaptiveOn);
        break;
    case Command::Kind::ResetEstimates:
        s.estimator.reset();
        if (s.adaptiveOn)
            retune();
        break;
    case Command::Kind::SetReference:
        if (std::isfinite(c.value)) {
            s.knob = true;
            s.knobValue = c.value;
        }
        break;
    case Command::Kind::ResumeProgram:
        s.knob = false;
        break;
    case Command::Kind::SetProgram: {
        // Bumpless: the new program starts now, holding the r commanded until its own start.
        s.liveProgram = c.program;
        s.liveProgram.excitation.settings.offset = s.reference;   // an excitation swings about the r commanded
        const LiveProgram& p = s.liveProgram;
        s.program = {static_cast<ReferenceProgram::Kind>(p.kind), p.startS, p.intervalS, {p.levels.data(), p.levelCount},
                     p.repeat, p.amplitude, p.periodS, p.offset, {p.setPoints.data(), p.setPointCount}, &p.excitation};
        s.programOriginS = static_cast<double>(m_tick) / m_rateHz;
        s.programHeld = s.reference;
        s.setPointCursor = 0;
        s.knob = false;
        break;
    }
    case Command::Kind::SetOuterLoop:
        if (!s.rig->info().closesInnerLoop) {
            s.prefilter.setCoefficients(c.prefilter);
            s.controller.setCoefficients(c.controller);
        }
        break;
    case Command::Kind::EmergencyStop:
        m_emergencyStop = true;
        s.rig->trip("emergency stop");
        break;
    }
}

void Pipeline::step(Frame& f) noexcept
{
    State& s = *m_s;
    const rig::RigInfo& info = s.rig->info();
    const double t = static_cast<double>(m_tick) / m_rateHz;

    // 1. Reference (held while the emergency stop is latched or the rig is faulted: a program stops).
    if (!m_emergencyStop && !m_faulted)
        s.reference = s.knob ? s.knobValue : programValue(t);
    const double r = s.reference;

    // 2. Shaper: always runs, so that switching it on later is bumpless.
    const double shaped = s.shaper.step(r);
    s.loopInput = s.shaperOn ? shaped : r;

    // 3. Outer loop (seed 001 Fig. 6): u = G (F r_s - y) on the position measured at the start of the tick.
    double command = s.loopInput;
    if (!info.closesInnerLoop)
        command = s.controller.step(s.prefilter.step(s.loopInput) - s.position);

    // 4. The rig: command over [t_k, t_k+1), measurement at t_k+1. What it applied: its safe command
    // while faulted (the emergency stop trips it), else the command within its limits.
    const bool ok = s.rig->exchange(command, s.measurement);
    if (!ok && !m_emergencyStop)
        m_faulted = true;
    const double applied = !ok ? s.rig->safeCommand()
                           : info.commandMax > info.commandMin ? std::clamp(command, info.commandMin, info.commandMax)
                                                              : command;

    // 5. Estimator on (u_k, y_k) (control/estimator.hpp's timing convention), then the bumpless retune.
    // y_k comes from the previous exchange and u_k goes into this one: RLS learns from the sample only
    // if both were healthy, unsaturated and without an emergency stop; the regressor filters always run
    // (on what the rig followed, for a rig that closes its own loop).
    const bool exchangeValid = ok && !s.measurement.saturated && !m_emergencyStop;
    const bool sampleValid = exchangeValid && s.lastSampleValid;
    s.lastSampleValid = exchangeValid;
    const double estimatorInput = info.closesInnerLoop ? applied : s.loopInput;
    s.inputs[m_tick % State::kInputHistory] = estimatorInput;
    const control::Estimator::Estimate estimate = estimateStep(sampleValid);
    const bool adapting = s.adaptiveOn && estimate.updated;
    if (adapting)
        retune();
    else if (s.adaptiveOn)
        s.tuning = s.shaper.map()(estimate.a, estimate.b);

    // 6. Eq. 19: s^2 M = wm^2 (1 - M) - 2 zeta_m wm s M.
    const control::ModelFilter::Outputs m = s.desiredAcceleration.step(r);
    const double wm = m_experiment.adaptive.modelFrequencyRadS;
    const double desired = s.desiredGain * (wm * wm * m.complement - 2.0 * m_experiment.adaptive.modelDamping * wm * m.derivative);

    // 7. The frame.
    const auto& v = s.measurement.values;
    f.tick = m_tick;
    // The shaped r drove the loop only while the rig followed the command (not its safe value).
    f.flags = (s.shaperOn && ok ? kShaperOn : 0u) | (adapting ? kAdaptiveOn : 0u) | (s.frozen ? kEstimatesFrozen : 0u)
              | (ok ? 0u : kRigFault) | (s.measurement.saturated ? kSaturated : 0u)
              | (m_emergencyStop ? kEmergencyStop : 0u) | (s.knob ? kKnob : 0u)
              | (s.adaptiveOn && s.retune == control::RetuneOutcome::Held ? kShaperHeld : 0u)
              | (s.adaptiveOn && s.retune == control::RetuneOutcome::Refused ? kShaperRefused : 0u);
    f.values[kChanReference] = r;
    f.values[kChanShapedReference] = shaped;
    f.values[kChanCommand] = applied;
    f.values[kChanPosition] = v[static_cast<std::size_t>(info.positionChannel)];
    f.values[kChanAcceleration] = v[static_cast<std::size_t>(info.accelerationChannel)];
    f.values[kChanDesiredAcceleration] = desired;
    f.values[kChanEstimateA] = estimate.a;
    f.values[kChanEstimateB] = estimate.b;
    f.values[kChanNaturalFrequency] = s.tuning.mode.naturalFrequency;
    f.values[kChanDamping] = s.tuning.mode.damping;
    f.values[kChanDelay] = s.tuning.shaper.delay;
    f.values[kChanGainK1] = s.tuning.shaper.k1;
    f.values[kChanOutput] = v[static_cast<std::size_t>(info.outputChannel)];
    std::uint32_t n = kFirstRigChannel;
    for (std::size_t i = 0; i < info.channels.size(); ++i)
        if (!carriedByPipeline(info, i))
            f.values[n++] = v[i];
    f.channelCount = n;

    s.position = v[static_cast<std::size_t>(info.positionChannel)];
    s.positionAge = s.measurement.age;
    ++m_tick;
}

control::Estimator::Estimate Pipeline::estimateStep(bool valid) noexcept
{
    // position came back from the previous exchange, answering the command of tick m_tick - 1 - age: in
    // the estimator's convention it is y_j with j = m_tick - age, paired with u_j. Fed once per answered
    // tick: a reused (late) answer is not fed again; a gap (answers lost) is fed but not learned from.
    State& s = *m_s;
    const bool known = s.positionAge < State::kInputHistory && s.positionAge <= m_tick;
    if (!known)
        return s.estimator.step(s.inputs[m_tick % State::kInputHistory], s.position, false);
    const auto j = static_cast<std::int64_t>(m_tick - s.positionAge);
    if (j <= s.pairedTick)
        return {s.estimator.a(), s.estimator.b(), false, false};
    const bool consecutive = j == s.pairedTick + 1;
    s.pairedTick = j;
    return s.estimator.step(s.inputs[static_cast<std::size_t>(j) % State::kInputHistory], s.position, valid && consecutive);
}

} // namespace posicast::engine
