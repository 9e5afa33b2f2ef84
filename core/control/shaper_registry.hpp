#pragma once
// The shaper registry: one table of every shaping method, in the manner of Klipper's shaper_defs.py.
// Each entry gives the method's name (as files, events and the command line spell it, matched
// case-insensitively), its title, what kind of shaper it is, how many impulses it puts down per mode,
// the damping it can design for, whether it takes the tolerable vibration V, and its design function.
// Everything that lists, parses, names or range-checks a method reads this table: adding a shaper is
// one entry in shaper_registry.cpp and its design function (docs/shapers.md).

#include "core/control/impulse_sequence.hpp"
#include "core/control/mode.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace posicast::control {

// The one shaper-method enum of the product, in table order.
enum class ShaperMethod : std::uint8_t {
    Off,      // r passes unchanged
    Zv,       // 2 impulses per mode; = the delayed-input shaper of seed 000 Eq. 3, 7 (seed 001 Eq. 1)
    Zvd,      // 3 impulses per mode (seed 001 Eq. 2)
    Zvdd,     // 4 impulses per mode, binomial (1 + K z)^3
    Ei,       // 3 impulses per mode, extra insensitive (Singhose), tolerable vibration V
    Mzv,      // 3 impulses per mode over 3/4 of a period, Klipper's modified ZV
    TwoHumpEi,   // 4 impulses per mode, two-hump extra insensitive (Singhose; Klipper's 2hump_ei), V
    ThreeHumpEi, // 5 impulses per mode, three-hump extra insensitive (Singhose; Klipper's 3hump_ei), V
    Si,       // specified insensitivity: V <= V_tol over omega_n [1 - I/2, 1 + I/2], shortest on a grid (GLPK)
    PoleZero, // C(s) = M(s) + A(1 - M(s)) + B s M(s) (seed 000 Eq. 12): a filter, not impulses
};

enum class ShaperKind : std::uint8_t {
    Passthrough, // Off
    Impulse,     // a sequence of impulses per mode, convolved over the modes (multi-mode shaping)
    PoleZero,    // the pole/zero compensator of seed 000 Eq. 11-12, on the first mode
};

// A method's numeric parameter, bounds inclusive.
struct ShaperParameterInfo {
    std::string_view key;    // as the command line spells it: --vtol
    std::string_view symbol; // as messages write it: V
    double min;
    double max;
    double defaultValue;
};

// The EI family's tolerable vibration V at the design frequency [-] (Klipper's vibration_tolerance).
// The range is that of Singhose's EI curve fit (impulse_shapers.hpp).
inline constexpr ShaperParameterInfo kTolerableVibration{"vtol", "V", 0.0, 0.15, 0.05};

// The SI shaper's insensitivity I: the relative width of the band around each mode, omega_n [1 - I/2,
// 1 + I/2], over which the residual vibration stays at or below V [-].
inline constexpr ShaperParameterInfo kInsensitivity{"width", "I", 0.0, 1.0, 0.4};

struct ShaperSpec {
    ShaperMethod method = ShaperMethod::Zv;
    double tolerableVibration = kTolerableVibration.defaultValue; // V [-], methods that take it only
    double insensitivity = kInsensitivity.defaultValue;           // I [-], methods that take it only
};

struct ShaperMethodInfo {
    ShaperMethod method;
    std::string_view name;   // lower case: "zvd"
    std::string_view title;  // for headings: "ZVD"
    std::string_view label;  // for a method list: "ZV / delayed input" (English; the UI translates it)
    ShaperKind kind;
    int impulsesPerMode;     // 0 unless kind == Impulse, or for a method whose count depends on the design (SI)
    double maxDamping;       // designs for modes with 0 <= zeta <= maxDamping (and zeta < 1)
    bool usesTolerableVibration;
    // The unit-sum sequence for one mode; called only once checkShaper() passed. Null unless Impulse.
    // Plain arithmetic that cannot fail, but for a design that solves a program (SI), which throws
    // std::invalid_argument naming why it found no sequence.
    ImpulseSequence (*designMode)(const Mode& mode, const ShaperSpec& spec);
    bool usesInsensitivity = false; // takes I (--width); its design solves a program (design time only)
};

std::span<const ShaperMethodInfo> shaperMethods() noexcept;
const ShaperMethodInfo& shaperMethodInfo(ShaperMethod method) noexcept;
std::string_view shaperMethodName(ShaperMethod method) noexcept;
// Any case: "ZVD", "zvd" and "Zvd" are the same method; std::nullopt for anything else.
std::optional<ShaperMethod> parseShaperMethod(std::string_view name) noexcept;
// "off, zv, zvd, zvdd, ei, mzv, 2hump_ei, 3hump_ei, si, pz" (impulseOnly: only the impulse shapers), for messages and help texts.
std::string shaperMethodNames(bool impulseOnly = false);
inline bool isImpulseMethod(ShaperMethod method) noexcept
{
    return shaperMethodInfo(method).kind == ShaperKind::Impulse;
}

// The one range check of a spec's parameters (V and I for the methods that take them; SI needs V > 0
// for a band of width I > 0).
bool isValidShaperSpec(const ShaperSpec& spec) noexcept;
void validateShaperSpec(const ShaperSpec& spec); // std::invalid_argument naming the value and its range

enum class ShaperProblem { None, NotImpulse, NaturalFrequency, Damping, MethodDamping, Parameter };
// Whether the impulse method of spec can design for mode.
ShaperProblem checkShaper(const ShaperSpec& spec, const Mode& mode) noexcept;
// The same, throwing std::invalid_argument naming the bad value, the method and the allowed range.
void validateShaper(const ShaperSpec& spec, const Mode& mode);

// The design function behind ZV, ZVD and ZVDD: (1 + K z)^(n+1) / (1 + K)^(n+1) at multiples of
// T = pi/omega_d, n = derivatives (0 ... kMaxDerivatives of impulse_shapers.hpp), mode checked.
ImpulseSequence zvDnImpulses(const Mode& mode, int derivatives) noexcept;

} // namespace posicast::control
