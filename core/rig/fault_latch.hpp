#pragma once
// A simulated rig's latched fault: the first trip wins (from any thread: the emergency stop, the end of a
// run), the worker reads it each tick without a lock. A reason is a string literal: it outlives the rig.

#include <atomic>
#include <string>

namespace posicast::rig {

class FaultLatch {
public:
    void trip(const char* reason) noexcept
    {
        const char* none = nullptr;
        m_reason.compare_exchange_strong(none, reason, std::memory_order_acq_rel);
    }
    // A fault that says more than any earlier trip (the simulation diverged and was reset to rest).
    void replace(const char* reason) noexcept { m_reason.store(reason, std::memory_order_release); }
    void clear() noexcept { m_reason.store(nullptr, std::memory_order_release); }
    bool latched() const noexcept { return m_reason.load(std::memory_order_acquire) != nullptr; }
    std::string message() const
    {
        const char* reason = m_reason.load(std::memory_order_acquire);
        return reason ? reason : "";
    }

private:
    std::atomic<const char*> m_reason{nullptr};
};

} // namespace posicast::rig
