#pragma once
// What a serial decoder must account for (docs/protocol.md §2): the runs of non-zero bytes closed by a
// 0x00 delimiter, each of them a frame or a dropped frame, counted here independently of the decoder.
// Header-only and without Qt: shared by tests/rig/tst_protocol_fuzz and fuzz/fuzz_serial_decoder.

#include <cstdint>
#include <span>

namespace posicast::test {

// Empty runs (two delimiters in a row) are not counted; nor is a run that no delimiter has closed yet.
inline std::uint64_t delimitedRuns(std::span<const std::uint8_t> stream)
{
    std::uint64_t runs = 0;
    bool inRun = false;
    for (const std::uint8_t b : stream) {
        if (b == 0x00) {
            runs += inRun ? 1 : 0;
            inRun = false;
        } else {
            inRun = true;
        }
    }
    return runs;
}

} // namespace posicast::test
