// posicast-hil: hardware in the loop. Runs the reference firmware's ELF (docs/firmware/posicast_rig, built
// for a real board by firmware/CMakeLists.txt) cycle by cycle on simavr, paced to wall time, and wires the
// emulated chip to the flexible arm of core/rig driven by torque: the firmware's own PD loop runs on the
// chip. Quadrature edges from the shaft angle go to the encoder pins, the accelerometer's voltage to the
// ADC, the PWM duty and the direction pin come back as the amplifier's torque. The chip's UART is bridged
// to a pseudo-terminal (--link makes a stable symbolic link to it, as posicast-rigd's does), so that
// `posicast-cli run --rig serial:PATH` runs against the real firmware. Every protocol state change on the
// line is logged with what the plant receives, and each run's timing as the chip's cycle counter measures
// it: the cycles of each tick (the firmware holds D7 HIGH from sampling to sending), the tick period, the
// stack's depth, the line's load at the byte time the firmware's UBRR/U2X really give.

#include "app/hil/boards.hpp"
#include "app/hil/text.hpp"
#include "app/hil/wire_log.hpp"
#include "core/rig/flexible_arm.hpp"
#include "core/rig/realtime.hpp"
#include "posicast/version.hpp"

#include <avr_adc.h>
#include <avr_extint.h>
#include <avr_ioport.h>
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_cycle_timers.h>
#include <sim_elf.h>
#include <sim_io.h>
#include <sim_irq.h>

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cxxabi.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <deque>
#include <numbers>
#include <string>
#include <vector>

namespace posicast::hil {
namespace {

using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

const char* const kHelp =
    "Usage: posicast-hil --board mega2560|uno --firmware ELF --link PATH [--duration S] [--seed N]\n"
    "                    [--policy fifo|other] [--priority N]\n"
    "\n"
    "Runs the reference firmware (docs/firmware/posicast_rig, built as firmware/posicast_rig-BOARD.elf)\n"
    "cycle by cycle on an emulated ATmega2560 or ATmega328P at 16 MHz (simavr), paced to wall time, and\n"
    "serves its UART on a pseudo-terminal: PATH becomes a symbolic link to it (an existing PATH is replaced\n"
    "only if it is such a link). Then: posicast-cli run --rig serial:PATH\n"
    "\n"
    "The chip's pins drive Posicast's flexible arm (core/rig) with the motor torque as input; the firmware\n"
    "closes the PD loop itself:\n"
    "  D2, D3   quadrature edges from the shaft angle (2000 decoded counts per revolution)\n"
    "  A0       the tip accelerometer: 1.65 V + 0.30 V/g, read against AVCC = 5 V\n"
    "  D9, D8   PWM duty and direction: the amplifier's torque, 1.5 N m at full duty\n"
    "  D7       HIGH while a tick runs: its cycles are the tick's cost on the chip\n"
    "\n"
    "It logs every protocol state change on the line (HELLO, the host's HELLO request, the first COMMAND\n"
    "and TELEMETRY of a run, STOP and its acknowledgement, FAULT with its code, heartbeats) with what the\n"
    "plant receives, and at the end of each run the timing measured on the chip: cycles per tick, tick\n"
    "period, stack depth, and the line's load at the baud rate the firmware's UBRR/U2X really give.\n"
    "\n"
    "  --board B      mega2560 (Arduino Mega 2560) or uno (Arduino Uno)\n"
    "  --firmware F   the firmware's ELF\n"
    "  --link PATH    the symbolic link to the pseudo-terminal\n"
    "  --duration S   stop after S seconds of the chip's time (default: run until SIGINT or SIGTERM)\n"
    "  --seed N       seed of the accelerometer's noise (default 1)\n"
    "  --policy P     scheduling of the emulation: fifo (SCHED_FIFO when permitted) or other (default fifo)\n"
    "  --priority N   its SCHED_FIFO priority, 1 to 99 (default 70: below the host's worker and I/O thread)\n"
    "  --help, --version\n";

struct Usage {
    std::string message;
};

struct Options {
    const Board* board = nullptr;
    std::string firmware;
    std::string link;
    double durationS = 0.0;
    std::uint64_t seed = 1;
    rig::RealTimeSettings realTime;
};

// The rig the firmware's "Hardware" block describes on an AVR board.
struct Wiring {
    double accelerometerZeroVolts = 1.65;
    double accelerometerVoltsPerG = 0.30;
    double supplyVolts = 5.0;         // AVCC, the ADC's reference
    double torqueFullScaleNm = 1.5;   // the amplifier at 100 % duty
};

struct CycleStats {
    std::uint64_t count = 0, sum = 0, max = 0;
    void add(std::uint64_t v)
    {
        ++count;
        sum += v;
        max = std::max(max, v);
    }
    double mean() const { return count ? double(sum) / double(count) : 0.0; }
};

std::string utcNow()
{
    const auto now = std::chrono::system_clock::now();
    const std::time_t t = std::chrono::system_clock::to_time_t(now);
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
    std::tm tm{};
    gmtime_r(&t, &tm);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &tm);
    return format("%s.%03dZ", text, int(ms));
}

// simavr's warnings on stderr, each kind once: the firmware's PWM writes on a timer mode simavr does not
// model (phase-correct PWM) warn at every write, and posicast-hil reads the PWM from the registers anyway.
void simavrLogger(avr_t* avr, const int level, const char* pattern, va_list args)
{
    static std::vector<const char*> seen;
    if (level > LOG_WARNING || (avr && level > avr->log))
        return;
    if (std::find(seen.begin(), seen.end(), pattern) != seen.end())
        return;
    seen.push_back(pattern);
    std::fputs("posicast-hil: simavr (said once): ", stderr);
    std::vfprintf(stderr, pattern, args);
}

class Hil {
public:
    Hil(const Options& options, avr_t* avr, int master, const elf_firmware_t& firmware)
        : m_options(options), m_board(*options.board), m_avr(avr), m_master(master),
          m_staticBytes(firmware.datasize + firmware.bsssize),
          m_arm(rig::FlexibleArmParameters{}, options.seed),
          m_quarterRad(2.0 * std::numbers::pi / (2.0 * rig::FlexibleArmParameters{}.encoderCountsPerRev)),
          m_wire(WireLog::Hooks{[this](const std::string& s) { log(s); }, [this] { return chipSeconds(); },
                                [this] { return plantText(); }, [this] { startRunTiming(); },
                                [this] { reportRunTiming(); }})
    {
        m_plantCycles = m_avr->frequency / 20000;   // the plant's step: 50 us
        m_edgeCycles = m_avr->frequency / 100000;   // the shortest time between two encoder edges: 10 us
        m_serviceCycles = m_avr->frequency / 4000;  // the line and the pacing: every 250 us
        m_stackLowest = m_avr->ramend;
        findPhases(firmware);
        connect();
    }

