#pragma once
// A worker run to the end of its experiment by a caller without an event loop (the CLI, what-if, tests):
// started, every UI frame handed to onFrame(const Frame&) on the calling thread as the queue fills, and the
// queue drained once more after the end. While the queue is empty the caller sleeps `idle`: a simulation
// running as fast as it can fills the queue within milliseconds, a real-time run at its sample rate.
// interrupt (optional, e.g. a SIGTERM / SIGINT flag set by a signal handler) is polled as often: once it is
// nonzero the worker is stopped, which trips the rig (a serial rig gets STOP), and the frames it made up to
// then are still handed over.

#include "core/engine/engine.hpp"

#include <atomic>
#include <chrono>
#include <thread>

namespace posicast::engine {

template <class OnFrame>
void runToTheEnd(Engine& worker, OnFrame&& onFrame, std::chrono::microseconds idle = std::chrono::microseconds(200),
                 const std::atomic<int>* interrupt = nullptr)
{
    Frame frame;
    const auto drain = [&] {
        bool any = false;
        while (worker.uiFrames().pop(frame)) {
            onFrame(static_cast<const Frame&>(frame));
            any = true;
        }
        return any;
    };
    worker.start();
    while (worker.isRunning()) {
        if (interrupt && interrupt->load(std::memory_order_relaxed) != 0)
            break;
        if (!drain())
            std::this_thread::sleep_for(idle);
    }
    if (interrupt && interrupt->load(std::memory_order_relaxed) != 0)
        worker.stop();   // ends the tick (a worker waiting for room in a queue stops waiting) and joins
    worker.waitUntilFinished();
    drain();
}

} // namespace posicast::engine
