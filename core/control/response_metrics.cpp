#include "core/control/response_metrics.hpp"

#include "core/control/number_text.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace posicast::control {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double at(std::span<const double> v, std::size_t k) { return k < v.size() ? v[k] : kNaN; }
} // namespace

void MetricOptions::validate() const
{
    if (!(settlingBand > 0.0 && settlingBand < 1.0))
        throw std::invalid_argument("settling band = " + numberText(settlingBand) + ": must be in (0, 1)");
    if (!(residualWindow >= 0.0 && std::isfinite(residualWindow)))
        throw std::invalid_argument("residual window = " + numberText(residualWindow) + " s: must be >= 0");
    if (!(stepThreshold >= 0.0 && std::isfinite(stepThreshold)))
        throw std::invalid_argument("step threshold = " + numberText(stepThreshold) + ": must be >= 0");
}

void StepMeter::Swing::restart(double a) noexcept
{
    count = 0;
    add(a);
}

void StepMeter::Swing::add(double a) noexcept
{
    if (!std::isfinite(a))
        return;
    lo = count == 0 ? a : std::min(lo, a);
    hi = count == 0 ? a : std::max(hi, a);
    ++count;
}

double StepMeter::Swing::half() const { return count >= 2 ? (hi - lo) / 2.0 : kNaN; }

StepMeter::StepMeter(double sampleRate, const MetricOptions& options)
    : m_rate(sampleRate), m_options(options), m_measuresSteps(options.stepsNotMeasured.empty())
{
    if (!(std::isfinite(sampleRate) && sampleRate > 0.0))
        throw std::invalid_argument("rate = " + numberText(sampleRate) + " Hz: the sample rate must be > 0");
    options.validate();
}

void StepMeter::open(std::size_t k, double from, double to) noexcept
{
    m_open = true;
    m_current = StepMetrics{};
    m_current.begin = k;
    m_current.from = from;
    m_current.to = to;
    m_current.settlingBand = m_options.settlingBand;
    m_windowStart = k + static_cast<std::size_t>(std::ceil(m_options.residualWindow * m_rate));
    m_beyond = 0.0;
    m_everOutside = false;
    m_haveNextError = false;
    m_residualSquares = 0.0;
    m_residualCount = 0;
    m_segmentAccSquares = 0.0;
    m_segmentAccCount = 0;
    m_segmentSwing.count = 0;
}

void StepMeter::close(std::size_t end) noexcept
{
    StepMetrics m = m_current;
    m.end = end;
    const double step = std::abs(m.to - m.from);
    const double band = m_options.settlingBand * step;
    m.overshoot = m_beyond / step;
    if (!m_everOutside) {
        m.settlingTime = 0.0;
    } else if (!m_haveNextError) {
        m.settlingTime = kNaN;
    } else {
        // |e| falls through the band between the last sample outside and the next one: interpolate.
        const double fraction = (m_errorOutside - band) / (m_errorOutside - m_nextError);
        m.settlingTime = (static_cast<double>(m_lastOutside - m.begin) + fraction) / m_rate;
    }
    m.residualRms = m_residualCount > 0 ? std::sqrt(m_residualSquares / static_cast<double>(m_residualCount)) : kNaN;
    m.rmsAcceleration = m_segmentAccCount > 0 ? std::sqrt(m_segmentAccSquares / static_cast<double>(m_segmentAccCount)) : kNaN;
    m.residualAcceleration = m_segmentSwing.half();
    m_completed = m;
    m_open = false;
}

bool StepMeter::add(const MetricSample& s) noexcept
{
    const std::size_t k = m_samples++;
    const double shaped = std::isnan(s.shapedReference) ? s.reference : s.shapedReference;
    bool closed = false;
    if (m_measuresSteps && k > 0 && std::abs(s.reference - m_previousReference) > m_options.stepThreshold) {
        if (m_open) {
            close(k);
            closed = true;
        }
        open(k, m_previousReference, s.reference);
    }
    // The move goes on while the shaped reference changes; the residual swing counts from its last change.
    const bool moved = k == 0 || std::abs(shaped - m_previousShaped) > 1e-12 * (1.0 + std::abs(s.reference));
    if (moved)
        m_recordSwing.restart(s.acceleration);
    else
        m_recordSwing.add(s.acceleration);
    if (std::isfinite(s.acceleration)) {
        m_accSquares += s.acceleration * s.acceleration;
        ++m_accCount;
    }

    if (m_open) {
        const double error = s.output - m_current.to;
        const double direction = m_current.to > m_current.from ? 1.0 : -1.0;
        m_beyond = std::max(m_beyond, direction * error);
        if (std::abs(error) > m_options.settlingBand * std::abs(m_current.to - m_current.from)) {
            m_everOutside = true;
            m_lastOutside = k;
            m_errorOutside = std::abs(error);
            m_haveNextError = false;
        } else if (m_everOutside && !m_haveNextError) {
            m_nextError = std::abs(error);
            m_haveNextError = true;
        }
        if (k >= m_windowStart) {
            m_residualSquares += error * error;
            ++m_residualCount;
        }
        if (std::isfinite(s.acceleration)) {
            m_segmentAccSquares += s.acceleration * s.acceleration;
            ++m_segmentAccCount;
        }
        if (moved || k == m_current.begin)
            m_segmentSwing.restart(s.acceleration);
        else
            m_segmentSwing.add(s.acceleration);
    }
    m_previousReference = s.reference;
    m_previousShaped = shaped;
    return closed;
}

bool StepMeter::finish() noexcept
{
    if (!m_open)
        return false;
    close(m_samples);
    return true;
}

double StepMeter::rmsAcceleration() const
{
    return m_accCount > 0 ? std::sqrt(m_accSquares / static_cast<double>(m_accCount)) : kNaN;
}

double StepMeter::residualAcceleration() const { return m_recordSwing.half(); }

ResponseMetrics responseMetrics(const ResponseRecord& record, double sampleRate, const MetricOptions& options)
{
    if (record.reference.size() != record.output.size())
        throw std::invalid_argument("output has " + control::numberText(record.output.size()) + " samples, the reference "
                                    + control::numberText(record.reference.size()) + ": they must match");
    StepMeter meter(sampleRate, options);
    ResponseMetrics m;
    m.settlingBand = options.settlingBand;
    m.stepsNotMeasured = options.stepsNotMeasured;
    for (std::size_t k = 0; k < record.reference.size(); ++k)
        if (meter.add({record.reference[k], record.output[k], at(record.shapedReference, k), at(record.acceleration, k)}))
            m.steps.push_back(meter.completed());
    if (meter.finish())
        m.steps.push_back(meter.completed());
    m.rmsAcceleration = meter.rmsAcceleration();
    m.residualAcceleration = meter.residualAcceleration();
    return m;
}

std::vector<StepMetrics> stepMetrics(std::span<const double> reference, std::span<const double> output,
                                     double sampleRate, const MetricOptions& options)
{
    return responseMetrics({reference, output, {}, {}}, sampleRate, options).steps;
}

double rmsRatio(double rmsA, double rmsB) { return rmsA > 0.0 ? rmsB / rmsA : kNaN; }

} // namespace posicast::control
