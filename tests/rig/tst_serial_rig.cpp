// The whole serial path for real: posicast-rigd serves the simulated flexible arm on a pseudo-terminal and
// `posicast-cli run --rig serial:PATH` runs an experiment over it in real time. The frames the CLI records
// are checked against the same simulation run here, in-process, on the commands the CLI sent: every rig
// channel within the float32 rounding of docs/protocol.md §7, |x^ - x| <= 2^-24 |x|. Then faults: garbage
// and dropped frames (the run completes, the counts are reported), a rig killed mid-run (stepped and
// rig-clocked: the run and a calibration end within 1 s of the kill, in the host's words, the frames up
// to the fault tick, a recording with the fault as event and end reason), a rig that pauses and comes back
// (reconnect, then a new session), a rig that answers with heartbeats but no telemetry (a fault within
// the timeout), two runs in a row (the same frames: rigd starts each host session afresh), STOP
// acknowledged however a run ends, STOP retried until acknowledged (and given up after the rig's timeout),
// a FAULT right behind the answer to reset()'s HELLO that reset() must not clear, a scripted rig whose
// HELLOs arrive one request late running without a false "restarted" fault, a rig-clocked run paced by
// rigd's own clock, SIGTERM / SIGINT of the CLI (STOP acknowledged, the recording closed) and SIGKILL of
// the CLI (rigd's HOST_SILENT within its timeout + 20 ms).
#include "core/rig/flexible_arm.hpp"
#include "core/rig/serial_rig.hpp"

#include <QDateTime>
#include <QFile>
#include <QJsonArray>
#include <QRegularExpression>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include "core/rig/protocol/decoder.hpp"
#include "core/rig/protocol/messages.hpp"
#include "tests/common/processes.hpp"
#include "tests/common/silent_pty.hpp"

#include <poll.h>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

namespace {

using posicast::test::startRigd;
using posicast::test::rigdSays;

// A stepped rig on the master side of a pseudo-terminal whose HELLOs reach the host one request late, as a
// loaded tty layer can deliver them: its boot HELLO answers the host's connect request, its answer to that
// request reset()'s request, and its answer to reset()'s request goes out after the run's first COMMAND
// (before that COMMAND's TELEMETRY: a rig sends in order). Each COMMAND is answered with one TELEMETRY.
void runLateHelloRig(int master, const std::atomic<bool>& done, std::atomic<int>& telemetrySent)
{
    using namespace posicast::rig::protocol;
    Hello hello;
    hello.flags = kStepped;
    hello.rateMilliHz = 1000000;
    hello.heartbeatMs = 100;
    hello.timeoutMs = 3000;
    hello.name = "late hello rig";
    hello.telemetry = {{"x", "m", kRolePosition | kRoleOutput}, {"acc", "g", kRoleAcceleration}};
    hello.commands = {{"force", "N", 0.0f, -10.0f, 10.0f}};
    Encoder encoder;
    Decoder decoder;
    const auto send = [&](std::span<const std::uint8_t> bytes) { (void)::write(master, bytes.data(), bytes.size()); };
    int requests = 0;
    bool answerAfterFirstCommand = false;
    std::uint32_t tick = 0;
    while (!done.load()) {
        pollfd p{master, POLLIN, 0};
        if (::poll(&p, 1, 20) <= 0)
            continue;
        std::uint8_t buffer[512];
        const ssize_t n = ::read(master, buffer, sizeof buffer);
        if (n <= 0)
            continue;
        decoder.feed(std::span<const std::uint8_t>(buffer, static_cast<std::size_t>(n)), [&](const FrameView& f) {
            switch (static_cast<MessageType>(f.type)) {
            case MessageType::Hello:   // request 1 gets the boot HELLO, request 2 the answer to request 1
                send(encoder.hello(hello));
                answerAfterFirstCommand = answerAfterFirstCommand || ++requests == 2;   // request 2's, held back
                return;
            case MessageType::Command: {
                if (answerAfterFirstCommand) {
                    send(encoder.hello(hello));
                    answerAfterFirstCommand = false;
                }
                Telemetry t;
                t.tick = tick++;
                t.commandSeq = f.seq;
                t.count = 2;
                send(encoder.telemetry(t));
                telemetrySent.fetch_add(1);
                return;
            }
            case MessageType::Stop:
                send(encoder.stop());
                return;
            default:
                return;
            }
        });
    }
}

// A stepped rig on the master side of a pseudo-terminal, scripted for the endings: it answers HELLO
// requests (while faultBehindHello, with a FAULT written in the same write() right behind the HELLO, so
// that the host's I/O thread handles both before reset() can look), COMMANDs with TELEMETRY, and
// acknowledges a STOP only from the ackFromStop-th on (0: never), counting the STOPs it got.
struct ScriptedRig {
    std::atomic<bool> faultBehindHello{false};
    int ackFromStop = 1;
    std::uint16_t timeoutMs = 300;
    std::atomic<int> stopsReceived{0};
    std::atomic<int> helloRequests{0};
    std::atomic<bool> done{false};
    posicast::test::SilentPty pty;
    std::thread thread;

    bool start()
    {
        if (!pty.open())
            return false;
        thread = std::thread([this] { serve(); });
        return true;
    }
    ~ScriptedRig()
    {
        done = true;
        if (thread.joinable())
            thread.join();
    }

