// libFuzzer harness: the experiment-file reader (docs/engine.md) on arbitrary bytes. Checked: it returns
// a configuration or throws engine::ConfigError; no crash, no other exception, no undefined behaviour.
#include "core/engine/experiment.hpp"

#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const QByteArray json(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    try {
        (void)posicast::engine::parseExperimentConfig(json, QStringLiteral("fuzz.json"));
    } catch (const posicast::engine::ConfigError&) {
    }
    return 0;
}