    int run();

private:
    void connect();
    void findPhases(const elf_firmware_t& firmware);
    void timePhases(std::uint16_t sp);
    void log(const std::string& what) const
    {
        std::printf("posicast-hil: %s chip %.6f s: %s\n", utcNow().c_str(), chipSeconds(), what.c_str());
        std::fflush(stdout);
    }
    double chipSeconds() const { return double(m_avr->cycle) / m_avr->frequency; }
    avr_irq_t* portIrq(PortBit p) { return avr_io_getirq(m_avr, AVR_IOCTL_IOPORT_GETIRQ(p.port), p.bit); }

    // The amplifier: the PWM's duty on D9 with the sign of D8.
    double torqueCommandNm() const;
    void plantStep();
    void driveEncoderPin(PortBit pin, bool level);
    void encoderEdge();
    void checkLine();
    void service();
    void pace();
    std::string plantText() const;
    void startRunTiming();
    void reportRunTiming();

    static avr_cycle_count_t plantTimer(avr_t*, avr_cycle_count_t when, void* self)
    {
        auto* h = static_cast<Hil*>(self);
        h->plantStep();
        return when + h->m_plantCycles;
    }
    static avr_cycle_count_t edgeTimer(avr_t*, avr_cycle_count_t when, void* self)
    {
        auto* h = static_cast<Hil*>(self);
        h->encoderEdge();
        if (h->m_quarter != h->m_quarterTarget)
            return when + h->m_edgeCycles;
        h->m_edgePending = false;
        return 0;
    }
    static void onUartByte(avr_irq_t*, std::uint32_t value, void* self)
    {
        auto* h = static_cast<Hil*>(self);
        const std::uint8_t b = static_cast<std::uint8_t>(value);
        if (!h->m_lineSaid) {
            h->checkLine();
            h->m_lineSaid = true;
            h->log(h->m_lineText);
        }
        h->m_toHost.push_back(b);
        if (h->m_wire.running())
            ++h->m_runBytes;
        h->m_wire.fromRig(std::span<const std::uint8_t>(&b, 1));
    }
    static void onXon(avr_irq_t*, std::uint32_t, void* self) { static_cast<Hil*>(self)->m_xoff = false; }
    static void onXoff(avr_irq_t*, std::uint32_t value, void* self) { static_cast<Hil*>(self)->m_xoff = value != 0; }
    static void onTickPin(avr_irq_t*, std::uint32_t value, void* self)
    {
        auto* h = static_cast<Hil*>(self);
        const avr_cycle_count_t now = h->m_avr->cycle;
        h->m_inTick = value != 0;
        if (value) {
            if (h->m_lastRise)
                h->m_period.add(now - h->m_lastRise);
            h->m_lastRise = now;
        } else if (h->m_lastRise) {
            (h->m_wire.running() ? h->m_busyRunning : h->m_busyIdle).add(now - h->m_lastRise);
        }
    }

