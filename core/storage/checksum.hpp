#pragma once
// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, as zlib's crc32) and the checksum stored with
// every chunk of samples, so that damage inside a sample blob (which SQLite's own checks never see) is
// found on read.

#include <cstddef>
#include <cstdint>

namespace posicast::storage {

// CRC-32 of bytes, continuing from crc (0 to start). crc32("123456789") = 0xCBF43926.
std::uint32_t crc32(const void* bytes, std::size_t size, std::uint32_t crc = 0) noexcept;

// The checksum of one stored chunk: CRC-32 over its first tick (8 bytes, little-endian) and its sample
// bytes, so a chunk moved to another tick fails as well as a flipped sample.
std::uint32_t chunkChecksum(std::int64_t t0, const void* samples, std::size_t bytes) noexcept;

} // namespace posicast::storage
