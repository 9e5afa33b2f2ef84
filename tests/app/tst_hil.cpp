// posicast-hil with the reference firmware built for the Mega 2560: the emulated board answers a HELLO
// request with its HELLO, runs on COMMANDs (TELEMETRY with consecutive ticks), and acknowledges a STOP;
// posicast-hil logs the exchange and the run's timing on the chip. Skipped where posicast-hil or the
// firmware is not built (libsimavr or avr-gcc not found).
#include "core/rig/protocol/decoder.hpp"
#include "core/rig/protocol/messages.hpp"

#include <QDeadlineTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <vector>

using namespace posicast::rig::protocol;

namespace {

struct Line {
    int fd = -1;
    Decoder decoder;
    std::vector<std::uint8_t> types;   // every frame's type, in order
    Hello hello;
    std::vector<std::uint32_t> ticks;

    ~Line()
    {
        if (fd >= 0)
            ::close(fd);
    }
    void send(std::span<const std::uint8_t> bytes) const { QVERIFY(::write(fd, bytes.data(), bytes.size()) == ssize_t(bytes.size())); }
    void poll()
    {
        std::uint8_t buffer[256];
        for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;)
            decoder.feed(std::span<const std::uint8_t>(buffer, std::size_t(n)), [this](const FrameView& f) {
                types.push_back(f.type);
                if (f.type == std::uint8_t(MessageType::Hello))
                    hello = decodeHello(f.payload);
                Telemetry t;
                if (f.type == std::uint8_t(MessageType::Telemetry) && decodeTelemetry(f.payload, t))
                    ticks.push_back(t.tick);
            });
    }
    // Reads until a frame of this type arrives (true) or the wall-time timeout passes.
    bool waitFor(MessageType type, int timeoutMs)
    {
        const QDeadlineTimer deadline(timeoutMs);
        const std::size_t seen = types.size();
        while (!deadline.hasExpired()) {
            poll();
            for (std::size_t i = seen; i < types.size(); ++i)
                if (types[i] == std::uint8_t(type))
                    return true;
            QThread::msleep(2);
        }
        return false;
    }
};

} // namespace

