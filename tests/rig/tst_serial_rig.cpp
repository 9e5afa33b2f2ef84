// The whole serial path for real: posicast-rigd serves the simulated flexible arm on a pseudo-terminal and
// `posicast-cli run --rig serial:PATH` runs an experiment over it in real time. The frames the CLI records
// are checked against the same simulation run here, in-process, on the commands the CLI sent: every rig
// channel within the float32 rounding of docs/protocol.md §7, |x^ - x| <= 2^-24 |x|. Then faults: garbage
// and dropped frames (the run completes, the counts are reported), a rig killed mid-run (a fault within
// the timeout, every frame up to it recorded), a rig that pauses and comes back (reconnect), a rig that
// answers with heartbeats but no telemetry (a fault within the timeout), two runs in a row (the same
// frames: rigd starts each host session afresh), STOP acknowledged however a run ends, and a scripted rig
// whose HELLOs arrive one request late (the answer to reset()'s request after the run's first COMMAND)
// running without a false "restarted" fault.
#include "core/rig/flexible_arm.hpp"
#include "core/rig/serial_rig.hpp"

#include <QFile>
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

#include <atomic>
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

    void killingTheRigGivesAFaultWithinTheTimeoutAndKeepsTheFrames()
    {
        ServedArm served;
        const QString frames = served.dir.filePath(QStringLiteral("frames.csv"));
        QVERIFY(served.start({QStringLiteral("--timeout"), QStringLiteral("3")}));
        QProcess cli;
        cli.start(QStringLiteral(POSICAST_CLI_PATH),
                  {QStringLiteral("run"), QStringLiteral("--rig"), QStringLiteral("serial:") + served.link, QStringLiteral("--duration"),
                   QStringLiteral("3"), QStringLiteral("--timeout"), QStringLiteral("0.5"), QStringLiteral("--frames"), frames,
                   QStringLiteral("--json")});
        QVERIFY(cli.waitForStarted());
        // Killed once the run is under way (rigd says "running" at the first COMMAND), however long the
        // CLI's start-up and connect took on a loaded machine, then 0.5 s into the run.
        QByteArray rigdLog;
        QVERIFY2(rigdSays(served.rigd, rigdLog, {"running"}, 0, 20000), rigdLog.constData());
        QTest::qWait(500);
        served.rigd.kill();                                   // SIGKILL: no goodbye on the line
        served.rigd.waitForFinished();
        QVERIFY(cli.waitForFinished(30000));
        QCOMPARE(cli.exitCode(), 1);                   // a faulted run
        const QJsonObject json = QJsonDocument::fromJson(cli.readAllStandardOutput()).object();
        const QString fault = json.value(QStringLiteral("fault")).toString();
        qInfo("fault: %s", qPrintable(fault));
        QVERIFY(fault.contains(served.link));
        const QJsonObject serial = json.value(QStringLiteral("serial")).toObject();
        const double silence = serial.value(QStringLiteral("silenceAtFaultS")).toDouble();
        // The timeout, plus the I/O thread's timer being late on a loaded machine.
        QVERIFY2(silence <= 0.5 + 0.4, qPrintable(QStringLiteral("fault after %1 s of silence").arg(silence)));

        // Every tick is in the file; those before the fault carry no fault flag, those after do.
        const Csv csv = readCsv(frames);
        QCOMPARE(csv.rows.size(), std::size_t{1500});
        const int flags = csv.column("flags");
        std::size_t firstFault = csv.rows.size();
        for (std::size_t k = 0; k < csv.rows.size(); ++k)
            if ((static_cast<unsigned>(csv.rows[k][static_cast<std::size_t>(flags)]) & 8u) != 0) {   // kRigFault
                firstFault = k;
                break;
            }
        for (std::size_t k = firstFault; k < csv.rows.size(); ++k)
            QVERIFY((static_cast<unsigned>(csv.rows[k][static_cast<std::size_t>(flags)]) & 8u) != 0);
        const int received = serial.value(QStringLiteral("telemetryReceived")).toInt();
        qInfo("%d telemetry frames received, first faulted tick %zu", received, firstFault);
        // Killed 0.5 s into the run: about tick 250 (plus the time the kill and the fault took to reach the
        // worker), fewer by the deadlines a loaded machine made the worker skip (docs/engine.md "Missed
        // deadlines"); never before the run was under way.
        QVERIFY2(firstFault >= 1 && firstFault < 250 + 500, qPrintable(QString::number(firstFault)));
        QVERIFY(std::size_t(received) <= firstFault + 1);
        QVERIFY(std::size_t(received) + 50 >= firstFault);  // what arrived before the fault was used and kept
    }

    void aPauseLongerThanTheTimeoutFaultsAndTheRigComesBack()
    {
        ServedArm served;
        QVERIFY(served.start({QStringLiteral("--pause-at"), QStringLiteral("0.5"), QStringLiteral("--pause-for"),
                              QStringLiteral("0.8")}));
        const CliRun run = served.run({QStringLiteral("--duration"), QStringLiteral("2.5"), QStringLiteral("--timeout"),
                                       QStringLiteral("0.3"), QStringLiteral("--json")});
        served.stop();
        QCOMPARE(run.exitCode, 1);
        const QJsonObject serial = run.json.value(QStringLiteral("serial")).toObject();
        QVERIFY(run.json.value(QStringLiteral("fault")).toString().contains(QStringLiteral("silent")));
        const double silence = serial.value(QStringLiteral("silenceAtFaultS")).toDouble();
        QVERIFY2(silence >= 0.3 && silence <= 0.3 + 0.4, qPrintable(QStringLiteral("fault after %1 s of silence").arg(silence)));
        QVERIFY(serial.value(QStringLiteral("reconnects")).toInt() >= 1);   // the HELLO came back after the pause
        QVERIFY(serial.value(QStringLiteral("linkUp")).toBool());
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
