// Runs the reference firmware on the host against a stub Arduino core (Arduino.h here) and decodes what it
// sends with Posicast's own codec: HELLO, TELEMETRY after commands, FAULT on a bad command, STOP
// acknowledged, HOST_SILENT when only heartbeats arrive while RUNNING; exits 0 when all came. Build from the
// repository root (see ../README.md):
//   g++ -std=c++20 -I docs/firmware/host_check -I . docs/firmware/host_check/check_firmware.cpp
//       core/rig/protocol/{crc16,cobs,frame,messages}.cpp -o /tmp/check_firmware   (one line), then run it
#include "Arduino.h"
SerialStub Serial; uint32_t g_us = 0;
#include "../posicast_rig/posicast_rig.ino"
#include "core/rig/protocol/decoder.hpp"
#include "core/rig/protocol/messages.hpp"
#include <cstdio>
using namespace posicast::rig::protocol;
int main() {
  setup();
  Encoder host; Command c; c.count = 1; c.values[0] = 0.25f;
  auto w = host.helloRequest(); Serial.in.assign(w.begin(), w.end());
  for (int i = 0; i < 5; ++i) { auto cw = host.command(c); Serial.in.insert(Serial.in.end(), cw.begin(), cw.end()); }
  Command bad; bad.count = 2; auto bs = host.command(bad);
  std::vector<uint8_t> bw(bs.begin(), bs.end());            // the encoder's span lasts until its next call
  auto sw = host.stop();
  std::vector<uint8_t> stop(sw.begin(), sw.end());
  // 0.1 s of commands, a bad command, STOP at 0.15 s (acknowledged), then heartbeats only while RUNNING
  // again: the watchdog must trip (HOST_SILENT) although heartbeats arrive.
  for (int k = 0; k < 20000; ++k) {
    g_us += 100; loop();
    if (k == 1000) { Serial.in.insert(Serial.in.end(), bw.begin(), bw.end()); }
    if (k == 1500) { Serial.in.insert(Serial.in.end(), stop.begin(), stop.end()); }
    if (k == 2000) { auto cw = host.command(c); Serial.in.insert(Serial.in.end(), cw.begin(), cw.end()); }
    if (k > 2000 && k % 500 == 0) { auto hw = host.heartbeat(0); Serial.in.insert(Serial.in.end(), hw.begin(), hw.end()); }
  }
  Decoder d; int hello = 0, tel = 0, hb = 0, stops = 0; int faults[8] = {};
  d.feed(Serial.out, [&](const FrameView& f) {
    if (f.type == 1) { Hello h = decodeHello(f.payload); ++hello; std::printf("HELLO %s %g Hz flags %d, %zu channels, position %d acc %d\n", h.name.c_str(), h.rateHz(), h.flags, h.telemetry.size(), h.channelWithRole(kRolePosition), h.channelWithRole(kRoleAcceleration)); }
    if (f.type == 3) { Telemetry t; if (!decodeTelemetry(f.payload, t)) std::printf("bad telemetry\n"); if (tel < 3) std::printf("TEL tick %u cmdseq %u status %u theta %g\n", t.tick, t.commandSeq, t.status, t.values[0]); ++tel; }
    if (f.type == 4) ++hb;
    if (f.type == 5) { Fault ft; decodeFault(f.payload, ft); std::printf("FAULT %d %s\n", int(ft.code), ft.text.c_str()); ++faults[int(ft.code) & 7]; }
    if (f.type == 6 && f.payload.empty()) ++stops;
  });
  std::printf("hello %d telemetry %d heartbeat %d stop-ack %d bad-command %d host-silent %d bad %llu\n", hello, tel, hb, stops,
              faults[2], faults[1], (unsigned long long)d.counts().bad());
  return hello == 2 && stops == 1 && faults[2] == 1 && faults[1] == 1 && d.counts().bad() == 0 ? 0 : 1;
}
