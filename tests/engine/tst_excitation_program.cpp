// The excitation reference programs (sweep, multisine, pulses): read from experiment files with every key
// bounded and refused clearly (unknown keys, out-of-range values, a band above the rig's Nyquist rate, an
// amplitude above the rig's excitation limit); and in the tick, the reference equals the published closed
// forms at chosen samples (Farina's exponential sweep, the pulse train), stays within offset +- amplitude
// and rests at its offset after the excitation, also when it is started mid-run.
#include "core/engine/pipeline.hpp"
#include "tests/common/error_message.hpp"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>
#include <utility>

using namespace posicast::engine;

namespace {
QString experimentError(const QByteArray& json)
{
    return posicast::test::messageOf<ConfigError>([&] { parseExperimentConfig(json, QStringLiteral("bad.json")); });
}

// A sweep experiment on the arm with this reference object.
QByteArray withReference(const char* reference)
{
    return QByteArray(R"({"rig": "arm", "durationS": 20, "reference": )") + reference + "}";
}

// What building the pipeline says (empty when it builds).
QString pipelineError(const RigConfig& rig, const ExperimentConfig& e)
{
    try {
        Pipeline p(rig, e);
    } catch (const std::invalid_argument& x) {
        return QString::fromUtf8(x.what());
    }
    return {};
}

ExperimentConfig excitationExperiment(ReferenceProgram::Kind kind, double startS, double durationS)
{
    ExperimentConfig e = loadExperimentConfig(QStringLiteral("builtin:arm-sweep"));
    e.durationS = durationS;
    e.reference.kind = kind;
    e.reference.startS = startS;
    return e;
}

// Farina's exponential sweep (Farina 2000, Eq. 2): x(t) = sin(2 pi f1 L (e^{t/L} - 1)), L = T / ln(f2 / f1),
// written here from the paper, with a raised-cosine fade in and out over 2 % of T.
double farinaSweep(double t, double f1, double f2, double T)
{
    const double L = T / std::log(f2 / f1);
    const double fade = 0.02 * T;
    const double edge = std::min({1.0, t / fade, (T - t) / fade});
    const double taper = edge >= 1.0 ? 1.0 : 0.5 * (1.0 - std::cos(std::numbers::pi * edge));
    return taper * std::sin(2.0 * std::numbers::pi * f1 * L * (std::exp(t / L) - 1.0));
}
} // namespace

