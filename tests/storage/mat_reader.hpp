#pragma once
// A minimal MATLAB level-5 MAT-file reader for the tests of the export (numeric N x M doubles and uint16
// char arrays, uncompressed, little-endian), written from MathWorks' "MAT-File Format" independently of
// core/storage/export.cpp. An empty map: the file is not well-formed.

#include <QByteArray>

#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace posicast::storage::testing {

// A minimal level-5 reader: numeric N x M doubles and uint16 char arrays, uncompressed, little-endian.
struct MatVariable {
    std::uint32_t arrayClass = 0, rows = 0, cols = 0;
    std::vector<double> values;
    std::u16string text;
};

inline std::uint32_t u32(const QByteArray& b, qsizetype at)
{
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i)
        v = (v << 8) | static_cast<std::uint8_t>(b[at + i]);
    return v;
}

inline std::map<std::string, MatVariable> parseMat(const QByteArray& b)
{
    std::map<std::string, MatVariable> vars;
    if (b.size() < 128 || !b.startsWith("MATLAB 5.0 MAT-file") || b[126] != 'I' || b[127] != 'M'
        || static_cast<std::uint8_t>(b[124]) != 0x00 || static_cast<std::uint8_t>(b[125]) != 0x01)
        return vars;
    qsizetype at = 128;
    const auto pad8 = [](std::uint32_t n) { return (n + 7) / 8 * 8; };
    while (at + 8 <= b.size()) {
        const std::uint32_t type = u32(b, at), bytes = u32(b, at + 4);
        if (type != 14)
            return {};
        qsizetype p = at + 8;
        MatVariable v;
        v.arrayClass = u32(b, p + 8) & 0xffu; // flags element: tag, then class in the low byte
        p += 16;
        v.rows = u32(b, p + 8);
        v.cols = u32(b, p + 12);
        p += 16;
        const std::uint32_t nameBytes = u32(b, p + 4);
        const std::string name(b.constData() + p + 8, nameBytes);
        p += 8 + pad8(nameBytes);
        const std::uint32_t dataType = u32(b, p), dataBytes = u32(b, p + 4);
        p += 8;
        if (dataType == 9) {
            v.values.resize(dataBytes / 8);
            std::memcpy(v.values.data(), b.constData() + p, dataBytes); // the test machine is little-endian
        } else if (dataType == 4) {
            for (std::uint32_t i = 0; i < dataBytes / 2; ++i)
                v.text += static_cast<char16_t>(static_cast<std::uint8_t>(b[p + 2 * i])
                                                | (static_cast<std::uint8_t>(b[p + 2 * i + 1]) << 8));
        }
        if (p + pad8(dataBytes) != at + 8 + bytes)
            return {}; // the element's size does not add up
        vars[name] = v;
        at += 8 + bytes;
    }
    return vars;
}

} // namespace posicast::storage::testing
