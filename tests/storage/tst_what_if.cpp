// "What if": a simulated arm run recorded unshaped through the real recorder, re-run from the library with
// the adaptive ZV shaper and with no shaper. The independent check that the re-run is the same experiment:
// without a shaper and with the same seed it reproduces the recorded position bit for bit.
#include "core/engine/engine.hpp"

#include "core/control/number_text.hpp"
#include "core/engine/pipeline.hpp"
#include "core/storage/recorder.hpp"
#include "core/storage/session_metrics.hpp"
#include "core/storage/what_if.hpp"
#include "tests/common/engine_run.hpp"
#include "tests/storage/recording_fixture.hpp"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>


using namespace posicast;
using namespace posicast::storage;
namespace ch = engine::channel;

namespace {

// The arm's demonstration (0.5 rad steps every 4 s from 0.5 s) without a shaper, 16 s, recorded as
// `posicast-cli run --record` records it. Returns the session id.
std::int64_t recordUnshapedArmRun(const std::string& path)
{
    const engine::RigConfig rig = engine::loadRigConfig(QStringLiteral("arm"));
    engine::ExperimentConfig e = engine::loadExperimentConfig(QStringLiteral("builtin:arm-adaptive-zv"));
    e.durationS = 16.0;
    e.seed = 7;
    e.shaper.method = control::ShaperMethod::Off;
    e.shaper.enabled = false;
    e.adaptive.enabled = false;
    engine::EngineOptions options;
    options.pacing = engine::Pacing::AsFastAsPossible;
    options.recorderQueueCapacity = 1 << 12;
    engine::Engine worker(std::make_unique<engine::Pipeline>(rig, e), options);
    Recorder recorder(path, describeRun(QStringLiteral("arm"), rig, e, false), worker.layout(), *worker.recorderFrames());
    recorder.start();
    posicast::test::runToTheEnd(worker);
    recorder.stop();
    return recorder.sessionId();
}

std::vector<double> recorded(const SessionReader& s, const char* name)
{
    return s.samples(s.signalIndex(name), s.firstTick(), s.endTick()).values;
}

} // namespace

class TestWhatIf : public QObject {
    Q_OBJECT
private slots:
    // A live run on the pendulum as the workbench records it: the method with the modes it shapes, the
    // program with its parameters, the outer loop, and no made-up duration.
    void aLiveRunIsDescribedCompletely()
    {
        const engine::RigConfig rig = engine::loadRigConfig(QStringLiteral("pendulum"));
        engine::ExperimentConfig e;
        e.source = QStringLiteral("gui");
        e.durationS = 86400.0;   // the live run's bound, not its length
        e.shaper.method = control::ShaperMethod::Zvd;
        e.shaper.enabled = true;
        e.shaper.modes = engine::ModeSource::Paper;
        e.reference.kind = engine::ReferenceProgram::Kind::SquareWave;
        e.reference.amplitude = 0.5;
        e.reference.periodS = 8.0;
        e.reference.startS = 1.0;
        const SessionInfo info = describeRun(QStringLiteral("pendulum"), rig, e, false, RunLength::UntilStopped);
        const QJsonObject x = QJsonDocument::fromJson(QByteArray::fromStdString(info.experimentJson)).object();
        QCOMPARE(x.value(QLatin1String("shaper")).toString(), QStringLiteral("zvd"));
        QVERIFY(!x.contains(QLatin1String("durationS")));
        QCOMPARE(x.value(QLatin1String("untilStopped")).toBool(), true);
        // Seed 001's three modes: 2.83, 6.82, 17.1 rad/s with zeta 0.0935, 0.215, 0.0813.
        const QJsonArray modes = x.value(QLatin1String("shapedModes")).toArray();
        QCOMPARE(modes.size(), 3);
        const double wn[3] = {2.83, 6.82, 17.1};
        const double zeta[3] = {0.0935, 0.215, 0.0813};
        for (int i = 0; i < 3; ++i) {
            QCOMPARE(modes[i].toObject().value(QLatin1String("naturalFrequency")).toDouble(), wn[i]);
            QCOMPARE(modes[i].toObject().value(QLatin1String("damping")).toDouble(), zeta[i]);
        }
        const QJsonObject program = x.value(QLatin1String("program")).toObject();
        QCOMPARE(program.value(QLatin1String("kind")).toString(), QStringLiteral("square"));
        QCOMPARE(program.value(QLatin1String("amplitude")).toDouble(), 0.5);
        QCOMPARE(program.value(QLatin1String("periodS")).toDouble(), 8.0);
        QCOMPARE(program.value(QLatin1String("startS")).toDouble(), 1.0);
        // Seed 001's loop: G = 1955.8 (s + 1.616) / ((s + 17.46)(s + 29.17)), F = 6.0688 / (s + 6.069).
        const auto near = [](const QJsonArray& a, std::vector<double> b) {   // the rig file rounds to 8 digits
            if (a.size() != static_cast<qsizetype>(b.size()))
                return false;
            for (std::size_t i = 0; i < b.size(); ++i)
                if (std::abs(a[static_cast<qsizetype>(i)].toDouble() - b[i]) > 1e-7 * std::abs(b[i]))
                    return false;
            return true;
        };
        const QJsonObject rigJson = QJsonDocument::fromJson(QByteArray::fromStdString(info.rigParamsJson)).object();
        const QJsonObject g = rigJson.value(QLatin1String("outerLoop")).toObject().value(QLatin1String("controller")).toObject();
        QVERIFY(near(g.value(QLatin1String("num")).toArray(), {1955.8085, 1955.8085 * 1.616}));
        QVERIFY(near(g.value(QLatin1String("den")).toArray(), {1.0, 17.46 + 29.17, 17.46 * 29.17}));
        const QJsonObject f = rigJson.value(QLatin1String("outerLoop")).toObject().value(QLatin1String("prefilter")).toObject();
        QVERIFY(near(f.value(QLatin1String("den")).toArray(), {1.0, 6.069}));
        // A file's run keeps its duration.
        const QJsonObject file = QJsonDocument::fromJson(QByteArray::fromStdString(
            describeRun(QStringLiteral("pendulum"), rig, e, false).experimentJson)).object();
        QCOMPARE(file.value(QLatin1String("durationS")).toDouble(), 86400.0);
    }

