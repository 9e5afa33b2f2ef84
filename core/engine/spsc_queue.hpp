#pragma once
// A lock-free single-producer/single-consumer ring buffer: the real-time worker pushes frames, one other
// thread pops them. Capacity is fixed at construction; push never blocks and never allocates: when the
// queue is full the item is dropped and counted, so the producer's deadline is never at risk.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <new>
#include <optional>
#include <stdexcept>
#include <vector>

namespace posicast::engine {

template <typename T>
class SpscQueue {
public:
    // capacity: how many items can wait at once (>= 1).
    explicit SpscQueue(std::size_t capacity) : m_slots(capacity + 1)
    {
        if (capacity == 0)
            throw std::invalid_argument("an SPSC queue needs a capacity of at least 1");
    }

    SpscQueue(const SpscQueue&) = delete;
    SpscQueue& operator=(const SpscQueue&) = delete;

    std::size_t capacity() const { return m_slots.size() - 1; }

    // Producer side. Returns false (and counts a drop) if the queue is full.
    bool push(const T& item) noexcept
    {
        if (tryPush(item))
            return true;
        m_dropped.fetch_add(1, std::memory_order_relaxed);
        return false;
    }
    // Producer side, for a producer that may wait for room and try again: false if the queue is full,
    // nothing counted (the item is not dropped yet).
    bool tryPush(const T& item) noexcept
    {
        const std::size_t head = m_head.load(std::memory_order_relaxed);
        const std::size_t next = increment(head);
        if (next == m_tail.load(std::memory_order_acquire))
            return false;
        m_slots[head] = item;
        m_head.store(next, std::memory_order_release);
        return true;
    }

    // Consumer side. Returns false if there was nothing to take.
    bool pop(T& out) noexcept
    {
        const std::size_t tail = m_tail.load(std::memory_order_relaxed);
        if (tail == m_head.load(std::memory_order_acquire))
            return false;
        out = m_slots[tail];
        m_tail.store(increment(tail), std::memory_order_release);
        return true;
    }

    // Consumer side: how many items are waiting (a snapshot; the producer may add more meanwhile).
    std::size_t sizeApprox() const noexcept
    {
        const std::size_t head = m_head.load(std::memory_order_acquire);
        const std::size_t tail = m_tail.load(std::memory_order_acquire);
        return head >= tail ? head - tail : head + m_slots.size() - tail;
    }

    // Items refused because the queue was full, since construction.
    std::uint64_t dropped() const noexcept { return m_dropped.load(std::memory_order_relaxed); }

private:
    std::size_t increment(std::size_t i) const noexcept { return i + 1 == m_slots.size() ? 0 : i + 1; }

    std::vector<T> m_slots;
    // Producer and consumer indices on their own cache lines, so the two threads do not share one.
    alignas(64) std::atomic<std::size_t> m_head{0};
    alignas(64) std::atomic<std::size_t> m_tail{0};
    alignas(64) std::atomic<std::uint64_t> m_dropped{0};
};

} // namespace posicast::engine
