// Bad input to posicast-cli, one table: each case exits with the expected status and one line on stderr
// naming what was wrong (the flag or the file and key, the value, the allowed range), in bounded time, and
// leaves the folder it runs in exactly as it was: every file there (the inputs, an old export, a library
// folder) is hashed before and after, and no file appears (a read never creates a library).
#include "tests/common/processes.hpp"

#include <QCryptographicHash>
#include <QDir>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <functional>

namespace {
// Every file under folder (hidden ones too, recursively), by relative path, with the hash of its bytes.
QMap<QString, QByteArray> snapshot(const QString& folder)
{
    QMap<QString, QByteArray> files;
    QDirIterator it(folder, QDir::Files | QDir::Hidden | QDir::System, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        QFile f(path);
        files.insert(QDir(folder).relativeFilePath(path),
                     f.open(QIODevice::ReadOnly) ? QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256)
                                                 : QByteArrayLiteral("unreadable"));
    }
    return files;
}

QByteArray readFile(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot read %s", qPrintable(path));
    return f.readAll();
}

// A built-in file (resources/) with one change made to its JSON.
QByteArray changed(const char* resource, const std::function<void(QJsonObject&)>& change)
{
    QJsonObject o = QJsonDocument::fromJson(readFile(QStringLiteral(POSICAST_SOURCE_DIR "/resources/") +
                                                     QLatin1String(resource))).object();
    change(o);
    return QJsonDocument(o).toJson();
}

QByteArray pendulumDesign(const std::function<void(QJsonObject&)>& change)
{
    return changed("qft/pendulum.json", change);
}
} // namespace

class TestCliBadInput : public QObject {
    Q_OBJECT
private slots:
    void refusedWithOneLineAndNothingWritten_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QByteArray>("input"); // written to in.json before the run (none if empty)
        QTest::addColumn<int>("status");
        QTest::addColumn<QString>("expected");

        // Flags.
        QTest::newRow("shaper --mode 1e-308,0.1") << QStringList{"shaper", "--method", "zv", "--mode", "1e-308,0.1"}
                                                 << QByteArray() << 2
                                                 << "--mode: '1e-308,0.1': omega_n: 1e-308 is outside [0.01, 100000] rad/s";
        QTest::newRow("shaper --mode with zeta 1.5") << QStringList{"shaper", "--method", "zv", "--mode", "3,1.5"}
                                                     << QByteArray() << 2 << "zeta: 1.5 is outside [0, 1)";
        QTest::newRow("modes --modes foo") << QStringList{"modes", "--modes", "foo"} << QByteArray() << 2
                                           << "--modes: 'foo' is not model or paper";
        QTest::newRow("run --duration 1e7") << QStringList{"run", "--duration", "1e7"} << QByteArray() << 2
                                            << "--duration: 1e+07 is outside [0.001, 86400] s";
        QTest::newRow("run --db without --record") << QStringList{"run", "--duration", "0.1", "--db", "new.posicast"}
                                                   << QByteArray() << 2 << "give --record too";
        QTest::newRow("run --record --db a folder")
            << QStringList{"run", "--duration", "0.1", "--record", "--db", "folder"} << QByteArray() << 1 << "is a folder";
        QTest::newRow("posicast-cli --bogus") << QStringList{"--bogus"} << QByteArray() << 2 << "unknown option '--bogus'";
        QTest::newRow("--lang without a value") << QStringList{"--lang"} << QByteArray() << 2 << "--lang needs a language code";
        QTest::newRow("sessions list --lang without a value")
            << QStringList{"sessions", "list", "--db", "typo.sqlite", "--lang"} << QByteArray() << 2
            << "--lang needs a language code";
        QTest::newRow("sessions show -1") << QStringList{"sessions", "show", "-1", "--db", "typo.sqlite"} << QByteArray()
                                          << 2 << "'-1' is not a session id";
        QTest::newRow("sessions list --db a folder") << QStringList{"sessions", "list", "--db", "folder"} << QByteArray()
                                                     << 1 << "'folder' is a folder, not a session library";
        for (const char* command : {"list", "delete", "show", "verify", "export"}) {
            QStringList args{"sessions", QString::fromLatin1(command)};
            if (args[1] == QLatin1String("delete") || args[1] == QLatin1String("show"))
                args << "1";
            if (args[1] == QLatin1String("export"))
                args << "1" << "--format" << "csv" << "--out" << "old.csv";
            QTest::newRow(qPrintable(QStringLiteral("sessions %1 --db typo.sqlite").arg(QLatin1String(command))))
                << (args << "--db" << "typo.sqlite") << QByteArray() << 1 << "there is no session library at 'typo.sqlite'";
        }

