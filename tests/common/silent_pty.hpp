#pragma once
// A pseudo-terminal whose far side never answers: the master is held by the test and never written, so a
// host connecting to the slave waits for a HELLO that does not come. Header-only, for the tests of a
// connect in progress.

#include <QString>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>

namespace posicast::test {

struct SilentPty {
    int master = -1;
    QString slave;   // the path to connect to

    bool open()
    {
        master = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
        if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0)
            return false;
        slave = QString::fromLocal8Bit(::ptsname(master));
        return true;
    }
    // true once nobody holds the slave open any more: reading the master then fails with EIO.
    bool slaveClosed() const
    {
        char buffer[256];
        for (;;) {
            const ssize_t n = ::read(master, buffer, sizeof buffer);
            if (n > 0)
                continue;   // what the host wrote (HELLO requests): drained
            return n < 0 && errno == EIO;
        }
    }
    SilentPty() = default;
    SilentPty(const SilentPty&) = delete;
    SilentPty& operator=(const SilentPty&) = delete;
    ~SilentPty()
    {
        if (master >= 0)
            ::close(master);
    }
};

} // namespace posicast::test
