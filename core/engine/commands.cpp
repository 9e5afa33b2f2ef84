#include "core/engine/commands.hpp"

#include "core/control/impulse_shapers.hpp"
#include "core/control/lti.hpp"
#include "core/control/pole_zero_shaper.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace posicast::engine {
namespace {

DiscreteTf discretise(const ContinuousTf& tf, double sampleRateHz, const char* what)
{
    if (tf.denominator.empty() || tf.numerator.empty())
        throw std::invalid_argument(std::string(what) + ": empty transfer function");
    const std::size_t order = tf.denominator.size() - 1;
    if (order > kMaxOuterLoopOrder)
        throw std::invalid_argument(std::string(what) + ": order " + std::to_string(order) + " above "
                                    + std::to_string(kMaxOuterLoopOrder));
    const control::DiscreteTransferFunction h = control::toDiscreteTransferFunction(
        control::discretiseTustin(control::toStateSpace(transferFunction(tf)), 1.0 / sampleRateHz));
    DiscreteTf out;
    out.order = static_cast<std::uint32_t>(std::max(h.a.size(), h.b.size()) - 1);
    if (out.order > kMaxOuterLoopOrder)
        throw std::invalid_argument(std::string(what) + ": discretised order too high");
    for (std::size_t i = 0; i < h.b.size(); ++i)
        out.b[i] = h.b[i] / h.a[0];
    for (std::size_t i = 0; i < h.a.size(); ++i)
        out.a[i] = h.a[i] / h.a[0];
    return out;
}

} // namespace

control::TransferFunction transferFunction(const ContinuousTf& tf)
{
    // ContinuousTf is in descending powers of s, Polynomial in ascending ones.
    return {control::Polynomial(std::vector<double>(tf.numerator.rbegin(), tf.numerator.rend())),
            control::Polynomial(std::vector<double>(tf.denominator.rbegin(), tf.denominator.rend()))};
}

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
    const control::ShaperSpec design{spec.method, spec.eiTolerance};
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

Command Command::setOuterLoop(const ContinuousTf& prefilter, const ContinuousTf& controller, double sampleRateHz)
{
    if (!(sampleRateHz > 0.0))
        throw std::invalid_argument("outer loop: sample rate must be positive, got " + std::to_string(sampleRateHz));
    Command c = of(Kind::SetOuterLoop);
    c.prefilter = discretise(prefilter, sampleRateHz, "prefilter F");
    c.controller = discretise(controller, sampleRateHz, "controller G");
    return c;
}

} // namespace posicast::engine