    void serve()
    {
        using namespace posicast::rig::protocol;
        Hello hello;
        hello.flags = kStepped;
        hello.rateMilliHz = 500000;
        hello.heartbeatMs = 100;
        hello.timeoutMs = timeoutMs;
        hello.name = "scripted rig";
        hello.telemetry = {{"x", "m", kRolePosition | kRoleOutput}, {"acc", "g", kRoleAcceleration}};
        hello.commands = {{"force", "N", 0.0f, -10.0f, 10.0f}};
        Encoder encoder;
        Decoder decoder;
        const auto send = [&](const std::vector<std::uint8_t>& bytes) { (void)::write(pty.master, bytes.data(), bytes.size()); };
        const auto bytes = [](std::span<const std::uint8_t> b) { return std::vector<std::uint8_t>(b.begin(), b.end()); };
        std::uint32_t tick = 0;
        auto lastBeat = std::chrono::steady_clock::now();
        while (!done.load()) {
            if (std::chrono::steady_clock::now() - lastBeat > std::chrono::milliseconds(hello.heartbeatMs)) {
                send(bytes(encoder.heartbeat(0)));   // the line stays alive while nobody commands
                lastBeat = std::chrono::steady_clock::now();
            }
            pollfd p{pty.master, POLLIN, 0};
            if (::poll(&p, 1, 10) <= 0)
                continue;
            std::uint8_t buffer[512];
            const ssize_t n = ::read(pty.master, buffer, sizeof buffer);
            if (n <= 0)
                continue;
            decoder.feed(std::span<const std::uint8_t>(buffer, static_cast<std::size_t>(n)), [&](const FrameView& f) {
                switch (static_cast<MessageType>(f.type)) {
                case MessageType::Hello: {
                    std::vector<std::uint8_t> out = bytes(encoder.hello(hello));
                    ++helloRequests;
                    if (faultBehindHello.load()) {
                        const auto fault = encoder.fault(FaultCode::Sensor, "encoder lost");
                        out.insert(out.end(), fault.begin(), fault.end());
                    }
                    send(out);
                    return;
                }
                case MessageType::Command: {
                    Telemetry t;
                    t.tick = tick++;
                    t.commandSeq = f.seq;
                    t.count = 2;
                    send(bytes(encoder.telemetry(t)));
                    return;
                }
                case MessageType::Stop:
                    if (ackFromStop > 0 && ++stopsReceived >= ackFromStop)
                        send(bytes(encoder.stop()));
                    else if (ackFromStop == 0)
                        ++stopsReceived;
                    return;
                default:
                    return;
                }
            });
        }
    }
};

struct Csv {
    QStringList header;
    std::vector<std::vector<double>> rows;
    int column(const char* name) const { return static_cast<int>(header.indexOf(QLatin1String(name))); }
};

Csv readCsv(const QString& path)
{
    Csv csv;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        return csv;
    csv.header = QString::fromUtf8(f.readLine()).trimmed().split(QLatin1Char(','));
    while (!f.atEnd()) {
        const QStringList cells = QString::fromUtf8(f.readLine()).trimmed().split(QLatin1Char(','));
        std::vector<double> row;
        for (const QString& c : cells)
            row.push_back(c.toDouble());
        csv.rows.push_back(std::move(row));
    }
    return csv;
}

struct CliRun {
    int exitCode = -1;
    QJsonObject json;
    QByteArray stderrText;
};

CliRun runCli(const QStringList& args, int timeoutMs = 60000)
{
    QProcess cli;
    cli.start(QStringLiteral(POSICAST_CLI_PATH), args);
    CliRun r;
    if (!cli.waitForFinished(timeoutMs)) {
        cli.kill();
        cli.waitForFinished();
        return r;
    }
    r.exitCode = cli.exitStatus() == QProcess::NormalExit ? cli.exitCode() : -2;
    const QByteArray out = cli.readAllStandardOutput();
    r.json = QJsonDocument::fromJson(out).object();
    r.stderrText = cli.readAllStandardError() + out.left(2000);
    return r;
}

// posicast-rigd serving the simulated arm on a pseudo-terminal in a temporary folder; stopped at the end.
struct ServedArm {
    QTemporaryDir dir;
    QString link = dir.filePath(QStringLiteral("arm"));
    QProcess rigd;
    // rigd with these options besides --rig arm --link.
    bool start(const QStringList& options)
    {
        return startRigd(rigd, QStringList{QStringLiteral("--rig"), QStringLiteral("arm"), QStringLiteral("--link"), link} + options);
    }
    // `posicast-cli run --rig serial:LINK` with these options.
    CliRun run(const QStringList& options) const
    {
        return runCli(QStringList{QStringLiteral("run"), QStringLiteral("--rig"), QStringLiteral("serial:") + link} + options);
    }
    void stop() { posicast::test::stopProcess(rigd); }
    ~ServedArm() { stop(); }
};

// posicast-cli with args, started once rigd is up, and waited for until rigd says "running" (the run's
// first COMMAND, however long the start-up and connect took on a loaded machine) and settleMs more: a run
// under way. rigd's log so far is in rigdLog, its "running" at `running`.
bool startRunUnderWay(ServedArm& served, QProcess& cli, const QStringList& args, QByteArray& rigdLog, qsizetype& running,
                      int settleMs)
{
    cli.start(QStringLiteral(POSICAST_CLI_PATH), args);
    if (!cli.waitForStarted() || !rigdSays(served.rigd, rigdLog, {"running"}, 0, 20000))
        return false;
    running = rigdLog.indexOf("running");
    QTest::qWait(settleMs);
    return true;
}

// How long cli takes from now to end [s] (at most 30 s; -1 if it does not end).
double secondsUntilItEnds(QProcess& cli)
{
    const auto from = std::chrono::steady_clock::now();
    if (!cli.waitForFinished(30000))
        return -1.0;
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - from).count();
}

// docs/protocol.md §7: round to nearest binary32.
bool withinFloat32(double received, double exact)
{
    return std::abs(received - exact) <= std::ldexp(std::abs(exact), -24) + 1e-45;
}

} // namespace

