#pragma once
// Whether the event loop keeps running while something is under way (a connect that waits on a silent
// port, say): a 20 ms timer counted while the test waits in the loop. Header-only, for the GUI tests.

#include <QObject>
#include <QTest>
#include <QTimer>

namespace posicast::test {

// How often a 20 ms timer fires in waitMs of QTest::qWait: about waitMs / 20 when nothing blocks the loop.
inline int timerTicksDuring(int waitMs)
{
    int ticks = 0;
    QTimer timer;
    QObject::connect(&timer, &QTimer::timeout, [&] { ++ticks; });
    timer.start(20);
    QTest::qWait(waitMs);
    return ticks;
}

} // namespace posicast::test
