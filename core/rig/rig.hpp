#pragma once
// The Rig interface: what the engine drives once per tick, simulated in-process or real over a serial line.
//
// What a rig is: RigInfo (name, sample rate, channels with units, whether it closes its own inner loop).
// How it is driven: exchange(command) once per tick; the command goes in, one measurement comes out.
// How it fails: faulted() latches with a message; while faulted the rig applies safeCommand(), never the
// engine's command, until clearFault() (design time) succeeds.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace posicast::rig {

inline constexpr std::size_t kMaxRigChannels = 16;

struct RigChannel {
    std::string name;   // stable identifier, e.g. "theta", "x", "p"
    std::string unit;   // "rad", "m", "g", "N", "N*m", "" for dimensionless
    std::string label;  // what it measures, as a stable key ("shaft_angle_encoder"): the same in every language,
                        // stored in sessions; the interface translates known keys and shows others as they are
};

struct RigInfo {
    std::string name;                  // "arm", "pendulum", or what a serial rig announces
    std::string description;           // one line in English; the interface translates the built-in rigs' by name
    double sampleRateHz = 0.0;         // one exchange() per sample
    // true: the command is a set-point for the rig's own feedback loop (the arm's PD loop), so the engine
    // feeds the shaped reference straight in. false: the command is the actuator input (the pendulum's
    // force) and the engine closes the outer loop (prefilter F, controller G) on positionChannel.
    bool closesInnerLoop = false;
    RigChannel command;                // what exchange() takes
    double commandMin = 0.0;           // the rig clamps its command (or its actuator) to [min, max]
    double commandMax = 0.0;
    std::vector<RigChannel> channels;  // what exchange() returns, in this order (at most kMaxRigChannels)
    int positionChannel = 0;           // fed back by the outer loop and to the estimator (arm: shaft, pendulum: slider)
    int accelerationChannel = 1;       // tip / payload acceleration [g]
    int outputChannel = 0;             // what the operator positions and the metrics judge (arm: shaft, pendulum: payload)
    // A channel that reports the command exactly as applied (within the limits, or the safe value), which
    // the engine's u already carries: it is left out of the frame so that no channel is recorded twice.
    // -1: none (a serial rig's own force reading is a measurement and stays).
    int appliedCommandChannel = -1;
};

// One sample, as read at the end of a tick. values[i] belongs to RigInfo::channels[i].
struct Measurement {
    // age: kUnknownAge, the rig did not say which command it answers.
    static constexpr std::uint32_t kUnknownAge = UINT32_MAX;

    std::array<double, kMaxRigChannels> values{};
    bool saturated = false;            // the actuator hit its limit during this tick
    // How many exchanges before this one the command was sent that this measurement answers: 0, this
    // exchange's own (a simulation, a stepped rig that answers at once); k, the answer lags k ticks (a
    // rig whose telemetry is delayed, a late reply reused). The engine pairs the measurement with the input
    // of its own tick by it (control/estimator.hpp's timing convention).
    std::uint32_t age = 0;
};

class Rig {
public:
    virtual ~Rig() = default;

    virtual const RigInfo& info() const noexcept = 0;

    // Back to rest at the initial state, fault cleared, noise re-seeded: the same seed gives the same run,
    // bit for bit. Design time (may allocate, never called by step()).
    virtual void reset(std::uint64_t seed) = 0;

    // One tick: apply command for one sample period, then measure. Never allocates, locks or throws.
    // Returns false when the rig is (or just became) faulted: it then applied safeCommand() instead.
    virtual bool exchange(double command, Measurement& out) noexcept = 0;

    virtual bool faulted() const noexcept = 0;
    virtual std::string faultMessage() const = 0;     // empty when not faulted; not for the real-time path
    // What the rig applies while faulted (arm: hold the current shaft angle; pendulum: zero force).
    virtual double safeCommand() const noexcept = 0;
    // Latch a fault from outside (emergency stop, a lost serial line, the end of a run). reason must be a
    // string literal. Safe to call from any thread, also while another thread is in exchange().
    virtual void trip(const char* reason) noexcept = 0;

    // true: the rig's own clock paces the loop (a rig-clocked serial rig): exchange() waits for the rig's
    // next tick, so the worker must not sleep on its own clock as well.
    virtual bool pacesTheLoop() const noexcept { return false; }
    // How long the last exchange() waited for the rig [ns] (0 for a simulation).
    virtual std::int64_t lastWaitNs() const noexcept { return 0; }
};

} // namespace posicast::rig
