#pragma once
// printf-style formatting into a std::string, for posicast-hil's log lines.

#include <string>

namespace posicast::hil {

[[gnu::format(printf, 1, 2)]] std::string format(const char* pattern, ...);

} // namespace posicast::hil
