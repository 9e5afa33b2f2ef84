#pragma once
// A worker run to the end of its experiment by a caller without an event loop (the CLI, what-if, tests):
// started, every UI frame handed to onFrame(const Frame&) on the calling thread as the queue fills, and the
// queue drained once more after the end. While the queue is empty the caller sleeps `idle`: a simulation
// running as fast as it can fills the queue within milliseconds, a real-time run at its sample rate.

#include "core/engine/engine.hpp"

#include <chrono>
#include <thread>

namespace posicast::engine {

template <class OnFrame>
void runToTheEnd(Engine& worker, OnFrame&& onFrame, std::chrono::microseconds idle = std::chrono::microseconds(200))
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
    while (worker.isRunning())
        if (!drain())
            std::this_thread::sleep_for(idle);
    worker.waitUntilFinished();
    drain();
}

} // namespace posicast::engine
