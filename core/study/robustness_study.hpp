#pragma once
// Monte-Carlo over a rig's uncertain parameters (the rig file's "uncertain" list): N samples drawn by Latin
// hypercube from a seed, each giving the linearised closed-loop modes and, optionally, a full nonlinear
// headless run of an experiment; for every shaper (designed once, on the nominal rig's modes) the residual
// vibration on each sample's modes and the settling time of its run; summaries with median, p95, worst
// case and the worst sample's parameters; and the recommendation: the shortest shaper whose p95 residual
// vibration stays under V_tol. Samples run in parallel, each single-threaded and deterministic: the
// result does not depend on the number of threads.

#include "core/control/impulse_sequence.hpp"
#include "core/control/mode.hpp"
#include "core/control/shaper_registry.hpp"
#include "core/engine/commands.hpp"
#include "core/engine/experiment.hpp"

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace posicast::study {

// One shaper of the study: a method of the registry designed for the first `modes` nominal modes. For SI
// (spec.method Si) one program keeps V <= the study's V_tol over the family's spread of each of those
// modes (omega_n and zeta ranges over the samples; spec.insensitivity and V are set from the study).
struct StudyShaper {
    control::ShaperSpec spec;
    std::uint32_t modes = 1;
};

struct StudyOptions {
    std::size_t samples = 200;           // N, 1 .. 100000
    std::uint64_t seed = 1;
    std::vector<StudyShaper> shapers;
    std::uint32_t evaluatedModes = 1;    // residual vibration: the largest over the sample's first K modes
    double tolerableVibration = 0.05;    // V_tol of the recommendation (and of SI) [-]
    std::optional<engine::ExperimentConfig> experiment; // a nonlinear run per sample and shaper
    unsigned threads = 0;                // 0: every core (std::thread::hardware_concurrency)

    // std::invalid_argument naming the value and range, or an experiment whose reference is not stepwise.
    void validate(const engine::RigConfig& rig) const;
};

// Median, 95th percentile (nearest rank on the sorted values), worst (largest) and the sample it came from;
// NaN values (a run that never settled) count as worst.
struct Distribution {
    double median = 0.0;
    double p95 = 0.0;
    double worst = 0.0;
    std::size_t worstSample = 0;
    std::size_t missing = 0; // NaN values (never settled)
};
Distribution distributionOf(const std::vector<double>& values);

struct ShaperOutcome {
    StudyShaper shaper;
    std::string title;                    // "ZVD", "ZVD x3" (three modes)
    control::ImpulseSequence sequence;    // as designed on the nominal modes
    std::vector<control::Mode> designModes;
    std::vector<double> residualVibration; // per sample [-]
    std::vector<double> settlingTime;     // per sample [s], worst over the run's steps (with an experiment)
    std::vector<double> residualAcceleration; // per sample [acc unit], worst over the run's steps
    Distribution vibration;
    Distribution settling;
    Distribution acceleration;
};

struct StudyResult {
    std::vector<qft::UncertainParameter> parameters;
    std::vector<std::vector<double>> samples;           // [sample][parameter]
    std::vector<control::Mode> nominalModes;
    std::vector<std::vector<control::Mode>> modes;      // [sample][mode], ascending
    std::vector<Distribution> modeFrequency;            // per nominal mode: omega_n over the samples
    std::vector<Distribution> modeDamping;              // per nominal mode: zeta
    std::vector<double> modeFrequencyMin, modeFrequencyMax, modeDampingMin, modeDampingMax;
    std::vector<ShaperOutcome> shapers;
    std::optional<std::size_t> recommended;             // index into shapers
    unsigned threads = 1;
};

// Latin hypercube on the box: one value per stratum of each parameter, strata shuffled per parameter,
// uniform within the stratum; a std::mt19937_64 from seed (values from its raw output, so the same on
// every platform).
std::vector<std::vector<double>> latinHypercube(const std::vector<qft::UncertainParameter>& box, std::size_t n,
                                                std::uint64_t seed);

// progress(done, total) from any thread as samples finish; cancel stops between samples (result partial).
using StudyProgress = std::function<void(std::size_t done, std::size_t total)>;
StudyResult runStudy(const engine::RigConfig& rig, const StudyOptions& options, const StudyProgress& progress = {},
                     const std::atomic<bool>* cancel = nullptr);

// Runs the experiment on rig to its end without a worker thread and measures every step (response_metrics):
// the worst settling time and residual acceleration over the steps (NaN when a step never settled).
struct RunMeasure {
    double settlingTime = 0.0;
    double residualAcceleration = 0.0;
};
// shaper: a SetShaper command applied (and switched on) before the first tick, or nullptr for the experiment's own.
RunMeasure runHeadless(const engine::RigConfig& rig, const engine::ExperimentConfig& experiment,
                       const engine::Command* shaper = nullptr);

} // namespace posicast::study
