#pragma once
// The per-tick pipeline (DESIGN.md "The tick"): reference -> shaper -> outer loop -> rig.exchange ->
// estimator -> bumpless retune -> one Frame. Built (and designed) at construction; step() and apply()
// are plain arithmetic on preallocated state: they never allocate, lock or throw.

#include "core/control/adaptive_tuner.hpp"
#include "core/control/estimator.hpp"
#include "core/engine/commands.hpp"
#include "core/engine/experiment.hpp"
#include "core/engine/frame.hpp"
#include "core/rig/rig.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace posicast::engine {

// Indices of the pipeline's own channels in every Frame (FrameLayout names them; see frame.hpp).
// The rig's channels other than position and acceleration follow from kFirstRigChannel on.
enum PipelineChannel : std::uint32_t {
    kChanReference, kChanShapedReference, kChanCommand, kChanPosition, kChanAcceleration,
    kChanDesiredAcceleration, kChanEstimateA, kChanEstimateB, kChanNaturalFrequency, kChanDamping,
    kChanDelay, kChanGainK1, kChanOutput, kFirstRigChannel,
};

class Pipeline {
public:
    // Builds the rig, designs the starting shaper from the experiment (modes from the rig's closed-loop
    // model, the paper's, or the file's) and discretises the outer loop. Throws ConfigError /
    // std::invalid_argument for what cannot be built.
    // drive: a rig to run instead of the simulation `rig` describes (a serial rig); `rig` still supplies
    // the model the shaper and the outer loop are designed from, and drive's own rate is used.
    Pipeline(const RigConfig& rig, const ExperimentConfig& experiment, std::unique_ptr<rig::Rig> drive = nullptr);
    ~Pipeline();
    Pipeline(const Pipeline&) = delete;
    Pipeline& operator=(const Pipeline&) = delete;

    const FrameLayout& layout() const { return m_layout; }
    const rig::RigInfo& rigInfo() const;
    rig::Rig& rig() noexcept;                      // the rig it drives (the worker trips it when it ends)
    const rig::Rig& rig() const noexcept;
    const RigConfig& rigConfig() const { return m_rigConfig; }
    const ExperimentConfig& experiment() const { return m_experiment; }
    // The shaper designed at construction, and the modes it was designed for.
    const Command& initialShaper() const { return m_initialShaper; }
    // The shaper stage: the design in use, its modes and the outcome of the last adaptive retune.
    const control::AdaptiveShaperTuner& shaper() const;

    // Back to tick 0 with the experiment's seed: the same run again, bit for bit. Design time.
    void reset();

    void apply(const Command& command) noexcept;   // at a tick boundary
    void step(Frame& out) noexcept;                // one tick

    std::uint64_t tick() const noexcept { return m_tick; }
    double sampleRateHz() const noexcept { return m_rateHz; }
    std::uint64_t durationTicks() const noexcept { return m_durationTicks; }
    bool finished() const noexcept { return m_tick >= m_durationTicks; }
    bool emergencyStopped() const noexcept { return m_emergencyStop; }
    // The rig faulted by itself (not by the emergency stop): the reference is held from then on.
    bool faulted() const noexcept { return m_faulted; }

private:
    struct State;
    double programValue(double timeS) noexcept;
    void applyDesign(const Command& shaper) noexcept;
    void retune() noexcept;
    // The estimator's sample: the previous exchange's measurement with the input of its own tick.
    control::Estimator::Estimate estimateStep(bool valid) noexcept;

    RigConfig m_rigConfig;
    ExperimentConfig m_experiment;
    FrameLayout m_layout;
    Command m_initialShaper;
    Command m_outerLoop;
    double m_rateHz = 0.0;
    std::uint64_t m_durationTicks = 0;
    std::uint64_t m_tick = 0;
    bool m_emergencyStop = false;
    bool m_faulted = false;
    std::unique_ptr<State> m_s;
};

} // namespace posicast::engine
