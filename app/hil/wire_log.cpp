#include "app/hil/wire_log.hpp"

#include "app/hil/text.hpp"
#include "core/rig/protocol/messages.hpp"

#include <stdexcept>
#include <utility>

namespace posicast::hil {
namespace {

using rig::protocol::FaultCode;
using rig::protocol::FrameView;
using rig::protocol::MessageType;

const char* faultName(FaultCode code)
{
    switch (code) {
    case FaultCode::HostSilent: return "HOST_SILENT";
    case FaultCode::BadCommand: return "BAD_COMMAND";
    case FaultCode::Limit: return "LIMIT";
    case FaultCode::Sensor: return "SENSOR";
    case FaultCode::Amplifier: return "AMPLIFIER";
    case FaultCode::EmergencyStop: return "EMERGENCY_STOP";
    }
    return "unknown";
}

bool is(const FrameView& f, MessageType t) { return f.type == static_cast<std::uint8_t>(t); }

} // namespace

WireLog::WireLog(Hooks hooks) : m_hooks(std::move(hooks)) {}

void WireLog::fromRig(std::span<const std::uint8_t> bytes)
{
    m_rig.feed(bytes, [this](const FrameView& f) { onRigFrame(f); });
}

void WireLog::fromHost(std::span<const std::uint8_t> bytes)
{
    m_host.feed(bytes, [this](const FrameView& f) { onHostFrame(f); });
}

void WireLog::say(const std::string& what) { m_hooks.log(what + "; plant: " + m_hooks.plant()); }

void WireLog::endRun(const std::string& why)
{
    if (!m_running)
        return;
    m_running = false;
    m_hooks.log(format("run ended (%s): %llu TELEMETRY, %llu ticks missing, %llu COMMANDs", why.c_str(),
                       static_cast<unsigned long long>(m_telemetry), static_cast<unsigned long long>(m_missingTicks),
                       static_cast<unsigned long long>(m_commands)));
    m_hooks.runEnded();
}

void WireLog::onRigFrame(const FrameView& f)
{
    if (is(f, MessageType::Hello)) {
        endRun("HELLO");
        m_idleSaid = false;
        try {
            const rig::protocol::Hello h = rig::protocol::decodeHello(f.payload);
            m_rateHz = h.rateHz();
            std::string channels;
            for (const auto& c : h.telemetry)
                channels += (channels.empty() ? "" : ", ") + c.name + " [" + c.unit + "]";
            say(format("rig: HELLO version %u, '%s' at %g Hz%s%s, %zu channels (%s), heartbeat %u ms, timeout %u ms",
                       unsigned(h.version), h.name.c_str(), h.rateHz(),
                       (h.flags & rig::protocol::kStepped) ? ", stepped" : ", rig-clocked",
                       (h.flags & rig::protocol::kInnerLoop) ? ", inner loop" : "", h.telemetry.size(),
                       channels.c_str(), unsigned(h.heartbeatMs), unsigned(h.timeoutMs)));
        } catch (const std::invalid_argument& e) {
            say(std::string("rig: HELLO that breaks the protocol: ") + e.what());
        }
    } else if (is(f, MessageType::Telemetry)) {
        rig::protocol::Telemetry t;
        if (!rig::protocol::decodeTelemetry(f.payload, t)) {
            m_hooks.log("rig: malformed TELEMETRY");
            return;
        }
        if (!m_running) {
            m_running = true;
            m_idleSaid = false;
            m_telemetry = m_commands = m_missingTicks = 0;
            say(format("rig: running, first TELEMETRY tick %u (command seq %u)", unsigned(t.tick), unsigned(t.commandSeq)));
            m_hooks.runStarted();
        } else if (t.tick > m_lastTick + 1) {
            m_missingTicks += t.tick - m_lastTick - 1;
        }
        m_lastTick = t.tick;
        ++m_telemetry;
    } else if (is(f, MessageType::Heartbeat)) {
        endRun("heartbeats");
        if (!m_idleSaid) {
            m_idleSaid = true;
            say("rig: idle, sending heartbeats");
        }
    } else if (is(f, MessageType::Fault)) {
        rig::protocol::Fault fault;
        const bool decoded = rig::protocol::decodeFault(f.payload, fault);
        if (decoded)
            say(format("rig: FAULT %s (%u) '%s'%s", faultName(fault.code), unsigned(fault.code), fault.text.c_str(),
                       m_lastCommandAt >= 0.0
                           ? format(", %.1f ms after the host's last COMMAND", 1e3 * (m_hooks.now() - m_lastCommandAt)).c_str()
                           : ""));
        else
            say("rig: malformed FAULT");
        m_idleSaid = false;
        endRun(decoded ? std::string("FAULT ") + faultName(fault.code) : std::string("a malformed FAULT"));
    } else if (is(f, MessageType::Stop)) {
        if (m_hostStopAt >= 0.0)
            say(format("rig: STOP acknowledged, %.1f ms after the host's STOP", 1e3 * (m_hooks.now() - m_hostStopAt)));
        else
            say("rig: STOP acknowledgement without a STOP from the host");
        m_hostStopAt = -1.0;
        m_idleSaid = false;
        endRun("STOP");
    } else {
        m_hooks.log(format("rig: frame of unknown type %u", unsigned(f.type)));
    }
}

void WireLog::onHostFrame(const FrameView& f)
{
    if (is(f, MessageType::Hello)) {
        std::uint8_t version = 0;
        rig::protocol::decodeHelloRequest(f.payload, version);
        m_hostCommanding = false;
        say(format("host: HELLO request (version %u)", unsigned(version)));
    } else if (is(f, MessageType::Command)) {
        ++m_commands;
        m_lastCommandAt = m_hooks.now();
        if (!m_hostCommanding) {
            m_hostCommanding = true;
            rig::protocol::Command c;
            if (rig::protocol::decodeCommand(f.payload, c) && c.count > 0)
                say(format("host: first COMMAND (seq %u), set-point %g", unsigned(f.seq), double(c.values[0])));
            else
                say("host: first COMMAND, malformed");
        }
    } else if (is(f, MessageType::Stop)) {
        m_hostCommanding = false;
        m_hostStopAt = m_hooks.now();
        say("host: STOP");
    } else if (!is(f, MessageType::Heartbeat)) {
        m_hooks.log(format("host: frame of type %u, which a host does not send", unsigned(f.type)));
    }
}

} // namespace posicast::hil