class TestHil : public QObject {
    Q_OBJECT
private slots:
    void helloCommandsAndAnAcknowledgedStop()
    {
#if !defined(POSICAST_HIL_PATH)
        QSKIP("posicast-hil or the AVR firmware is not built (libsimavr or avr-gcc not found; scripts/install-deps.sh installs them)");
#else
        QTemporaryDir dir;
        const QString link = dir.filePath(QStringLiteral("hil"));
        QProcess hil;
        hil.setProcessChannelMode(QProcess::MergedChannels);
        // --policy other: the test asks for no real-time priority; the exchange below does not depend on timing.
        hil.start(QStringLiteral(POSICAST_HIL_PATH),
                  {QStringLiteral("--board"), QStringLiteral("mega2560"), QStringLiteral("--firmware"),
                   QStringLiteral(POSICAST_HIL_FIRMWARE), QStringLiteral("--link"), link, QStringLiteral("--duration"),
                   QStringLiteral("20"), QStringLiteral("--policy"), QStringLiteral("other")});
        QVERIFY(hil.waitForStarted());
        const QDeadlineTimer linkDeadline(10000);
        while (!QFileInfo(link).isSymLink() && !linkDeadline.hasExpired())
            QThread::msleep(10);
        QVERIFY2(QFileInfo(link).isSymLink(), qPrintable(QString::fromUtf8(hil.readAll())));

        Line line;
        line.fd = ::open(link.toLocal8Bit().constData(), O_RDWR | O_NOCTTY | O_NONBLOCK);
        QVERIFY(line.fd >= 0);
        termios raw{};
        ::tcgetattr(line.fd, &raw);
        ::cfmakeraw(&raw);
        ::tcsetattr(line.fd, TCSANOW, &raw);

        Encoder host;
        line.send(host.helloRequest());
        QVERIFY(line.waitFor(MessageType::Hello, 10000));
        QCOMPARE(line.hello.name, std::string("arm"));
        QCOMPARE(line.hello.rateMilliHz, 500000u);
        QCOMPARE(line.hello.flags, std::uint8_t(kInnerLoop));
        QCOMPARE(line.hello.telemetry.size(), std::size_t(3));

        Command c;
        c.count = 1;
        c.values[0] = 0.1f;
        for (int i = 0; i < 100; ++i) {   // about 0.2 s of COMMANDs at the rig's 500 Hz
            line.send(host.command(c));
            QThread::msleep(2);
            line.poll();
        }
        QVERIFY(line.waitFor(MessageType::Telemetry, 5000));
        QVERIFY2(line.ticks.size() >= 10, qPrintable(QStringLiteral("%1 TELEMETRY").arg(line.ticks.size())));
        // Consecutive ticks; a run starts afresh at tick 0 only after a HOST_SILENT (this test's thread held
        // off the CPU for the firmware's 300 ms by a busy machine), which must then be on the line.
        const auto faults = std::count(line.types.begin(), line.types.end(), std::uint8_t(MessageType::Fault));
        std::ptrdiff_t restarts = 0;
        for (std::size_t i = 1; i < line.ticks.size(); ++i) {
            if (line.ticks[i] == 0) {
                ++restarts;
                continue;
            }
            QCOMPARE(line.ticks[i], line.ticks[i - 1] + 1);
        }
        QVERIFY2(restarts <= faults, qPrintable(QStringLiteral("%1 restarts, %2 FAULTs").arg(restarts).arg(faults)));

        line.send(host.stop());
        QVERIFY(line.waitFor(MessageType::Stop, 5000));
        QCOMPARE(line.decoder.counts().bad(), std::uint64_t(0));

        hil.terminate();
        QVERIFY(hil.waitForFinished(10000));
        QCOMPARE(hil.exitCode(), 0);
        const QString log = QString::fromUtf8(hil.readAll());
        QVERIFY2(log.contains(QLatin1String("host: HELLO request")), qPrintable(log));
        QVERIFY2(log.contains(QLatin1String("rig: running, first TELEMETRY")), qPrintable(log));
        QVERIFY2(log.contains(QLatin1String("host: STOP")), qPrintable(log));
        QVERIFY2(log.contains(QLatin1String("rig: STOP acknowledged")), qPrintable(log));
        QVERIFY2(log.contains(QLatin1String("line: UBRR 3, U2X 1, 8N1: 500000 baud")), qPrintable(log));
        QVERIFY2(log.contains(QLatin1String("timing on the chip")), qPrintable(log));
        QVERIFY2(!QFileInfo(link).isSymLink(), "posicast-hil left its link behind");
#endif
    }
    void badOptionsAreNamedAndNothingStarts()
    {
#if !defined(POSICAST_HIL_PATH)
        QSKIP("posicast-hil or the AVR firmware is not built (libsimavr or avr-gcc not found; scripts/install-deps.sh installs them)");
#else
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("notes.txt"));
        QFile notes(file);
        QVERIFY(notes.open(QIODevice::WriteOnly));
        notes.write("not a link\n");
        notes.close();
        const QString elf = QStringLiteral(POSICAST_HIL_FIRMWARE);
        const QString link = dir.filePath(QStringLiteral("hil"));
        const struct {
            QStringList args;
            const char* message;
        } cases[] = {
            {{QStringLiteral("--board"), QStringLiteral("due"), QStringLiteral("--firmware"), elf, QStringLiteral("--link"), link},
             "posicast-hil: --board: 'due' is not mega2560 or uno"},
            {{QStringLiteral("--board"), QStringLiteral("uno"), QStringLiteral("--firmware"), elf, QStringLiteral("--link"), file},
             "is not a link to a pseudo-terminal"},
            {{QStringLiteral("--board"), QStringLiteral("uno"), QStringLiteral("--firmware"), file, QStringLiteral("--link"), link},
             "is not an AVR ELF (build it with avr-gcc"},
            {{QStringLiteral("--board"), QStringLiteral("uno"), QStringLiteral("--firmware"), elf, QStringLiteral("--link"), link},
             "is built for the atmega2560, not the atmega328p of --board uno"},
            {{QStringLiteral("--board"), QStringLiteral("uno"), QStringLiteral("--firmware"), elf}, "--link is required"},
            {{QStringLiteral("--board"), QStringLiteral("uno"), QStringLiteral("--firmware"), elf, QStringLiteral("--link"), link,
              QStringLiteral("--duration"), QStringLiteral("0")},
             "--duration: '0' is not a number from 0.001 to 86400"},
        };
        for (const auto& c : cases) {
            QProcess hil;
            hil.start(QStringLiteral(POSICAST_HIL_PATH), c.args);
            QVERIFY(hil.waitForFinished(10000));
            const QString err = QString::fromUtf8(hil.readAllStandardError());
            QCOMPARE(hil.exitCode(), 2);
            QVERIFY2(err.contains(QLatin1String(c.message)), qPrintable(err));
            QVERIFY2(err.count(QLatin1Char('\n')) == 1, qPrintable(err));
            QVERIFY(!QFileInfo(link).exists() && !QFileInfo(link).isSymLink());
        }
        QVERIFY(QFileInfo(file).isFile());   // never replaced
#endif
    }
};

QTEST_GUILESS_MAIN(TestHil)
#include "tst_hil.moc"
