// Reference firmware for a Posicast serial rig (docs/protocol.md, version 1), written from that document
// alone. An Arduino-class board (Arduino Mega 2560 or Uno: built and run cycle by cycle with posicast-hil,
// each tick measured at about 1 ms of the 2 ms period, docs/firmware/README.md; a 32-bit board with the
// Arduino core: Due, Teensy, STM32duino) next to a DC motor with a quadrature encoder, a current (torque)
// amplifier driven by PWM + direction, and an analog accelerometer on the beam's tip.
//
// What it does:
//   - rig-clocked (HELLO flag STEPPED = 0): a 500 Hz tick from micros(); each tick samples, sends one
//     TELEMETRY, then applies the newest COMMAND for the next interval (§6.2);
//   - INNER_LOOP = 1: it closes a PD position loop on the motor itself; the COMMAND is the shaft set-point
//     [rad], held between commands and kept when the host goes silent (§9);
//   - HELLO on boot and on request (a request starts a host session: IDLE, the COMMAND seq check
//     restarts), HEARTBEAT while IDLE, FAULT on a bad command or a silent host (only COMMANDs feed the
//     watchdog while RUNNING), STOP applied and acknowledged, duplicate and older COMMANDs dropped,
//     every malformed frame (wrong length, wrong direction, unknown type) counted and never acted on.
// Adapt the block "Hardware" to your board; nothing else depends on it.

#include <Arduino.h>
#include <math.h>
#include <string.h>

// ---------------------------------------------------------------- Hardware (adapt) ---------------
// The pins and the rig's constants are the same on every board; the line and the ADC are the board's.
#if defined(ARDUINO_ARCH_AVR)
// Arduino Uno (ATmega328P) and Mega 2560: 16 MHz, a 10-bit ADC against AVCC = 5 V. The UART makes
// 16 MHz / (8 (UBRR + 1)) baud (U2X): 500000 exactly (UBRR = 3); 921600 would be 1000000 there (UBRR = 1),
// 8.5 % off a host at 921600. Set the host to the same baud (posicast-cli --baud 500000).
static const long kBaud = 500000;
static const float kAdcVolts = 5.0f;         // AVCC, analogReference(DEFAULT)
static const float kAdcCounts = 1024.0f;     // 10 bit: V = ADC * Vref / 1024
#else
// 32-bit boards (Due, Teensy 3/4, STM32duino): a 12-bit ADC against 3.3 V.
static const long kBaud = 921600;            // ignored over USB-CDC
static const float kAdcVolts = 3.3f;
static const float kAdcCounts = 4096.0f;     // analogReadResolution(12): V = ADC * Vref / 4096
#endif
static const int kPinEncoderA = 2;           // interrupt-capable
static const int kPinEncoderB = 3;
static const int kPinPwm = 9;
static const int kPinDirection = 8;
static const int kPinTickBusy = 7;           // HIGH while a tick runs (sample to send): a scope shows its time
static const int kPinAccelerometer = A0;
static const float kCountsPerRev = 2000.0f;  // decoded quadrature counts
static const float kAccZeroVolts = 1.65f;    // accelerometer output at 0 g [V] (a 3.3 V analog part)
static const float kAccVoltsPerG = 0.30f;    // sensitivity [V/g]
static const float kTorquePerPwm = 1.5f / 255.0f;   // [N m] per PWM step at full amplifier scale
static const float kKp = 1.352f;             // PD gains [N m/rad], [N m s/rad]
static const float kKd = 0.0208f;

// ---------------------------------------------------------------- Protocol constants (§3-§5) -----
enum { HELLO = 0x01, COMMAND = 0x02, TELEMETRY = 0x03, HEARTBEAT = 0x04, FAULT = 0x05, STOP = 0x06 };
enum { FLAG_STEPPED = 1, FLAG_INNER_LOOP = 2 };
enum { ROLE_POSITION = 1, ROLE_ACCELERATION = 2, ROLE_OUTPUT = 4 };
enum { STATUS_SAFE = 1, STATUS_SATURATED = 2, STATUS_LATE = 4 };
enum { FAULT_HOST_SILENT = 1, FAULT_BAD_COMMAND = 2 };

