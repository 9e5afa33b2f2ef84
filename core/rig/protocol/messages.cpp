#include "core/rig/protocol/messages.hpp"

#include "core/control/number_text.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

namespace posicast::rig::protocol {
namespace {

// Little-endian field writer over a fixed buffer; the callers size their payloads within it.
class Writer {
public:
    explicit Writer(std::span<std::uint8_t> out) noexcept : m_out(out) {}
    void u8(std::uint8_t v) noexcept { m_out[m_n++] = v; }
    void u16(std::uint16_t v) noexcept
    {
        u8(static_cast<std::uint8_t>(v & 0xFFu));
        u8(static_cast<std::uint8_t>(v >> 8));
    }
    void u32(std::uint32_t v) noexcept
    {
        u16(static_cast<std::uint16_t>(v & 0xFFFFu));
        u16(static_cast<std::uint16_t>(v >> 16));
    }
    void f32(float v) noexcept { u32(std::bit_cast<std::uint32_t>(v)); }
    void text(std::string_view s) noexcept
    {
        u8(static_cast<std::uint8_t>(s.size()));
        for (const char c : s)
            u8(static_cast<std::uint8_t>(c));
    }
    std::size_t size() const noexcept { return m_n; }

private:
    std::span<std::uint8_t> m_out;
    std::size_t m_n = 0;
};

// Little-endian field reader; any read past the end makes ok() false for good.
class Reader {
public:
    explicit Reader(std::span<const std::uint8_t> in) noexcept : m_in(in) {}
    std::uint8_t u8() noexcept
    {
        if (m_n >= m_in.size()) {
            m_ok = false;
            return 0;
        }
        return m_in[m_n++];
    }
    std::uint16_t u16() noexcept
    {
        const unsigned lo = u8();
        return static_cast<std::uint16_t>(lo | (unsigned{u8()} << 8));
    }
    std::uint32_t u32() noexcept
    {
        const std::uint32_t lo = u16();
        return lo | (std::uint32_t{u16()} << 16);
    }
    float f32() noexcept
    {
        const float v = std::bit_cast<float>(u32());
        if (!std::isfinite(v))
            m_ok = false;
        return v;
    }
    std::string text(std::size_t maxBytes)
    {
        const std::size_t n = u8();
        if (n > maxBytes || m_n + n > m_in.size()) {
            m_ok = false;
            return {};
        }
        std::string s(reinterpret_cast<const char*>(m_in.data() + m_n), n);
        m_n += n;
        return s;
    }
    bool ok() const noexcept { return m_ok; }
    bool atEnd() const noexcept { return m_ok && m_n == m_in.size(); }

private:
    std::span<const std::uint8_t> m_in;
    std::size_t m_n = 0;
    bool m_ok = true;
};

// The payload's last field: count values (1 to N, as read just before), and nothing after them.
template <std::size_t N>
bool readValues(Reader& r, std::uint8_t count, std::array<float, N>& values) noexcept
{
    if (!r.ok() || count < 1 || count > N)
        return false;
    for (std::size_t i = 0; i < count; ++i)
        values[i] = r.f32();
    return r.atEnd();
}

void checkText(const std::string& what, const std::string& s, std::size_t minBytes, std::size_t maxBytes)
{
    if (s.size() < minBytes || s.size() > maxBytes)
        throw std::invalid_argument("HELLO: " + what + " \"" + s + "\" has " + control::numberText(s.size()) +
                                    " bytes; allowed are " + control::numberText(minBytes) + " to " +
                                    control::numberText(maxBytes));
}

} // namespace

void validateHello(const Hello& hello)
{
    if (hello.rateMilliHz == 0)
        throw std::invalid_argument("HELLO: the rate is 0 mHz; a rig needs a positive tick rate");
    if (hello.heartbeatMs < 10)
        throw std::invalid_argument("HELLO: heartbeat_ms " + control::numberText(hello.heartbeatMs) +
                                    " is below the minimum of 10");
    if (hello.timeoutMs < 3u * hello.heartbeatMs)
        throw std::invalid_argument("HELLO: timeout_ms " + control::numberText(hello.timeoutMs) +
                                    " is less than 3 x heartbeat_ms (" + control::numberText(hello.heartbeatMs) + ")");
    checkText("rig name", hello.name, 1, kMaxRigNameBytes);
    if (hello.telemetry.empty() || hello.telemetry.size() > kMaxTelemetryChannels)
        throw std::invalid_argument("HELLO: " + control::numberText(hello.telemetry.size()) +
                                    " telemetry channels; allowed are 1 to 16");
    if (hello.commands.empty() || hello.commands.size() > kMaxCommandValues)
        throw std::invalid_argument("HELLO: " + control::numberText(hello.commands.size()) +
                                    " command values; allowed are 1 to 4");
    int roleCount[3] = {0, 0, 0};
    for (const auto& c : hello.telemetry) {
        checkText("channel name", c.name, 1, kMaxChannelNameBytes);
        checkText("unit of channel " + c.name, c.unit, 0, kMaxUnitBytes);
        if (c.roles > (kRolePosition | kRoleAcceleration | kRoleOutput))
            throw std::invalid_argument("HELLO: channel " + c.name + " has unknown role bits " + control::numberText(c.roles));
        for (int bit = 0; bit < 3; ++bit)
            roleCount[bit] += (c.roles >> bit) & 1;
    }
    if (roleCount[0] != 1 || roleCount[1] > 1 || roleCount[2] > 1)
        throw std::invalid_argument("HELLO: " + control::numberText(roleCount[0]) + " POSITION, " +
                                    control::numberText(roleCount[1]) + " ACCELERATION and " + control::numberText(roleCount[2]) +
                                    " OUTPUT channels; exactly one POSITION and at most one of the others are allowed");
    for (const auto& c : hello.commands) {
        checkText("command name", c.name, 1, kMaxChannelNameBytes);
        checkText("unit of command " + c.name, c.unit, 0, kMaxUnitBytes);
        if (!std::isfinite(c.safe) || !std::isfinite(c.min) || !std::isfinite(c.max) || !(c.min <= c.safe) ||
            !(c.safe <= c.max))
            throw std::invalid_argument("HELLO: command " + c.name + " needs finite min <= safe <= max, got " +
                                        control::numberText(c.min) + ", " + control::numberText(c.safe) + ", " +
                                        control::numberText(c.max));
    }
}

int Hello::channelWithRole(ChannelRole role) const
{
    for (std::size_t i = 0; i < telemetry.size(); ++i)
        if (telemetry[i].roles & role)
            return static_cast<int>(i);
    return -1;
}

Hello decodeHello(std::span<const std::uint8_t> payload)
{
    Reader r(payload);
    Hello h;
    h.version = r.u8();
    if (r.ok() && h.version != kProtocolVersion)
        throw std::invalid_argument("HELLO: the rig speaks protocol version " + control::numberText(h.version) +
                                    ", Posicast speaks version " + control::numberText(kProtocolVersion));
    h.flags = r.u8();
    h.rateMilliHz = r.u32();
    h.heartbeatMs = r.u16();
    h.timeoutMs = r.u16();
    h.name = r.text(kMaxRigNameBytes);
    const std::size_t nTelemetry = r.u8();
    for (std::size_t i = 0; r.ok() && i < nTelemetry && i < kMaxTelemetryChannels; ++i) {
        ChannelDescription c;
        c.name = r.text(kMaxChannelNameBytes);
        c.unit = r.text(kMaxUnitBytes);
        c.roles = r.u8();
        h.telemetry.push_back(std::move(c));
    }
    const std::size_t nCommands = r.ok() && nTelemetry <= kMaxTelemetryChannels ? r.u8() : 0;
    for (std::size_t i = 0; r.ok() && i < nCommands && i < kMaxCommandValues; ++i) {
        CommandDescription c;
        c.name = r.text(kMaxChannelNameBytes);
        c.unit = r.text(kMaxUnitBytes);
        c.safe = r.f32();
        c.min = r.f32();
        c.max = r.f32();
        h.commands.push_back(std::move(c));
    }
    if (nTelemetry > kMaxTelemetryChannels || nCommands > kMaxCommandValues)
        throw std::invalid_argument("HELLO: " + control::numberText(nTelemetry) + " telemetry channels and " +
                                    control::numberText(nCommands) + " commands exceed the limits of 16 and 4");
    if (!r.atEnd())
        throw std::invalid_argument("HELLO: the payload of " + control::numberText(payload.size()) +
                                    " bytes is truncated, too long or holds a string over its limit");
    validateHello(h);
    return h;
}

bool decodeHelloRequest(std::span<const std::uint8_t> payload, std::uint8_t& version) noexcept
{
    Reader r(payload);
    version = r.u8();
    return r.atEnd();
}

bool decodeCommand(std::span<const std::uint8_t> payload, Command& out) noexcept
{
    Reader r(payload);
    out.count = r.u8();
    return readValues(r, out.count, out.values);
}

bool decodeTelemetry(std::span<const std::uint8_t> payload, Telemetry& out) noexcept
{
    Reader r(payload);
    out.tick = r.u32();
    out.commandSeq = r.u16();
    out.status = r.u8();
    out.count = r.u8();
    return readValues(r, out.count, out.values);
}

bool decodeHeartbeat(std::span<const std::uint8_t> payload, std::uint32_t& badFrames) noexcept
{
    Reader r(payload);
    badFrames = r.u32();
    return r.atEnd();
}

bool decodeFault(std::span<const std::uint8_t> payload, Fault& out)
{
    Reader r(payload);
    out.code = static_cast<FaultCode>(r.u8());
    out.text = r.text(kMaxFaultTextBytes);
    return r.atEnd();
}

std::span<const std::uint8_t> Encoder::hello(const Hello& hello)
{
    validateHello(hello);
    Writer w(m_payload);
    w.u8(hello.version);
    w.u8(hello.flags);
    w.u32(hello.rateMilliHz);
    w.u16(hello.heartbeatMs);
    w.u16(hello.timeoutMs);
    w.text(hello.name);
    w.u8(static_cast<std::uint8_t>(hello.telemetry.size()));
    for (const auto& c : hello.telemetry) {
        w.text(c.name);
        w.text(c.unit);
        w.u8(c.roles);
    }
    w.u8(static_cast<std::uint8_t>(hello.commands.size()));
    for (const auto& c : hello.commands) {
        w.text(c.name);
        w.text(c.unit);
        w.f32(c.safe);
        w.f32(c.min);
        w.f32(c.max);
    }
    return finish(MessageType::Hello, w.size());
}

std::span<const std::uint8_t> Encoder::helloRequest() noexcept
{
    Writer w(m_payload);
    w.u8(kProtocolVersion);
    return finish(MessageType::Hello, w.size());
}

std::span<const std::uint8_t> Encoder::command(const Command& command) noexcept
{
    const std::size_t n = std::min<std::size_t>(command.count, kMaxCommandValues);
    Writer w(m_payload);
    w.u8(static_cast<std::uint8_t>(n));
    for (std::size_t i = 0; i < n; ++i)
        w.f32(command.values[i]);
    return finish(MessageType::Command, w.size());
}

std::span<const std::uint8_t> Encoder::telemetry(const Telemetry& telemetry) noexcept
{
    const std::size_t n = std::min<std::size_t>(telemetry.count, kMaxTelemetryChannels);
    Writer w(m_payload);
    w.u32(telemetry.tick);
    w.u16(telemetry.commandSeq);
    w.u8(telemetry.status);
    w.u8(static_cast<std::uint8_t>(n));
    for (std::size_t i = 0; i < n; ++i)
        w.f32(telemetry.values[i]);
    return finish(MessageType::Telemetry, w.size());
}

std::span<const std::uint8_t> Encoder::heartbeat(std::uint32_t badFrames) noexcept
{
    Writer w(m_payload);
    w.u32(badFrames);
    return finish(MessageType::Heartbeat, w.size());
}

std::span<const std::uint8_t> Encoder::fault(FaultCode code, std::string_view text) noexcept
{
    Writer w(m_payload);
    w.u8(static_cast<std::uint8_t>(code));
    w.text(text.substr(0, kMaxFaultTextBytes));
    return finish(MessageType::Fault, w.size());
}

std::span<const std::uint8_t> Encoder::stop() noexcept
{
    return finish(MessageType::Stop, 0);
}

std::span<const std::uint8_t> Encoder::finish(MessageType type, std::size_t payloadBytes) noexcept
{
    const std::size_t n = encodeFrame(static_cast<std::uint8_t>(type), m_seq,
                                      std::span<const std::uint8_t>(m_payload.data(), payloadBytes), m_wire);
    ++m_seq;
    return {m_wire.data(), n};
}

} // namespace posicast::rig::protocol
