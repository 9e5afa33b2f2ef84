#pragma once
// Runs a worker to the end of its experiment as a headless caller does (core/engine/headless_run.hpp),
// its frames dropped: the UI queue is emptied as it fills (a full queue only drops frames, but a test should
// not depend on that) and once more after the end.

#include "core/engine/headless_run.hpp"

namespace posicast::test {

inline void runToTheEnd(engine::Engine& worker)
{
    engine::runToTheEnd(worker, [](const engine::Frame&) {});
}

} // namespace posicast::test