    const Options& m_options;
    const Board& m_board;
    avr_t* m_avr;
    int m_master;
    std::uint32_t m_staticBytes;       // .data + .bss of the firmware
    Wiring m_wiring;
    rig::TorqueDrivenArm m_arm;
    double m_quarterRad;               // one quadrature state [rad]
    WireLog m_wire;

    avr_cycle_count_t m_plantCycles = 0, m_edgeCycles = 0, m_serviceCycles = 0;
    avr_irq_t* m_adc = nullptr;
    avr_irq_t* m_uartIn = nullptr;
    avr_uart_t* m_uart = nullptr;
    long long m_quarter = 0, m_quarterTarget = 0;
    bool m_edgePending = false;
    std::uint8_t m_levels[2] = {0, 0};  // A, B as driven
    std::uint8_t m_portExternalMask[26] = {}, m_portExternalValue[26] = {};

    std::vector<std::uint8_t> m_toHost;
    std::deque<std::uint8_t> m_fromHost;
    bool m_xoff = false;
    std::uint64_t m_dropped = 0;

    std::uint32_t m_lineKey = 0;       // UBRR, U2X and the frame format last seen
    double m_byteSeconds = 0.0;
    double m_baud = 0.0;
    avr_cycle_count_t m_cyclesPerByte = 0;
    std::string m_lineText;
    bool m_lineSaid = true;

    avr_cycle_count_t m_lastRise = 0;
    bool m_inTick = false;
    CycleStats m_busyRunning, m_busyIdle, m_period;
    // The phases of a running tick: the firmware's functions found in the ELF's symbols, timed from their
    // first instruction to their return (interrupts meanwhile included).
    struct Phase {
        std::vector<std::uint32_t> entries;   // byte addresses of the functions
        const char* label;
        std::uint64_t cycles = 0;
    };
    std::vector<Phase> m_phases;
    int m_phaseOpen = -1;                      // the phase being timed
    std::uint16_t m_phaseSp = 0;               // SP at its entry: it has returned once SP is above
    avr_cycle_count_t m_phaseStart = 0;
    std::uint64_t m_runBytes = 0;
    double m_runStartS = 0.0;
    std::uint16_t m_stackLowest = 0;
    double m_torqueMin = 0.0, m_torqueMax = 0.0;
    bool m_helloSeen = false;

