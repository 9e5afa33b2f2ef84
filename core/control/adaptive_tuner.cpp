#include "core/control/adaptive_tuner.hpp"

#include "core/control/number_text.hpp"
#include "core/control/shaper_registry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace posicast::control {

namespace {
const AdaptiveTunerOptions& validated(const AdaptiveTunerOptions& o)
{
    if (o.fixedModes.size() > AdaptiveShaperTuner::kMaxFixedModes)
        throw std::invalid_argument(control::numberText(o.fixedModes.size()) + " fixed modes: at most " +
                                    control::numberText(AdaptiveShaperTuner::kMaxFixedModes));
    for (const Mode& m : o.fixedModes)
        validateMode(m);
    if (!(o.retuneTolerance >= 0.0) || !std::isfinite(o.retuneTolerance))
        throw std::invalid_argument("retune tolerance " + numberText(o.retuneTolerance) + " must be zero or positive");
    return o;
}
} // namespace

AdaptiveShaperTuner::AdaptiveShaperTuner(const AdaptiveTunerOptions& options)
    : m_map(validated(options).model, options.guards),
      m_designer(options.spec, options.sampleRate, options.maxDuration),
      m_shaper(m_designer),
      m_poleZero(options.model, 1.0 / options.sampleRate),
      m_kind(shaperMethodInfo(options.spec.method).kind),
      m_modeCount(options.fixedModes.size() + 1),
      m_tolerance(options.retuneTolerance)
{
    for (std::size_t i = 0; i < options.fixedModes.size(); ++i)
        m_modes[i + 1] = options.fixedModes[i];
}

bool AdaptiveShaperTuner::adopt(const ShaperSpec& spec, std::span<const Mode> modes, const ImpulseSequence& impulses,
                                const PoleZeroParameters& poleZero) noexcept
{
    const ShaperKind kind = shaperMethodInfo(spec.method).kind;
    if (modes.size() > kMaxModes || !isValidShaperSpec(spec))
        return false;
    if (kind == ShaperKind::Impulse) {
        if (modes.empty() || !ShaperTaps::trySample(impulses, m_designer.sampleRate(), m_scratch)
            || !m_shaper.retune(m_scratch))
            return false;
    } else if (kind == ShaperKind::PoleZero) {
        if (!std::isfinite(poleZero.a) || !std::isfinite(poleZero.b))
            return false;
        m_poleZero.setParameters(poleZero.a, poleZero.b);
    }
    m_designer.setSpec(spec);
    m_kind = kind;
    m_modeCount = std::max<std::size_t>(modes.size(), 1);
    std::copy(modes.begin(), modes.end(), m_modes.begin());
    m_haveDesign = !modes.empty();
    m_lastOutcome = RetuneOutcome::Unchanged;
    return true;
}

RetuneOutcome AdaptiveShaperTuner::update(double a, double b) noexcept
{
    m_tuning = m_map(a, b); // Eq. 17-18 with the guards
    switch (m_kind) {
    case ShaperKind::Passthrough: m_lastOutcome = RetuneOutcome::Unchanged; break;
    case ShaperKind::Impulse: m_lastOutcome = retuneImpulses(); break;
    case ShaperKind::PoleZero: m_lastOutcome = retunePoleZero(a, b); break;
    }
    return m_lastOutcome;
}

RetuneOutcome AdaptiveShaperTuner::retuneImpulses() noexcept
{
    // A design that solves a program (SI: GLPK, milliseconds, allocating) has no place in a tick: such a
    // method keeps the design it was adopted with, and every redesign is refused (and flagged).
    if (m_tuning.nonFinite || shaperMethodInfo(m_designer.spec().method).usesInsensitivity)
        return RetuneOutcome::Refused;
    // Without a design yet, the guarded estimate is the best there is (seed 000 starts so: T = 0.6 s).
    if (m_haveDesign && (m_tuning.aMinActed || m_tuning.zetaMaxActed))
        return RetuneOutcome::Held;
    const Mode& mode = m_tuning.mode;
    const Mode& designed = m_modes[0];
    if (m_haveDesign && std::abs(mode.naturalFrequency - designed.naturalFrequency) <= m_tolerance * designed.naturalFrequency
        && std::abs(mode.damping - designed.damping) <= m_tolerance)
        return RetuneOutcome::Unchanged;
    const Mode previous = m_modes[0];
    m_modes[0] = mode;
    if (!m_designer.design(modes(), m_scratch) || !m_shaper.retune(m_scratch)) {
        m_modes[0] = previous;
        return RetuneOutcome::Refused;
    }
    m_haveDesign = true;
    return RetuneOutcome::Retuned;
}

RetuneOutcome AdaptiveShaperTuner::retunePoleZero(double a, double b) noexcept
{
    // The same guards as the delayed-input map: A < A_min would invert or blow up the first-sample
    // kick of Eq. 12, a non-finite A or B would poison the output.
    if (m_tuning.nonFinite || m_tuning.aMinActed)
        return RetuneOutcome::Refused;
    if (a == m_poleZero.a() && b == m_poleZero.b())
        return RetuneOutcome::Unchanged;
    m_poleZero.setParameters(a, b); // Eq. 12 with the estimates
    return RetuneOutcome::Retuned;
}

} // namespace posicast::control