        // Rig and experiment files: the file, the key, the value and its range (or the inputs of the
        // derived check that failed); --record --db is given so that a library created too early shows.
        const auto runWith = [](const char* option) {
            return QStringList{"run", QString::fromLatin1(option), "in.json", "--duration", "1", "--record", "--db", "new.posicast"};
        };
        QTest::newRow("--experiment {}") << runWith("--experiment") << QByteArray("{}") << 2
                                         << "in.json: reference: missing";
        QTest::newRow("rig sampleRateHz 1e9")
            << runWith("--rig") << QByteArray(R"({"rig": "arm", "parameters": {"sampleRateHz": 1e9}})")
            << 2 << "in.json: parameters.sampleRateHz: 1e+09 is outside [10, 10000] Hz";
        QTest::newRow("rig hubFrictionNmS 1e308")
            << runWith("--rig") << changed("rigs/arm.json", [](QJsonObject& o) {
                   QJsonObject p = o[QStringLiteral("parameters")].toObject();
                   p[QStringLiteral("hubFrictionNmS")] = 1e308;
                   o[QStringLiteral("parameters")] = p;
               })
            << 2 << "in.json: parameters.hubFrictionNmS: 1e+308 is outside [0, 10] N·m·s";
        QTest::newRow("rig gravity 1e308")
            << runWith("--rig") << QByteArray(R"({"rig": "pendulum", "parameters": {"gravity": 1e308}})")
            << 2 << "in.json: parameters.gravity: 1e+308 is outside [0.1, 30] m/s²";
        QTest::newRow("rig whose controller -1 makes the loop unstable")
            << runWith("--rig")
            << QByteArray(R"({"rig": "pendulum", "controller": {"numerator": [-1], "denominator": [1]}})") << 2
            << "in.json: controller: the closed loop with this controller is unstable";
        QTest::newRow("experiment reference.initial 1e308")
            << runWith("--experiment")
            << QByteArray(R"({"reference": {"kind": "knob", "initial": 1e308}})") << 2
            << "in.json: reference.initial: 1e+308 is outside [-1000, 1000] m or rad";
        QTest::newRow("experiment adaptive.memoryS 0")
            << runWith("--experiment")
            << QByteArray(R"({"reference": {"kind": "knob"}, "adaptive": {"enabled": true, "memoryS": 0}})") << 2
            << "in.json: adaptive.memoryS: 0 is outside [0.01, 3600] s";
        // An excitation the rig cannot take: a swing over its limit (the arm's 0.5 rad), a band above its
        // Nyquist rate (the arm samples at 500 Hz); both need the rig, so they name it.
        QTest::newRow("experiment sweep amplitude over the arm's limit")
            << runWith("--experiment")
            << QByteArray(R"({"reference": {"kind": "sweep", "fromHz": 1, "toHz": 20, "durationS": 10, "amplitude": 0.6}})") << 2
            << "in.json on rig arm: reference.amplitude: 0.6 is above the rig's excitation limit 0.5";
        QTest::newRow("experiment pulses above the arm's Nyquist rate")
            << runWith("--experiment")
            << QByteArray(R"({"reference": {"kind": "pulses", "fromHz": 1, "toHz": 300, "durationS": 10, "amplitude": 0.1}})") << 2
            << "in.json on rig arm: reference.toHz: 300 Hz must lie below half the rig's sample rate (250 Hz of 500 Hz)";

