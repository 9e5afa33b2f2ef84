#include "core/control/streaming_shaper.hpp"

#include "core/control/number_text.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>

namespace posicast::control {

namespace {
// An impulse within this fraction of a sample of a grid point sits on it (t = 0.02 s at 1 kHz is
// 19.999999999999996 samples in floating point, not a split between 19 and 20).
constexpr double kOnGrid = 1e-9;
constexpr double kMaxSamples = 2147483647.0; // 2^31 - 1

bool validRate(double rate) noexcept { return std::isfinite(rate) && rate > 0.0; }
} // namespace

ShaperTaps::ShaperTaps() noexcept { m_taps[0] = {0, 1.0}; }

bool ShaperTaps::trySample(const ImpulseSequence& sequence, double sampleRate, ShaperTaps& out) noexcept
{
    if (!validRate(sampleRate) || !(sequence.duration() * sampleRate + 1.0 < kMaxSamples))
        return false;
    ShaperTaps result;
    result.m_count = 0;
    result.m_sampleRate = sampleRate;
    const auto add = [&result](double position, double gain) {
        const auto delay = static_cast<std::uint32_t>(position);
        if (result.m_count > 0 && result.m_taps[result.m_count - 1].delay == delay)
            result.m_taps[result.m_count - 1].gain += gain;
        else
            result.m_taps[result.m_count++] = {delay, gain};
    };
    for (const Impulse& p : sequence.impulses()) {
        const double x = p.time * sampleRate; // [samples]
        const double nearest = std::round(x);
        if (std::abs(x - nearest) <= kOnGrid * std::max(1.0, x)) {
            add(nearest, p.amplitude);
            continue;
        }
        const double below = std::floor(x);
        const double fraction = x - below;
        add(below, (1.0 - fraction) * p.amplitude);
        add(below + 1.0, fraction * p.amplitude);
    }
    out = result;
    return true;
}

ShaperTaps ShaperTaps::sample(const ImpulseSequence& sequence, double sampleRate)
{
    if (!validRate(sampleRate))
        throw std::invalid_argument("rate = " + numberText(sampleRate) + " Hz: the sample rate must be a finite number > 0");
    ShaperTaps taps;
    if (!trySample(sequence, sampleRate, taps))
        throw std::invalid_argument("shaper duration " + numberText(sequence.duration())
                                    + " s: too many samples at " + numberText(sampleRate) + " Hz");
    return taps;
}

double ShaperTaps::gainSum() const noexcept
{
    double sum = 0.0;
    for (const Tap& t : taps())
        sum += t.gain;
    return sum;
}

ImpulseSequence ShaperTaps::sequence() const
{
    std::array<Impulse, kCapacity> impulses{};
    const double period = m_sampleRate > 0.0 ? 1.0 / m_sampleRate : 0.0;
    for (std::size_t i = 0; i < m_count; ++i)
        impulses[i] = {m_taps[i].delay * period, m_taps[i].gain};
    return ImpulseSequence(std::span<const Impulse>(impulses.data(), m_count));
}

ShaperDesigner::ShaperDesigner(const ShaperSpec& spec, double sampleRate, double maxDuration)
    : m_spec(spec), m_sampleRate(sampleRate), m_maxDelay(0)
{
    if (!validRate(sampleRate))
        throw std::invalid_argument("rate = " + numberText(sampleRate) + " Hz: the sample rate must be a finite number > 0");
    if (!(std::isfinite(maxDuration) && maxDuration > 0.0 && maxDuration * sampleRate + 2.0 < kMaxSamples))
        throw std::invalid_argument("maximum duration = " + numberText(maxDuration)
                                    + " s: must be > 0 and fewer than 2^31 samples");
    validateShaperSpec(spec);
    // The last impulse may split onto the sample after ceil(maxDuration * rate).
    m_maxDelay = static_cast<std::uint32_t>(std::ceil(maxDuration * sampleRate)) + 1;
}

bool ShaperDesigner::setSpec(const ShaperSpec& spec) noexcept
{
    if (!isValidShaperSpec(spec))
        return false;
    m_spec = spec;
    return true;
}

bool ShaperDesigner::design(std::span<const Mode> modes, ShaperTaps& out) const noexcept
{
    const std::optional<ImpulseSequence> sequence = tryDesignShaper(m_spec, modes);
    ShaperTaps taps;
    if (!sequence || !ShaperTaps::trySample(*sequence, m_sampleRate, taps) || taps.maxDelay() > m_maxDelay)
        return false;
    out = taps;
    return true;
}

ShaperTaps ShaperDesigner::designOrThrow(std::span<const Mode> modes) const
{
    const ShaperTaps taps = ShaperTaps::sample(designShaper(m_spec, modes), m_sampleRate);
    if (taps.maxDelay() > m_maxDelay)
        throw std::invalid_argument("shaper duration " + numberText(taps.maxDelay() / m_sampleRate)
                                    + " s: longer than the maximum of " + numberText(m_maxDelay / m_sampleRate) + " s");
    return taps;
}

StreamingShaper::StreamingShaper(std::uint32_t maxDelay, const ShaperTaps& taps)
    : m_taps(taps), m_maxDelay(maxDelay), m_history(std::bit_ceil(std::size_t{maxDelay} + 1), 0.0),
      m_mask(m_history.size() - 1)
{
    if (taps.maxDelay() > maxDelay)
        throw std::invalid_argument("shaper taps reach " + control::numberText(taps.maxDelay())
                                    + " samples, beyond the maximum delay of " + control::numberText(maxDelay));
}

StreamingShaper::StreamingShaper(const ShaperDesigner& designer, const ShaperTaps& taps)
    : StreamingShaper(designer.maxDelay(), taps)
{
}

double StreamingShaper::step(double r) noexcept
{
    m_history[m_head] = r;
    double y = 0.0;
    for (const Tap& t : m_taps.taps())
        y += t.gain * m_history[(m_head - t.delay) & m_mask];
    m_head = (m_head + 1) & m_mask;
    return y;
}

bool StreamingShaper::retune(const ShaperTaps& taps) noexcept
{
    if (taps.maxDelay() > m_maxDelay)
        return false;
    m_taps = taps;
    return true;
}

void StreamingShaper::reset(double value) noexcept { std::fill(m_history.begin(), m_history.end(), value); }

} // namespace posicast::control
