#pragma once
// Recorded sessions for the session UI tests and screenshots: the arm's first mode (2 Hz, zeta = 0.05) as
// a second-order system y'' = wn^2 (r_s - y) - 2 zeta wn y', stepped by 1 rad at t = 0.5 s, unshaped or
// through a ZV shaper (A = [1, K] / (1 + K) at [0, pi / wd]). y and y'' are the closed-form step
// responses, superposed; the tip acceleration is y'' * 0.38 m / 9.81 m/s^2 [g] plus a small known noise.

#include "core/engine/engine.hpp"
#include "core/engine/pipeline.hpp"
#include "core/storage/engine_recording.hpp"
#include "core/storage/recorder.hpp"
#include "tests/common/engine_run.hpp"

#include <cmath>
#include <numbers>
#include <thread>

namespace posicast::ui::testing {

inline constexpr double kRateHz = 1000.0;
inline constexpr double kStepAtS = 0.5;
inline constexpr double kWn = 2.0 * std::numbers::pi * 2.0; // [rad/s]
inline constexpr double kZeta = 0.05;
inline constexpr double kArmLength = 0.38;                   // [m], accelerometer radius
inline constexpr double kNoiseG = 0.002;                     // [g] amplitude of the added noise

inline double wd() { return kWn * std::sqrt(1.0 - kZeta * kZeta); }
inline double zvK() { return std::exp(-kZeta * std::numbers::pi / std::sqrt(1.0 - kZeta * kZeta)); }

// Step response of amplitude a starting at t0: position [rad] and acceleration [rad/s^2].
inline double stepPosition(double a, double t0, double t)
{
    const double tau = t - t0;
    if (tau < 0)
        return 0.0;
    const double s = std::sqrt(1.0 - kZeta * kZeta);
    return a * (1.0 - std::exp(-kZeta * kWn * tau) * (std::cos(wd() * tau) + kZeta / s * std::sin(wd() * tau)));
}
inline double stepAcceleration(double a, double t0, double t)
{
    const double tau = t - t0;
    if (tau < 0)
        return 0.0;
    const double s = std::sqrt(1.0 - kZeta * kZeta);
    return a * kWn / s * std::exp(-kZeta * kWn * tau) * (wd() * std::cos(wd() * tau) - kZeta * kWn * std::sin(wd() * tau));
}

struct Sample {
    double r, rShaped, u, y, accCleanG, accG;
};

inline Sample sampleAt(std::uint64_t tick, bool shaped)
{
    const double t = static_cast<double>(tick) / kRateHz;
    const double k = zvK();
    const double a1 = shaped ? 1.0 / (1.0 + k) : 1.0;
    const double a2 = shaped ? k / (1.0 + k) : 0.0;
    const double t2 = kStepAtS + std::numbers::pi / wd();
    Sample s{};
    s.r = t >= kStepAtS ? 1.0 : 0.0;
    s.rShaped = (t >= kStepAtS ? a1 : 0.0) + (t >= t2 ? a2 : 0.0);
    s.u = s.rShaped;
    s.y = stepPosition(a1, kStepAtS, t) + stepPosition(a2, t2, t);
    s.accCleanG = (stepAcceleration(a1, kStepAtS, t) + stepAcceleration(a2, t2, t)) * kArmLength / 9.81;
    // A deterministic broadband noise: a hash of the tick mapped to [-1, 1].
    std::uint64_t h = tick * 0x9E3779B97F4A7C15ull;
    h ^= h >> 29;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 32;
    s.accG = s.accCleanG + kNoiseG * (static_cast<double>(h % 20001) / 10000.0 - 1.0);
    return s;
}

inline engine::FrameLayout layout()
{
    namespace ch = engine::channel;
    engine::FrameLayout l;
    l.sampleRateHz = kRateHz;
    l.channels = {{ch::kReference, "rad", "reference"}, {ch::kShapedReference, "rad", "shaped reference"},
                  {ch::kCommand, "rad", "command"}, {ch::kPosition, "rad", "shaft angle"},
                  {ch::kAcceleration, "g", "tip acceleration"}};
    return l;
}

// Records durationS of the step test into the library at path; returns the session id.
inline std::int64_t recordStep(const std::string& path, const std::string& name, bool shaped, double durationS = 6.0)
{
    engine::SpscQueue<engine::Frame> queue(16384);
    storage::SessionInfo info;
    info.name = name;
    info.rig = "flexible-arm";
    info.rigParamsJson = R"({"mode_hz":2,"zeta":0.05})";
    info.experimentJson = shaped ? R"({"shaper":"ZV"})" : R"({"shaper":"off"})";
    info.appVersion = "0.1.0";
    info.tags = {shaped ? "zv" : "unshaped", "step"};
    storage::Recorder recorder(path, info, layout(), queue);
    recorder.addEvent({0, storage::event_kind::kReferenceProgram, R"({"program":"step","amplitude":1})"});
    recorder.addEvent({0, storage::event_kind::kShaperToggled, shaped ? R"({"on":true})" : R"({"on":false})"});
    if (shaped)
        recorder.addEvent({0, storage::event_kind::kMethodChanged, R"({"method":"ZV"})"});
    recorder.addEvent({2500, storage::event_kind::kNote, R"({"text":"payload 100 g"})"});
    const auto frames = static_cast<std::uint64_t>(durationS * kRateHz);
    recorder.start();
    for (std::uint64_t tick = 0; tick < frames; ++tick) {
        const Sample s = sampleAt(tick, shaped);
        engine::Frame f;
        f.tick = tick;
        f.flags = shaped ? engine::kShaperOn : 0u;
        f.channelCount = 5;
        f.values[0] = s.r;
        f.values[1] = s.rShaped;
        f.values[2] = s.u;
        f.values[3] = s.y;
        f.values[4] = s.accG;
        while (!queue.push(f))
            std::this_thread::yield();
    }
    recorder.stop();
    return recorder.sessionId();
}

// The simulated pendulum on its demonstration (square wave, seed 001's three modes, multi-mode ZVD; or another
// built-in experiment), durationS long, as fast as the machine goes, recorded as the workbench records a live
// run. Returns the session id.
inline std::int64_t recordPendulum(const std::string& path, double durationS, bool shaperOn,
                                   const char* experiment = "builtin:pendulum-square-zvd")
{
    const engine::RigConfig rig = engine::loadRigConfig(QStringLiteral("pendulum"));
    engine::ExperimentConfig e = engine::loadExperimentConfig(QString::fromLatin1(experiment));
    e.durationS = durationS;
    e.shaper.enabled = shaperOn;
    engine::EngineOptions options;
    options.pacing = engine::Pacing::AsFastAsPossible;
    options.recorderQueueCapacity = 1 << 14;
    engine::Engine worker(std::make_unique<engine::Pipeline>(rig, e), options);
    auto recorder = storage::startEngineRecording(path, QStringLiteral("pendulum"), rig, e, false, worker,
                                                  {shaperOn ? "zvd" : "unshaped"}, {}, storage::RunLength::UntilStopped);
    posicast::test::runToTheEnd(worker);
    storage::recordTiming(*recorder, worker.statistics());
    recorder->stop();
    return recorder->sessionId();
}

} // namespace posicast::ui::testing