        // QFT designs: bounded work (phase step, plants per template), strict types and keys.
        const QStringList bounds{"qft", "bounds", "--design", "in.json"};
        QTest::newRow("qft bounds phaseStepDeg 1e-6")
            << bounds << pendulumDesign([](QJsonObject& o) { o[QStringLiteral("phaseStepDeg")] = 1e-6; }) << 2
            << "in.json: phaseStepDeg: 1e-06 is outside [0.1, 10] deg";
        QTest::newRow("qft bounds phaseStepDeg 1e-308")
            << bounds << pendulumDesign([](QJsonObject& o) { o[QStringLiteral("phaseStepDeg")] = 1e-308; }) << 2
            << "in.json: phaseStepDeg: 1e-308 is outside [0.1, 10] deg";
        QTest::newRow("qft bounds interior with 100 points per parameter")
            << bounds << pendulumDesign([](QJsonObject& o) {
                   o[QStringLiteral("sampling")] = QJsonObject{{"pointsPerParameter", 100}, {"interior", true}};
               })
            << 2 << "in.json: sampling: 100 points on each of 2 parameters with the interior give 10000 plants, more than 2000";
        QTest::newRow("qft bounds interior \"yes\"")
            << bounds << pendulumDesign([](QJsonObject& o) {
                   o[QStringLiteral("sampling")] = QJsonObject{{"pointsPerParameter", 5}, {"interior", "yes"}};
               })
            << 2 << "in.json: sampling.interior: must be true or false, not text";
        QTest::newRow("qft bounds unknown key in a tracking spec")
            << bounds << pendulumDesign([](QJsonObject& o) {
                   QJsonArray specs = o[QStringLiteral("specs")].toArray();
                   for (qsizetype i = 0; i < specs.size(); ++i) {
                       QJsonObject s = specs[i].toObject();
                       if (s[QStringLiteral("kind")] == QLatin1String("tracking")) {
                           s[QStringLiteral("bogus")] = 1;
                           specs[i] = s;
                       }
                   }
                   o[QStringLiteral("specs")] = specs;
               })
            << 2 << "in.json: specs[2].bogus: unknown key";

