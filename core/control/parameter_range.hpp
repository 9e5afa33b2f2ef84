#pragma once
// A parameter's physical range: stated once beside the parameter (a static constexpr Range next to the
// member) and checked by its struct's validate(), the only place a range is checked. The ranges are what a
// lab can mean, so that they also bound the work and memory a file or flag can ask for.

#include "core/control/status.hpp"

#include <cmath>
#include <initializer_list>

namespace posicast::control {

struct Range {
    double min = 0.0;
    double max = 0.0;
    const char* unit = "";   // printed after the interval: "Hz", "N·m·s", "" for a pure number
    bool minOpen = false;    // (min, ...: min itself is not allowed
    bool maxOpen = false;    // ..., max): max itself is not allowed

    constexpr bool contains(double v) const noexcept
    {
        return (minOpen ? v > min : v >= min) && (maxOpen ? v < max : v <= max);
    }
};

// "[0, 10] N·m·s", "(0, 1)".
inline std::string rangeText(const Range& r)
{
    return message(r.minOpen ? "(" : "[", r.min, ", ", r.max, r.maxOpen ? ")" : "]",
                   *r.unit ? " " : "", r.unit);
}

// Ok when value is finite and inside range; else key with "VALUE is outside [MIN, MAX] UNIT".
inline Status checkRange(const char* key, double value, const Range& range)
{
    if (std::isfinite(value) && range.contains(value))
        return {};
    return Status::failure(key, message(value, " is outside ", rangeText(range)));
}

// The first failure of several checks, or ok: validate() { return firstFailure({checkRange(...), ...}); }
inline Status firstFailure(std::initializer_list<Status> checks)
{
    for (const Status& s : checks)
        if (!s.ok())
            return s;
    return {};
}

} // namespace posicast::control
