#include "core/storage/checksum.hpp"

#include <array>

namespace posicast::storage {

namespace {
constexpr std::array<std::uint32_t, 256> makeTable()
{
    std::array<std::uint32_t, 256> table{};
    for (std::uint32_t i = 0; i < 256; ++i) {
        std::uint32_t c = i;
        for (int k = 0; k < 8; ++k)
            c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        table[i] = c;
    }
    return table;
}
constexpr std::array<std::uint32_t, 256> kTable = makeTable();
} // namespace

std::uint32_t crc32(const void* bytes, std::size_t size, std::uint32_t crc) noexcept
{
    const auto* p = static_cast<const unsigned char*>(bytes);
    crc = ~crc;
    for (std::size_t i = 0; i < size; ++i)
        crc = kTable[(crc ^ p[i]) & 0xffu] ^ (crc >> 8);
    return ~crc;
}

std::uint32_t chunkChecksum(std::int64_t t0, const void* samples, std::size_t bytes) noexcept
{
    std::array<unsigned char, 8> tick{};
    const auto bits = static_cast<std::uint64_t>(t0);
    for (std::size_t b = 0; b < 8; ++b)
        tick[b] = static_cast<unsigned char>((bits >> (8 * b)) & 0xffu);
    return crc32(samples, bytes, crc32(tick.data(), tick.size()));
}

} // namespace posicast::storage
