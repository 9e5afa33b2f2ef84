#pragma once
// Numbers in messages: shortest readable form ("0.05", "1e-07", "nan", "1e+308"), never std::to_string's
// fixed six decimals (which prints 1e-7 as "0.000000"). Whole numbers print in full ("100000").

#include <cstdio>
#include <string>
#include <type_traits>

namespace posicast::control {

inline std::string numberText(double value)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}

// (type_traits rather than concepts: Qt 6.4's moc reads these headers too and cannot parse <concepts>)
template <class Integer, std::enable_if_t<std::is_integral_v<Integer> && !std::is_same_v<Integer, bool>, int> = 0>
std::string numberText(Integer value)
{
    char buffer[32];
    if constexpr (std::is_signed_v<Integer>)
        std::snprintf(buffer, sizeof buffer, "%lld", static_cast<long long>(value));
    else
        std::snprintf(buffer, sizeof buffer, "%llu", static_cast<unsigned long long>(value));
    return buffer;
}

} // namespace posicast::control
