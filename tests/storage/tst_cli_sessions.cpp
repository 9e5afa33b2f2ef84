// posicast-cli sessions list|show|export|delete on a library written by the recorder.
#include "tests/storage/recording_fixture.hpp"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace posicast;
using namespace posicast::storage;
namespace fx = posicast::storage::testing;

namespace {
struct Result {
    int status = -1;
    QByteArray out, err;
};

Result cli(const QStringList& args)
{
    QProcess p;
    p.start(QStringLiteral(POSICAST_CLI_PATH), args);
    p.waitForFinished(30000);
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
            p.readAllStandardError()};
}

std::int64_t record(const std::string& path, const std::string& name, std::uint64_t frames)
{
    SessionInfo info = fx::armSession(name);
    info.tags = {"demo"};
    return fx::recordFrames(path, info, frames, {{42, event_kind::kMethodChanged, R"({"method":"ZVD"})"}});
}
} // namespace

class TestCliSessions : public QObject {
    Q_OBJECT
private slots:
    void listShowExportDelete()
    {
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("lib.posicast"));
        const std::int64_t first = record(db.toStdString(), "baseline", 1000);
        const std::int64_t second = record(db.toStdString(), "with ZVD", 2000);

        Result r = cli({"sessions", "list", "--db", db, "--json"});
        QCOMPARE(r.status, 0);
        const QJsonArray sessions = QJsonDocument::fromJson(r.out).object().value("sessions").toArray();
        QCOMPARE(sessions.size(), 2);
        QCOMPARE(sessions[0].toObject().value("name").toString(), QStringLiteral("with ZVD")); // newest first
        QCOMPARE(sessions[0].toObject().value("frames").toInt(), 2000);
        QCOMPARE(sessions[1].toObject().value("interrupted").toBool(), false);

        r = cli({"sessions", "list", "--db", db, "--search", "zvd", "--json"});
        QCOMPARE(QJsonDocument::fromJson(r.out).object().value("sessions").toArray().size(), 1);

        r = cli({"sessions", "show", QString::number(first), "--db", db, "--json"});
        QCOMPARE(r.status, 0);
        const QJsonObject shown = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(shown.value("signals").toArray().size(), static_cast<int>(fx::kChannels) + 1);
        QCOMPARE(shown.value("events").toArray()[0].toObject().value("payload").toObject().value("method").toString(),
                 QStringLiteral("ZVD"));

        const QString csv = dir.filePath(QStringLiteral("s.csv"));
        r = cli({"sessions", "export", QString::number(second), "--db", db, "--format", "csv", "--out", csv});
        QCOMPARE(r.status, 0);
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
        QCOMPARE(lines.size(), 2001);
        QVERIFY(lines[0].startsWith("tick,t [s],r [rad]"));

        const QString mat = dir.filePath(QStringLiteral("s.mat"));
        r = cli({"sessions", "export", QString::number(second), "--db", db, "--format", "mat", "--out", mat});
        QCOMPARE(r.status, 0);
        QFile m(mat);
        QVERIFY(m.open(QIODevice::ReadOnly));
        QVERIFY(m.read(19) == "MATLAB 5.0 MAT-file");

