// Calibrations in the session library: the excitation kept as an event reads back as it was written, and a
// payload that is not exactly the excitation's five keys is refused naming the key; a re-opened calibration
// gives the excitation's own samples (floor(durationS fs) of them, the moment after it left out), any other
// session all its samples; only sessions whose experiment source is "calibrate" are listed as calibrations.
#include "core/io/json_reader.hpp"
#include "core/storage/calibration_session.hpp"
#include "tests/storage/recording_fixture.hpp"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace posicast;
using namespace posicast::storage;
namespace fx = posicast::storage::testing;

namespace {

// frames ticks of the fixture's rig at 1 kHz, with the events given, as a calibration or not.
std::int64_t record(const std::string& path, bool calibration, std::uint64_t frames, const std::vector<Event>& events)
{
    SessionInfo info;
    info.name = calibration ? "arm, calibration" : "arm, unshaped";
    info.rig = "arm";
    info.experimentJson = calibration ? R"({"source":"calibrate","shaper":"off"})" : R"({"source":"gui","shaper":"off"})";
    return fx::recordFrames(path, info, frames, events);
}

ident::ExcitationSettings sweep()
{
    ident::ExcitationSettings s;
    s.kind = ident::ExcitationKind::Multisine;
    s.fromHz = 2.5;      // four periods in the 1.6 s
    s.toHz = 40.0;
    s.durationS = 1.6;   // 1600 samples at 1 kHz
    s.amplitude = 0.05;
    return s;
}

} // namespace

class TestCalibrationSession : public QObject {
    Q_OBJECT
private slots:
    void aCalibrationKeepsItsExcitationAndItsOwnSamples()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath("lib.posicast").toStdString();
        QVERIFY(calibrationSessions(path).empty());   // no library yet: none, and no file made
        QVERIFY(!QFile::exists(QString::fromStdString(path)));
        const std::int64_t calibration = record(path, true, 1750, {excitationEvent(sweep())});
        const std::int64_t other = record(path, false, 1750, {});

        const RecordedResponse r = readRecordedResponse(path, calibration, engine::channel::kShapedReference,
                                                        engine::channel::kAcceleration);
        QVERIFY(r.excitation.has_value());
        QCOMPARE(int(r.excitation->kind), int(ident::ExcitationKind::Multisine));
        QCOMPARE(r.excitation->fromHz, 2.5);
        QCOMPARE(r.excitation->toHz, 40.0);
        QCOMPARE(r.excitation->durationS, 1.6);
        QCOMPARE(r.excitation->amplitude, 0.05);
        QVERIFY(isCalibration(r.session));
        // 1.6 s at 1 kHz: ticks 0..1599 of the 1750 recorded; r_shaped is channel 1, acc channel 4.
        QCOMPARE(r.input.size(), std::size_t(1600));
        QCOMPARE(r.output.size(), std::size_t(1600));
        QCOMPARE(r.input[1599], fx::value(1599, 1));
        QCOMPARE(r.output[0], fx::value(0, 4));
        QCOMPARE(QString::fromStdString(r.inputUnit), QStringLiteral("rad"));
        QCOMPARE(QString::fromStdString(r.outputUnit), QStringLiteral("g"));

        const RecordedResponse o = readRecordedResponse(path, other, engine::channel::kShapedReference, engine::channel::kAcceleration);
        QVERIFY(!o.excitation.has_value());
        QVERIFY(!isCalibration(o.session));
        QCOMPARE(o.input.size(), std::size_t(1750));

        const std::vector<SessionSummary> listed = calibrationSessions(path);
        QCOMPARE(listed.size(), std::size_t(1));
        QCOMPARE(listed.front().id, calibration);

        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 readRecordedResponse(path, calibration, "no_such_signal", engine::channel::kAcceleration));
    }

    void aDamagedExcitationIsRefusedNamingTheKey_data()
    {
        QTest::addColumn<QString>("payload");
        QTest::addColumn<QString>("message");
        QTest::newRow("unknown key") << QString(R"({"excitation":"sweep","fromHz":2.5,"toHz":40,"durationS":1.6,"amplitude":0.05,"offset":1})")
                                     << QString("session 1: excitation.offset: unknown key");
        QTest::newRow("unknown kind") << QString(R"({"excitation":"chirp","fromHz":2.5,"toHz":40,"durationS":1.6,"amplitude":0.05})")
                                      << QString("session 1: excitation.excitation: unknown excitation 'chirp'");
        QTest::newRow("missing") << QString(R"({"excitation":"sweep","fromHz":2.5,"durationS":1.6,"amplitude":0.05})")
                                 << QString("session 1: excitation.toHz");
        QTest::newRow("text for a number") << QString(R"({"excitation":"sweep","fromHz":"2.5","toHz":40,"durationS":1.6,"amplitude":0.05})")
                                           << QString("session 1: excitation.fromHz");
        // The session's rate is 1 kHz: a band edge above fs / 2 is refused.
        QTest::newRow("above Nyquist") << QString(R"({"excitation":"sweep","fromHz":2.5,"toHz":600,"durationS":1.6,"amplitude":0.05})")
                                       << QString("session 1: excitation.toHz: 600 Hz must lie below half the rig's sample rate (500 Hz of 1000 Hz)");
    }

    void aDamagedExcitationIsRefusedNamingTheKey()
    {
        QFETCH(QString, payload);
        QFETCH(QString, message);
        QTemporaryDir dir;
        const std::string path = dir.filePath("lib.posicast").toStdString();
        const std::int64_t id = record(path, true, 100, {{0, event_kind::kExcitation, payload.toStdString()}});
        QCOMPARE(id, std::int64_t(1));
        try {
            readRecordedResponse(path, id, engine::channel::kShapedReference, engine::channel::kAcceleration);
            QFAIL("accepted");
        } catch (const io::FileError& e) {
            QVERIFY2(QString::fromUtf8(e.what()).startsWith(message), e.what());
        }
    }
};

QTEST_GUILESS_MAIN(TestCalibrationSession)
#include "tst_calibration_session.moc"
