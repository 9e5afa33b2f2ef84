// The safe end on SIGTERM and SIGINT (app/common/termination_signals.hpp): the first signal is kept (the
// flag a run loop polls, the cancel flag of a serial connect, caught() through the self-pipe for a program
// with an event loop, also for a signal that came before the object was made), and the handler is reset
// after it so that a second signal ends the process as by default.
#include "app/common/termination_signals.hpp"

#include <QSignalSpy>
#include <QTest>

#include <csignal>

using posicast::app::TerminationSignals;

class TestTerminationSignals : public QObject {
    Q_OBJECT

    static bool handlerIsDefault(int signal)
    {
        struct sigaction now {};
        ::sigaction(signal, nullptr, &now);
        return now.sa_handler == SIG_DFL;
    }

private slots:
    void theFirstSignalIsKeptAndTheHandlerReset()
    {
        TerminationSignals::install();   // over QtTest's own handlers
        TerminationSignals::install();   // idempotent
        QCOMPARE(TerminationSignals::received(), 0);
        const auto cancel = TerminationSignals::cancelFlag();
        QVERIFY(cancel && !cancel->load());

        // Before any TerminationSignals object exists: the byte waits in the pipe.
        QCOMPARE(::raise(SIGTERM), 0);
        QCOMPARE(TerminationSignals::received(), SIGTERM);
        QCOMPARE(TerminationSignals::flag().load(), SIGTERM);
        QVERIFY(cancel->load());
        QVERIFY(handlerIsDefault(SIGTERM));     // a second SIGTERM would end the process
        QVERIFY(!handlerIsDefault(SIGINT));

        TerminationSignals notifier;
        QSignalSpy caught(&notifier, &TerminationSignals::caught);
        QVERIFY(caught.wait(2000));
        QCOMPARE(caught.takeFirst().at(0).toInt(), SIGTERM);

        // SIGINT is caught once as well; the first signal stays the one received.
        QCOMPARE(::raise(SIGINT), 0);
        QVERIFY(caught.wait(2000));
        QCOMPARE(caught.takeFirst().at(0).toInt(), SIGINT);
        QCOMPARE(TerminationSignals::received(), SIGTERM);
        QVERIFY(handlerIsDefault(SIGINT));
    }

    void namesAndExitCodes()
    {
        QCOMPARE(TerminationSignals::name(SIGTERM), QStringLiteral("SIGTERM"));
        QCOMPARE(TerminationSignals::name(SIGINT), QStringLiteral("SIGINT"));
        QCOMPARE(TerminationSignals::exitCode(SIGINT), 130);   // what a shell reports for Ctrl-C
        QCOMPARE(TerminationSignals::exitCode(SIGTERM), 143);
    }
};

QTEST_GUILESS_MAIN(TestTerminationSignals)
#include "tst_termination_signals.moc"
