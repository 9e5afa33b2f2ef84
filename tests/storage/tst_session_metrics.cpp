// Whether a recorded session's reference is stepwise over a window (storage::stepsNotMeasured), the one
// decision sessionMetrics, sessions show, sessions whatif, the Compare window and the lab library measure
// by. The fixture's r is sin(0.001 tick): it changes at every tick, so measured as steps it gives one
// "step" per tick after the window's first; its acc is sin(0.005 tick) + 2 (recording_fixture.hpp).
#include "core/storage/session_metrics.hpp"
#include "tests/storage/recording_fixture.hpp"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace posicast;
using namespace posicast::storage;
namespace fx = posicast::storage::testing;

namespace {
constexpr std::uint64_t kFrames = 1000;

// A session whose description records the program `kind` (none if empty), with `events`.
std::int64_t record(const std::string& path, const std::string& kind, const std::vector<Event>& events = {})
{
    SessionInfo info = fx::armSession("run");
    if (!kind.empty())
        info.experimentJson = R"({"source":"test","program":{"kind":")" + kind + R"(","initial":0}})";
    return fx::recordFrames(path, info, kFrames, events);
}

Event programEvent(std::int64_t tick, const char* payload) { return {tick, event_kind::kReferenceProgram, payload}; }

MetricsWindow window(std::int64_t from, std::int64_t to)
{
    MetricsWindow w;
    w.fromTick = from;
    w.toTick = to;
    return w;
}

// The RMS of the fixture's acc over ticks [from, to), summed here from its definition.
double accRms(std::uint64_t from, std::uint64_t to)
{
    double squares = 0.0;
    for (std::uint64_t t = from; t < to; ++t) {
        const double a = std::sin(0.005 * static_cast<double>(t)) + 2.0;
        squares += a * a;
    }
    return std::sqrt(squares / static_cast<double>(to - from));
}
} // namespace

class TestSessionMetrics : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    std::string path(const char* name) const { return m_dir.filePath(QLatin1String(name)).toStdString(); }

private slots:
    void aSessionWithoutItsProgramIsMeasuredAsBefore()
    {
        const std::string db = path("older.posicast");
        const SessionReader reader(db, record(db, ""));
        QCOMPARE(stepsNotMeasured(reader), std::string());
        const control::ResponseMetrics m = sessionMetrics(reader);
        QVERIFY(m.stepsNotMeasured.empty());
        QCOMPARE(m.steps.size(), std::size_t{kFrames - 1});
    }

    void anExcitationHasNoStepsAndKeepsItsAcceleration()
    {
        for (const char* kind : {"sweep", "multisine", "pulses"}) {
            const std::string db = path(kind);
            const SessionReader reader(db, record(db, kind));
            QCOMPARE(stepsNotMeasured(reader), std::string(kind));
            const control::ResponseMetrics m = sessionMetrics(reader);
            QCOMPARE(m.stepsNotMeasured, std::string(kind));
            QVERIFY(m.steps.empty());
            QVERIFY2(std::abs(m.rmsAcceleration - accRms(0, kFrames)) < 1e-12, qPrintable(QString::number(m.rmsAcceleration)));
        }
        for (const char* kind : {"steps", "square", "setpoints", "knob"}) {
            const std::string db = path(kind);
            QCOMPARE(stepsNotMeasured(SessionReader(db, record(db, kind))), std::string());
        }
    }

    void theProgramsInForceOverTheWindowDecide()
    {
        // Steps, then a multisine from tick 500 (a live run whose program was changed).
        const std::string db = path("changed.posicast");
        const SessionReader reader(db, record(db, "steps", {programEvent(0, R"({"program":"steps"})"),
                                                            programEvent(500, R"({"program":"multisine"})")}));
        QCOMPARE(stepsNotMeasured(reader), std::string("multisine"));
        QCOMPARE(stepsNotMeasured(reader, window(0, 500)), std::string());
        QCOMPARE(stepsNotMeasured(reader, window(100, 400)), std::string());
        QCOMPARE(stepsNotMeasured(reader, window(499, 501)), std::string("multisine"));
        QCOMPARE(stepsNotMeasured(reader, window(500, 1000)), std::string("multisine"));
        QCOMPARE(sessionMetrics(reader, window(0, 500)).steps.size(), std::size_t{499});

        // A sweep, then set points from tick 300 (an older spelling, and a what-if's payload); an unknown
        // name changes nothing.
        const std::string db2 = path("then_steps.posicast");
        const SessionReader after(db2, record(db2, "sweep", {programEvent(300, R"({"program":"set_points","fromSession":3})"),
                                                             programEvent(600, R"({"program":"step","amplitude":1})")}));
        QCOMPARE(stepsNotMeasured(after), std::string("sweep"));
        QCOMPARE(stepsNotMeasured(after, window(300, 1000)), std::string());
        const control::ResponseMetrics m = sessionMetrics(after, window(300, 1000));
        QCOMPARE(m.steps.size(), std::size_t{699});   // ticks 301 .. 999
        QVERIFY(std::abs(m.rmsAcceleration - accRms(300, 1000)) < 1e-12);
    }
};

QTEST_GUILESS_MAIN(TestSessionMetrics)
#include "tst_session_metrics.moc"