static const uint32_t kRateMilliHz = 500000;         // 500 Hz
static const uint32_t kPeriodUs = 2000;
static const uint16_t kHeartbeatMs = 100;
static const uint16_t kTimeoutMs = 300;
static const float kSafe = 0.0f, kMin = -3.5f, kMax = 3.5f;   // the set-point [rad]
static const uint8_t kChannels = 3;                  // theta [rad], acc [g], torque [N m]

// ---------------------------------------------------------------- CRC-16/CCITT-FALSE (§3) --------
// A byte at a time without a table (polynomial 0x1021, MSB first): the eight shift-and-xor steps folded
// into shifts of the byte's two nibbles; on a 16 MHz AVR it takes about 1500 cycles less per TELEMETRY than
// the bit loop (measured with posicast-hil).
static uint16_t crcUpdate(uint16_t crc, uint8_t b)
{
    uint8_t x = (uint8_t)((crc >> 8) ^ b);
    x ^= x >> 4;
    return (uint16_t)((crc << 8) ^ ((uint16_t)x << 12) ^ ((uint16_t)x << 5) ^ x);
}

// ---------------------------------------------------------------- Sending (§2, §3) ---------------
static uint16_t txSeq = 0;
static uint8_t txFrame[96];      // decoded: type, seq, payload, crc (our largest frame is the HELLO)
static uint8_t txWire[104];
static uint32_t lastTxMs = 0;

// COBS-encodes txFrame[0..n) into txWire, appends the 0x00 delimiter, writes it.
static void sendFrame(size_t n)
{
    size_t out = 1, code = 0;
    uint8_t run = 1;
    for (size_t i = 0; i < n; ++i) {
        if (txFrame[i] != 0) {
            txWire[out++] = txFrame[i];
            ++run;
        }
        if (txFrame[i] == 0 || run == 0xFF) {
            txWire[code] = run;
            run = 1;
            if (txFrame[i] == 0 || i + 1 < n)
                code = out++;
            else {
                code = SIZE_MAX;           // ended on a full block: no final code byte
                break;
            }
        }
    }
    if (code != SIZE_MAX)
        txWire[code] = run;
    txWire[out++] = 0x00;
    Serial.write(txWire, out);
    lastTxMs = millis();
}

// Little-endian field writers into txFrame.
static size_t put8(size_t at, uint8_t v) { txFrame[at] = v; return at + 1; }
static size_t put16(size_t at, uint16_t v) { at = put8(at, v & 0xFF); return put8(at, v >> 8); }
static size_t put32(size_t at, uint32_t v) { at = put16(at, v & 0xFFFF); return put16(at, v >> 16); }
static size_t putF(size_t at, float f) { uint32_t v; memcpy(&v, &f, 4); return put32(at, v); }
static size_t putS(size_t at, const char* s) { size_t n = strlen(s); at = put8(at, (uint8_t)n); memcpy(txFrame + at, s, n); return at + n; }

static size_t begin(uint8_t type) { size_t at = put8(0, type); return put16(at, txSeq++); }
static void finish(size_t at)
{
    uint16_t crc = 0xFFFF;
    for (size_t i = 0; i < at; ++i)
        crc = crcUpdate(crc, txFrame[i]);
    at = put16(at, crc);
    sendFrame(at);
}

static void sendHello()
{
    size_t at = begin(HELLO);
    at = put8(at, 1);                                  // version
    at = put8(at, FLAG_INNER_LOOP);                    // rig-clocked, closes its own loop
    at = put32(at, kRateMilliHz);
    at = put16(at, kHeartbeatMs);
    at = put16(at, kTimeoutMs);
    at = putS(at, "arm");                              // Posicast designs from its built-in "arm" model
    at = put8(at, kChannels);
    at = putS(at, "theta"); at = putS(at, "rad"); at = put8(at, ROLE_POSITION | ROLE_OUTPUT);
    at = putS(at, "acc");   at = putS(at, "g");   at = put8(at, ROLE_ACCELERATION);
    at = putS(at, "torque"); at = putS(at, "N*m"); at = put8(at, 0);
    at = put8(at, 1);                                  // one command value
    at = putS(at, "setpoint"); at = putS(at, "rad");
    at = putF(at, kSafe); at = putF(at, kMin); at = putF(at, kMax);
    finish(at);
}

static void sendFault(uint8_t code, const char* text)
{
    size_t at = begin(FAULT);
    at = put8(at, code);
    finish(putS(at, text));
}

