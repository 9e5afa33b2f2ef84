#pragma once
// SIGTERM and SIGINT (a desktop's "end process", Ctrl-C) turned into a safe end instead of an abrupt one:
// a program that drives a rig catches them, trips the rig (STOP and its acknowledgement) and closes what it
// records before it exits.
//
// The handler is async-signal-safe: it only stores the signal's number in lock-free atomics and writes one
// byte into a self-pipe. A loop without an event loop polls flag() (engine::runToTheEnd takes it); a
// program with one constructs a TerminationSignals object, whose QSocketNotifier on the pipe emits caught()
// in its thread. The first signal is kept; the handlers are then reset to the default (SA_RESETHAND), so a
// second SIGTERM or SIGINT ends the process at once, as without them: the safe end is asked for once and
// never stands in the way of a user who insists (the rig's own watchdog still makes it safe).

#include <QObject>
#include <QString>

#include <atomic>
#include <memory>

class QSocketNotifier;

namespace posicast::app {

class TerminationSignals : public QObject {
    Q_OBJECT
public:
    // Catches SIGTERM and SIGINT from now on, process-wide. Idempotent; call it from the main thread before
    // the work it protects starts. Throws std::runtime_error if the self-pipe cannot be made.
    static void install();

    // The first signal caught (SIGTERM or SIGINT), 0 if none. Lock-free: safe from any thread.
    static int received() noexcept;
    // The same as an atomic for a loop that polls it (nonzero: stop).
    static const std::atomic<int>& flag() noexcept;
    // True from the first signal on: for SerialRigOptions::cancel (a connect in progress is abandoned).
    static std::shared_ptr<const std::atomic<bool>> cancelFlag();

    // "SIGTERM", "SIGINT" (the signal's number otherwise).
    static QString name(int signal);
    // The exit status a shell gives a process that a signal ended: 128 + signal (130 for SIGINT, 143 for
    // SIGTERM).
    static int exitCode(int signal) noexcept { return 128 + signal; }

    // Emits caught() in this object's thread for a signal received before or after it was made (install()
    // first). One such object per process: it reads the pipe.
    explicit TerminationSignals(QObject* parent = nullptr);
    ~TerminationSignals() override;

signals:
    void caught(int signal);

private:
    void onReadable();

    QSocketNotifier* m_notifier = nullptr;
};

} // namespace posicast::app
