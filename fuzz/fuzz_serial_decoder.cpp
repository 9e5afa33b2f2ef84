// libFuzzer harness: the serial decoder of docs/protocol.md fed arbitrary bytes in arbitrary chunks, every
// frame that passes COBS and CRC handed to the message decoders. Checked: no crash, no undefined
// behaviour (ASan, UBSan), every delimited run of bytes counted exactly once.
#include "core/rig/protocol/decoder.hpp"
#include "core/rig/protocol/messages.hpp"
#include "tests/common/delimited_runs.hpp"

#include <cstdint>
#include <cstdlib>
#include <exception>
#include <span>

using namespace posicast::rig::protocol;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size == 0)
        return 0;
    // The first byte chooses the chunk length, so that frames split across reads are covered too.
    const std::size_t chunk = 1 + data[0] % 64;
    const std::span<const std::uint8_t> stream(data + 1, size - 1);
    Decoder decoder;
    const auto onFrame = [](const FrameView& frame) {
        switch (static_cast<MessageType>(frame.type)) {
        case MessageType::Hello:
            try {
                (void)decodeHello(frame.payload);
            } catch (const std::exception&) {
                // a refused HELLO is reported, not a crash
            }
            break;
        case MessageType::Command: {
            Command c;
            (void)decodeCommand(frame.payload, c);
            break;
        }
        case MessageType::Telemetry: {
            Telemetry t;
            (void)decodeTelemetry(frame.payload, t);
            break;
        }
        case MessageType::Heartbeat: {
            std::uint32_t bad = 0;
            (void)decodeHeartbeat(frame.payload, bad);
            break;
        }
        case MessageType::Fault:
            try {
                Fault f;
                (void)decodeFault(frame.payload, f);
            } catch (const std::exception&) {
            }
            break;
        default: {
            std::uint8_t version = 0;
            (void)decodeHelloRequest(frame.payload, version);
            break;
        }
        }
    };
    for (std::size_t at = 0; at < stream.size(); at += chunk)
        decoder.feed(stream.subspan(at, std::min(chunk, stream.size() - at)), onFrame);
    const DecoderCounts& counts = decoder.counts();
    if (counts.bytes != stream.size() || counts.frames + counts.bad() != posicast::test::delimitedRuns(stream))
        std::abort(); // the decoder lost or double-counted a frame
    return 0;
}
