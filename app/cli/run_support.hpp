#pragma once
// What `run` and `modes` share: choosing the rig and experiment files from the command line.

#include "core/engine/engine.hpp"
#include "core/engine/experiment.hpp"

#include <QCommandLineParser>
#include <QString>

namespace posicast::cli {

// --rig arm|pendulum|FILE: a built-in name or a file. Throws UsageError with the file's message.
engine::RigConfig loadRig(const QString& rigOption);

// --mode WN,ZETA (repeatable) into modes; UsageError naming the bad text.
std::vector<control::Mode> parseModes(const QStringList& texts);

// --policy fifo|other, --priority N, --cpu N, --spin-tail-us US, --no-mlock: the real-time worker's
// scheduling (rig/realtime.hpp), shared by `run` and `latency`.
struct RealTimeOptions {
    RealTimeOptions();
    QList<QCommandLineOption> all() const;
    // settings with what was given on the command line applied over it; UsageError naming a bad value.
    rig::RealTimeSettings apply(const QCommandLineParser& parser, rig::RealTimeSettings settings) const;

    QCommandLineOption policy, priority, cpu, spinTail, noLock;
};

} // namespace posicast::cli
