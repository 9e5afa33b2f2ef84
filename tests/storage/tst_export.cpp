// Export of a recorded session: CSV with a header of names and units and every sample exact; a level-5
// MAT-file parsed here element by element (independently of the writer) and, where Debian's scipy is
// installed, read back by scipy.io.loadmat (tests/storage/data/check_mat.py).
#include "core/storage/export.hpp"
#include "tests/storage/mat_reader.hpp"
#include "tests/storage/recording_fixture.hpp"

#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cstring>
#include <map>
#include <sstream>

using namespace posicast;
using namespace posicast::storage;
namespace fx = posicast::storage::testing;
using posicast::storage::testing::parseMat;

namespace {
constexpr std::uint64_t kFirst = 5, kCount = 300;

std::int64_t recordSession(const std::string& path)
{
    return fx::recordFrames(path, fx::armSession(""), kCount,
                            {{10, event_kind::kShaperToggled, R"({"on":true})"},
                             {200, event_kind::kNote, R"({"text":"payload swapped"})"}},
                            kFirst);
}

} // namespace

class TestExport : public QObject {
    Q_OBJECT
private slots:
    void csvHasUnitsAndExactSamples()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath("lib.posicast").toStdString();
        const SessionReader reader(path, recordSession(path));
        std::ostringstream out;
        exportCsv(reader, out);
        std::istringstream in(out.str());
        std::string line;
        std::getline(in, line);
        QCOMPARE(QString::fromStdString(line),
                 QStringLiteral("tick,t [s],r [rad],r_shaped [rad],u [V],y [rad],acc [g],acc_desired [g],A [],"
                                "B [s],wn [rad/s],zeta [],T [s],K1 [],motor_current [A],flags []"));
        std::uint64_t tick = kFirst;
        while (std::getline(in, line)) {
            const QStringList cells = QString::fromStdString(line).split(QLatin1Char(','));
            QCOMPARE(cells.size(), 2 + static_cast<qsizetype>(fx::kChannels) + 1);
            QCOMPARE(cells[0].toULongLong(), tick);
            QCOMPARE(cells[1].toDouble(), static_cast<double>(tick) / 1000.0);
            for (std::size_t c = 0; c < fx::kChannels; ++c)
                QCOMPARE(cells[2 + static_cast<qsizetype>(c)].toDouble(), fx::value(tick, c)); // 17 digits: exact
            QCOMPARE(cells.last().toDouble(), static_cast<double>(fx::flags(tick)));
            ++tick;
        }
        QCOMPARE(tick, kFirst + kCount);
    }

    void matFileParsesBack()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath("lib.posicast").toStdString();
        const SessionReader reader(path, recordSession(path));
        const QString matPath = dir.filePath("session.mat");
        exportMat(reader, matPath.toStdString());
        QFile f(matPath);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const auto vars = parseMat(f.readAll());
        QVERIFY2(!vars.empty(), "not a well-formed level-5 MAT-file");
        QCOMPARE(vars.at("tick").rows, kCount);
        QCOMPARE(vars.at("tick").cols, 1u);
        QCOMPARE(vars.at("tick").arrayClass, 6u); // mxDOUBLE_CLASS
        QCOMPARE(vars.at("tick").values.front(), static_cast<double>(kFirst));
        QCOMPARE(vars.at("t").values.back(), static_cast<double>(kFirst + kCount - 1) / 1000.0);
        const auto& acc = vars.at("acc").values;
        QCOMPARE(acc.size(), kCount);
        for (std::uint64_t i = 0; i < kCount; ++i)
            QCOMPARE(acc[i], fx::value(kFirst + i, 4));
        QVERIFY(vars.count("acc_desired") == 1 && vars.count("motor_current") == 1 && vars.count("flags") == 1);
        QCOMPARE(vars.at("sample_rate_hz").values, std::vector<double>{1000.0});
        QCOMPARE(vars.at("units").arrayClass, 4u); // mxCHAR_CLASS
        QVERIFY(QString::fromStdU16String(vars.at("units").text).contains(QStringLiteral("wn [rad/s]")));
        QCOMPARE(vars.at("event_tick").values, (std::vector<double>{10.0, 200.0}));
        QVERIFY(QString::fromStdU16String(vars.at("event_text").text).contains(QStringLiteral("payload swapped")));
    }

    void scipyReadsTheMatFile()
    {
        QProcess probe;
        probe.start(QStringLiteral("/usr/bin/python3"), {QStringLiteral("-c"), QStringLiteral("import scipy.io")});
        if (!probe.waitForFinished(20000) || probe.exitCode() != 0)
            QSKIP("Debian's python3-scipy is not installed; the MAT-file is still checked by matFileParsesBack");
        QTemporaryDir dir;
        const std::string path = dir.filePath("lib.posicast").toStdString();
        const SessionReader reader(path, recordSession(path));
        const QString matPath = dir.filePath("session.mat");
        exportMat(reader, matPath.toStdString());
        QProcess check;
        check.start(QStringLiteral("/usr/bin/python3"),
                    {QStringLiteral(POSICAST_TEST_DATA_DIR "/check_mat.py"), matPath, QString::number(kFirst),
                     QString::number(kCount)});
        QVERIFY(check.waitForFinished(60000));
        QVERIFY2(check.exitCode() == 0, check.readAllStandardError().constData());
        QCOMPARE(check.readAllStandardOutput().trimmed(), QByteArray("ok"));
    }

    void matlabNames()
    {
        QCOMPARE(matlabName("acc desired"), std::string("acc_desired"));
        QCOMPARE(matlabName("2nd"), std::string("s_2nd"));
        QCOMPARE(matlabName(""), std::string("s_"));
        QCOMPARE(matlabName(std::string(80, 'x')).size(), 63u);
    }

    void unwritableTargetIsNamed()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath("lib.posicast").toStdString();
        const SessionReader reader(path, recordSession(path));
        try {
            exportMat(reader, "/nonexistent-folder/x.mat");
            QFAIL("wrote to a folder that does not exist");
        } catch (const std::runtime_error& e) {
            QVERIFY(QString::fromUtf8(e.what()).contains(QStringLiteral("/nonexistent-folder/x.mat")));
        }
    }
};

QTEST_GUILESS_MAIN(TestExport)
#include "tst_export.moc"