    Clock::time_point m_wallStart;
    double m_behindS = 0.0, m_behindMostS = 0.0;
    int m_behindCount = 0;
};

void Hil::connect()
{
    avr_cycle_timer_register(m_avr, m_plantCycles, plantTimer, this);
    m_adc = avr_io_getirq(m_avr, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC0 + m_board.accelerometerAdc);
    m_uartIn = avr_io_getirq(m_avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
    avr_irq_register_notify(avr_io_getirq(m_avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT), onUartByte, this);
    avr_irq_register_notify(avr_io_getirq(m_avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XON), onXon, this);
    avr_irq_register_notify(avr_io_getirq(m_avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XOFF), onXoff, this);
    avr_irq_register_notify(portIrq(m_board.tickBusy), onTickPin, this);
    // No console echo of the UART, no sleeping in its polls: the line is ours and so is the pacing.
    std::uint32_t flags = 0;
    avr_ioctl(m_avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
    for (avr_io_t* io = m_avr->io_port; io; io = io->next)
        if (std::strcmp(io->kind, "uart") == 0 && reinterpret_cast<avr_uart_t*>(io)->name == '0')
            m_uart = reinterpret_cast<avr_uart_t*>(io);
    // The firmware's external interrupts trigger on edges (CHANGE); simavr polls a low-level-triggered
    // one every cycle while its pin is low, which would take most of the emulation's time for nothing.
    for (std::uint8_t i = 0; i < EXTINT_COUNT; ++i)
        avr_extint_set_strict_lvl_trig(m_avr, i, 0);
    // The encoder drives its pins against the firmware's pull-ups.
    driveEncoderPin(m_board.encoderA, false);
    driveEncoderPin(m_board.encoderB, false);
    plantStep();
}

void Hil::findPhases(const elf_firmware_t& firmware)
{
    struct Wanted {
        const char* name;   // demangled, as avr-nm -C prints it
        const char* label;
    };
    static constexpr Wanted kWanted[] = {
        {"analogRead", "ADC read"},
        {"finish(unsigned int)", "CRC, COBS and Serial.write"},
        {"analogWrite", "PWM and pins"},
        {"digitalWrite", "PWM and pins"},
    };
    for (std::uint32_t i = 0; i < firmware.symbolcount; ++i) {
        const avr_symbol_t* symbol = firmware.symbol[i];
        int status = 0;
        char* demangled = abi::__cxa_demangle(symbol->symbol, nullptr, nullptr, &status);
        const std::string name = status == 0 && demangled ? demangled : symbol->symbol;
        std::free(demangled);
        for (const Wanted& w : kWanted) {
            if (name != w.name)
                continue;
            auto phase = std::find_if(m_phases.begin(), m_phases.end(),
                                      [&](const Phase& p) { return std::strcmp(p.label, w.label) == 0; });
            if (phase == m_phases.end())
                phase = m_phases.insert(m_phases.end(), Phase{{}, w.label});
            phase->entries.push_back(symbol->addr);
        }
    }
}

// Called after every instruction: opens a phase at a profiled function's first instruction inside a running
// tick, closes it when the function has returned.
void Hil::timePhases(std::uint16_t sp)
{
    if (m_phaseOpen >= 0) {
        if (sp > m_phaseSp) {
            m_phases[static_cast<std::size_t>(m_phaseOpen)].cycles += m_avr->cycle - m_phaseStart;
            m_phaseOpen = -1;
        }
        return;
    }
    if (!m_inTick || !m_wire.running())
        return;
    for (std::size_t i = 0; i < m_phases.size(); ++i)
        for (const std::uint32_t entry : m_phases[i].entries)
            if (m_avr->pc == entry) {
                m_phaseOpen = static_cast<int>(i);
                m_phaseSp = sp;
                m_phaseStart = m_avr->cycle;
                return;
            }
}

void Hil::driveEncoderPin(PortBit pin, bool level)
{
    const int p = pin.port - 'A';
    m_portExternalMask[p] |= std::uint8_t(1u << pin.bit);
    m_portExternalValue[p] = std::uint8_t((m_portExternalValue[p] & ~(1u << pin.bit)) | (level ? 1u << pin.bit : 0u));
    avr_ioport_external_t external{};
    external.name = static_cast<unsigned long>(pin.port) & 0x7F;
    external.mask = m_portExternalMask[p];
    external.value = m_portExternalValue[p];
    avr_ioctl(m_avr, AVR_IOCTL_IOPORT_SET_EXTERNAL(pin.port), &external);
    avr_raise_irq(portIrq(pin), level ? 1 : 0);
}

double Hil::torqueCommandNm() const
{
    const std::uint8_t* d = m_avr->data;
    const bool pwmOutput = (d[m_board.pwmPort - 1] >> m_board.pwmPortBit) & 1;   // DDRx precedes PORTx
    double duty = 0.0;
    if (pwmOutput) {
        if ((d[m_board.pwmControl] >> m_board.pwmConnectedBit) & 1)
            duty = d[m_board.pwmCompare] / 255.0;
        else
            duty = ((d[m_board.pwmPort] >> m_board.pwmPortBit) & 1) ? 1.0 : 0.0;
    }
    const bool forward = (d[m_board.directionPort] >> m_board.directionBit) & 1;
    return (forward ? 1.0 : -1.0) * duty * m_wiring.torqueFullScaleNm;
}

void Hil::plantStep()
{
    const double torque = torqueCommandNm();
    m_torqueMin = std::min(m_torqueMin, torque);
    m_torqueMax = std::max(m_torqueMax, torque);
    m_arm.advance(torque, double(m_plantCycles) / m_avr->frequency);
    const double volts = std::clamp(m_wiring.accelerometerZeroVolts + m_wiring.accelerometerVoltsPerG * m_arm.accelerationG(),
                                    0.0, m_wiring.supplyVolts);
    avr_raise_irq(m_adc, static_cast<std::uint32_t>(std::lround(volts * 1000.0)));   // [mV]
    m_quarterTarget = static_cast<long long>(std::floor(m_arm.shaftAngle() / m_quarterRad));
    if (m_quarterTarget != m_quarter && !m_edgePending) {
        m_edgePending = true;
        avr_cycle_timer_register(m_avr, 1, edgeTimer, this);
    }
}

// One quadrature state toward the shaft: (A, B) = (0, 0), (1, 0), (1, 1), (0, 1) going forward, so that
// the firmware's x2 decoding on A (count -1 when A == B after A's edge) counts up.
void Hil::encoderEdge()
{
    if (m_quarter == m_quarterTarget)
        return;
    m_quarter += m_quarterTarget > m_quarter ? 1 : -1;
    const int phase = static_cast<int>(((m_quarter % 4) + 4) % 4);
    const bool a = phase == 1 || phase == 2;
    const bool b = phase >= 2;
    if (a != bool(m_levels[0])) {
        m_levels[0] = a;
        driveEncoderPin(m_board.encoderA, a);
    }
    if (b != bool(m_levels[1])) {
        m_levels[1] = b;
        driveEncoderPin(m_board.encoderB, b);
    }
}

// The line's rate as the firmware set it: F_CPU / (8 or 16 (UBRR + 1)); simavr counts a parity bit in
// every word, so its byte time is set here to the frame the registers give (8N1: 10 bits).
void Hil::checkLine()
{
    const std::uint8_t* d = m_avr->data;
    const unsigned ubrr = d[kUbrr0l] | ((d[kUbrr0h] & 0x0Fu) << 8);
    const bool u2x = d[kUcsr0a] & kU2x0;
    const std::uint8_t ucsrc = d[kUcsr0c];
    const bool enabled = d[kUcsr0b] & (kRxen0 | kTxen0);   // simavr sets TXEN at reset
    const std::uint32_t key = ubrr | (u2x ? 1u << 16 : 0u) | (enabled ? 1u << 17 : 0u) | (std::uint32_t(ucsrc) << 20);
    if (key == m_lineKey) {
        if (m_uart && m_uart->cycles_per_byte != m_cyclesPerByte)   // simavr recomputes it at every UBRRL write
            m_uart->cycles_per_byte = m_cyclesPerByte;
        return;
    }
    m_lineKey = key;
    const unsigned dataBits = 5 + ((ucsrc >> 1) & 3u);
    const unsigned parityBits = ((ucsrc >> 4) & 3u) ? 1 : 0;
    const unsigned stopBits = (ucsrc & (1u << 3)) ? 2 : 1;
    const unsigned wordBits = 1 + dataBits + parityBits + stopBits;
    const unsigned cyclesPerBit = (u2x ? 8u : 16u) * (ubrr + 1);
    m_baud = double(m_avr->frequency) / cyclesPerBit;
    m_byteSeconds = double(wordBits * cyclesPerBit) / m_avr->frequency;
    m_cyclesPerByte = wordBits * cyclesPerBit;
    if (m_uart)
        m_uart->cycles_per_byte = m_cyclesPerByte;
    m_lineText = format("line: UBRR %u, U2X %d, %u%c%u: %.0f baud, %.1f us per byte", ubrr, u2x ? 1 : 0, dataBits,
                        parityBits ? 'P' : 'N', stopBits, m_baud, 1e6 * m_byteSeconds);
    m_lineSaid = !enabled;   // said with the next byte the chip sends: the rate it sends at, not a step of Serial.begin()
}

void Hil::service()
{
    checkLine();
    std::uint8_t buffer[512];
    for (;;) {
        const ssize_t n = ::read(m_master, buffer, sizeof buffer);
        if (n <= 0)
            break;
        m_wire.fromHost(std::span<const std::uint8_t>(buffer, static_cast<std::size_t>(n)));
        m_fromHost.insert(m_fromHost.end(), buffer, buffer + n);
    }
    while (!m_xoff && !m_fromHost.empty()) {
        avr_raise_irq(m_uartIn, m_fromHost.front());
        m_fromHost.pop_front();
    }
    if (!m_toHost.empty()) {
        const ssize_t n = ::write(m_master, m_toHost.data(), m_toHost.size());
        const std::size_t written = n > 0 ? static_cast<std::size_t>(n) : 0;
        m_toHost.erase(m_toHost.begin(), m_toHost.begin() + static_cast<std::ptrdiff_t>(written));
        if (m_toHost.size() > 4096) {   // nobody reads: the bytes are lost, as a UART's would be
            m_dropped += m_toHost.size();
            m_toHost.clear();
        }
    }
    if (!m_helloSeen && m_wire.rateHz() > 0.0)
        m_helloSeen = true;
    if (!m_helloSeen && chipSeconds() > 3.0) {
        m_helloSeen = true;   // said once
        log(format("no HELLO from the firmware in 3 s: is %s built for the %s (%s)?", m_options.firmware.c_str(),
                   std::string(m_board.name).c_str(), m_board.mcu));
    }
}

// Keeps the chip's time on wall time: sleeps (waiting for the host's bytes) while ahead; when the machine
// cannot keep up, the chip's time falls behind and the lost time is counted, never caught up in a burst.
void Hil::pace()
{
    const auto target = m_wallStart + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(chipSeconds()));
    const auto now = Clock::now();
    if (target > now + std::chrono::microseconds(200)) {
        const auto wait = std::chrono::duration_cast<std::chrono::nanoseconds>(target - now);
        timespec ts{static_cast<time_t>(wait.count() / 1000000000), static_cast<long>(wait.count() % 1000000000)};
        pollfd p{m_master, POLLIN, 0};
        ::ppoll(&p, 1, &ts, nullptr);
        return;
    }
    const double behind = std::chrono::duration<double>(now - target).count();
    if (behind > 0.02) {
        m_wallStart += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(behind));
        m_behindS += behind;
        m_behindMostS = std::max(m_behindMostS, behind);
        ++m_behindCount;
    }
}

std::string Hil::plantText() const
{
    return format("torque %+.3f N m, shaft %+.4f rad, tip %+.2f mm, accelerometer %+.3f g", m_arm.appliedTorque(),
                  m_arm.shaftAngle(), 1e3 * m_arm.tipDeflection(), m_arm.accelerationG());
}

void Hil::startRunTiming()
{
    m_busyRunning = CycleStats{};
    m_period = CycleStats{};
    m_runBytes = 0;
    m_runStartS = chipSeconds();
    m_stackLowest = m_avr->ramend;
    m_torqueMin = m_torqueMax = m_arm.appliedTorque();
    for (Phase& p : m_phases)
        p.cycles = 0;
}

void Hil::reportRunTiming()
{
    const double f = m_avr->frequency;
    const double periodS = m_wire.rateHz() > 0.0 ? 1.0 / m_wire.rateHz() : 0.0;
    const double runS = chipSeconds() - m_runStartS;
    log(format("timing on the chip: %llu running ticks of %.0f cycles on average, %llu at most (%.0f us, %.1f %% of the "
               "%.0f us period); idle ticks %.0f cycles on average; tick period %.0f us on average, %.0f us at most",
               static_cast<unsigned long long>(m_busyRunning.count), m_busyRunning.mean(),
               static_cast<unsigned long long>(m_busyRunning.max), 1e6 * double(m_busyRunning.max) / f,
               periodS > 0.0 ? 100.0 * double(m_busyRunning.max) / f / periodS : 0.0, 1e6 * periodS,
               m_busyIdle.mean(), 1e6 * m_period.mean() / f, 1e6 * double(m_period.max) / f));
    if (m_busyRunning.count > 0 && !m_phases.empty()) {
        std::string phases;
        std::uint64_t timed = 0;
        for (Phase& p : m_phases) {
            phases += format("%s %.0f, ", p.label, double(p.cycles) / double(m_busyRunning.count));
            timed += p.cycles;
            p.cycles = 0;
        }
        log(format("a running tick's cycles on average: %sthe rest (encoder, PD, TELEMETRY fields, interrupts) %.0f",
                   phases.c_str(), m_busyRunning.mean() - double(timed) / double(m_busyRunning.count)));
    }
    const double bytesPerS = runS > 0.0 ? double(m_runBytes) / runS : 0.0;
    log(format("line: %.0f bytes/s from the rig, %.1f %% of %.0f baud; stack %u bytes deep at most, %d bytes free above "
               "the %u bytes of static data; torque received %+.3f to %+.3f N m",
               bytesPerS, m_byteSeconds > 0.0 ? 100.0 * bytesPerS * m_byteSeconds : 0.0, m_baud,
               unsigned(m_avr->ramend - m_stackLowest),
               int(m_stackLowest) - int(m_board.ramStart) - int(m_staticBytes), unsigned(m_staticBytes),
               m_torqueMin, m_torqueMax));
    m_busyIdle = CycleStats{};
}

int Hil::run()
{
    m_wallStart = Clock::now();
    const avr_cycle_count_t endCycle =
        m_options.durationS > 0.0 ? static_cast<avr_cycle_count_t>(m_options.durationS * m_avr->frequency) : ~avr_cycle_count_t(0);
    avr_cycle_count_t nextService = 0;
    int state = cpu_Running;
    while (!g_stop && m_avr->cycle < endCycle) {
        while (m_avr->cycle < nextService) {
            state = avr_run(m_avr);
            if (state == cpu_Done || state == cpu_Crashed)
                break;
            const std::uint16_t sp = std::uint16_t(m_avr->data[0x5D] | (m_avr->data[0x5E] << 8));
            if (sp < m_stackLowest)
                m_stackLowest = sp;
            if (!m_phases.empty())
                timePhases(sp);
        }
        if (state == cpu_Done || state == cpu_Crashed) {
            log(state == cpu_Crashed ? "the firmware crashed" : "the firmware stopped");
            return 1;
        }
        service();
        pace();
        nextService = m_avr->cycle + m_serviceCycles;
    }
    if (m_wire.running())
        reportRunTiming();
    const double wallS = std::chrono::duration<double>(Clock::now() - m_wallStart).count() + m_behindS;
    log(format("emulated %.3f s in %.3f s of wall time; behind wall time %d times (%.3f s in all, %.3f s at most)%s",
               chipSeconds(), wallS, m_behindCount, m_behindS, m_behindMostS,
               m_dropped ? format(", %llu bytes to the host lost (nobody read)", static_cast<unsigned long long>(m_dropped)).c_str() : ""));
    return 0;
}

double parseNumber(const std::string& flag, const std::string& text, double low, double high)
{
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !(v >= low && v <= high))
        throw Usage{format("%s: '%s' is not a number from %g to %g", flag.c_str(), text.c_str(), low, high)};
    return v;
}