class TestExcitationProgram : public QObject {
    Q_OBJECT
private slots:
    void readsTheThreeKinds()
    {
        const ExperimentConfig sweep = loadExperimentConfig(QStringLiteral("builtin:arm-sweep"));
        QCOMPARE(sweep.reference.kind, ReferenceProgram::Kind::Sweep);
        QCOMPARE(sweep.reference.excitation.fromHz, 0.2);
        QCOMPARE(sweep.reference.excitation.toHz, 50.0);
        QCOMPARE(sweep.reference.excitation.durationS, 60.0);
        QCOMPARE(sweep.reference.excitation.amplitude, 0.1);
        QCOMPARE(sweep.reference.excitation.offset, 0.0);
        QCOMPARE(sweep.shaper.method, posicast::control::ShaperMethod::Off);
        QCOMPARE(loadExperimentConfig(QStringLiteral("builtin:pendulum-sweep")).reference.kind, ReferenceProgram::Kind::Sweep);
        // The offset is where it starts unless the file says otherwise.
        const ExperimentConfig multisine = parseExperimentConfig(
            withReference(R"({"kind": "multisine", "initial": 0.2, "fromHz": 1, "toHz": 10, "durationS": 8, "amplitude": 0.05})"),
            QStringLiteral("x"));
        QCOMPARE(multisine.reference.kind, ReferenceProgram::Kind::Multisine);
        QCOMPARE(multisine.reference.excitation.offset, 0.2);
        const ExperimentConfig pulses = parseExperimentConfig(
            withReference(R"({"kind": "pulses", "fromHz": 1, "toHz": 10, "durationS": 8, "amplitude": 0.05, "offset": -0.1,
                              "pulseWidthS": 0.05, "pulsePeriodS": 2})"),
            QStringLiteral("x"));
        QCOMPARE(pulses.reference.kind, ReferenceProgram::Kind::Pulses);
        QCOMPARE(pulses.reference.excitation.offset, -0.1);
        QCOMPARE(pulses.reference.excitation.pulseWidthS, 0.05);
        QCOMPARE(pulses.reference.excitation.pulsePeriodS, 2.0);
        // One spelling each, in files and events.
        for (auto kind : {ReferenceProgram::Kind::Sweep, ReferenceProgram::Kind::Multisine, ReferenceProgram::Kind::Pulses})
            QVERIFY(parseReferenceKind(QLatin1String(referenceKindName(kind))) == kind);
        QCOMPARE(QLatin1String(referenceKindName(ReferenceProgram::Kind::Pulses)), QLatin1String("pulses"));
    }

    void everyKeyIsBoundedAndNamed_data()
    {
        QTest::addColumn<QByteArray>("reference");
        QTest::addColumn<QString>("message");
        const auto row = [](const char* name, const char* reference, const char* message) {
            QTest::newRow(name) << QByteArray(reference) << QString::fromUtf8(message);
        };
        row("fromHz zero", R"({"kind": "sweep", "fromHz": 0, "toHz": 5, "durationS": 20, "amplitude": 0.1})",
            "bad.json: reference.fromHz: 0 is outside (0, 10000] Hz");
        row("toHz huge", R"({"kind": "sweep", "fromHz": 1, "toHz": 1e6, "durationS": 20, "amplitude": 0.1})",
            "bad.json: reference.toHz: 1e+06 is outside (0, 10000] Hz");
        row("durationS long", R"({"kind": "multisine", "fromHz": 1, "toHz": 5, "durationS": 7200, "amplitude": 0.1})",
            "bad.json: reference.durationS: 7200 is outside (0, 3600] s");
        row("amplitude zero", R"({"kind": "sweep", "fromHz": 1, "toHz": 5, "durationS": 20, "amplitude": 0})",
            "bad.json: reference.amplitude: 0 is outside (0, 1000]");
        row("offset huge", R"({"kind": "sweep", "fromHz": 1, "toHz": 5, "durationS": 20, "amplitude": 0.1, "offset": 1e9})",
            "bad.json: reference.offset: 1e+09 is outside [-1000, 1000]");
        row("startS negative", R"({"kind": "sweep", "startS": -1, "fromHz": 1, "toHz": 5, "durationS": 20, "amplitude": 0.1})",
            "bad.json: reference.startS: -1 is outside [0, 86400] s");
        row("pulse width negative",
            R"({"kind": "pulses", "fromHz": 1, "toHz": 5, "durationS": 20, "amplitude": 0.1, "pulseWidthS": -1})",
            "bad.json: reference.pulseWidthS: -1 is outside [0, 3600] s");
        row("pulse period huge",
            R"({"kind": "pulses", "fromHz": 1, "toHz": 5, "durationS": 20, "amplitude": 0.1, "pulsePeriodS": 1e4})",
            "bad.json: reference.pulsePeriodS: 10000 is outside [0, 3600] s");
        row("band upside down", R"({"kind": "sweep", "fromHz": 5, "toHz": 2, "durationS": 20, "amplitude": 0.1})",
            "bad.json: reference.toHz: 2 Hz must be above fromHz (5 Hz)");
        // four periods of 0.2 Hz: 20 s
        row("too short for the band", R"({"kind": "sweep", "fromHz": 0.2, "toHz": 5, "durationS": 10, "amplitude": 0.1})",
            "bad.json: reference.durationS: 10 s is shorter than four periods of fromHz (20 s)");
        row("pulse wider than its period",
            R"({"kind": "pulses", "fromHz": 1, "toHz": 5, "durationS": 20, "amplitude": 0.1, "pulseWidthS": 2, "pulsePeriodS": 1})",
            "bad.json: reference.pulseWidthS: 2 s must be below the pulse period (1 s)");
        row("missing amplitude", R"({"kind": "sweep", "fromHz": 1, "toHz": 5, "durationS": 20})",
            "bad.json: reference: an excitation (sweep) needs fromHz, toHz, durationS and amplitude");
    }
    void everyKeyIsBoundedAndNamed()
    {
        QFETCH(QByteArray, reference);
        QFETCH(QString, message);
        QCOMPARE(experimentError(withReference(reference)), message);
    }

    void unknownKeysAreRefused()
    {
        // A pulse key on a sweep, a square-wave key on a multisine, a misspelling.
        for (const char* reference :
             {R"({"kind": "sweep", "fromHz": 1, "toHz": 5, "durationS": 20, "amplitude": 0.1, "pulseWidthS": 0.1})",
              R"({"kind": "multisine", "fromHz": 1, "toHz": 5, "durationS": 20, "amplitude": 0.1, "periodS": 2})",
              R"({"kind": "pulses", "fromHz": 1, "toHz": 5, "durationS": 20, "amplitude": 0.1, "widthS": 0.1})"}) {
            const QString error = experimentError(withReference(reference));
            QVERIFY2(error.startsWith(QStringLiteral("bad.json: reference.")) && error.contains(QStringLiteral("unknown key")),
                     qPrintable(error));
        }
        QVERIFY(experimentError(withReference(R"({"kind": "chirp"})")).contains(QStringLiteral("sweep, multisine, pulses")));
    }

    void theRigBoundsTheBandAndTheSwing()
    {
        const RigConfig arm = loadRigConfig(QStringLiteral("arm"));   // 500 Hz, limit 0.5 rad
        const RigConfig pendulum = loadRigConfig(QStringLiteral("pendulum"));   // 1 kHz, limit 0.3 m
        QCOMPARE(arm.peakExcitation(), 0.5);
        QCOMPARE(pendulum.peakExcitation(), 0.3);
        ExperimentConfig e = excitationExperiment(ReferenceProgram::Kind::Sweep, 0.0, 70.0);
        QVERIFY(e.validate());
        e.reference.excitation.toHz = 300.0;   // above the arm's 250 Hz, below the pendulum's 500 Hz
        QVERIFY(e.validate());                 // no rig: nothing to say
        QCOMPARE(pipelineError(arm, e),
                 QStringLiteral("reference.toHz: 300 Hz must lie below half the rig's sample rate (250 Hz of 500 Hz)"));
        e.reference.excitation.toHz = 50.0;
        e.reference.excitation.amplitude = 0.6;
        const QString overArm = pipelineError(arm, e);
        QCOMPARE(overArm, QStringLiteral("reference.amplitude: 0.6 is above the rig's excitation limit 0.5 (the largest peak "
                                         "deviation it may be swung by: excitationLimit in the rig file)"));
        e.reference.excitation.amplitude = 0.35;
        QVERIFY(pipelineError(arm, e).isEmpty());
        QVERIFY(pipelineError(pendulum, e).startsWith(QStringLiteral("reference.amplitude: 0.35 is above the rig's excitation limit 0.3")));
        // A rig file may state its own bound, within a range.
        const RigConfig wide = parseRigConfig(R"({"rig": "arm", "excitationLimit": 1})", QStringLiteral("rig.json"));
        e.reference.excitation.amplitude = 0.6;
        QVERIFY(pipelineError(wide, e).isEmpty());
        try {
            parseRigConfig(R"({"rig": "arm", "excitationLimit": 1e9})", QStringLiteral("rig.json"));
            QFAIL("an excitation limit of 1e9 was accepted");
        } catch (const ConfigError& x) {
            QCOMPARE(QString::fromUtf8(x.what()), QStringLiteral("rig.json: excitationLimit: 1e+09 is outside [0, 1000] m or rad"));
        }
        // A program changed mid-run is designed for the rig, and refused without one.
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Command::setProgram(e.reference));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Command::setProgram(e.reference, excitationBounds(arm, 500.0)));
        e.reference.excitation.amplitude = 0.2;
        QCOMPARE(Command::setProgram(e.reference, excitationBounds(arm, 500.0)).program.kind, LiveProgram::Kind::Sweep);
    }

    void theTickFollowsFarinasSweep()
    {
        // 0.5 to 20 Hz over 10 s, 0.2 rad about 0.1 rad, from 0.5 s, on the arm at 500 Hz.
        ExperimentConfig e = excitationExperiment(ReferenceProgram::Kind::Sweep, 0.5, 12.0);
        e.reference.initial = 0.1;
        e.reference.excitation = {posicast::ident::ExcitationKind::Sweep, 0.5, 20.0, 10.0, 0.2, 0.1};
        Pipeline p(loadRigConfig(QStringLiteral("arm")), e);
        Frame f;
        for (std::uint64_t k = 0; k < 6000; ++k) {
            p.step(f);
            const double tau = double(k) / 500.0 - 0.5;   // time since the sweep began [s]
            // before it, in the fade-in (k = 300: 0.1 s in, taper 1/2), through it, in the fade-out, after it
            const bool chosen = k == 100 || k == 300 || k == 400 || k % 397 == 0 || k == 5240 || k == 5260 || k == 5999;
            if (!chosen)
                continue;
            const double expected = tau < 0.0 || tau >= 10.0 ? 0.1 : 0.1 + 0.2 * farinaSweep(tau, 0.5, 20.0, 10.0);
            QVERIFY2(std::abs(f.values[kChanReference] - expected) < 1e-12,
                     qPrintable(QStringLiteral("tick %1: r %2, expected %3").arg(k).arg(f.values[kChanReference], 0, 'g', 17)
                                    .arg(expected, 0, 'g', 17)));
        }
    }

    void theTickFollowsThePulseTrain()
    {
        // Pulses of 0.3 rad, 0.1 s wide every 1 s, alternating sign, over 4 s from 0; then 0.
        ExperimentConfig e = excitationExperiment(ReferenceProgram::Kind::Pulses, 0.0, 5.0);
        e.reference.excitation = {posicast::ident::ExcitationKind::Pulses, 1.0, 5.0, 4.0, 0.3, 0.0, 0.1, 1.0};
        Pipeline p(loadRigConfig(QStringLiteral("arm")), e);
        Frame f;
        const std::pair<std::uint64_t, double> expected[] = {
            {0, 0.3}, {25, 0.3}, {49, 0.3}, {50, 0.0}, {75, 0.0}, {499, 0.0}, {500, -0.3}, {525, -0.3},
            {560, 0.0}, {1010, 0.3}, {1520, -0.3}, {1750, 0.0}, {2000, 0.0}, {2400, 0.0}};
        std::size_t next = 0;
        for (std::uint64_t k = 0; k < 2500 && next < std::size(expected); ++k) {
            p.step(f);
            if (k != expected[next].first)
                continue;
            QVERIFY2(f.values[kChanReference] == expected[next].second,
                     qPrintable(QStringLiteral("tick %1: r %2").arg(k).arg(f.values[kChanReference])));
            ++next;
        }
        QCOMPARE(next, std::size(expected));
    }

    void theMultisineStaysWithinItsAmplitude()
    {
        ExperimentConfig e = excitationExperiment(ReferenceProgram::Kind::Multisine, 0.0, 22.0);
        e.reference.excitation = {posicast::ident::ExcitationKind::Multisine, 0.5, 30.0, 20.0, 0.15, 0.0};
        Pipeline p(loadRigConfig(QStringLiteral("arm")), e);
        Frame f;
        double peak = 0.0;
        double sum = 0.0;
        for (int k = 0; k < 10000; ++k) {
            p.step(f);
            peak = std::max(peak, std::abs(f.values[kChanReference]));
            sum += f.values[kChanReference];
        }
        QVERIFY(peak <= 0.15 * (1.0 + 1e-12));
        QVERIFY(peak >= 0.15 * (1.0 - 1e-12));   // scaled so that its largest sample is the amplitude
        // Cosines on the record's grid (multiples of 1/20 Hz): they sum to zero over the 20 s record.
        QVERIFY2(std::abs(sum / 10000.0) < 1e-9, qPrintable(QString::number(sum)));
        p.step(f);
        QCOMPARE(f.values[kChanReference], 0.0);   // at rest after it
    }

    void startedMidRunItSwingsAboutTheReferenceCommanded()
    {
        // The knob holds 0.25 rad; a sweep sent at tick 1000 (2 s) holds it 1 s, swings about it for 10 s, rests there.
        ExperimentConfig e = excitationExperiment(ReferenceProgram::Kind::Sweep, 0.0, 20.0);
        e.reference = {};
        Pipeline p(loadRigConfig(QStringLiteral("arm")), e);
        p.apply(Command::of(Command::Kind::SetReference, 0.25));
        Frame f;
        for (int k = 0; k < 1000; ++k)
            p.step(f);
        ReferenceProgram sweep;
        sweep.kind = ReferenceProgram::Kind::Sweep;
        sweep.startS = 1.0;
        sweep.excitation = {posicast::ident::ExcitationKind::Sweep, 0.5, 20.0, 10.0, 0.2, -5.0};   // the offset is replaced
        p.apply(Command::setProgram(sweep, excitationBounds(p.rigConfig(), p.sampleRateHz())));
        for (std::uint64_t k = 1000; k < 7000; ++k) {
            p.step(f);
            const double tau = double(k) / 500.0 - 2.0 - 1.0;
            if (k % 211 != 0 && k != 6499 && k != 6500)
                continue;
            const double expected = tau < 0.0 || tau >= 10.0 ? 0.25 : 0.25 + 0.2 * farinaSweep(tau, 0.5, 20.0, 10.0);
            QVERIFY2(std::abs(f.values[kChanReference] - expected) < 1e-12,
                     qPrintable(QStringLiteral("tick %1: r %2, expected %3").arg(k).arg(f.values[kChanReference]).arg(expected)));
        }
    }
};

QTEST_GUILESS_MAIN(TestExcitationProgram)
#include "tst_excitation_program.moc"
