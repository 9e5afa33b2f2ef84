#include "app/common/termination_signals.hpp"

#include <QSocketNotifier>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <stdexcept>

namespace posicast::app {
namespace {

std::atomic<int> g_received{0};
std::atomic<bool> g_cancel{false};
int g_pipe[2] = {-1, -1};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<bool>::is_always_lock_free,
              "the handler may only touch lock-free atomics");

extern "C" void onTermination(int signal)
{
    const int savedErrno = errno;
    int none = 0;
    g_received.compare_exchange_strong(none, signal);
    g_cancel.store(true);
    const auto byte = static_cast<unsigned char>(signal);
    [[maybe_unused]] const ssize_t n = ::write(g_pipe[1], &byte, 1);   // non-blocking; a full pipe is no loss
    errno = savedErrno;
}

} // namespace

void TerminationSignals::install()
{
    static const bool installed = [] {
        if (::pipe2(g_pipe, O_NONBLOCK | O_CLOEXEC) != 0)
            throw std::runtime_error("cannot create the pipe for SIGTERM and SIGINT");
        struct sigaction action {};
        action.sa_handler = onTermination;
        sigemptyset(&action.sa_mask);
        sigaddset(&action.sa_mask, SIGTERM);
        sigaddset(&action.sa_mask, SIGINT);
        action.sa_flags = SA_RESETHAND | SA_RESTART;
        ::sigaction(SIGTERM, &action, nullptr);
        ::sigaction(SIGINT, &action, nullptr);
        return true;
    }();
    (void)installed;
}

int TerminationSignals::received() noexcept
{
    return g_received.load();
}

const std::atomic<int>& TerminationSignals::flag() noexcept
{
    return g_received;
}

std::shared_ptr<const std::atomic<bool>> TerminationSignals::cancelFlag()
{
    return {std::shared_ptr<void>(), &g_cancel};   // aliasing, owns nothing: the flag lives as long as the process
}

QString TerminationSignals::name(int signal)
{
    switch (signal) {
    case SIGTERM:
        return QStringLiteral("SIGTERM");
    case SIGINT:
        return QStringLiteral("SIGINT");
    default:
        return QStringLiteral("signal %1").arg(signal);
    }
}

TerminationSignals::TerminationSignals(QObject* parent) : QObject(parent)
{
    install();
    m_notifier = new QSocketNotifier(g_pipe[0], QSocketNotifier::Read, this);
    connect(m_notifier, &QSocketNotifier::activated, this, &TerminationSignals::onReadable);
}

TerminationSignals::~TerminationSignals() = default;

void TerminationSignals::onReadable()
{
    unsigned char byte = 0;
    while (::read(g_pipe[0], &byte, 1) == 1)
        emit caught(static_cast<int>(byte));
}

} // namespace posicast::app
