// libFuzzer harness: the QFT design reader (docs/qft.md) on arbitrary bytes. Checked: a design or
// std::invalid_argument; no crash, no other exception, no undefined behaviour.
#include "core/io/qft_design_json.hpp"

#include <cstdint>
#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const QByteArray json(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    try {
        (void)posicast::io::designFromJson(json);
    } catch (const std::invalid_argument&) {
    }
    return 0;
}
