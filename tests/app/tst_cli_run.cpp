// posicast-cli run and modes as a user types them: the adaptive arm demo in JSON, the adaptive pendulum
// keeping its shaper, method names in any case, the pendulum's modes beside the paper's, a bad experiment
// file, values outside their ranges and a bad option (exit 2, one line naming them); a real-time run's
// timing (lateness percentiles, missed deadlines, the policy) and `latency`, the pacing loop alone.
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include "tests/common/processes.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <vector>

namespace {
using Result = posicast::test::CliResult;
Result run(const QStringList& args)
{
    return posicast::test::runCli(args, 120000);
}

// Runs posicast-cli with args (output discarded) and returns its peak resident set [KiB] (wait4's
// ru_maxrss of that child alone), -1 if it could not run or failed.
long peakResidentKiB(const QStringList& args)
{
    std::vector<QByteArray> storage{QByteArrayLiteral(POSICAST_CLI_PATH)};
    for (const QString& a : args)
        storage.push_back(a.toLocal8Bit());
    std::vector<char*> argv;
    for (QByteArray& a : storage)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    const int e = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (e != 0)
        return -1;
    int status = 0;
    rusage usage{};
    if (::wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
        return -1;
    return usage.ru_maxrss;
}
} // namespace

class TestCliRun : public QObject {
    Q_OBJECT
private slots:
    void adaptiveArmRunInJson()
    {
        const Result r = run({QStringLiteral("run"), QStringLiteral("--rig"), QStringLiteral("arm"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o[QStringLiteral("steps")].toArray().size(), 8);
        QVERIFY(o[QStringLiteral("adaptive")].toBool());
        const double t = o[QStringLiteral("estimates")].toObject()[QStringLiteral("T")].toDouble();
        QVERIFY2(std::abs(t - 0.248) < 0.02, qPrintable(r.out));   // the arm's half period (docs/rigs.md)
        QVERIFY(o[QStringLiteral("timing")].toObject()[QStringLiteral("realTimeMultiple")].toDouble() > 1.0);
    }
    // A rig named without an experiment runs its kind's demonstration: an unchanged copy of the built-in
    // pendulum file, under a name that does not say "pendulum", runs the pendulum's square wave.
    void aRigFileRunsItsKindsExperiment()
    {
        QTemporaryDir dir;
        const QString copy = dir.filePath(QStringLiteral("bench3.json"));
        QVERIFY(QFile::copy(QStringLiteral(POSICAST_SOURCE_DIR "/resources/rigs/pendulum.json"), copy));
        const Result r = run({QStringLiteral("run"), QStringLiteral("--rig"), copy, QStringLiteral("--duration"), QStringLiteral("1"),
                              QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o[QStringLiteral("experiment")].toString(), QStringLiteral("builtin:pendulum-square-zvd"));
    }
    void adaptivePendulumKeepsItsShaper()
    {
        // Adaptive ZVD on the pendulum: the estimate sits at zeta_max, the 27-impulse ZVD is held and the
        // payload steps as with the fixed shaper (0 % overshoot, 2.48 s settling; docs/adaptive.md),
        // where unshaped it overshoots by about 65 %.
        const Result r = run({QStringLiteral("run"), QStringLiteral("--rig"), QStringLiteral("pendulum"),
                              QStringLiteral("--adaptive"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        const QJsonArray steps = o[QStringLiteral("steps")].toArray();
        QCOMPARE(steps.size(), 4);
        for (const QJsonValue& step : steps) {
            QVERIFY2(step[QStringLiteral("overshootPercent")].toDouble() < 1.0, qPrintable(r.out));
            QVERIFY2(std::abs(step[QStringLiteral("settlingTimeS")].toDouble() - 2.48) < 0.05, qPrintable(r.out));
        }
        const QJsonObject estimates = o[QStringLiteral("estimates")].toObject();
        QVERIFY(estimates[QStringLiteral("shaperHeldTicks")].toDouble() > 0.0);
        QCOMPARE(estimates[QStringLiteral("shaperRefusedTicks")].toDouble(), 0.0);
    }
    void aRunsMemoryDoesNotGrowWithItsLength()
    {
        // 50 s and 1000 s of the adaptive arm (500 Hz, as fast as the machine goes): 475 000 more ticks. A run
        // that kept 48 B a tick of estimates would need 22 MB more; the metrics are online, so the peak
        // resident set is the same to what allocator and page-cache noise make of it.
        const auto args = [](const char* seconds) {
            return QStringList{QStringLiteral("run"), QStringLiteral("--rig"), QStringLiteral("arm"), QStringLiteral("--duration"),
                               QLatin1String(seconds), QStringLiteral("--json")};
        };
        const long shortRun = peakResidentKiB(args("50")), longRun = peakResidentKiB(args("1000"));
        qInfo("peak resident set: 50 s run %ld KiB, 1000 s run %ld KiB", shortRun, longRun);
        QVERIFY(shortRun > 0 && longRun > 0);
        QVERIFY2(longRun - shortRun < 4 * 1024, qPrintable(QStringLiteral("%1 KiB more").arg(longRun - shortRun)));
    }

    void methodNamesInAnyCase()
    {
        // The registry's names, case-insensitive in every command; --json writes them in lower case.
        const Result shaped = run({QStringLiteral("run"), QStringLiteral("--rig"), QStringLiteral("arm"),
                                   QStringLiteral("--shaper"), QStringLiteral("ZVD"), QStringLiteral("--duration"),
                                   QStringLiteral("2"), QStringLiteral("--json")});
        QCOMPARE(shaped.exitCode, 0);
        QCOMPARE(QJsonDocument::fromJson(shaped.out.toUtf8()).object()[QStringLiteral("shaper")].toString(),
                 QStringLiteral("zvd"));
        const Result designed = run({QStringLiteral("shaper"), QStringLiteral("--method"), QStringLiteral("ZVD"),
                                     QStringLiteral("--mode"), QStringLiteral("12,0.05"), QStringLiteral("--json")});
        QCOMPARE(designed.exitCode, 0);
        QCOMPARE(QJsonDocument::fromJson(designed.out.toUtf8()).object()[QStringLiteral("impulses")].toArray().size(), 3);
        const Result ei = run({QStringLiteral("sensitivity"), QStringLiteral("--method"), QStringLiteral("Ei"),
                               QStringLiteral("--mode"), QStringLiteral("12,0.05"), QStringLiteral("--json")});
        QCOMPARE(ei.exitCode, 0);
        const Result poleZero = run({QStringLiteral("shaper"), QStringLiteral("--method"), QStringLiteral("PZ"),
                                     QStringLiteral("--mode"), QStringLiteral("12,0.05")});
        QCOMPARE(poleZero.exitCode, 2);
        QVERIFY2(poleZero.err.contains(QStringLiteral("not an impulse shaper")), qPrintable(poleZero.err));
    }

    // --realtime: every tick's lateness is measured; the ticks and the skipped deadlines fill the wall
    // time on the 1 ms grid; the policy says what the worker got.
    void realTimeRunReportsItsTiming()
    {
        const Result r = run({QStringLiteral("run"), QStringLiteral("--rig"), QStringLiteral("pendulum"), QStringLiteral("--realtime"),
                              QStringLiteral("--duration"), QStringLiteral("2"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject t = QJsonDocument::fromJson(r.out.toUtf8()).object()[QStringLiteral("timing")].toObject();
        QCOMPARE(t[QStringLiteral("ticks")].toInt(), 2000);
        const QJsonObject lateness = t[QStringLiteral("lateness")].toObject();
        QCOMPARE(lateness[QStringLiteral("count")].toInt(), 2000);
        const double p50 = lateness[QStringLiteral("p50S")].toDouble(), p99 = lateness[QStringLiteral("p99S")].toDouble();
        const double p999 = lateness[QStringLiteral("p999S")].toDouble(), max = lateness[QStringLiteral("maxS")].toDouble();
        QVERIFY(0.0 <= p50 && p50 <= p99 && p99 <= p999 && p999 <= max);
        QVERIFY(t[QStringLiteral("policy")].toString().startsWith(QLatin1String("SCHED_")));
        const int missed = t[QStringLiteral("missedDeadlines")].toInt(), skipped = t[QStringLiteral("skippedTicks")].toInt();
        QVERIFY(missed <= skipped);
        // A miss means a wake-up at least one period late, so the maximum lateness says whether there were any.
        QCOMPARE(missed > 0, max >= 1e-3);
        const double grid = (2000 + skipped) * 1e-3;
        const double wall = t[QStringLiteral("wallTimeS")].toDouble();
        QVERIFY2(wall >= grid - 1e-3 && wall <= grid + 0.05, qPrintable(r.out));
    }

    void latencyMeasuresThePacingLoopAlone()
    {
        const Result r = run({QStringLiteral("latency"), QStringLiteral("--rate"), QStringLiteral("500"), QStringLiteral("--duration"),
                              QStringLiteral("1"), QStringLiteral("--policy"), QStringLiteral("other"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QVERIFY(o[QStringLiteral("policy")].toString().startsWith(QLatin1String("SCHED_OTHER")));
        // 500 deadlines in 1 s: each either woke a tick or was skipped by a late one.
        QCOMPARE(o[QStringLiteral("wakeups")].toInt() + o[QStringLiteral("skippedTicks")].toInt(), 500);
        QCOMPARE(o[QStringLiteral("lateness")].toObject()[QStringLiteral("count")].toInt(), o[QStringLiteral("wakeups")].toInt());
        int histogram = 0;
        for (const QJsonValue& bin : o[QStringLiteral("histogram")].toArray())
            histogram += bin.toObject()[QStringLiteral("count")].toInt();
        QCOMPARE(histogram, o[QStringLiteral("wakeups")].toInt());
        const Result bad = run({QStringLiteral("latency"), QStringLiteral("--priority"), QStringLiteral("120")});
        QCOMPARE(bad.exitCode, 2);
        QVERIFY(bad.err.contains(QStringLiteral("120")));
    }

    void humanOutputListsSteps()
    {
        const Result r = run({QStringLiteral("run"), QStringLiteral("--rig"), QStringLiteral("pendulum"),
                              QStringLiteral("--duration"), QStringLiteral("30")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains(QStringLiteral("shaper zvd")) && r.out.contains(QStringLiteral("Timing:")), qPrintable(r.out));
    }
    void pendulumModesBesideThePapers()
    {
        const Result r = run({QStringLiteral("modes"), QStringLiteral("--rig"), QStringLiteral("pendulum"),
                              QStringLiteral("--method"), QStringLiteral("zvd"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o[QStringLiteral("computed")].toArray().size(), 3);
        QCOMPARE(o[QStringLiteral("paper")].toArray()[0].toObject()[QStringLiteral("naturalFrequency")].toDouble(), 2.83);
        QCOMPARE(o[QStringLiteral("shaper")].toObject()[QStringLiteral("impulses")].toArray().size(), 27);
    }
    void badExperimentFileExitsTwoNamingFileAndKey()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("exp.json"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"durationS": 5, "shaper": {"method": "zv", "modes": [{"naturalFrequency": 3, "damping": 1.5}]}})");
        f.close();
        const Result r = run({QStringLiteral("run"), QStringLiteral("--experiment"), path});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(path + QStringLiteral(": shaper.modes[0].damping: 1.5 is outside [0, 1)")), qPrintable(r.err));
        QCOMPARE(r.err.count(QLatin1Char('\n')), 1);
    }
    // Files that would have run with nonsense: an empty experiment, a 1 GHz rig, a reference of 1e308.
    void filesOutsideTheirRangesExitTwo_data()
    {
        QTest::addColumn<QString>("option");
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("named");
        QTest::newRow("empty experiment") << QStringLiteral("--experiment") << QByteArray("{}") << QStringLiteral(": reference: missing");
        QTest::newRow("1 GHz rig") << QStringLiteral("--rig") << QByteArray(R"({"rig": "arm", "parameters": {"sampleRateHz": 1e9}})")
                                   << QStringLiteral(": parameters.sampleRateHz: 1e+09 is outside [10, 10000] Hz");
        QTest::newRow("reference 1e308") << QStringLiteral("--experiment")
                                         << QByteArray(R"({"reference": {"kind": "knob", "initial": 1e308}})")
                                         << QStringLiteral(": reference.initial: 1e+308 is outside [-1000, 1000] m or rad");
        QTest::newRow("gravity 1e308") << QStringLiteral("--rig") << QByteArray(R"({"rig": "pendulum", "parameters": {"gravity": 1e308}})")
                                       << QStringLiteral(": parameters.gravity: 1e+308 is outside [0.1, 30] m/s²");
    }
    void filesOutsideTheirRangesExitTwo()
    {
        QFETCH(QString, option);
        QFETCH(QByteArray, json);
        QFETCH(QString, named);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("file.json"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(json);
        f.close();
        // A refusal creates and changes nothing: no library for --record, the file as it was.
        const QString db = dir.filePath(QStringLiteral("lib.posicast"));
        const Result r = run({QStringLiteral("run"), option, path, QStringLiteral("--duration"), QStringLiteral("1"),
                              QStringLiteral("--record"), QStringLiteral("--db"), db});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.startsWith(QStringLiteral("posicast-cli run: ") + path + named), qPrintable(r.err));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{QStringLiteral("file.json")});
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256),
                 QCryptographicHash::hash(json, QCryptographicHash::Sha256));
    }
    void badOptionValueExitsTwo()
    {
        const Result r = run({QStringLiteral("run"), QStringLiteral("--shaper"), QStringLiteral("zvx")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains(QStringLiteral("'zvx'")));
        const Result m = run({QStringLiteral("run"), QStringLiteral("--mode"), QStringLiteral("3")});
        QCOMPARE(m.exitCode, 2);
        QVERIFY(m.err.contains(QStringLiteral("WN,ZETA")));
        const Result d = run({QStringLiteral("run"), QStringLiteral("--duration"), QStringLiteral("1e7")});
        QCOMPARE(d.exitCode, 2);
        QVERIFY2(d.err.contains(QStringLiteral("--duration: 1e+07 is outside [0.001, 86400] s")), qPrintable(d.err));
        // --modes is checked whether or not a shaper is designed from it
        const Result s = run({QStringLiteral("modes"), QStringLiteral("--modes"), QStringLiteral("foo")});
        QCOMPARE(s.exitCode, 2);
        QVERIFY2(s.err.contains(QStringLiteral("--modes: 'foo' is not model or paper")), qPrintable(s.err));
    }
};

QTEST_GUILESS_MAIN(TestCliRun)
#include "tst_cli_run.moc"