class TestSerialRig : public QObject {
    Q_OBJECT
private slots:
    void runOverAPtyMatchesTheSimulationInProcess()
    {
        ServedArm served;
        const QString frames = served.dir.filePath(QStringLiteral("frames.csv"));
        // A generous timeout: on a loaded machine a process can stall for a few hundred ms; this test is
        // about the numbers, the fault tests below use short timeouts.
        QVERIFY(served.start({QStringLiteral("--seed"), QStringLiteral("1"), QStringLiteral("--timeout"), QStringLiteral("3")}));
        const CliRun run = served.run({QStringLiteral("--duration"), QStringLiteral("3"), QStringLiteral("--frames"), frames,
                                       QStringLiteral("--json")});
        served.stop();
        QVERIFY2(run.exitCode == 0, run.stderrText.constData());
        const QJsonObject serial = run.json.value(QStringLiteral("serial")).toObject();
        QCOMPARE(serial.value(QStringLiteral("rateHz")).toDouble(), 500.0);
        // 3 s at 500 Hz: a command every tick. The run's statistics are read when the worker stops; on a
        // loaded machine the I/O thread may not yet have written the last few commands from its pipe, and
        // their replies cannot have come.
        const int sent = serial.value(QStringLiteral("commandsSent")).toInt();
        const int received = serial.value(QStringLiteral("telemetryReceived")).toInt();
        QVERIFY2(sent <= 1500 && sent >= 1450, qPrintable(QString::number(sent)));
        QVERIFY2(received <= sent && received >= sent - 2, qPrintable(QStringLiteral("%1 of %2").arg(received).arg(sent)));
        QCOMPARE(serial.value(QStringLiteral("commandsLost")).toInt(), 0);
        QCOMPARE(serial.value(QStringLiteral("badFrames")).toInt(), 0);
        const int late = serial.value(QStringLiteral("late")).toInt();

        const Csv csv = readCsv(frames);
        QCOMPARE(csv.rows.size(), std::size_t{1500});
        const int u = csv.column("u");
        const std::array<int, 5> channels = {csv.column("y"), csv.column("acc"), csv.column("torque"),
                                             csv.column("tip"), csv.column("theta_true")};
        QVERIFY(u >= 0 && *std::min_element(channels.begin(), channels.end()) >= 0);

        // The same arm, seed 1, in-process, driven by the commands as the rig received them (binary32).
        posicast::rig::FlexibleArm arm(posicast::rig::FlexibleArmParameters{}, 1);
        std::vector<std::array<double, 5>> exact(csv.rows.size());
        for (std::size_t k = 0; k < csv.rows.size(); ++k) {
            posicast::rig::Measurement m;
            arm.exchange(static_cast<double>(static_cast<float>(csv.rows[k][static_cast<std::size_t>(u)])), m);
            for (std::size_t c = 0; c < 5; ++c)
                exact[k][c] = m.values[c];
        }
        // Each frame holds the reply to its own command, or — when that reply was late — an earlier one.
        const auto matches = [&](std::size_t k, std::ptrdiff_t j) {
            for (std::size_t c = 0; c < 5; ++c) {
                const double got = csv.rows[k][static_cast<std::size_t>(channels[c])];
                if (!withinFloat32(got, j < 0 ? 0.0 : exact[static_cast<std::size_t>(j)][c]))
                    return false;
            }
            return true;
        };
        int onTime = 0, stale = 0;
        double worst = 0.0;
        for (std::size_t k = 0; k < csv.rows.size(); ++k) {
            if (matches(k, static_cast<std::ptrdiff_t>(k))) {
                ++onTime;
                for (std::size_t c = 0; c < 5; ++c)
                    if (exact[k][c] != 0.0)
                        worst = std::max(worst, std::abs(csv.rows[k][static_cast<std::size_t>(channels[c])] - exact[k][c]) /
                                                    std::abs(exact[k][c]));
                continue;
            }
            bool earlier = false;
            for (std::ptrdiff_t j = static_cast<std::ptrdiff_t>(k) - 1; j >= -1 && !earlier; --j)
                earlier = matches(k, j);
            QVERIFY2(earlier, qPrintable(QStringLiteral("frame %1 matches no reply of the simulation").arg(k)));
            ++stale;
        }
        qInfo("%d frames within 2^-24 of the in-process simulation (worst relative error %.3g), %d late ones "
              "holding an earlier reply (the CLI counted %d late)", onTime, worst, stale, late);
        QVERIFY(stale <= late);
        QVERIFY(onTime > 0);
        QVERIFY(worst <= std::ldexp(1.0, -24));
    }

    void garbageAndDroppedFramesAreCountedAndTheRunCompletes()
    {
        ServedArm served;
        QVERIFY(served.start({QStringLiteral("--garbage"), QStringLiteral("0.05"), QStringLiteral("--drop"),
                              QStringLiteral("0.05"), QStringLiteral("--seed"), QStringLiteral("7"),
                              QStringLiteral("--timeout"), QStringLiteral("3")}));
        const CliRun run = served.run({QStringLiteral("--duration"), QStringLiteral("3"), QStringLiteral("--json")});
        served.stop();
        QVERIFY2(run.exitCode == 0, run.stderrText.constData());
        const QJsonObject serial = run.json.value(QStringLiteral("serial")).toObject();
        const int received = serial.value(QStringLiteral("telemetryReceived")).toInt();
        const int missing = serial.value(QStringLiteral("telemetryMissing")).toInt();
        const int bad = serial.value(QStringLiteral("badFrames")).toInt();
        const int stepped = received + missing;   // ticks the rig made, as its tick counter tells
        qInfo("1500 ticks: the rig stepped %d times; %d telemetry frames, %d missing, %d bad frames, %d late", stepped,
              received, missing, bad, serial.value(QStringLiteral("late")).toInt());
        QCOMPARE(run.json.value(QStringLiteral("timing")).toObject().value(QStringLiteral("ticks")).toInt(), 1500);
        // As in runOverAPtyMatchesTheSimulationInProcess: the last few commands may still be in the I/O
        // thread's pipe when the run's statistics are read.
        const int sent = serial.value(QStringLiteral("commandsSent")).toInt();
        QVERIFY2(sent <= 1500 && sent >= 1450, qPrintable(QString::number(sent)));
        // The rig steps once per command it got; on a loaded machine the last commands may still be queued
        // when the run ends, so it may have stepped fewer than 1500 times, never more.
        QVERIFY(stepped >= 300 && stepped <= 1500);
        // About 5 % dropped and 5 % spoilt by garbage (a burst usually ruins the frame after it).
        QVERIFY(missing >= stepped / 100);
        QVERIFY(bad >= stepped / 100);
        QCOMPARE(serial.value(QStringLiteral("malformed")).toInt(), 0);     // the CRC let no garbage through
        QVERIFY(run.json.value(QStringLiteral("fault")).isNull());
    }

