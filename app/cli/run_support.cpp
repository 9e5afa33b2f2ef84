#include "app/cli/run_support.hpp"

#include "app/cli/cli_support.hpp"

#include <stdexcept>

namespace posicast::cli {

engine::RigConfig loadRig(const QString& rigOption)
{
    try {
        return engine::loadRigConfig(rigOption);
    } catch (const engine::ConfigError& e) {
        throw UsageError(QString::fromUtf8(e.what()));
    }
}

std::vector<control::Mode> parseModes(const QStringList& texts)
{
    std::vector<control::Mode> modes;
    for (const QString& text : texts) {
        const QStringList parts = text.split(QLatin1Char(','));
        if (parts.size() != 2)
            throw UsageError(tr("--mode: '%1' is not WN,ZETA (rad/s, damping)").arg(text));
        const control::Mode m{parseNumber(QStringLiteral("--mode"), parts[0]), parseNumber(QStringLiteral("--mode"), parts[1])};
        if (const control::Status s = control::checkMode(m); !s)
            throw UsageError(QStringLiteral("--mode: '%1': %2").arg(text, QString::fromStdString(s.error().text())));
        modes.push_back(m);
    }
    return modes;
}

RealTimeOptions::RealTimeOptions()
    : policy(QStringLiteral("policy"), tr("Real-time scheduling: fifo (SCHED_FIFO when permitted, else the best nice value) or other (default fifo)."), tr("POLICY")),
      priority(QStringLiteral("priority"), tr("SCHED_FIFO priority of the worker, 1 to 99 (default 80; the serial I/O thread runs one above)."), tr("N")),
      cpu(QStringLiteral("cpu"), tr("Pin the worker to this CPU (default: any)."), tr("N")),
      spinTail(QStringLiteral("spin-tail-us"), tr("Busy-wait this long before each deadline instead of sleeping [us] (default 0: off)."), tr("US")),
      noLock(QStringLiteral("no-mlock"), tr("Do not lock the process's memory (mlockall)."))
{
}

QList<QCommandLineOption> RealTimeOptions::all() const
{
    return {policy, priority, cpu, spinTail, noLock};
}

rig::RealTimeSettings RealTimeOptions::apply(const QCommandLineParser& parser, rig::RealTimeSettings s) const
{
    if (parser.isSet(policy)) {
        const QString p = parser.value(policy);
        if (p != QLatin1String("fifo") && p != QLatin1String("other"))
            throw UsageError(tr("--policy: '%1' is not fifo or other").arg(p));
        s.fifo = p == QLatin1String("fifo");
    }
    if (parser.isSet(priority))
        s.priority = parseInteger(QStringLiteral("--priority"), parser.value(priority));
    if (parser.isSet(cpu))
        s.cpu = parseInteger(QStringLiteral("--cpu"), parser.value(cpu));
    if (parser.isSet(spinTail))
        s.spinTailS = 1e-6 * parseNumber(QStringLiteral("--spin-tail-us"), parser.value(spinTail));
    if (parser.isSet(noLock))
        s.lockMemory = false;
    try {
        rig::validate(s);
    } catch (const std::invalid_argument& e) {
        throw UsageError(QString::fromUtf8(e.what()));
    }
    return s;
}

} // namespace posicast::cli
