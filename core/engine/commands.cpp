#include "core/engine/commands.hpp"

#include "core/control/iir.hpp"
#include "core/control/impulse_shapers.hpp"
#include "core/control/lti.hpp"
#include "core/control/pole_zero_shaper.hpp"
#include "core/engine/experiment.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace posicast::engine {
namespace {

OuterLoopSections discretise(const control::TransferFunction& tf, double sampleRateHz, const char* what)
{
    const int order = tf.denominator().degree();
    if (order > static_cast<int>(kMaxOuterLoopOrder))
        throw std::invalid_argument(std::string(what) + ": order " + std::to_string(order) + " above "
                                    + std::to_string(kMaxOuterLoopOrder));
    try {
        return OuterLoopSections::from(control::tustin(tf, 1.0 / sampleRateHz), what);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string(what) + ": " + e.what());
    }
}

} // namespace

Command Command::of(Kind kind, double value)
{
    Command c;
    c.kind = kind;
    c.value = value;
    return c;
}

Command Command::setShaper(const ShaperSpec& spec)
{
    Command c = of(Kind::SetShaper);
    c.shaper = spec;
    if (spec.method == control::ShaperMethod::Off)
        return c;
    if (spec.modeCount == 0 || spec.modeCount > kMaxShaperModes)
        throw std::invalid_argument("shaper: needs 1 to " + std::to_string(kMaxShaperModes) + " modes, got "
                                    + std::to_string(spec.modeCount));
    const std::span<const control::Mode> modes(spec.modes.data(), spec.modeCount);
    for (const control::Mode& m : modes)
        control::validateMode(m);
    const control::ShaperSpec design{spec.method, spec.eiTolerance, spec.insensitivity};
    control::validateShaperSpec(design);
    if (spec.method == control::ShaperMethod::PoleZero) {
        // Eq. 11 cancels one second-order mode: the first (lowest) one.
        const control::ReferenceModel model{spec.modelFrequencyRadS, spec.modelDamping};
        model.validate();
        const control::PoleZeroParameters ab = control::poleZeroParameters(model, modes[0].naturalFrequency, modes[0].damping);
        c.poleZeroA = ab.a;
        c.poleZeroB = ab.b;
        return c;
    }
    c.impulses = control::designShaper(design, modes);
    return c;
}

// LiveProgram::Kind mirrors ReferenceProgram::Kind (the pipeline converts between them).
static_assert(static_cast<int>(LiveProgram::Kind::Steps) == static_cast<int>(ReferenceProgram::Kind::Steps)
              && static_cast<int>(LiveProgram::Kind::SquareWave) == static_cast<int>(ReferenceProgram::Kind::SquareWave)
              && static_cast<int>(LiveProgram::Kind::SetPoints) == static_cast<int>(ReferenceProgram::Kind::SetPoints));

Command Command::setProgram(const ReferenceProgram& program)
{
    const auto bad = [](const std::string& what) { return std::invalid_argument("reference program: " + what); };
    const auto finite = [&](double v, const char* name) {
        if (!std::isfinite(v))
            throw bad(std::string(name) + " must be finite, got " + std::to_string(v));
    };
    Command c = of(Kind::SetProgram);
    LiveProgram& p = c.program;
    using K = ReferenceProgram::Kind;
    p.kind = static_cast<LiveProgram::Kind>(program.kind);
    finite(program.startS, "startS");
    if (program.startS < 0.0)
        throw bad("startS must be >= 0 s, got " + std::to_string(program.startS));
    p.startS = program.startS;
    switch (program.kind) {
    case K::Knob: break;
    case K::Steps:
        if (!(program.intervalS > 0.0) || !std::isfinite(program.intervalS))
            throw bad("the step interval must be positive, got " + std::to_string(program.intervalS) + " s");
        if (program.levels.empty() || program.levels.size() > kMaxLiveProgramLevels)
            throw bad("a program changed mid-run holds 1 to " + std::to_string(kMaxLiveProgramLevels) + " levels, got "
                      + std::to_string(program.levels.size()) + " (start a new run for more)");
        for (std::size_t i = 0; i < program.levels.size(); ++i) {
            finite(program.levels[i], "a level");
            p.levels[i] = program.levels[i];
        }
        p.levelCount = static_cast<std::uint32_t>(program.levels.size());
        p.intervalS = program.intervalS;
        p.repeat = program.repeat;
        break;
    case K::SquareWave:
        if (!(program.periodS > 0.0) || !std::isfinite(program.periodS))
            throw bad("the period must be positive, got " + std::to_string(program.periodS) + " s");
        finite(program.amplitude, "the amplitude");
        finite(program.offset, "the offset");
        p.periodS = program.periodS;
        p.amplitude = program.amplitude;
        p.offset = program.offset;
        break;
    case K::SetPoints:
        if (program.setPoints.empty() || program.setPoints.size() > kMaxLiveProgramSetPoints)
            throw bad("a program changed mid-run holds 1 to " + std::to_string(kMaxLiveProgramSetPoints)
                      + " set points, got " + std::to_string(program.setPoints.size()) + " (start a new run for more)");
        for (std::size_t i = 0; i < program.setPoints.size(); ++i) {
            const auto& [t, v] = program.setPoints[i];
            finite(t, "a set point's time");
            finite(v, "a set point's value");
            if (t < 0.0 || (i > 0 && t <= program.setPoints[i - 1].first))
                throw bad("set point " + std::to_string(i + 1) + ": times must be >= 0 s and ascending, got "
                          + std::to_string(t) + " s");
            p.setPoints[i] = program.setPoints[i];
        }
        p.setPointCount = static_cast<std::uint32_t>(program.setPoints.size());
        break;
    }
    return c;
}

Command Command::setOuterLoop(const control::TransferFunction& prefilter, const control::TransferFunction& controller,
                              double sampleRateHz)
{
    if (!(sampleRateHz > 0.0))
        throw std::invalid_argument("outer loop: sample rate must be positive, got " + std::to_string(sampleRateHz));
    Command c = of(Kind::SetOuterLoop);
    c.prefilter = discretise(prefilter, sampleRateHz, "prefilter F");
    c.controller = discretise(controller, sampleRateHz, "controller G");
    return c;
}

} // namespace posicast::engine