    void aDelayedAnswerSaysWhichCommandItAnswers()
    {
        // rigd --delay-ticks 5 sends each TELEMETRY 5 COMMANDs late, with the seq of the COMMAND it answers:
        // each measurement says it is 5 exchanges old (the pipeline pairs it with the input of its own tick
        // by that, tst_engine_adaptive_pipeline), and after the host has seen the lag in its first 32
        // answers an exchange waits for the answer due this tick instead of timing out on every one.
        ServedArm served;
        QVERIFY(served.start({QStringLiteral("--timeout"), QStringLiteral("3"), QStringLiteral("--delay-ticks"), QStringLiteral("5")}));
        posicast::rig::SerialRigOptions o;
        o.portName = served.link;
        posicast::rig::SerialRig serial(o);
        serial.reset(1);
        posicast::rig::Measurement m;
        int fiveOld = 0, younger = 0;
        for (int k = 0; k < 1000; ++k) {
            QVERIFY(serial.exchange(0.1, m));
            if (k >= 100) {
                fiveOld += m.age == 5;
                younger += m.age < 5;
            }
        }
        const posicast::rig::SerialLinkStatistics l = serial.statistics();
        serial.trip("test over");
        served.stop();
        qInfo("of the last 900 answers %d were 5 exchanges old; %llu exchanges late", fiveOld,
              static_cast<unsigned long long>(l.late));
        QCOMPARE(younger, 0);                // never paired with a command it cannot have answered yet
        QVERIFY(fiveOld >= 800);             // older ones: a late answer reused (a loaded machine)
        QVERIFY(l.late < 200);               // not every exchange waited out its time
    }

    // A fault ends a headless run when it happens: rigd killed 2 s into an hour-long run (SIGKILL: its end
    // of the line closes), and the CLI exits 1 within 1 s of the kill, in the host's words - the line
    // closed, so no STOP could go out and the rig's own watchdog is what makes it safe - with the frames up
    // to the fault tick and none after. Recorded, the session keeps the fault as an event at that tick and
    // as its end reason, and holds the healthy frames only (its metrics cover them alone).
    void killingTheRigEndsTheRunWithinASecond_data()
    {
        QTest::addColumn<QString>("clock");
        QTest::newRow("stepped") << QStringLiteral("stepped");
        QTest::newRow("rig-clocked") << QStringLiteral("rig");
    }
    void killingTheRigEndsTheRunWithinASecond()
    {
        QFETCH(QString, clock);
        ServedArm served;
        const QString frames = served.dir.filePath(QStringLiteral("frames.csv"));
        const QString db = served.dir.filePath(QStringLiteral("library.posicast"));
        QVERIFY(served.start({QStringLiteral("--timeout"), QStringLiteral("1"), QStringLiteral("--clock"), clock}));
        QProcess cli;
        QByteArray rigdLog;
        qsizetype running = 0;
        QVERIFY2(startRunUnderWay(served, cli,
                                  {QStringLiteral("run"), QStringLiteral("--rig"), QStringLiteral("serial:") + served.link,
                                   QStringLiteral("--duration"), QStringLiteral("3600"), QStringLiteral("--frames"), frames,
                                   QStringLiteral("--record"), QStringLiteral("--db"), db, QStringLiteral("--json")},
                                  rigdLog, running, 2000),
                 rigdLog.constData());
        served.rigd.kill();
        const double exitS = secondsUntilItEnds(cli);
        QVERIFY2(exitS >= 0.0 && exitS < 1.0, qPrintable(QStringLiteral("the CLI exited %1 s after the kill").arg(exitS)));
        QCOMPARE(cli.exitCode(), 1);
        const QJsonObject json = QJsonDocument::fromJson(cli.readAllStandardOutput()).object();
        const QString stderrText = QString::fromUtf8(cli.readAllStandardError());
        const QString fault = json.value(QStringLiteral("fault")).toString();
        qInfo("exit %.3f s after the kill: %s", exitS, qPrintable(fault));
        const QRegularExpressionMatch m =
            QRegularExpression(QStringLiteral("^the serial line (.*) closed at ([0-9.]+) s; the rig's watchdog makes it safe within 1000 ms$"))
                .match(fault);
        QVERIFY2(m.hasMatch(), qPrintable(fault));
        QCOMPARE(m.captured(1), served.link);
        const double atS = m.captured(2).toDouble();
        QVERIFY2(atS >= 1.9 && atS <= 3.0, qPrintable(fault));    // 2 s into the run, plus the kill's way to the host
        QVERIFY(stderrText.contains(QStringLiteral("posicast-cli run: ") + fault));
        QVERIFY(!stderrText.contains(QStringLiteral("reported")) && !stderrText.contains(QStringLiteral("holds its safe value")));
        const QJsonObject serial = json.value(QStringLiteral("serial")).toObject();
        QVERIFY(!serial.value(QStringLiteral("stopAcknowledged")).toBool());

        // The frames: up to the fault tick (the last, flagged), none after it.
        const Csv csv = readCsv(frames);
        const int flags = csv.column("flags");
        QVERIFY(!csv.rows.empty() && flags >= 0);
        const auto faulted = [&](std::size_t k) { return (static_cast<unsigned>(csv.rows[k][std::size_t(flags)]) & 8u) != 0; };   // kRigFault
        const std::size_t faultTick = csv.rows.size() - 1;
        QVERIFY(faulted(faultTick));
        for (std::size_t k = 0; k < faultTick; ++k)
            QVERIFY(!faulted(k));
        QCOMPARE(atS, std::round(double(faultTick) / 500.0 * 1000.0) / 1000.0);

        // The session: "stopped on error" with the fault as its reason and an event, the healthy frames only.
        const posicast::test::CliResult show = posicast::test::runCli(
            {QStringLiteral("sessions"), QStringLiteral("show"), QStringLiteral("1"), QStringLiteral("--db"), db, QStringLiteral("--json")});
        QCOMPARE(show.exitCode, 0);
        const QJsonObject session = QJsonDocument::fromJson(show.out.toUtf8()).object();
        QVERIFY(!session.value(QStringLiteral("interrupted")).toBool());
        QCOMPARE(session.value(QStringLiteral("endReason")).toString(),
                 QStringLiteral("the rig faulted at %1 s: the serial line %2 closed").arg(m.captured(2), served.link));
        QCOMPARE(session.value(QStringLiteral("frames")).toInteger(), qint64(faultTick));
        bool faultEvent = false;
        for (const QJsonValue e : session.value(QStringLiteral("events")).toArray())
            if (e.toObject().value(QStringLiteral("kind")).toString() == QLatin1String("fault")) {
                faultEvent = true;
                QCOMPARE(e.toObject().value(QStringLiteral("tick")).toInteger(), qint64(faultTick));
                QCOMPARE(e.toObject().value(QStringLiteral("payload")).toObject().value(QStringLiteral("message")).toString(),
                         QStringLiteral("the serial line %1 closed").arg(served.link));
            }
        QVERIFY(faultEvent);
        const posicast::test::CliResult list = posicast::test::runCli(
            {QStringLiteral("sessions"), QStringLiteral("list"), QStringLiteral("--db"), db});
        QVERIFY2(!list.out.contains(QStringLiteral("complete")), qPrintable(list.out));
    }

