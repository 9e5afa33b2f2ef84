#pragma once
// Both ends of the serial link judge the other's silence (docs/protocol.md §6.3) on the time they were
// looking: when the watching loop itself stalled (a loaded or paused machine; the loops wake every 10 ms
// at least), that time is not the peer's silence, so the last-heard times move on by the stall.

#include <algorithm>
#include <chrono>
#include <initializer_list>

namespace posicast::rig {

// A gap between two looks longer than this is the watcher's own stall.
inline constexpr std::chrono::milliseconds kWatcherStall{50};

// Called at each look (now); lastLook is the previous one and becomes now. Each last-heard time moves on
// by a stall, never past now.
inline void excuseOwnStall(std::chrono::steady_clock::time_point now, std::chrono::steady_clock::time_point& lastLook,
                           std::initializer_list<std::chrono::steady_clock::time_point*> lastHeard) noexcept
{
    const auto stall = now - lastLook;
    if (stall > kWatcherStall)
        for (std::chrono::steady_clock::time_point* heard : lastHeard)
            *heard = std::min(now, *heard + stall);
    lastLook = now;
}

} // namespace posicast::rig
