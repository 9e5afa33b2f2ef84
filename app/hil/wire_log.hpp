#pragma once
// What posicast-hil reads on the line between the emulated board and the host, decoded with Posicast's own
// codec (core/rig/protocol): every change of the protocol's state is logged — the rig's HELLO, the host's
// HELLO request, the first COMMAND and TELEMETRY of a run, the host's STOP and the rig's acknowledgement
// (with the delay between them), FAULTs with their code and the time since the host's last COMMAND (a
// HOST_SILENT's delay), the rig falling back to heartbeats — each with
// what the plant receives at that moment. Counts (frames, missing ticks, malformed frames) are kept per run.

#include "core/rig/protocol/decoder.hpp"

#include <cstdint>
#include <functional>
#include <span>
#include <string>

namespace posicast::hil {

class WireLog {
public:
    struct Hooks {
        std::function<void(const std::string&)> log;   // one line, the caller stamps it
        std::function<double()> now;                   // the chip's time [s]
        std::function<std::string()> plant;            // what the plant receives now, for the log
        std::function<void()> runStarted;              // the rig's first TELEMETRY of a run
        std::function<void()> runEnded;                // after the line that says why
    };

    explicit WireLog(Hooks hooks);

    void fromRig(std::span<const std::uint8_t> bytes);
    void fromHost(std::span<const std::uint8_t> bytes);

    bool running() const noexcept { return m_running; }
    double rateHz() const noexcept { return m_rateHz; }   // from the rig's HELLO, 0 before it
    std::uint64_t malformed() const noexcept { return m_rig.counts().bad() + m_host.counts().bad(); }

private:
    void onRigFrame(const rig::protocol::FrameView& f);
    void onHostFrame(const rig::protocol::FrameView& f);
    void endRun(const std::string& why);
    void say(const std::string& what);

    Hooks m_hooks;
    rig::protocol::Decoder m_rig;
    rig::protocol::Decoder m_host;
    double m_rateHz = 0.0;
    bool m_running = false;        // the rig sends TELEMETRY
    bool m_idleSaid = false;       // "heartbeats" logged since the last change
    bool m_hostCommanding = false; // a COMMAND since the host's last HELLO request or STOP
    double m_hostStopAt = -1.0;    // chip time of the host's STOP not yet acknowledged
    double m_lastCommandAt = -1.0; // chip time of the host's last COMMAND
    std::uint64_t m_telemetry = 0; // in this run
    std::uint64_t m_commands = 0;
    std::uint64_t m_missingTicks = 0;
    std::uint32_t m_lastTick = 0;
};

} // namespace posicast::hil
