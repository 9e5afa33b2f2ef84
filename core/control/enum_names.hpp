#pragma once
// An enum's one spelling (in files, events and the CLI) as a table of (value, name) pairs, read both ways:
// the table is the only list of the enum's names.

#include <cstddef>
#include <optional>
#include <string_view>

namespace posicast::control {

template <class Enum>
struct EnumName {
    Enum value;
    const char* name;
};

// The name of value, or fallback when the table lacks it.
template <class Enum, std::size_t N>
constexpr const char* enumName(const EnumName<Enum> (&table)[N], Enum value, const char* fallback = "?") noexcept
{
    for (const EnumName<Enum>& entry : table)
        if (entry.value == value)
            return entry.name;
    return fallback;
}

// The value spelt name (exactly), or nullopt.
template <class Enum, std::size_t N>
constexpr std::optional<Enum> enumFromName(const EnumName<Enum> (&table)[N], std::string_view name) noexcept
{
    for (const EnumName<Enum>& entry : table)
        if (name == entry.name)
            return entry.value;
    return std::nullopt;
}

} // namespace posicast::control