        r = cli({"sessions", "delete", QString::number(first), "--db", db});
        QCOMPARE(r.status, 0);
        r = cli({"sessions", "list", "--db", db, "--json"});
        QCOMPARE(QJsonDocument::fromJson(r.out).object().value("sessions").toArray().size(), 1);
    }

    void runRecordWritesASession()
    {
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("lib.posicast"));
        Result r = cli({"run", "--rig", "arm", "--duration", "3", "--record", "--db", db, "--json"});
        QVERIFY2(r.status == 0, r.err.constData());
        QVERIFY(r.err.contains("Recorded session 1"));
        r = cli({"sessions", "show", "1", "--db", db, "--json"});
        QCOMPARE(r.status, 0);
        const QJsonObject s = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(s.value("interrupted").toBool(), false);
        // Every tick of the run: duration x rate frames, on one grid from tick 0.
        const double rate = s.value("sampleRateHz").toDouble();
        QVERIFY(rate > 0);
        QCOMPARE(s.value("frames").toInteger(), static_cast<qint64>(std::llround(3.0 * rate)));
        QCOMPARE(s.value("rig").toString(), QStringLiteral("arm"));
        const QJsonArray events = s.value("events").toArray();
        QVERIFY(events.size() >= 3);
        QCOMPARE(events[0].toObject().value("tick").toInt(), 0);
        bool hasAcc = false;
        for (const QJsonValue& v : s.value("signals").toArray())
            hasAcc = hasAcc || v.toObject().value("name").toString() == QLatin1String("acc");
        QVERIFY(hasAcc);
    }

    // A real-time recorded run keeps the worker's timing: a "timing" event at its last tick with the
    // same figures `run --json` prints under "timing".
    void recordedSessionKeepsTheTiming()
    {
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("lib.posicast"));
        Result r = cli({"run", "--rig", "pendulum", "--duration", "1", "--realtime", "--record", "--db", db, "--json"});
        QVERIFY2(r.status == 0, r.err.constData());
        const QJsonObject runTiming = QJsonDocument::fromJson(r.out).object().value("timing").toObject();
        r = cli({"sessions", "show", "1", "--db", db, "--json"});
        QCOMPARE(r.status, 0);
        QJsonObject timing;
        qint64 tick = -1;
        for (const QJsonValue& v : QJsonDocument::fromJson(r.out).object().value("events").toArray())
            if (v.toObject().value("kind").toString() == QLatin1String("timing")) {
                timing = v.toObject().value("payload").toObject();
                tick = v.toObject().value("tick").toInteger();
            }
        QCOMPARE(tick, qint64{1000});
        QCOMPARE(timing.value("ticks").toInt(), 1000);
        for (const char* key : {"policy", "missedDeadlines", "skippedTicks", "lateness", "compute", "exchangeWait"})
            QCOMPARE(timing.value(QLatin1String(key)), runTiming.value(QLatin1String(key)));
        QCOMPARE(timing.value("lateness").toObject().value("count").toInt(), 1000);
    }

    // Core stores channel keys, never translated labels: a session recorded with --lang de has the same
    // signal names and labels as one recorded in English, and the labels are the keys ("tip_acceleration").
    void recordingStoresTheSameChannelKeysInEveryLanguage()
    {
        QTemporaryDir dir;
        const auto signalsOf = [&](const QStringList& lang, const QString& name) {
            const QString db = dir.filePath(name);
            const Result r = cli(lang + QStringList{"run", "--rig", "arm", "--duration", "0.5", "--record", "--db", db});
            if (r.status != 0)
                qWarning("%s", r.err.constData());
            return QJsonDocument::fromJson(cli({"sessions", "show", "1", "--db", db, "--json"}).out).object().value("signals").toArray();
        };
        const QJsonArray english = signalsOf({}, QStringLiteral("en.posicast"));
        const QJsonArray german = signalsOf({"--lang", "de"}, QStringLiteral("de.posicast"));
        QVERIFY(english.size() >= 10);
        QCOMPARE(german, english);
        QStringList labels;
        for (const QJsonValue& v : english)
            labels << v.toObject().value("label").toString();
        QVERIFY2(labels.contains(QStringLiteral("tip_acceleration")) && labels.contains(QStringLiteral("shaped_reference"))
                     && labels.contains(QStringLiteral("shaft_angle_encoder")),
                 qPrintable(labels.join(QLatin1Char(','))));
    }

    void whatIf()
    {
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("lib.posicast"));
        Result r = cli({"run", "--rig", "arm", "--duration", "9", "--shaper", "off", "--record", "--db", db, "--json"});
        QVERIFY2(r.status == 0, r.err.constData());

        r = cli({"sessions", "whatif", "1", "--shaper", "zv", "--adaptive", "--record", "--db", db, "--json"});
        QVERIFY2(r.status == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.value("session").toInt(), 1);
        QCOMPARE(o.value("shaper").toString(), QStringLiteral("zv"));
        QCOMPARE(o.value("adaptive").toBool(), true);
        QCOMPARE(o.value("modes").toString(), QStringLiteral("model"));
        QCOMPARE(o.value("setPoints").toInt(), 3);   // the demonstration's steps at 0.5, 4.5 and 8.5 s
        QCOMPARE(o.value("recordedSession").toInt(), 2);
        const QJsonArray steps = o.value("steps").toArray();
        QCOMPARE(steps.size(), 3);
        for (const char* side : {"original", "whatIf"})
            for (const char* key : {"overshootPercent", "settlingTimeS", "residualRms", "residualAcceleration", "rmsAcceleration"})
                QVERIFY2(steps[1].toObject().value(side).toObject().contains(key), key);
        QVERIFY(steps[1].toObject().value("rmsRatio").toDouble() < 1.0);
        QVERIFY(o.value("rmsAcceleration").toObject().contains("ratio"));
        r = cli({"sessions", "list", "--search", "what-if", "--db", db, "--json"});
        QCOMPARE(QJsonDocument::fromJson(r.out).object().value("sessions").toArray().size(), 1);

        r = cli({"sessions", "whatif", "1", "--shaper", "zvd", "--no-adaptive", "--modes", "model", "--db", db});
        QVERIFY2(r.status == 0, r.err.constData());
        QVERIFY(r.out.contains("overshoot [%]"));

        // Bad usage: one line naming what was wrong, exit 2.
        r = cli({"sessions", "whatif", "1", "--shaper", "zz", "--db", db});
        QCOMPARE(r.status, 2);
        QVERIFY(r.err.contains("'zz'"));
        r = cli({"sessions", "whatif", "99", "--shaper", "zv", "--db", db});
        QCOMPARE(r.status, 2);
        QVERIFY(r.err.contains("no session 99"));
        r = cli({"sessions", "whatif", "abc", "--shaper", "zv", "--db", db});
        QCOMPARE(r.status, 2);
        QVERIFY(r.err.contains("'abc'"));
        r = cli({"sessions", "whatif", "1", "--db", db});
        QCOMPARE(r.status, 2);
        QVERIFY(r.err.contains("--shaper"));
        r = cli({"sessions", "whatif", "1", "--shaper", "off", "--adaptive", "--db", db});
        QCOMPARE(r.status, 2);
        r = cli({"sessions", "whatif", "1", "--shaper", "zv", "--modes", "guess", "--db", db});
        QCOMPARE(r.status, 2);
        QVERIFY(r.err.contains("'guess'"));
        // A session that names no rig file (written by the recorder test helper): refused, naming it.
        record(db.toStdString(), "no rig", 100);
        r = cli({"sessions", "whatif", "3", "--shaper", "zv", "--db", db});
        QCOMPARE(r.status, 2);
        QVERIFY(r.err.contains("session 3 does not record its rig file"));
    }

    // A sweep (an excitation) moves r every tick: no steps, the reason said in run and sessions show (text and
    // --json), the RMS acceleration kept; whatif refuses it. A stepwise run says "stepsNotMeasured": null.
    void anExcitationHasNoStepsAndSaysWhy()
    {
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("lib.posicast"));
        const QString experiment = dir.filePath(QStringLiteral("sweep.json"));
        QFile file(experiment);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(R"({"rig": "arm", "durationS": 5, "seed": 1, "reference": {"kind": "sweep", "initial": 0, "startS": 0.5,
                       "fromHz": 1, "toHz": 20, "durationS": 4, "amplitude": 0.05}})");
        file.close();
        Result r = cli({"run", "--rig", "arm", "--experiment", experiment, "--record", "--db", db, "--json"});
        QVERIFY2(r.status == 0, r.err.constData());
        const QJsonObject ran = QJsonDocument::fromJson(r.out).object();
        QVERIFY(ran.value("steps").isArray() && ran.value("steps").toArray().isEmpty());
        QCOMPARE(ran.value("stepsNotMeasured").toString(), QStringLiteral("sweep"));

        r = cli({"sessions", "show", "1", "--db", db, "--json"});
        QCOMPARE(r.status, 0);
        const QJsonObject metrics = QJsonDocument::fromJson(r.out).object().value("metrics").toObject();
        QVERIFY(metrics.value("steps").isArray() && metrics.value("steps").toArray().isEmpty());
        QCOMPARE(metrics.value("stepsNotMeasured").toString(), QStringLiteral("sweep"));

        // The recorded samples, summed here: r moved on most ticks (what a step per tick would have been),
        // and the RMS of acc is what both outputs kept.
        const QString csv = dir.filePath(QStringLiteral("sweep.csv"));
        QCOMPARE(cli({"sessions", "export", "1", "--db", db, "--format", "csv", "--out", csv}).status, 0);
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
        const QList<QByteArray> header = lines[0].split(',');
        const auto column = [&](const char* name) {
            for (qsizetype c = 0; c < header.size(); ++c)
                if (header[c].startsWith(QByteArray(name) + " ["))
                    return c;
            return qsizetype{-1};
        };
        const qsizetype rColumn = column("r"), accColumn = column("acc");
        QVERIFY(rColumn > 0 && accColumn > 0);
        double squares = 0.0, previous = 0.0;
        int moves = 0;
        for (qsizetype k = 1; k < lines.size(); ++k) {
            const QList<QByteArray> cells = lines[k].split(',');
            const double value = cells[rColumn].toDouble(), acc = cells[accColumn].toDouble();
            moves += k > 1 && value != previous;
            previous = value;
            squares += acc * acc;
        }
        QVERIFY2(moves > 1000, qPrintable(QString::number(moves)));   // 4 s of sweep at 500 Hz
        const double rms = std::sqrt(squares / static_cast<double>(lines.size() - 1));
        for (const QJsonObject& o : {ran, metrics})
            QVERIFY2(std::abs(o.value("rmsAcceleration").toDouble() - rms) < 1e-9 * rms,
                     qPrintable(QString::number(o.value("rmsAcceleration").toDouble(), 'g', 17)));

        r = cli({"sessions", "show", "1", "--db", db});
        QCOMPARE(r.status, 0);
        QVERIFY2(r.out.contains("No steps: the reference is an excitation (sweep)"), r.out.constData());
        QVERIFY(r.out.contains("posicast-cli identify --session 1 --db"));
        QVERIFY(r.out.contains("RMS acceleration over the session"));
        QVERIFY(!r.out.contains("overshoot 0.0 %"));

        r = cli({"sessions", "whatif", "1", "--shaper", "zv", "--db", db});
        QCOMPARE(r.status, 2);
        QVERIFY2(r.err.contains("excitation (sweep)") && r.err.contains("identify --session 1"), r.err.constData());
        QVERIFY(r.out.isEmpty());

        r = cli({"run", "--rig", "arm", "--duration", "3", "--json"});
        QCOMPARE(r.status, 0);
        const QJsonObject stepwise = QJsonDocument::fromJson(r.out).object();
        QVERIFY(stepwise.contains("stepsNotMeasured") && stepwise.value("stepsNotMeasured").isNull());
    }

    void badUsageAndBadFiles()
    {
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("lib.posicast"));
        record(db.toStdString(), "x", 10);
        Result r = cli({"sessions", "frobnicate", "--db", db});
        QCOMPARE(r.status, 2);
        QVERIFY(r.err.contains("frobnicate"));
        r = cli({"sessions", "show", "--db", db});
        QCOMPARE(r.status, 2);
        r = cli({"sessions", "export", "1", "--db", db, "--format", "xls", "--out", dir.filePath("x")});
        QCOMPARE(r.status, 2);
        QVERIFY(r.err.contains("xls"));
        r = cli({"sessions", "show", "99", "--db", db});
        QCOMPARE(r.status, 1);
        QVERIFY(r.err.contains("no session 99"));

        const QString text = dir.filePath(QStringLiteral("notes.txt"));
        QFile t(text);
        QVERIFY(t.open(QIODevice::WriteOnly));
        t.write(QByteArray("not a database\n").repeated(100));
        t.close();
        r = cli({"sessions", "list", "--db", text});
        QCOMPARE(r.status, 1);
        QVERIFY(r.err.contains("notes.txt"));
    }
};

QTEST_GUILESS_MAIN(TestCliSessions)
#include "tst_cli_sessions.moc"
