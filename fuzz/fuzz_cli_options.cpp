// libFuzzer harness: posicast-cli's option parsing. The input is an argument list (arguments separated by
// NUL bytes, the first the subcommand) handed to the real dispatch under --check, so every subcommand
// parses and checks its options and the files they name, then stops before it runs, writes, deletes or
// connects to anything. Checked: exit status 0 (valid) or 2 (a usage error, printed as one line); no
// crash, no other status or exception, no undefined behaviour.
#include "app/cli/cli_command.hpp"

#include <QCoreApplication>
#include <QStringList>

#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv)
{
    // The library of the default paths and the settings are this run's own, never the user's.
    qputenv("XDG_CONFIG_HOME", "/nonexistent/posicast-fuzz");
    qputenv("XDG_DATA_HOME", "/nonexistent/posicast-fuzz");
    qputenv("PGCONNECT_TIMEOUT", "1");
    static QCoreApplication app(*argc, *argv);
    QCoreApplication::setApplicationName(QStringLiteral("Posicast"));
    QCoreApplication::setOrganizationName(QStringLiteral("Posicast"));
    std::freopen("/dev/null", "w", stdout);   // the results of valid checks; refusals stay on stderr
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size > 4096)
        return 0;
    QStringList args{QStringLiteral("--check")};
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    for (const QByteArray& part : bytes.split('\0'))
        args << QString::fromUtf8(part);
    const int status = posicast::cli::dispatch(args);
    if (status != 0 && status != 2) {
        std::fprintf(stderr, "posicast-cli %s: exit status %d, neither valid nor a usage error\n",
                     qPrintable(args.join(QLatin1Char(' '))), status);
        std::abort();
    }
    return 0;
}
