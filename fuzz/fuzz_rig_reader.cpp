// libFuzzer harness: the rig-file reader (docs/rigs.md) on arbitrary bytes; a rig it accepts is also built
// (makeRig), since building checks what the reader let through. Checked: a configuration or
// engine::ConfigError / std::invalid_argument; no crash, no other exception, no undefined behaviour.
#include "core/engine/experiment.hpp"

#include <cstdint>
#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const QByteArray json(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    try {
        const posicast::engine::RigConfig rig = posicast::engine::parseRigConfig(json, QStringLiteral("fuzz.json"));
        (void)posicast::engine::makeRig(rig, 1);
    } catch (const posicast::engine::ConfigError&) {
    } catch (const std::invalid_argument&) {
    }
    return 0;
}
