#include "core/engine/period_stats.hpp"

#include "core/control/number_text.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace posicast::engine {

PeriodStats::PeriodStats(double nominalPeriodS) : m_nominal(nominalPeriodS)
{
    if (!(nominalPeriodS > 0.0) || !std::isfinite(nominalPeriodS))
        throw std::invalid_argument("nominal loop period must be a positive number of seconds, got "
                                    + control::numberText(nominalPeriodS));
}

void PeriodStats::add(double measuredPeriodS)
{
    ++m_n;
    const double delta = measuredPeriodS - m_mean;
    m_mean += delta / static_cast<double>(m_n);
    m_m2 += delta * (measuredPeriodS - m_mean);
    m_maxDeviation = std::fmax(m_maxDeviation, std::fabs(measuredPeriodS - m_nominal));
    if (measuredPeriodS > 2.0 * m_nominal)
        ++m_overruns;
}

void PeriodStats::reset()
{
    m_n = 0;
    m_mean = m_m2 = m_maxDeviation = 0.0;
    m_overruns = 0;
}

double PeriodStats::jitterS() const
{
    return m_n > 1 ? std::sqrt(m_m2 / static_cast<double>(m_n - 1)) : 0.0;
}

} // namespace posicast::engine
