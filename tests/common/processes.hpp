#pragma once
// The programs as tests drive them: posicast-cli run to completion, posicast-rigd started on a
// pseudo-terminal and stopped. Header-only, shared by the test executables that need them.

#include <QByteArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QList>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace posicast::test {

struct CliResult {
    int exitCode;
    QString out;
    QString err;
};

// Runs posicast-cli with args and waits for it (timeoutMs).
inline CliResult runCli(const QStringList& args, int timeoutMs = 60000)
{
    QProcess p;
    p.start(QStringLiteral(POSICAST_CLI_PATH), args);
    p.waitForFinished(timeoutMs);
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}

// Runs posicast-cli with args and --json: the object it printed (empty, with a warning showing stderr,
// when the command failed).
inline QJsonObject runCliJson(const QStringList& args)
{
    const CliResult r = runCli(args + QStringList{QStringLiteral("--json")});
    if (r.exitCode != 0)
        qWarning("%s", qPrintable(r.err));
    return QJsonDocument::fromJson(r.out.toUtf8()).object();
}

// What is wrong with r as a usage error that names `named` (exit status 2, one line on stderr containing
// it); empty when nothing is.
inline QString usageErrorProblem(const CliResult& r, const QString& named)
{
    if (r.exitCode != 2)
        return QStringLiteral("exit status %1, not 2; stderr: %2").arg(r.exitCode).arg(r.err);
    if (r.err.trimmed().count(QLatin1Char('\n')) != 0)
        return QStringLiteral("more than one line on stderr: %1").arg(r.err);
    if (!r.err.contains(named))
        return QStringLiteral("stderr does not name '%1': %2").arg(named, r.err);
    return {};
}

// Starts posicast-rigd with args and waits for the line naming its device.
inline bool startRigd(QProcess& rigd, const QStringList& args)
{
    rigd.setProgram(QStringLiteral(POSICAST_RIGD_PATH));
    rigd.setArguments(args);
    rigd.start();
    if (!rigd.waitForStarted(5000))
        return false;
    QByteArray out;
    for (int i = 0; i < 100 && !out.contains("posicast-rigd:"); ++i) {
        rigd.waitForReadyRead(100);
        out += rigd.readAllStandardOutput();
    }
    return out.contains("/dev/pts/");
}

// Waits up to timeoutMs for rigd to have printed every one of texts, in this order, after `from`.
inline bool rigdSays(QProcess& rigd, QByteArray& log, const QList<QByteArray>& texts, qsizetype from = 0,
                     int timeoutMs = 2000)
{
    const auto inOrder = [&] {
        qsizetype at = from;
        for (const QByteArray& t : texts) {
            at = log.indexOf(t, at);
            if (at < 0)
                return false;
        }
        return true;
    };
    for (int i = 0; i < timeoutMs / 50 && !inOrder(); ++i) {
        rigd.waitForReadyRead(50);
        log += rigd.readAllStandardOutput();
    }
    return inOrder();
}

// Terminates p, killing it if it does not end within 3 s.
inline void stopProcess(QProcess& p)
{
    if (p.state() != QProcess::NotRunning) {
        p.terminate();
        if (!p.waitForFinished(3000)) {
            p.kill();
            p.waitForFinished();
        }
    }
}

} // namespace posicast::test