Options parse(int argc, char** argv, bool& help)
{
    Options o;
    o.realTime.priority = 70;
    std::string board;
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        std::string value;
        const auto eq = arg.find('=');
        const bool inlineValue = arg.rfind("--", 0) == 0 && eq != std::string::npos;
        if (inlineValue) {
            value = arg.substr(eq + 1);
            arg = arg.substr(0, eq);
        }
        auto next = [&]() -> std::string {
            if (inlineValue)
                return value;
            if (i + 1 >= argc)
                throw Usage{arg + " needs a value"};
            return argv[++i];
        };
        if (arg == "--help" || arg == "-h") {
            help = true;
        } else if (arg == "--board") {
            board = next();
            o.board = findBoard(board);
            if (!o.board)
                throw Usage{"--board: '" + board + "' is not mega2560 or uno"};
        } else if (arg == "--firmware") {
            o.firmware = next();
        } else if (arg == "--link") {
            o.link = next();
        } else if (arg == "--duration") {
            o.durationS = parseNumber(arg, next(), 0.001, 86400.0);
        } else if (arg == "--policy") {
            const std::string policy = next();
            if (policy != "fifo" && policy != "other")
                throw Usage{"--policy: '" + policy + "' is not fifo or other"};
            o.realTime.fifo = policy == "fifo";
        } else if (arg == "--priority") {
            const std::string text = next();
            const double p = parseNumber(arg, text, 1.0, 99.0);
            if (p != std::floor(p))
                throw Usage{"--priority: '" + text + "' is not a whole number from 1 to 99"};
            o.realTime.priority = static_cast<int>(p);
        } else if (arg == "--seed") {
            o.seed = static_cast<std::uint64_t>(parseNumber(arg, next(), 0.0, 9007199254740992.0));
        } else {
            throw Usage{"unknown option '" + arg + "' (see --help)"};
        }
    }
    if (help)
        return o;
    if (!o.board)
        throw Usage{"--board is required (mega2560 or uno)"};
    if (o.firmware.empty())
        throw Usage{"--firmware is required (the ELF, e.g. build/release/firmware/posicast_rig-" + board + ".elf)"};
    if (o.link.empty())
        throw Usage{"--link is required (the path the host opens, e.g. /tmp/hil)"};
    return o;
}

