#include "core/engine/commands.hpp"

#include "core/control/iir.hpp"
#include "core/control/number_text.hpp"
#include "core/control/impulse_shapers.hpp"
#include "core/control/lti.hpp"
#include "core/control/pole_zero_shaper.hpp"
#include "core/control/status.hpp"
#include "core/engine/experiment.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace posicast::engine {
namespace {

OuterLoopSections discretise(const control::TransferFunction& tf, double sampleRateHz, const char* what)
{
    const int order = tf.denominator().degree();
    if (order > static_cast<int>(kMaxOuterLoopOrder))
        throw std::invalid_argument(std::string(what) + ": order " + control::numberText(order) + " above "
                                    + control::numberText(kMaxOuterLoopOrder));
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
        throw std::invalid_argument("shaper: needs 1 to " + control::numberText(kMaxShaperModes) + " modes, got "
                                    + control::numberText(spec.modeCount));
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
              && static_cast<int>(LiveProgram::Kind::SetPoints) == static_cast<int>(ReferenceProgram::Kind::SetPoints)
              && static_cast<int>(LiveProgram::Kind::Sweep) == static_cast<int>(ReferenceProgram::Kind::Sweep)
              && static_cast<int>(LiveProgram::Kind::Multisine) == static_cast<int>(ReferenceProgram::Kind::Multisine)
              && static_cast<int>(LiveProgram::Kind::Pulses) == static_cast<int>(ReferenceProgram::Kind::Pulses));

Command Command::setProgram(const ReferenceProgram& program, const ExcitationBounds& rig)
{
    program.validate().within("reference program").orThrow();
    program.validateOn(rig).within("reference program").orThrow();
    using K = ReferenceProgram::Kind;
    if (program.kind == K::Steps && program.levels.size() > kMaxLiveProgramLevels)
        throw std::invalid_argument(control::message("reference program: a program changed mid-run holds up to ",
                                                     kMaxLiveProgramLevels, " levels, got ", program.levels.size(),
                                                     " (start a new run for more)"));
    if (program.kind == K::SetPoints && program.setPoints.size() > kMaxLiveProgramSetPoints)
        throw std::invalid_argument(control::message("reference program: a program changed mid-run holds up to ",
                                                     kMaxLiveProgramSetPoints, " set points, got ", program.setPoints.size(),
                                                     " (start a new run for more)"));
    Command c = of(Kind::SetProgram);
    LiveProgram& p = c.program;
    p.kind = static_cast<LiveProgram::Kind>(program.kind);
    p.startS = program.startS;
    p.intervalS = program.intervalS;
    p.repeat = program.repeat;
    p.amplitude = program.amplitude;
    p.periodS = program.periodS;
    p.offset = program.offset;
    if (program.kind == K::Steps) {
        std::copy(program.levels.begin(), program.levels.end(), p.levels.begin());
        p.levelCount = static_cast<std::uint32_t>(program.levels.size());
    }
    if (program.kind == K::SetPoints) {
        std::copy(program.setPoints.begin(), program.setPoints.end(), p.setPoints.begin());
        p.setPointCount = static_cast<std::uint32_t>(program.setPoints.size());
    }
    if (program.isExcitation())
        p.excitation = ident::designExcitation(program.excitationSettings(), rig.sampleRateHz);
    return c;
}

Command Command::setOuterLoop(const control::TransferFunction& prefilter, const control::TransferFunction& controller,
                              double sampleRateHz)
{
    if (!(sampleRateHz > 0.0))
        throw std::invalid_argument("outer loop: sample rate must be positive, got " + control::numberText(sampleRateHz));
    Command c = of(Kind::SetOuterLoop);
    c.prefilter = discretise(prefilter, sampleRateHz, "prefilter F");
    c.controller = discretise(controller, sampleRateHz, "controller G");
    return c;
}

} // namespace posicast::engine
