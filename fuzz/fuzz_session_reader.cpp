// libFuzzer harness: a session library read from arbitrary bytes (the seed is a real recorded library):
// the list, every signal's samples and overview, the events, and verify(). Checked: every failure is a
// DatabaseError (or invalid_argument for a request the file makes impossible); no crash, no undefined
// behaviour (the integer range checks), no file written (the library is opened read-only).
#include "core/storage/session_reader.hpp"
#include "core/storage/session_store.hpp"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

using namespace posicast::storage;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    // One scratch file per process, removed when the fuzzer exits.
    static const std::string path = [] {
        std::string p = "/tmp/posicast-fuzz-session-" + std::to_string(::getpid()) + ".posicast";
        static std::string removeAtExit = p;
        std::atexit([] { std::remove(removeAtExit.c_str()); });
        return p;
    }();
    {
        std::ofstream file(path, std::ios::binary | std::ios::trunc);
        file.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    try {
        const SessionStore store(path, Database::Mode::ReadOnly);
        for (const SessionSummary& s : store.list()) {
            const SessionReader reader(path, s.id);
            for (std::size_t k = 0; k < reader.signalList().size(); ++k) {
                (void)reader.samples(static_cast<int>(k), reader.firstTick(), reader.endTick());
                if (reader.endTick() > reader.firstTick())
                    (void)reader.overview(static_cast<int>(k), reader.firstTick(), reader.endTick(), 64);
            }
            (void)reader.events();
            (void)reader.verify();
        }
    } catch (const DatabaseError&) {
    } catch (const std::invalid_argument&) {
    }
    return 0;
}
