#pragma once
// One frame per tick, out of the real-time worker to the UI and the recorder. A frame is fixed-size so it
// can be copied through the lock-free queues without allocation; which value is which is described once
// per session by a FrameLayout (names and units), never per frame.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace posicast::engine {

inline constexpr std::size_t kMaxFrameChannels = 32;

// Bits of Frame::flags.
enum FrameFlag : std::uint32_t {
    kShaperOn = 1u << 0,        // the shaper's output, not the raw reference, drove the loop
    kAdaptiveOn = 1u << 1,      // the estimator updated this tick
    kEstimatesFrozen = 1u << 2,
    kRigFault = 1u << 3,        // the rig reported a fault; the command was the safe value
    kSaturated = 1u << 4,       // the command hit the rig's limit
    kEmergencyStop = 1u << 5,   // the emergency stop is latched: the rig gets its safe command
    kKnob = 1u << 6,            // the operator's knob, not the reference program, sets r
    kLateTick = 1u << 7,        // the tick woke more than one period after its deadline (ticks were skipped)
    // Adaptation did not redesign the shaper from the current estimate; the last good design is in use:
    kShaperHeld = 1u << 8,      // the estimate sits at a guard limit (A at A_min, |zeta| at zeta_max)
    kShaperRefused = 1u << 9,   // the estimate is not finite, or the method cannot design for it
};

struct Frame {
    std::uint64_t tick = 0;                       // sample index since start; time = tick / rate
    std::uint32_t flags = 0;                      // FrameFlag bits
    std::uint32_t channelCount = 0;               // values[0 .. channelCount) are meaningful
    std::array<double, kMaxFrameChannels> values{};
};

struct ChannelInfo {
    std::string name;   // stable identifier, e.g. "y" (see channel names below)
    std::string unit;   // e.g. "rad", "m", "g", "s", "" for dimensionless
    std::string label;  // for people, e.g. "shaft angle"
};

struct FrameLayout {
    double sampleRateHz = 0.0;
    std::vector<ChannelInfo> channels;            // at most kMaxFrameChannels

    // Index of a channel by name, or -1.
    int indexOf(const std::string& name) const
    {
        for (std::size_t i = 0; i < channels.size(); ++i)
            if (channels[i].name == name)
                return static_cast<int>(i);
        return -1;
    }
};

// Names of the channels every pipeline emits first, in this order; a rig's own channels follow.
namespace channel {
inline constexpr const char* kReference = "r";            // operator's reference
inline constexpr const char* kShapedReference = "r_shaped";
inline constexpr const char* kCommand = "u";              // what the rig applied (its safe command while faulted)
inline constexpr const char* kPosition = "y";             // measured position
inline constexpr const char* kAcceleration = "acc";       // measured tip / payload acceleration [g]
inline constexpr const char* kDesiredAcceleration = "acc_desired"; // seed 000 Eq. 19 [g]
inline constexpr const char* kEstimateA = "A";            // seed 000 Eq. 13
inline constexpr const char* kEstimateB = "B";            // [s]
inline constexpr const char* kNaturalFrequency = "wn";    // [rad/s]
inline constexpr const char* kDamping = "zeta";
inline constexpr const char* kDelay = "T";                // [s], seed 000 Eq. 18
inline constexpr const char* kGainK1 = "K1";
inline constexpr const char* kOutput = "out";            // what the operator positions (arm: shaft, pendulum: payload)
} // namespace channel

} // namespace posicast::engine