int serve(const Options& options)
{
    // --link replaces only a symbolic link to a pseudo-terminal (one an earlier run left), never a file.
    struct stat st {};
    if (::lstat(options.link.c_str(), &st) == 0) {
        char target[256] = {};
        const ssize_t n = S_ISLNK(st.st_mode) ? ::readlink(options.link.c_str(), target, sizeof target - 1) : -1;
        if (n <= 0 || std::strncmp(target, "/dev/pts/", 9) != 0)
            throw Usage{"--link: " + options.link + " exists and is not a link to a pseudo-terminal (/dev/pts/N); "
                        "choose another path or remove it yourself"};
    }
    if (::access(options.firmware.c_str(), R_OK) != 0)
        throw Usage{"--firmware: cannot read " + options.firmware + ": " + std::strerror(errno)};

    // An ELF for the AVR (e_machine 83) before simavr reads it (its reader prints its own errors), and one
    // built for this chip: avr-gcc names the device in the ELF's .note.gnu.avr.deviceinfo.
    std::string image;
    if (std::FILE* f = std::fopen(options.firmware.c_str(), "rb")) {
        char chunk[65536];
        for (std::size_t n; (n = std::fread(chunk, 1, sizeof chunk, f)) > 0 && image.size() < (16u << 20);)
            image.append(chunk, n);
        std::fclose(f);
    }
    if (image.size() < 20 || image.compare(0, 4, "\x7f" "ELF") != 0 || image[18] != 83 || image[19] != 0)
        throw Usage{"--firmware: " + options.firmware + " is not an AVR ELF (build it with avr-gcc: firmware/posicast_rig-BOARD.elf)"};
    for (const Board& other : kBoards)
        if (&other != options.board && image.find(other.mcu) != std::string::npos && image.find(options.board->mcu) == std::string::npos)
            throw Usage{"--firmware: " + options.firmware + " is built for the " + other.mcu + ", not the " + options.board->mcu +
                        " of --board " + std::string(options.board->name)};
    avr_global_logger_set(simavrLogger);
    elf_firmware_t firmware{};
    if (elf_read_firmware(options.firmware.c_str(), &firmware) != 0 || firmware.flashsize == 0)
        throw Usage{"--firmware: " + options.firmware + " is not an AVR ELF with code"};
    if (firmware.flashsize > options.board->flashBytes)
        throw Usage{format("--firmware: %u bytes of flash do not fit the %u the %s has beside its bootloader",
                           unsigned(firmware.flashsize), unsigned(options.board->flashBytes), options.board->mcu)};
    avr_t* avr = avr_make_mcu_by_name(options.board->mcu);
    if (!avr) {
        std::fprintf(stderr, "posicast-hil: simavr has no %s\n", options.board->mcu);
        return 1;
    }
    avr_init(avr);
    avr->log = LOG_WARNING;
    firmware.frequency = kClockHz;
    firmware.vcc = firmware.avcc = firmware.aref = 5000;
    avr_load_firmware(avr, &firmware);
    avr->frequency = kClockHz;
    avr->vcc = avr->avcc = avr->aref = 5000;

    // The pseudo-terminal: raw bytes, non-blocking; the slave stays open here so the device outlives hosts.
    const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) {
        std::fprintf(stderr, "posicast-hil: cannot create a pseudo-terminal: %s\n", std::strerror(errno));
        return 1;
    }
    const std::string device = ::ptsname(master);
    termios raw{};
    ::tcgetattr(master, &raw);
    ::cfmakeraw(&raw);
    ::tcsetattr(master, TCSANOW, &raw);
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
    const int slave = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (slave >= 0) {
        ::tcgetattr(slave, &raw);
        ::cfmakeraw(&raw);
        ::tcsetattr(slave, TCSANOW, &raw);
    }
    ::unlink(options.link.c_str());   // a stale link, checked above
    if (::symlink(device.c_str(), options.link.c_str()) != 0) {
        std::fprintf(stderr, "posicast-hil: cannot make the link %s: %s\n", options.link.c_str(), std::strerror(errno));
        return 1;
    }
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    std::printf("posicast-hil: %s (%s, 16 MHz) running %s on %s (link %s)\n", std::string(options.board->name).c_str(),
                options.board->mcu, options.firmware.c_str(), device.c_str(), options.link.c_str());
    std::fflush(stdout);

    const rig::ThreadReport report = rig::makeCurrentThreadRealTime(options.realTime);
    std::printf("posicast-hil: emulation scheduling %s%s%s\n", report.describe().c_str(), report.problems.empty() ? "" : " (",
                report.problems.empty() ? "" : (report.problems + ")").c_str());
    std::fflush(stdout);

    int status = 0;
    {
        Hil hil(options, avr, master, firmware);
        status = hil.run();
    }
    char target[256] = {};
    if (::readlink(options.link.c_str(), target, sizeof target - 1) > 0 && device == target)
        ::unlink(options.link.c_str());   // ours; another run may have taken the path since
    if (slave >= 0)
        ::close(slave);
    ::close(master);
    avr_terminate(avr);
    return status;
}

} // namespace
} // namespace posicast::hil

int main(int argc, char** argv)
{
    using namespace posicast::hil;
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--version") == 0) {
            std::printf("posicast-hil %s\n", posicast::kVersion);
            return 0;
        }
    try {
        bool help = false;
        const Options options = parse(argc, argv, help);
        if (help) {
            std::fputs(kHelp, stdout);
            return 0;
        }
        return serve(options);
    } catch (const Usage& u) {
        std::fprintf(stderr, "posicast-hil: %s\n", u.message.c_str());
        return 2;
    }
}