    void setPointsAtEveryChange()
    {
        // Hand-made r at 500 Hz on ticks 10..15: 0, 0, 0.5, 0.5, 0.25, 0.25.
        const Series r{{10, 11, 12, 13, 14, 15}, {0.0, 0.0, 0.5, 0.5, 0.25, 0.25}};
        const engine::ReferenceProgram p = setPointsFromRecording(r, 500.0);
        QVERIFY(p.kind == engine::ReferenceProgram::Kind::SetPoints);
        QCOMPARE(p.initial, 0.0);
        QCOMPARE(p.setPoints.size(), std::size_t(2));
        QCOMPARE(p.setPoints[0].first, 12.0 / 500.0);
        QCOMPARE(p.setPoints[0].second, 0.5);
        QCOMPARE(p.setPoints[1].first, 14.0 / 500.0);
        QCOMPARE(p.setPoints[1].second, 0.25);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, setPointsFromRecording(r, 0.0));
    }

    void rerunOfARecordedArmRun()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath(QStringLiteral("lib.posicast")).toStdString();
        const std::int64_t id = recordUnshapedArmRun(path);
        const SessionReader session(path, id);
        const double rate = session.summary().sampleRateHz;
        const std::vector<double> r = recorded(session, ch::kReference), y = recorded(session, ch::kPosition),
                                  acc = recorded(session, ch::kAcceleration);
        QCOMPARE(static_cast<double>(r.size()), 16.0 * rate);

        // Without a shaper and with the recorded seed: the recorded run again, bit for bit.
        WhatIfOptions off;
        off.shaper.method = control::ShaperMethod::Off;
        const WhatIfResult same = whatIf(session, off);
        QCOMPARE(same.experiment.seed, std::uint64_t(7));
        QCOMPARE(same.experiment.reference.setPoints.size(), std::size_t(4));   // the steps at 0.5, 4.5, 8.5, 12.5 s
        QCOMPARE(channelValues(same, ch::kPosition), y);
        QCOMPARE(channelValues(same, ch::kAcceleration), acc);

        // The adaptive ZV shaper: the same reference sample for sample, recorded as a new session.
        WhatIfOptions zv;
        zv.shaper.method = control::ShaperMethod::Zv;
        zv.shaper.adaptive = true;
        zv.recordTo = path;
        const WhatIfResult shaped = whatIf(session, zv);
        QVERIFY(shaped.experiment.adaptive.enabled);
        QVERIFY(shaped.experiment.shaper.enabled);
        const std::vector<double> shapedR = channelValues(shaped, ch::kReference);
        QCOMPARE(shapedR, r);
        QVERIFY(channelValues(shaped, ch::kShapedReference) != r);   // the shaper did shape

        // Later steps (the estimator has converged after the first): far less overshoot than the recorded
        // unshaped run, both from the same metrics code.
        const std::vector<double> shapedShaped = channelValues(shaped, ch::kShapedReference);
        const std::vector<double> shapedY = channelValues(shaped, ch::kPosition);
        const std::vector<double> shapedAcc = channelValues(shaped, ch::kAcceleration);
        const std::vector<double> recordedShaped = recorded(session, ch::kShapedReference);
        const auto before = control::responseMetrics({r, y, recordedShaped, acc}, rate).steps;
        const auto after = control::responseMetrics({shapedR, shapedY, shapedShaped, shapedAcc}, rate).steps;
        QCOMPARE(before.size(), std::size_t(4));
        QCOMPARE(after.size(), before.size());
        for (std::size_t k = 1; k < before.size(); ++k) {
            QCOMPARE(after[k].begin, before[k].begin);
            QVERIFY2(after[k].overshoot < 0.5 * before[k].overshoot,
                     qPrintable(QStringLiteral("step %1: %2 shaped vs %3 unshaped").arg(k)
                                    .arg(after[k].overshoot).arg(before[k].overshoot)));
            QVERIFY(control::rmsRatio(before[k].rmsAcceleration, after[k].rmsAcceleration) < 1.0);
        }

        // The recorded re-run: tagged, named after its source, every frame, and itself re-runnable.
        QVERIFY(shaped.sessionId > id);
        const SessionReader copy(path, shaped.sessionId);
        QCOMPARE(copy.summary().tags, std::vector<std::string>{"what-if"});
        QVERIFY(copy.summary().notes.find("session " + posicast::control::numberText(id)) != std::string::npos);
        QVERIFY(copy.summary().notes.find("shaper zv, adaptive") != std::string::npos);
        QCOMPARE(recorded(copy, ch::kPosition), channelValues(shaped, ch::kPosition));
        const WhatIfResult again = whatIf(copy, WhatIfOptions{zv.shaper, {}, {}});
        QCOMPARE(channelValues(again, ch::kPosition), channelValues(shaped, ch::kPosition));
    }

    void serialSessionNeedsAModel()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath(QStringLiteral("lib.posicast")).toStdString();
        const engine::RigConfig arm = engine::loadRigConfig(QStringLiteral("arm"));
        const engine::ExperimentConfig e = engine::loadExperimentConfig(QStringLiteral("builtin:arm-adaptive-zv"));
        engine::SpscQueue<engine::Frame> queue(1024);
        const engine::FrameLayout layout = testing::layout(engine::Pipeline(arm, e).sampleRateHz());
        Recorder recorder(path, describeRun(QStringLiteral("arm"), arm, e, true), layout, queue);
        for (std::uint64_t t = 0; t < 600; ++t)   // r = sin(t / 1000 s): a knob that moves every tick
            queue.push(testing::frame(t));
        recorder.stop();
        const SessionReader session(path, recorder.sessionId());
        WhatIfOptions o;
        o.shaper.method = control::ShaperMethod::Zvd;
        try {
            whatIf(session, o);
            QFAIL("a serial session was re-run without a model");
        } catch (const WhatIfError& error) {
            QVERIFY2(QString::fromUtf8(error.what()).contains(QLatin1String("serial rig")), error.what());
        }
        o.modelRig = arm;
        const WhatIfResult run = whatIf(session, o);
        QCOMPARE(run.frames.size(), std::size_t(600));
        QCOMPARE(run.experiment.reference.setPoints.size(), std::size_t(599));   // one per tick it moved
        QCOMPARE(channelValues(run, ch::kReference), recorded(session, ch::kReference));
    }
};

QTEST_GUILESS_MAIN(TestWhatIf)
#include "tst_what_if.moc"
