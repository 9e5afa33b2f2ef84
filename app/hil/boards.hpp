#pragma once
// The boards posicast-hil emulates and where the reference firmware's pins (docs/firmware/posicast_rig,
// block "Hardware") sit on each chip: the Arduino pin numbers mapped to ports and bits by the core's
// variants (variants/standard and variants/mega), and the registers the amplifier and the line are read from
// (data-space addresses of the datasheets).

#include <cstdint>
#include <string_view>

namespace posicast::hil {

struct PortBit {
    char port;          // 'B', 'D', ...
    std::uint8_t bit;
};

struct Board {
    std::string_view name;        // --board
    const char* mcu;              // simavr's core name
    std::uint32_t flashBytes;     // less the bootloader
    std::uint16_t ramStart;       // the first SRAM address: .data, then .bss; the stack grows down from RAMEND
    PortBit encoderA;             // D2, an external interrupt
    PortBit encoderB;             // D3
    PortBit tickBusy;             // D7: HIGH while a tick runs
    // D9's PWM: the timer's compare register, its COM bit (PWM connected) and the pin's PORT bit
    // (analogWrite(0) and (255) disconnect the PWM and drive the pin).
    std::uint16_t pwmCompare;
    std::uint16_t pwmControl;
    std::uint8_t pwmConnectedBit;
    std::uint16_t pwmPort;
    std::uint8_t pwmPortBit;
    std::uint16_t directionPort;  // D8
    std::uint8_t directionBit;
    int accelerometerAdc;         // A0
};

// USART0, at the same addresses on both chips.
inline constexpr std::uint16_t kUcsr0a = 0xC0, kUcsr0b = 0xC1, kUcsr0c = 0xC2, kUbrr0l = 0xC4, kUbrr0h = 0xC5;
inline constexpr std::uint8_t kU2x0 = 1u << 1;                        // in UCSR0A
inline constexpr std::uint8_t kRxen0 = 1u << 4, kTxen0 = 1u << 3;     // in UCSR0B
inline constexpr std::uint32_t kClockHz = 16000000;   // both boards' crystal

inline constexpr Board kBoards[] = {
    // Mega 2560: D2 = PE4 (INT4), D3 = PE5, D7 = PH4, D8 = PH5, D9 = PH6 = OC2B (TCCR2A 0xB0, COM2B1, OCR2B 0xB4).
    {"mega2560", "atmega2560", 253952, 0x200, {'E', 4}, {'E', 5}, {'H', 4}, 0xB4, 0xB0, 5, 0x102, 6, 0x102, 5, 0},
    // Uno: D2 = PD2 (INT0), D3 = PD3, D7 = PD7, D8 = PB0, D9 = PB1 = OC1A (TCCR1A 0x80, COM1A1, OCR1AL 0x88).
    {"uno", "atmega328p", 32256, 0x100, {'D', 2}, {'D', 3}, {'D', 7}, 0x88, 0x80, 7, 0x25, 1, 0x25, 0, 0},
};

inline const Board* findBoard(std::string_view name)
{
    for (const Board& b : kBoards)
        if (b.name == name)
            return &b;
    return nullptr;
}

} // namespace posicast::hil
