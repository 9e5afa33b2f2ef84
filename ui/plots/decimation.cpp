#include "ui/plots/decimation.hpp"

#include <algorithm>

namespace posicast::ui {

void accumulateMinMax(std::span<const std::uint64_t> ticks, std::span<const double> values, TickWindow window,
                      std::span<PixelColumn> columns) noexcept
{
    const std::size_t n = std::min(ticks.size(), values.size());
    if (columns.empty() || window.end <= window.begin || n == 0)
        return;
    const std::uint64_t span = window.end - window.begin;
    const std::uint64_t width = columns.size();
    const auto firstTick = ticks.begin();
    const auto lastTick = ticks.begin() + static_cast<std::ptrdiff_t>(n);
    auto from = std::lower_bound(firstTick, lastTick, window.begin);
    auto to = std::lower_bound(from, lastTick, window.end);
    if (from == to)
        return;
    // Integer arithmetic: exact, so a sample on a column boundary always lands in the same column. Sample t
    // is in column floor((t - begin) width / span); column c ends before offset ceil((c + 1) span / width),
    // so one division per column crossed, not per sample.
    std::uint64_t column = (*from - window.begin) * width / span;
    const auto endOf = [span, width](std::uint64_t c) { return ((c + 1) * span + width - 1) / width; };
    std::uint64_t columnEnd = endOf(column);
    for (auto it = from; it != to; ++it) {
        const std::uint64_t offset = *it - window.begin;
        if (offset >= columnEnd) {
            column = offset * width / span;
            columnEnd = endOf(column);
        }
        PixelColumn& c = columns[static_cast<std::size_t>(column)];
        const double v = values[static_cast<std::size_t>(it - firstTick)];
        if (!std::isfinite(v)) {
            ++c.skipped;
            continue;
        }
        if (c.count == 0)
            c.first = v;
        c.last = v;
        c.min = std::min(c.min, v);
        c.max = std::max(c.max, v);
        ++c.count;
    }
}

std::vector<PixelColumn> decimateMinMax(std::span<const std::uint64_t> ticks, std::span<const double> values,
                                        TickWindow window, std::size_t width)
{
    std::vector<PixelColumn> columns(width);
    accumulateMinMax(ticks, values, window, columns);
    return columns;
}

} // namespace posicast::ui