static uint32_t badFrames = 0;
static void sendHeartbeat() { finish(put32(begin(HEARTBEAT), badFrames)); }

// ---------------------------------------------------------------- Receiving (§2) -----------------
// Incremental COBS decoding into rxFrame; a 64-byte buffer holds every frame a host sends (§8).
static uint8_t rxFrame[64];
static size_t rxLen = 0;
static uint8_t rxRemaining = 0, rxCode = 0;
static bool rxZeroPending = false, rxOverflow = false, rxAny = false;

static void onFrame(const uint8_t* f, size_t n);

static void rxByte(uint8_t b)
{
    if (b == 0x00) {                                   // delimiter: judge the frame
        if (rxAny) {
            if (rxOverflow || rxRemaining != 0 || rxLen < 5) {
                ++badFrames;
            } else {
                uint16_t crc = 0xFFFF;
                for (size_t i = 0; i < rxLen - 2; ++i)
                    crc = crcUpdate(crc, rxFrame[i]);
                if (crc == (uint16_t)(rxFrame[rxLen - 2] | (rxFrame[rxLen - 1] << 8)))
                    onFrame(rxFrame, rxLen - 2);
                else
                    ++badFrames;
            }
        }
        rxLen = 0; rxRemaining = 0; rxCode = 0; rxZeroPending = rxOverflow = rxAny = false;
        return;
    }
    rxAny = true;
    if (rxOverflow)
        return;
    if (rxRemaining == 0) {                            // a code byte
        if (rxZeroPending) {
            if (rxLen == sizeof rxFrame) { rxOverflow = true; return; }
            rxFrame[rxLen++] = 0;
        }
        rxCode = b;
        rxRemaining = b - 1;
    } else {
        if (rxLen == sizeof rxFrame) { rxOverflow = true; return; }
        rxFrame[rxLen++] = b;
        --rxRemaining;
    }
    rxZeroPending = rxRemaining == 0 && rxCode != 0xFF;
}

// ---------------------------------------------------------------- The rig ------------------------
static volatile long encoderCounts = 0;
static void onEncoder()                                // x2 decoding on channel A; use x4 for 4x counts
{
    const bool a = digitalRead(kPinEncoderA), bb = digitalRead(kPinEncoderB);
    encoderCounts = encoderCounts + ((a == bb) ? -1 : 1);
}

static bool running = false;                           // §6.1: IDLE / RUNNING
static uint32_t tick = 0;
static uint32_t lastCommandMs = 0;                     // §6.3: the watchdog counts COMMANDs only
static bool commandSeqKnown = false;                   // a COMMAND was applied in this host session
static uint16_t lastCommandSeq = 0;
static float setPoint = kSafe;                         // applied over the current tick
static uint16_t appliedSeq = 0;
static uint8_t status = STATUS_SAFE;
static bool commandPending = false;                    // a COMMAND arrived since the last tick
static float pendingValue = 0.0f;
static uint16_t pendingSeq = 0;
static float lastTheta = 0.0f;

static void goIdle(float holdAt)
{
    running = false;
    setPoint = holdAt;                                 // INNER_LOOP: hold where the shaft is
    status = STATUS_SAFE;
    commandPending = false;
}

static void onFrame(const uint8_t* f, size_t n)
{
    const uint8_t type = f[0];
    const uint16_t seq = (uint16_t)(f[1] | (f[2] << 8));
    const uint8_t* p = f + 3;
    const size_t len = n - 3;
    switch (type) {
    case HELLO:                                        // §5.1, §6.4: a request starts a host session
        if (len != 1) { ++badFrames; break; }
        goIdle(lastTheta);
        commandSeqKnown = false;
        sendHello();
        break;
    case COMMAND: {
        float v;
        bool ok = len == 5 && p[0] == 1;
        if (ok) { memcpy(&v, p + 1, 4); ok = isfinite(v); }   // little-endian host, little-endian MCU
        if (!ok) {                                     // §5.2: malformed, never applied, answered
            ++badFrames;
            sendFault(FAULT_BAD_COMMAND, "one finite value expected");
            goIdle(lastTheta);
            break;
        }
        if (commandSeqKnown) {                         // §6.3: drop a duplicate or older COMMAND
            const uint16_t d = (uint16_t)(seq - lastCommandSeq);
            if (d == 0 || d >= 32768) break;
        }
        commandSeqKnown = true;
        lastCommandSeq = seq;
        lastCommandMs = millis();
        pendingValue = v;
        pendingSeq = seq;
        commandPending = true;
        if (!running) { running = true; tick = 0; }
        break;
    }
    case STOP:                                         // §5.6: apply the safe value, then acknowledge
        if (len != 0) { ++badFrames; break; }
        goIdle(lastTheta);
        finish(begin(STOP));
        break;
    case HEARTBEAT:
        if (len != 4) ++badFrames;
        break;
    default:
        ++badFrames;                                   // TELEMETRY/FAULT go rig -> host; unknown types
        break;
    }
}

