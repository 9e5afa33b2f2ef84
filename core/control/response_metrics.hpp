#pragma once
// Figures of merit of a response to a stepwise reference, per step: overshoot, settling time within a stated
// band (seed 001 uses 3 %), residual vibration as an RMS after a window, the acceleration's RMS and its
// residual swing once the shaped reference has stopped moving. The reference is cut into segments at its
// steps; each segment runs from one step to the next (or to the end of the record).
//
// One API for every output: `posicast-cli run`, the session metrics, the Compare window and the what-if
// report all measure with StepMeter (directly, or through responseMetrics for a whole record), and every
// output states the band it used. StepMeter is online: fed sample by sample it keeps O(1) state, so a run
// of any length is measured in bounded memory.
//
// A reference that is not stepwise (an excitation: a sweep moves it every tick) has no steps to measure: a
// "step" per tick would read as overshoots of millions of percent. The caller says so in
// MetricOptions::stepsNotMeasured (decided once from the reference program, engine::stepsNotMeasured);
// then only the record's acceleration figures are measured and every output says why there are no steps.

#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace posicast::control {

struct MetricOptions {
    double settlingBand = 0.03;   // x / 100: the band is +- settlingBand * |step| around the new value
    double residualWindow = 2.0;  // [s] after the step, where the residual RMS starts
    double stepThreshold = 0.0;   // a change of the reference larger than this is a step
    // Empty: the reference is stepwise and its steps are measured. Otherwise why they are not, the
    // reference's kind ("sweep"): no step is opened, only the record's acceleration figures are measured.
    std::string stepsNotMeasured;

    // Throws std::invalid_argument naming a band outside (0, 1), a negative window or threshold.
    void validate() const;
};

struct StepMetrics {
    static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
    std::size_t begin = 0;     // first sample at the new value
    std::size_t end = 0;       // one past the segment's last sample
    double from = 0.0;         // reference before the step
    double to = 0.0;           // reference after the step
    double settlingBand = 0.0; // [-] the band the settling time was measured in (MetricOptions::settlingBand)
    double overshoot = 0.0;    // [-] largest excursion beyond `to`, as a fraction of |to - from| (0 if none)
    double settlingTime = 0.0; // [s] from the step until |y - to| stays within the band (interpolated
                               // between samples); NaN if the segment ends outside the band
    double residualRms = 0.0;  // RMS of y - to from residualWindow after the step to the segment's end;
                               // NaN if the segment is shorter than the window
    double rmsAcceleration = kNone;      // [acc unit] over the segment; NaN without acceleration
    double residualAcceleration = kNone; // [acc unit] half the peak-to-peak acceleration from the shaped
                                         // reference's last change in the segment to its end; NaN if < 2 samples
};

// One sample of a record. A NaN shaped reference means "as the reference"; a NaN acceleration "none".
struct MetricSample {
    double reference = 0.0;
    double output = 0.0;
    double shapedReference = std::numeric_limits<double>::quiet_NaN();
    double acceleration = std::numeric_limits<double>::quiet_NaN();
};

// The online form: add() one sample at a time; when a step of the reference closes the segment before it,
// add() returns true and completed() holds that segment's metrics; finish() closes the last one. O(1) state,
// add() never allocates or throws. With options.stepsNotMeasured set, add() and finish() never close a step.
class StepMeter {
public:
    // Throws std::invalid_argument naming a bad rate [Hz] or option.
    StepMeter(double sampleRate, const MetricOptions& options = {});

    [[nodiscard]] bool add(const MetricSample& s) noexcept;
    // Closes the open segment (if any) at the end of the record; true if it did. The meter can go on after.
    [[nodiscard]] bool finish() noexcept;
    const StepMetrics& completed() const { return m_completed; }

    // Over every sample added: the acceleration's RMS, and half its peak-to-peak swing since the shaped
    // reference last changed (NaN without acceleration or with fewer than two samples there).
    double rmsAcceleration() const;
    double residualAcceleration() const;
    std::size_t samples() const { return m_samples; }
    const MetricOptions& options() const { return m_options; }
    bool measuresSteps() const { return m_measuresSteps; }

private:
    // Peak-to-peak of the acceleration since the last change of the shaped reference.
    struct Swing {
        double lo = 0.0, hi = 0.0;
        std::size_t count = 0;
        void restart(double a) noexcept;
        void add(double a) noexcept;
        double half() const;
    };
    void open(std::size_t k, double from, double to) noexcept;
    void close(std::size_t end) noexcept;

    double m_rate;
    MetricOptions m_options;
    bool m_measuresSteps;   // options.stepsNotMeasured is empty
    std::size_t m_samples = 0;
    double m_previousReference = 0.0;
    double m_previousShaped = 0.0;
    double m_accSquares = 0.0;
    std::size_t m_accCount = 0;
    Swing m_recordSwing;

    // The open segment.
    bool m_open = false;
    StepMetrics m_current;
    std::size_t m_windowStart = 0;
    double m_beyond = 0.0;
    bool m_everOutside = false;
    std::size_t m_lastOutside = 0;
    double m_errorOutside = 0.0; // |y - to| at m_lastOutside
    bool m_haveNextError = false;
    double m_nextError = 0.0;    // |y - to| at m_lastOutside + 1
    double m_residualSquares = 0.0;
    std::size_t m_residualCount = 0;
    double m_segmentAccSquares = 0.0;
    std::size_t m_segmentAccCount = 0;
    Swing m_segmentSwing;

    StepMetrics m_completed;
};

// The metrics of a whole record: every step, and the record's acceleration figures.
struct ResponseMetrics {
    double settlingBand = 0.0;                        // [-] the band every step was measured in
    std::string stepsNotMeasured;                     // MetricOptions::stepsNotMeasured: empty if the steps were
                                                      // measured (then an empty `steps` means none happened)
    std::vector<StepMetrics> steps;
    double rmsAcceleration = StepMetrics::kNone;      // over the whole record
    double residualAcceleration = StepMetrics::kNone; // from the shaped reference's last change to the end

    const StepMetrics* firstStep() const { return steps.empty() ? nullptr : &steps.front(); }
};

// A record on one grid; shapedReference and acceleration may be empty (reference and output must match).
struct ResponseRecord {
    std::span<const double> reference;
    std::span<const double> output;
    std::span<const double> shapedReference;
    std::span<const double> acceleration;
};

// StepMeter over a whole record. Throws std::invalid_argument naming a length mismatch, a bad rate or option.
ResponseMetrics responseMetrics(const ResponseRecord& record, double sampleRate, const MetricOptions& options = {});

// The steps only (responseMetrics(...).steps without acceleration).
std::vector<StepMetrics> stepMetrics(std::span<const double> reference, std::span<const double> output,
                                     double sampleRate, const MetricOptions& options = {});

// RMS acceleration of b over a (the "ratio" column of a comparison); NaN if a's is zero or missing.
double rmsRatio(double rmsA, double rmsB);

} // namespace posicast::control