    // calibrate too ends at the fault, within 1 s of the kill, naming it: nothing is identified.
    void killingTheRigEndsACalibrationWithinASecond()
    {
        ServedArm served;
        QVERIFY(served.start({QStringLiteral("--timeout"), QStringLiteral("1"), QStringLiteral("--clock"), QStringLiteral("rig")}));
        QProcess cli;
        QByteArray rigdLog;
        qsizetype running = 0;
        QVERIFY2(startRunUnderWay(served, cli,
                                  {QStringLiteral("calibrate"), QStringLiteral("--rig"), QStringLiteral("serial:") + served.link,
                                   QStringLiteral("--duration"), QStringLiteral("600")},
                                  rigdLog, running, 2000),
                 rigdLog.constData());
        served.rigd.kill();
        const double exitS = secondsUntilItEnds(cli);
        const QString stderrText = QString::fromUtf8(cli.readAllStandardError());
        qInfo("exit %.3f s after the kill: %s", exitS, qPrintable(stderrText.trimmed()));
        QVERIFY2(exitS >= 0.0 && exitS < 1.0, qPrintable(QString::number(exitS)));
        QCOMPARE(cli.exitCode(), 1);
        QVERIFY2(QRegularExpression(QStringLiteral("^posicast-cli calibrate: the serial line .* closed at [0-9.]+ s; the rig's watchdog makes "
                                                   "it safe within 1000 ms: nothing was identified\n$"))
                     .match(stderrText)
                     .hasMatch(),
                 qPrintable(stderrText));
    }