        // Second pass: every value checked where it enters, with its range, naming the key or option.
        QTest::newRow("rig with an unstable prefilter [-1, 6.069]")
            << runWith("--rig") << changed("rigs/pendulum.json", [](QJsonObject& o) {
                   o[QStringLiteral("prefilter")] = QJsonObject{{"numerator", QJsonArray{6.0688}}, {"denominator", QJsonArray{-1, 6.069}}};
               })
            << 2 << "in.json: prefilter.denominator: [-1, 6.069] has a pole at 6.069 + 0i rad/s: F must be stable";
        QTest::newRow("rig with a prefilter numerator 1e308")
            << runWith("--rig") << changed("rigs/pendulum.json", [](QJsonObject& o) {
                   o[QStringLiteral("prefilter")] = QJsonObject{{"numerator", QJsonArray{1e308}}, {"denominator", QJsonArray{1, 6.069}}};
               })
            << 2 << "in.json: prefilter.numerator[0]: 1e+308 is outside [-1e+12, 1e+12]";
        QTest::newRow("robust on a rig with an uncertain max 1e308")
            << QStringList{"robust", "--rig", "in.json", "--samples", "10"} << changed("rigs/pendulum.json", [](QJsonObject& o) {
                   QJsonArray u = o[QStringLiteral("uncertain")].toArray();
                   QJsonObject first = u[0].toObject();
                   first[QStringLiteral("max")] = 1e308;
                   u[0] = first;
                   o[QStringLiteral("uncertain")] = u;
               })
            << 2 << "in.json: uncertain[0].max: 1e+308 is outside [0.001, 100] kg";
        QTest::newRow("experiment with \"rig\": \"\"")
            << runWith("--experiment") << QByteArray(R"({"rig": "", "reference": {"kind": "knob"}})") << 2 << "in.json: rig: is empty";
        QTest::newRow("qft plant mass range with min -1")
            << bounds << pendulumDesign([](QJsonObject& o) {
                   QJsonObject plant = o[QStringLiteral("plant")].toObject();
                   QJsonArray parameters = plant[QStringLiteral("parameters")].toArray();
                   QJsonObject mass = parameters[0].toObject();
                   mass[QStringLiteral("min")] = -1;
                   parameters[0] = mass;
                   plant[QStringLiteral("parameters")] = parameters;
                   o[QStringLiteral("plant")] = plant;
               })
            << 2 << "in.json: plant: parameter 'M' at its min -1: the denominator's leading coefficient 'M' is -1";
        QTest::newRow("qft prefilter with an integrator")
            << bounds << pendulumDesign([](QJsonObject& o) {
                   QJsonArray f = o[QStringLiteral("prefilter")].toArray();
                   f.append(QJsonObject{{"type", "integrator"}});
                   o[QStringLiteral("prefilter")] = f;
               })
            << 2 << "in.json: prefilter: element 2 is an integrator: F must be stable";
        QTest::newRow("qft controller with an undamped pole pair")
            << bounds << pendulumDesign([](QJsonObject& o) {
                   QJsonArray g = o[QStringLiteral("controller")].toArray();
                   g.append(QJsonObject{{"type", "complexPole"}, {"omega", 10}, {"zeta", 0}});
                   o[QStringLiteral("controller")] = g;
               })
            << 2 << "in.json: controller[4]: complexPole: damping: 0 is outside (0, 100]";
        QTest::newRow("qft bounds --every 3e9")
            << QStringList{"qft", "bounds", "--design", "builtin:pendulum", "--every", "3e9"} << QByteArray() << 2
            << "--every: 3e+09 is outside [1, 360] deg";
        QTest::newRow("robust --method zv:99") << QStringList{"robust", "--method", "zv:99"} << QByteArray() << 2
                                               << "--method zv:99: 99 is outside [1, 4] modes";
        QTest::newRow("robust --method zvd:4 on the pendulum's 3 modes")
            << QStringList{"robust", "--method", "zvd:4"} << QByteArray() << 2 << "--method zvd:4: the rig has 3 nominal modes";
        QTest::newRow("robust --seed -1") << QStringList{"robust", "--seed", "-1"} << QByteArray() << 2
                                          << "--seed: -1 is outside [0, 1e+09]";
        QTest::newRow("robust --samples -1") << QStringList{"robust", "--samples", "-1"} << QByteArray() << 2
                                             << "--samples: -1 is outside [1, 100000] samples";
        QTest::newRow("calibrate --seed -1") << QStringList{"calibrate", "--seed", "-1"} << QByteArray() << 2
                                             << "--seed: -1 is outside [0, 1e+09]";
        QTest::newRow("run --seed 3e9") << QStringList{"run", "--seed", "3e9"} << QByteArray() << 2
                                        << "--seed: 3e+09 is outside [0, 1e+09]";
        QTest::newRow("identify --rate -5") << QStringList{"identify", "--csv", "old.csv", "--rate", "-5"} << QByteArray() << 2
                                            << "--rate: -5 is outside [0.001, 100000] Hz";
        QTest::newRow("identify --rate 1e308") << QStringList{"identify", "--csv", "old.csv", "--rate", "1e308"} << QByteArray()
                                               << 2 << "--rate: 1e+308 is outside [0.001, 100000] Hz";
        QTest::newRow("identify --session -1") << QStringList{"identify", "--session", "-1", "--db", "typo.sqlite"} << QByteArray()
                                               << 2 << "--session: -1 is outside [1, 1e+09]";
        QTest::newRow("identify --session with --rate nan")
            << QStringList{"identify", "--session", "1", "--db", "typo.sqlite", "--rate", "nan"} << QByteArray() << 2
            << "--rate is the sample rate of a CSV file";
        QTest::newRow("calibrate --to above 0.45 of the arm's 500 Hz")
            << QStringList{"calibrate", "--to", "300"} << QByteArray() << 2 << "--to: 300 Hz is above 225 Hz, 0.45 of the sample rate (500 Hz)";
        QTest::newRow("run --experiment ''") << QStringList{"run", "--experiment", ""} << QByteArray() << 2
                                             << "--experiment: the value is empty";
        QTest::newRow("run --frames ''") << QStringList{"run", "--duration", "1", "--frames", ""} << QByteArray() << 2
                                         << "--frames: the value is empty";
        QTest::newRow("run --frames a folder") << QStringList{"run", "--duration", "1", "--frames", "folder"} << QByteArray() << 2
                                               << "--frames: 'folder' is a folder; give a file name";
        QTest::newRow("qft bounds --design ''") << QStringList{"qft", "bounds", "--design", ""} << QByteArray() << 2
                                                << "posicast-cli qft: --design: the value is empty";
        QTest::newRow("qft --design x") << QStringList{"qft", "--design", "builtin:pendulum"} << QByteArray() << 2
                                        << "say what to do: bounds, check, prefilter or shape";
        QTest::newRow("lab init --server ''") << QStringList{"lab", "init", "--server", ""} << QByteArray() << 2
                                              << "--server: the value is empty";
        QTest::newRow("sessions export --server ''")
            << QStringList{"sessions", "export", "1", "--server", "", "--format", "csv", "--out", "x.csv"} << QByteArray() << 2
            << "--server: the value is empty";
        QTest::newRow("sessions without an action") << QStringList{"sessions", "--db", "typo.sqlite"} << QByteArray() << 2
                                                    << "sessions: say what to do: list, show, export, delete, verify or whatif";
        QTest::newRow("--lang xx") << QStringList{"--lang", "xx", "--version"} << QByteArray() << 2
                                   << "--lang xx: no such language here (en, de)";
        QTest::newRow("--lang ''") << QStringList{"--lang", "", "--version"} << QByteArray() << 2 << "--lang needs a language code";
        QTest::newRow("--version extra") << QStringList{"--version", "extra"} << QByteArray() << 2
                                         << "--version takes no argument ('extra')";
        QTest::newRow("run --rig /dev/zero") << QStringList{"run", "--rig", "/dev/zero"} << QByteArray() << 2
                                             << "/dev/zero: larger than 64 MB, more than a rig, experiment or design file holds";
        QTest::newRow("--check without a command") << QStringList{"--check"} << QByteArray() << 2 << "--check needs a command";
    }
    void refusedWithOneLineAndNothingWritten()
    {
        QFETCH(QStringList, args);
        QFETCH(QByteArray, input);
        QFETCH(int, status);
        QFETCH(QString, expected);
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("folder")));
        const auto write = [&](const QString& name, const QByteArray& bytes) {
            QFile f(dir.filePath(name));
            QVERIFY(f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size());
        };
        write(QStringLiteral("old.csv"), "the previous export\n");
        write(QStringLiteral("folder/note.txt"), "a file in the folder given as a library\n");
        if (!input.isEmpty())
            write(QStringLiteral("in.json"), input);
        const auto before = snapshot(dir.path());

        QProcess cli;
        cli.setWorkingDirectory(dir.path()); // relative names land here, where the snapshot looks
        QElapsedTimer clock;
        clock.start();
        cli.start(QStringLiteral(POSICAST_CLI_PATH), args);
        const bool finished = cli.waitForFinished(60000);
        if (!finished)
            posicast::test::stopProcess(cli);
        QVERIFY2(finished, qPrintable(QStringLiteral("still running after %1 s").arg(clock.elapsed() / 1000)));
        const QString err = QString::fromUtf8(cli.readAllStandardError()).trimmed();
        QCOMPARE(cli.exitStatus(), QProcess::NormalExit);
        QVERIFY2(cli.exitCode() == status, qPrintable(QStringLiteral("exit %1: ").arg(cli.exitCode()) + err));
        QVERIFY2(err.contains(expected), qPrintable(err));
        QVERIFY2(!err.contains(QLatin1Char('\n')), qPrintable(err));
        QVERIFY2(cli.readAllStandardOutput().isEmpty(), "a refusal prints nothing on stdout");
        QCOMPARE(snapshot(dir.path()), before); // nothing created, changed or truncated
    }
};

QTEST_GUILESS_MAIN(TestCliBadInput)
#include "tst_cli_bad_input.moc"