static float readTheta() { noInterrupts(); const long c = encoderCounts; interrupts(); return c * (6.2831853f / kCountsPerRev); }
static float readAccG() { return (analogRead(kPinAccelerometer) * (kAdcVolts / kAdcCounts) - kAccZeroVolts) / kAccVoltsPerG; }

static float applyTorque(float torque)                 // [N m], returns what was applied
{
    int pwm = (int)lroundf(fabsf(torque) / kTorquePerPwm);
    if (pwm > 255) pwm = 255;
    digitalWrite(kPinDirection, torque >= 0.0f ? HIGH : LOW);
    analogWrite(kPinPwm, pwm);
    return (torque >= 0.0f ? 1.0f : -1.0f) * pwm * kTorquePerPwm;
}

void setup()
{
    Serial.begin(kBaud);
    pinMode(kPinEncoderA, INPUT_PULLUP);
    pinMode(kPinEncoderB, INPUT_PULLUP);
    pinMode(kPinDirection, OUTPUT);
    pinMode(kPinTickBusy, OUTPUT);
    attachInterrupt(digitalPinToInterrupt(kPinEncoderA), onEncoder, CHANGE);
#if defined(ARDUINO_ARCH_SAM) || defined(ARDUINO_ARCH_STM32) || defined(TEENSYDUINO)
    analogReadResolution(12);
#endif
    applyTorque(0.0f);
    sendHello();                                       // §5.1: once after boot
}

void loop()
{
    static uint32_t nextTickUs = micros();
    while (Serial.available() > 0)
        rxByte((uint8_t)Serial.read());

    const uint32_t nowMs = millis();
    if (running && nowMs - lastCommandMs > kTimeoutMs) {   // §6.3: no COMMAND: the host is silent
        sendFault(FAULT_HOST_SILENT, "host silent");
        goIdle(lastTheta);
    }
    if (!running && nowMs - lastTxMs >= kHeartbeatMs)
        sendHeartbeat();

    if ((int32_t)(micros() - nextTickUs) < 0)
        return;
    nextTickUs += kPeriodUs;                           // absolute deadlines: no drift
    digitalWrite(kPinTickBusy, HIGH);

    // 1. Sample at the tick boundary.
    const float theta = readTheta();
    static float previousTheta = 0.0f;
    const float rate = (theta - previousTheta) * (1e6f / kPeriodUs);   // [rad/s], backward difference
    previousTheta = lastTheta = theta;
    const float acc = readAccG();

    // 2. TELEMETRY of this tick (§5.3), while RUNNING: the measurement, and the command and torque
    //    applied over the interval that ends here.
    static float torque = 0.0f;
    if (running) {
        size_t at = begin(TELEMETRY);
        at = put32(at, tick++);
        at = put16(at, appliedSeq);
        at = put8(at, status);
        at = put8(at, kChannels);
        at = putF(at, theta);
        at = putF(at, acc);
        at = putF(at, torque);
        finish(at);
    }

    // 3. The newest command for the next interval (§6.2); clamp it, or hold the old one and say LATE.
    if (commandPending) {
        commandPending = false;
        const float v = pendingValue < kMin ? kMin : (pendingValue > kMax ? kMax : pendingValue);
        status = v != pendingValue ? STATUS_SATURATED : 0;
        setPoint = v;
        appliedSeq = pendingSeq;
    } else if (running) {
        status = (uint8_t)((status & ~STATUS_SAFE) | STATUS_LATE);
    }

    // 4. The inner PD loop on that set-point, for the next interval (it runs in IDLE too).
    torque = applyTorque(kKp * (setPoint - theta) - kKd * rate);
    digitalWrite(kPinTickBusy, LOW);
}