    // A rig that goes silent for longer than the timeout is a fault at the timeout (the host's words: the
    // line was silent), and the I/O thread brings the rig back when it answers again (a reconnect);
    // reset() then starts a new session on it.
    void aPauseLongerThanTheTimeoutFaultsAndTheRigComesBack()
    {
        ServedArm served;
        QVERIFY(served.start({QStringLiteral("--pause-at"), QStringLiteral("0.5"), QStringLiteral("--pause-for"),
                              QStringLiteral("0.8")}));
        posicast::rig::SerialRigOptions o;
        o.portName = served.link;
        o.silenceTimeoutS = 0.3;
        posicast::rig::SerialRig serial(o);
        serial.reset(1);
        posicast::rig::Measurement m;
        int k = 0;
        while (k < 2500 && serial.exchange(0.0, m)) {   // 2 ms a tick: at most 5 s
            ++k;
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
        QVERIFY(serial.faulted());
        const QString fault = QString::fromStdString(serial.faultMessage());
        QVERIFY2(fault.startsWith(QStringLiteral("the serial line %1 was silent for").arg(served.link)), qPrintable(fault));
        const double silence = serial.statistics().silenceAtFaultS;
        QVERIFY2(silence >= 0.3 && silence <= 0.3 + 0.4, qPrintable(QStringLiteral("fault after %1 s of silence").arg(silence)));
        QVERIFY(QTest::qWaitFor([&] { return serial.statistics().reconnects >= 1; }, 5000));   // the HELLO came back
        QVERIFY(serial.statistics().linkUp);
        serial.reset(1);
        QVERIFY(!serial.faulted());
        QVERIFY(serial.exchange(0.0, m));
        serial.trip("test over");
    }

    // docs/protocol.md §6.3: while commanding, only TELEMETRY proves the rig runs. rigd --drop 1 keeps
    // sending heartbeats but no telemetry: a fault within the timeout, exit status 1, metrics marked.
    void telemetryDroppedEntirelyIsAFaultWithinTheTimeout()
    {
        ServedArm served;
        QVERIFY(served.start({QStringLiteral("--drop"), QStringLiteral("1")}));
        const CliRun run = served.run({QStringLiteral("--duration"), QStringLiteral("5"), QStringLiteral("--timeout"),
                                       QStringLiteral("0.3"), QStringLiteral("--json")});
        served.rigd.waitForReadyRead(500);
        const QByteArray rigdLog = served.rigd.readAllStandardOutput();
        served.stop();
        QCOMPARE(run.exitCode, 1);
        QVERIFY2(run.json.value(QStringLiteral("fault")).toString().contains(QStringLiteral("no telemetry")),
                 run.stderrText.constData());
        const QJsonObject serial = run.json.value(QStringLiteral("serial")).toObject();
        QCOMPARE(serial.value(QStringLiteral("telemetryReceived")).toInt(), 0);
        const double silence = serial.value(QStringLiteral("silenceAtFaultS")).toDouble();
        // The I/O thread checks every 10 ms; on a loaded machine it may run late by a few hundred ms.
        QVERIFY2(silence >= 0.3 && silence <= 0.3 + 0.4, qPrintable(QStringLiteral("fault after %1 s without telemetry").arg(silence)));
        const QJsonObject cover = run.json.value(QStringLiteral("metricsCover")).toObject();
        QVERIFY(cover.value(QStringLiteral("healthyOnly")).toBool());
        QVERIFY(cover.value(QStringLiteral("toS")).toDouble() <= 0.3 + 0.4);
        QVERIFY(serial.value(QStringLiteral("stopAcknowledged")).toBool());
        QVERIFY(rigdLog.contains("STOP received"));
    }

    // rigd starts its simulation afresh at each host session: two runs in a row give the same frames. A
    // tick whose reply came too late reuses the previous measurement (the run counts it as late), so
    // at most that many rows of each run may differ.
    void twoSerialRunsInARowGiveTheSameFrames()
    {
        ServedArm served;
        QVERIFY(served.start({QStringLiteral("--timeout"), QStringLiteral("3")}));
        std::vector<Csv> csv;
        int late = 0;
        for (int k = 0; k < 2; ++k) {
            const QString frames = served.dir.filePath(QStringLiteral("frames%1.csv").arg(k));
            // Fixed shaper, no adaptation: the commands do not depend on the measurements.
            const CliRun run = served.run({QStringLiteral("--duration"), QStringLiteral("2"), QStringLiteral("--shaper"),
                                           QStringLiteral("zv"), QStringLiteral("--no-adaptive"), QStringLiteral("--frames"),
                                           frames, QStringLiteral("--json")});
            QVERIFY2(run.exitCode == 0, run.stderrText.constData());
            late += run.json.value(QStringLiteral("serial")).toObject().value(QStringLiteral("late")).toInt();
            csv.push_back(readCsv(frames));
        }
        served.stop();
        QCOMPARE(csv[0].rows.size(), std::size_t{1000});
        QCOMPARE(csv[1].rows.size(), csv[0].rows.size());
        const int y = csv[0].column("y");
        const int acc = csv[0].column("acc");
        QVERIFY(y >= 0 && acc >= 0);
        int differing = 0;
        for (std::size_t k = 0; k < csv[0].rows.size(); ++k)
            if (csv[0].rows[k][std::size_t(y)] != csv[1].rows[k][std::size_t(y)] ||
                csv[0].rows[k][std::size_t(acc)] != csv[1].rows[k][std::size_t(acc)])
                ++differing;
        QVERIFY2(differing <= late, qPrintable(QStringLiteral("%1 rows differ, %2 late ticks").arg(differing).arg(late)));
    }

    void aHelloAnsweringAnEarlierRequestIsNoRestart()
    {
        posicast::test::SilentPty pty;
        QVERIFY(pty.open());
        std::atomic<bool> done{false};
        std::atomic<int> telemetrySent{0};
        std::thread rig(runLateHelloRig, pty.master, std::cref(done), std::ref(telemetrySent));
        bool healthy = false;
        std::string fault;
        try {
            posicast::rig::SerialRigOptions o;
            o.portName = pty.slave;
            posicast::rig::SerialRig serial(o);
            serial.reset(1);
            posicast::rig::Measurement m;
            healthy = true;
            for (int k = 0; k < 200 && healthy; ++k)
                healthy = serial.exchange(0.0, m);
            fault = serial.faultMessage();
            serial.trip("test over");
        } catch (const std::exception& e) {
            fault = e.what();
        }
        done = true;
        rig.join();
        QVERIFY2(healthy, fault.c_str());
        QVERIFY(telemetrySent.load() >= 200);   // the run went on: every command answered
    }

    // STOP is retried (every 20 ms, up to the rig's timeout) until the rig acknowledges it: a rig that lets
    // the first two go unanswered acknowledges the third, and the wait says so.
    void stopIsRetriedUntilAcknowledged()
    {
        ScriptedRig scripted;
        scripted.ackFromStop = 3;
        scripted.timeoutMs = 1000;   // the retries' window: ample on a loaded machine
        QVERIFY(scripted.start());
        posicast::rig::SerialRigOptions o;
        o.portName = scripted.pty.slave;
        posicast::rig::SerialRig serial(o);
        QCOMPARE(serial.stopWaitS(), 1.0);
        serial.trip("test over");
        const bool acknowledged = serial.waitForStopAcknowledged(serial.stopWaitS());
        const posicast::rig::SerialLinkStatistics l = serial.statistics();
        QVERIFY2(acknowledged, qPrintable(QStringLiteral("%1 STOPs sent, %2 received").arg(l.stopsSent).arg(scripted.stopsReceived.load())));
        QCOMPARE(scripted.stopsReceived.load(), 3);
        QCOMPARE(l.stopsAcknowledged, std::uint64_t{1});
        QCOMPARE(serial.safeStateText(true), std::string("the rig acknowledged STOP"));
        // Acknowledged: no more retries.
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        QCOMPARE(scripted.stopsReceived.load(), 3);
    }

    // A rig that never acknowledges gets STOP again for its declared timeout (300 ms) and no longer; the
    // wait returns false after that time and says what makes the rig safe.
    void anUnacknowledgedStopIsRetriedForTheRigsTimeoutOnly()
    {
        ScriptedRig scripted;
        scripted.ackFromStop = 0;
        QVERIFY(scripted.start());
        posicast::rig::SerialRigOptions o;
        o.portName = scripted.pty.slave;
        posicast::rig::SerialRig serial(o);
        serial.trip("test over");
        const auto began = std::chrono::steady_clock::now();
        QVERIFY(!serial.waitForStopAcknowledged(serial.stopWaitS()));
        QVERIFY(std::chrono::steady_clock::now() - began >= std::chrono::milliseconds(300));
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        const std::uint64_t sent = serial.statistics().stopsSent;
        // One at once, then one per 20 ms (the I/O thread's 10 ms timer) within the 300 ms: 16 at most; at
        // least a few even when the machine is loaded.
        QVERIFY2(sent >= 3 && sent <= 16, qPrintable(QString::number(sent)));
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        QCOMPARE(serial.statistics().stopsSent, sent);   // given up: the rig's watchdog has made it safe
        QCOMPARE(serial.safeStateText(false),
                 std::string("no acknowledgement in 300 ms: the rig's watchdog makes it safe within 300 ms"));
    }

    // reset() clears the fault it recovers from, never one latched after the new session's HELLO: the rig
    // reports a FAULT right behind that HELLO, in the same write(), which the I/O thread handles before
    // reset() can look. (reset() used to clear the fault itself once it saw the HELLO, losing this one.)
    void aFaultRightBehindTheSessionsHelloSurvivesReset()
    {
        ScriptedRig scripted;
        QVERIFY(scripted.start());
        posicast::rig::SerialRigOptions o;
        o.portName = scripted.pty.slave;
        posicast::rig::SerialRig serial(o);
        serial.trip("before the reset");
        QVERIFY(serial.faulted());
        serial.reset(1);
        QVERIFY(!serial.faulted());                   // the fault it recovers from: cleared
        scripted.faultBehindHello = true;
        serial.reset(1);
        QVERIFY2(serial.faulted(), "the FAULT behind the session's HELLO was lost");
        QCOMPARE(serial.faultMessage(), std::string("the rig reported fault 4: encoder lost"));
    }

    // rigd --clock rig ticks on its own timer (HELLO STEPPED = 0), as a microcontroller rig does: the run is
    // paced by the rig's telemetry, every tick of it, and its end is acknowledged.
    void aRigClockedRunIsPacedByTheRig()
    {
        ServedArm served;
        QVERIFY(served.start({QStringLiteral("--clock"), QStringLiteral("rig"), QStringLiteral("--timeout"), QStringLiteral("1")}));
        const CliRun run = served.run({QStringLiteral("--duration"), QStringLiteral("3"), QStringLiteral("--json")});
        served.stop();
        QVERIFY2(run.exitCode == 0, run.stderrText.constData());
        const QJsonObject timing = run.json.value(QStringLiteral("timing")).toObject();
        const QJsonObject serial = run.json.value(QStringLiteral("serial")).toObject();
        QVERIFY(timing.value(QStringLiteral("pacedByRig")).toBool());
        QCOMPARE(timing.value(QStringLiteral("ticks")).toInt(), 1500);
        const double wallS = timing.value(QStringLiteral("wallTimeS")).toDouble();
        const int received = serial.value(QStringLiteral("telemetryReceived")).toInt();
        qInfo("1500 ticks in %.3f s of wall time; %d telemetry frames, %d late ticks", wallS, received,
              serial.value(QStringLiteral("late")).toInt());
        // The rig's clock, 2 ms a tick: about 3 s (a tick whose telemetry was late reuses the last one, so on
        // a loaded machine the host may tick a little more often than the rig), never as fast as it could.
        QVERIFY2(wallS >= 2.8 && wallS <= 3.5, qPrintable(QString::number(wallS)));
        QVERIFY(received >= 1400 && received <= 1501);
        QVERIFY(serial.value(QStringLiteral("stopAcknowledged")).toBool());
        QCOMPARE(serial.value(QStringLiteral("safeState")).toString(), QStringLiteral("the rig acknowledged STOP"));
    }

    // SIGTERM and SIGINT of the CLI mid-run (run, calibrate) trip the rig: STOP, acknowledged, said on
    // stderr, the exit status a shell gives a process the signal ended; the recording is closed with what
    // was measured and says why it ended.
    void aSignalToTheCliTripsTheRigAndClosesTheRecording_data()
    {
        QTest::addColumn<QString>("command");
        QTest::addColumn<QString>("duration");
        QTest::addColumn<int>("signal");
        QTest::newRow("run, SIGTERM") << QStringLiteral("run") << QStringLiteral("3600") << int(SIGTERM);
        QTest::newRow("run, SIGINT") << QStringLiteral("run") << QStringLiteral("3600") << int(SIGINT);
        QTest::newRow("calibrate, SIGTERM") << QStringLiteral("calibrate") << QStringLiteral("600") << int(SIGTERM);
    }
    void aSignalToTheCliTripsTheRigAndClosesTheRecording()
    {
        QFETCH(QString, command);
        QFETCH(QString, duration);
        QFETCH(int, signal);
        const QString name = signal == SIGTERM ? QStringLiteral("SIGTERM") : QStringLiteral("SIGINT");
        ServedArm served;
        const QString db = served.dir.filePath(QStringLiteral("library.posicast"));
        QVERIFY(served.start({QStringLiteral("--clock"), QStringLiteral("rig"), QStringLiteral("--timeout"), QStringLiteral("1")}));
        QProcess cli;
        QByteArray rigdLog;
        qsizetype running = 0;
        QVERIFY2(startRunUnderWay(served, cli,
                                  {command, QStringLiteral("--rig"), QStringLiteral("serial:") + served.link, QStringLiteral("--duration"),
                                   duration, QStringLiteral("--record"), QStringLiteral("--db"), db},
                                  rigdLog, running, 1000),
                 rigdLog.constData());
        QCOMPARE(::kill(static_cast<pid_t>(cli.processId()), signal), 0);
        const double exitS = secondsUntilItEnds(cli);
        QCOMPARE(cli.exitStatus(), QProcess::NormalExit);        // it ended itself, safely
        QCOMPARE(cli.exitCode(), 128 + signal);
        const QString stderrText = QString::fromUtf8(cli.readAllStandardError());
        qInfo("exit %.3f s after %s: %s", exitS, qPrintable(name), qPrintable(stderrText.trimmed()));
        QVERIFY2(exitS >= 0.0 && exitS < 1.0, qPrintable(QString::number(exitS)));
        const QRegularExpressionMatch m =
            QRegularExpression(QStringLiteral("posicast-cli %1: interrupted by %2 at ([0-9.]+) s; the rig acknowledged STOP\n$").arg(command, name))
                .match(stderrText);
        QVERIFY2(m.hasMatch(), qPrintable(stderrText));
        QVERIFY2(rigdSays(served.rigd, rigdLog, {"STOP received", "safe value applied"}, running), rigdLog.constData());

        const posicast::test::CliResult show = posicast::test::runCli(
            {QStringLiteral("sessions"), QStringLiteral("show"), QStringLiteral("1"), QStringLiteral("--db"), db, QStringLiteral("--json")});
        QCOMPARE(show.exitCode, 0);
        const QJsonObject session = QJsonDocument::fromJson(show.out.toUtf8()).object();
        QCOMPARE(session.value(QStringLiteral("endReason")).toString(), QStringLiteral("interrupted by %1 at %2 s").arg(name, m.captured(1)));
        // Every tick measured up to the signal is kept: 1 s of the run and more, at 500 Hz.
        const qint64 frames = session.value(QStringLiteral("frames")).toInteger();
        QCOMPARE(frames, qint64(std::llround(m.captured(1).toDouble() * 500.0)));
        QVERIFY(frames >= 500);
    }

    // SIGKILL of the CLI: nothing on the host side can act, the rig's own watchdog does. rigd (rig-clocked,
    // 0.5 s) sends FAULT HOST_SILENT within its timeout + 20 ms of wall time after the kill, as its log's
    // UTC timestamps show.
    void aKilledCliLeavesTheRigToItsWatchdog()
    {
        ServedArm served;
        QVERIFY(served.start({QStringLiteral("--clock"), QStringLiteral("rig"), QStringLiteral("--timeout"), QStringLiteral("0.5")}));
        QProcess cli;
        QByteArray rigdLog;
        qsizetype running = 0;
        // The host's own silence timeout is longer: a loaded machine must not end the run before the kill.
        QVERIFY2(startRunUnderWay(served, cli,
                                  {QStringLiteral("run"), QStringLiteral("--rig"), QStringLiteral("serial:") + served.link,
                                   QStringLiteral("--duration"), QStringLiteral("3600"), QStringLiteral("--timeout"), QStringLiteral("3")},
                                  rigdLog, running, 1000),
                 rigdLog.constData());
        QVERIFY2(!rigdLog.contains("HOST_SILENT"), rigdLog.constData());
        const QDateTime killed = QDateTime::currentDateTimeUtc();
        cli.kill();
        QVERIFY(cli.waitForFinished(5000));
        QVERIFY2(rigdSays(served.rigd, rigdLog, {"fault HOST_SILENT"}, running, 3000), rigdLog.constData());
        // "posicast-rigd: 2026-01-01T12:00:00.123Z fault HOST_SILENT: ..."
        const qsizetype at = rigdLog.indexOf("fault HOST_SILENT", running);
        const qsizetype lineStart = rigdLog.lastIndexOf('\n', at) + 1;
        const QByteArray stamp = rigdLog.mid(lineStart, at - lineStart).trimmed().split(' ').value(1);
        const QDateTime silent = QDateTime::fromString(QString::fromLatin1(stamp), Qt::ISODateWithMs);
        QVERIFY2(silent.isValid(), stamp.constData());
        const qint64 afterMs = killed.msecsTo(silent);
        qInfo("HOST_SILENT %lld ms after the kill (timeout 500 ms)", static_cast<long long>(afterMs));
        QVERIFY2(afterMs >= 400 && afterMs <= 500 + 20, qPrintable(QString::number(afterMs)));
    }

    // However a run ends, the rig gets STOP, acknowledges it and applies its safe value (rigd says so).
    void aRunThatEndsLeavesTheRigStoppedAndSafe()
    {
        ServedArm served;
        QVERIFY(served.start({QStringLiteral("--timeout"), QStringLiteral("3")}));
        const CliRun run = served.run({QStringLiteral("--duration"), QStringLiteral("1"), QStringLiteral("--json")});
        QByteArray log;
        for (int i = 0; i < 20 && !log.contains("safe value applied"); ++i) {
            served.rigd.waitForReadyRead(50);
            log += served.rigd.readAllStandardOutput();
        }
        served.stop();
        QVERIFY2(run.exitCode == 0, run.stderrText.constData());
        QVERIFY(run.json.value(QStringLiteral("serial")).toObject().value(QStringLiteral("stopAcknowledged")).toBool());
        QVERIFY(log.contains("running"));
        QVERIFY(log.indexOf("STOP received") > log.indexOf("running"));
        QVERIFY(log.indexOf("safe value applied") > log.indexOf("running"));
    }
};

QTEST_GUILESS_MAIN(TestSerialRig)
#include "tst_serial_rig.moc"
