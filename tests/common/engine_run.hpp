#pragma once
// Runs a worker to the end of its experiment as a headless caller does: the UI queue is emptied as it
// fills (a full queue only drops frames, but a test should not depend on that) and once more after the end.

#include "core/engine/engine.hpp"

#include <chrono>
#include <thread>

namespace posicast::test {

inline void runToTheEnd(engine::Engine& worker)
{
    worker.start();
    engine::Frame f;
    while (worker.isRunning())
        if (!worker.uiFrames().pop(f))
            std::this_thread::sleep_for(std::chrono::microseconds(200));
    worker.waitUntilFinished();
    while (worker.uiFrames().pop(f)) {
    }
}

} // namespace posicast::test
