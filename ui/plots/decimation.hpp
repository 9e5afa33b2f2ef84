#pragma once
// Min/max decimation of a sampled signal to the pixel columns of a plot. Every sample that falls in a
// column contributes to that column's first, last, minimum and maximum value, so drawing the column as
// first -> min -> max -> last keeps every peak a brute-force drawing would show, at a cost of at most four
// points per pixel however many samples the window holds. Pure functions: the output depends only on the
// arguments.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace posicast::ui {

// The visible ticks [begin, end) (end > begin) spread over `width` pixel columns: tick t falls in column
// floor((t - begin) * width / (end - begin)).
struct TickWindow {
    std::uint64_t begin = 0;
    std::uint64_t end = 1;
};

struct PixelColumn {
    std::uint32_t count = 0;   // samples that fell in this column; 0: the other fields are meaningless
    std::uint32_t skipped = 0; // non-finite samples that fell in it (no measurement: drawn as a gap)
    double first = 0.0;
    double last = 0.0;
    double min = std::numeric_limits<double>::infinity();
    double max = -std::numeric_limits<double>::infinity();
};

// Adds the samples (ticks[i], values[i]), ticks ascending, that fall inside the window to columns
// (columns.size() is the width). Non-finite values are skipped and counted (NaN: a channel the rig does
// not measure, or a frame without a valid measurement). Call it once per contiguous run of a ring buffer, older run first. Does not allocate.
void accumulateMinMax(std::span<const std::uint64_t> ticks, std::span<const double> values, TickWindow window,
                      std::span<PixelColumn> columns) noexcept;

// The whole decimation of one contiguous run into `width` columns.
std::vector<PixelColumn> decimateMinMax(std::span<const std::uint64_t> ticks, std::span<const double> values,
                                        TickWindow window, std::size_t width);

} // namespace posicast::ui
