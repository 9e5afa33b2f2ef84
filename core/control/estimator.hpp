#pragma once
// Online estimation of A and B of the pole/zero shaper (seed 000 section 4).
//
// Regressors (Eq. 14): x1 = (1 - M) y, x2 = s M y, x3 = M u, ym = M y, which satisfy
// A x1 + B x2 = x3 - ym (Eq. 16) for the plant of Eq. 2; Rls2 fits (A, B) to that relation.
// The filters on y use Tustin, the one on u ZOH (see lti.hpp for why), so that all four are the
// samples at t_k of the continuous signals of Eq. 14.
//
// Timing convention of step(u, y): y is the measurement taken at t_k, u the command applied from t_k
// on (held until t_{k+1}). Pass them in that alignment; a one-sample skew biases the estimate.

#include "core/control/reference_model.hpp"
#include "core/control/rls.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace posicast::control {

class Regressors {
public:
    struct Sample {
        double x1; // (1 - M) y
        double x2; // s M y
        double x3; // M u
        double ym; // M y
    };

    Regressors(const ReferenceModel& model, double samplePeriod);
    Sample step(double u, double y) noexcept
    {
        const ModelFilter::Outputs fy = m_onMeasurement.step(y);
        const ModelFilter::Outputs fu = m_onCommand.step(u);
        return {fy.complement, fy.derivative, fu.model, fy.model};
    }
    // At rest with constant u and y (for a rig that starts away from zero).
    void reset(double u = 0.0, double y = 0.0) noexcept
    {
        m_onCommand.reset(u);
        m_onMeasurement.reset(y);
    }

private:
    ModelFilter m_onMeasurement; // Tustin
    ModelFilter m_onCommand;     // ZOH
};

struct EstimatorOptions {
    ReferenceModel model;       // M of Eq. 10; default 144/(s+12)^2
    double samplePeriod = 0.002; // [s]; the seed's arm runs at 500 Hz
    double startDelay = 0.0;     // [s] before the first update (seed 000 Fig. 7 postpones 2 s)
    double memory = 2.0;         // [s] forgetting time: lambda = exp(-h / memory)
    double initialCovariance = 10.0;
    double maxTrace = 0.0;       // <= 0: trace of the initial covariance
    // Excitation gate [unit of y]: a sample updates the estimate only if max(|x1|, |x2| / wm) reaches
    // it. Below it the regressors are measurement noise, which carries no information about A and B
    // but biases them (errors in the variables: noise in y enters x1, x2 and the target together and
    // pulls A, B towards C = 0); such samples are neither used nor allowed to make the RLS forget.
    // Set it to a few times the noise on y (e.g. 3 encoder counts); 0 switches the gate off.
    double excitationThreshold = 0.0;
    double initialA = 1.0;       // A = 1, B = 0: C = 1, no compensation (seed 000 section 5)
    double initialB = 0.0;

    void validate() const; // throws std::invalid_argument naming the bad value
};

class Estimator {
public:
    struct Estimate {
        double a;
        double b;
        bool adapting; // started, not frozen
        bool updated;  // adapting and excited: this sample updated A, B
    };

    explicit Estimator(const EstimatorOptions& options = {});

    // One sample (see the timing convention above). The regressor filters always run, so that they
    // are settled when adaptation starts or resumes; the RLS update only when adapting and the sample
    // is usable (usable = false: a rig fault, an emergency stop, a saturated command; such a sample
    // neither updates nor makes the RLS forget). A NaN or infinite u or y is skipped (nothing changes).
    Estimate step(double u, double y, bool usable = true) noexcept
    {
        if (!std::isfinite(u) || !std::isfinite(y)) // a faulty sample must not poison the filter states
            return {a(), b(), false, false};
        const Regressors::Sample s = m_regressors.step(u, y);
        m_lastRegressors = s;
        const bool started = m_samplesUntilStart == 0; // sample k adapts from t_k = k h >= startDelay
        if (!started)
            --m_samplesUntilStart;
        const bool adapting = started && !m_frozen;
        const double excitation = std::max(std::abs(s.x1), std::abs(s.x2) / m_options.model.naturalFrequency);
        const bool update = adapting && usable && excitation >= m_options.excitationThreshold;
        if (update)
            m_rls.update({s.x1, s.x2}, s.x3 - s.ym); // Eq. 16
        return {m_rls.estimate()(0), m_rls.estimate()(1), adapting, update};
    }

    void freeze(bool frozen) noexcept { m_frozen = frozen; }
    bool frozen() const { return m_frozen; }
    // Back to the initial A, B and covariance; the filters and the start delay are left as they are.
    void reset() noexcept;
    // Everything from the beginning, filters at rest with constant u and y, start delay re-armed.
    void restart(double u = 0.0, double y = 0.0) noexcept;

    double a() const { return m_rls.estimate()(0); }
    double b() const { return m_rls.estimate()(1); }
    const Rls2& rls() const { return m_rls; }
    const Regressors::Sample& lastRegressors() const { return m_lastRegressors; }
    const EstimatorOptions& options() const { return m_options; }

private:
    EstimatorOptions m_options;
    Regressors m_regressors;
    Rls2 m_rls;
    std::int64_t m_startSamples;
    std::int64_t m_samplesUntilStart;
    bool m_frozen = false;
    Regressors::Sample m_lastRegressors{};
};

} // namespace posicast::control
