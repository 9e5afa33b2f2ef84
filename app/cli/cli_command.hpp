#pragma once
// posicast-cli's subcommands: one file per subcommand (app/cli/cmd_NAME.cpp) defining its run function,
// listed once, with its summary, in the table of main.cpp. main() looks them up by name.

#include <QString>
#include <QStringList>

#include <stdexcept>
#include <vector>

namespace posicast::cli {

// Thrown by a subcommand for bad usage or a bad value: main prints "posicast-cli NAME: message", exits 2.
class UsageError : public std::runtime_error {
public:
    explicit UsageError(const QString& message) : std::runtime_error(message.toStdString()) {}
};

// Thrown for a failure that is not the user's wording (a rig fault, a write error): exit 1.
class RunError : public std::runtime_error {
public:
    explicit RunError(const QString& message) : std::runtime_error(message.toStdString()) {}
};

struct CliCommand {
    const char* name;
    const char* summary;                  // marked with QT_TRANSLATE_NOOP("posicast::cli", ...)
    int (*run)(const QStringList& args);  // args[0] is the subcommand's name; returns the exit status
};

// Every subcommand, by name.
const std::vector<CliCommand>& commands();

// Runs the subcommand named by args[0]; prints usage errors as one line. Returns the exit status.
// "--check COMMAND ...": the subcommand only checks its options and the files they name (exit 0 when valid).
int dispatch(const QStringList& args);

// Where a subcommand's checks end and its work begins (before it runs, writes, deletes or connects to
// anything): under --check the subcommand ends here, with exit status 0.
void checkpoint();

// The subcommands (args[0] is the subcommand's name; each returns the exit status).
int runCalibrate(const QStringList& args);
int runDemo(const QStringList& args);
int runIdentify(const QStringList& args);
int runLab(const QStringList& args);
int runLatency(const QStringList& args);
int runModes(const QStringList& args);
int runQft(const QStringList& args);
int runRobust(const QStringList& args);
int runRun(const QStringList& args);
int runSensitivity(const QStringList& args);
int runSessions(const QStringList& args);
int runShaper(const QStringList& args);
int runTune(const QStringList& args);

} // namespace posicast::cli
