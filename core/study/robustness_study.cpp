#include "core/study/robustness_study.hpp"

#include "core/control/impulse_shapers.hpp"
#include "core/control/number_text.hpp"
#include "core/control/response_metrics.hpp"
#include "core/control/specified_insensitivity.hpp"
#include "core/control/status.hpp"
#include "core/engine/modal.hpp"
#include "core/engine/pipeline.hpp"
#include "core/engine/uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <numeric>
#include <random>
#include <stdexcept>
#include <thread>

namespace posicast::study {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A double in [0, 1) from the generator's raw 64 bits (the standard distributions differ between libraries).
double unitUniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// fn(i) for i in [0, n) on `threads` threads; each index runs once, on one thread. The first exception
// stops the others between indices and is rethrown here.
void parallelFor(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& fn,
                 const std::function<void()>& finishedOne, const std::atomic<bool>* cancel)
{
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::exception_ptr error;
    std::mutex errorMutex;
    const auto work = [&] {
        for (;;) {
            if (failed.load() || (cancel && cancel->load()))
                return;
            const std::size_t i = next.fetch_add(1);
            if (i >= n)
                return;
            try {
                fn(i);
            } catch (...) {
                const std::lock_guard lock(errorMutex);
                if (!error)
                    error = std::current_exception();
                failed = true;
                return;
            }
            if (finishedOne)
                finishedOne();
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t)
        pool.emplace_back(work);
    work();
    for (std::thread& t : pool)
        t.join();
    if (error)
        std::rethrow_exception(error);
}

std::string shaperTitle(const StudyShaper& s)
{
    std::string title(control::shaperMethodInfo(s.spec.method).title);
    if (s.modes > 1)
        title += control::message(" x", s.modes);
    return title;
}

} // namespace

void StudyOptions::validate(const engine::RigConfig& rig) const
{
    if (samples < 1 || samples > 100000)
        throw std::invalid_argument(control::message("samples = ", samples, ": must be in [1, 100000]"));
    if (rig.uncertain.empty())
        throw std::invalid_argument(rig.source.toStdString()
                                    + ": the rig declares no uncertain parameters (\"uncertain\" in the rig file)");
    if (shapers.empty())
        throw std::invalid_argument("shapers: none given; name at least one method");
    for (const StudyShaper& s : shapers) {
        const control::ShaperMethodInfo& info = control::shaperMethodInfo(s.spec.method);
        if (info.kind == control::ShaperKind::PoleZero)
            throw std::invalid_argument("method " + std::string(info.name)
                                        + ": the study takes the impulse shapers and off, not the pole/zero filter");
        if (s.modes < 1 || s.modes > engine::kMaxShaperModes)
            throw std::invalid_argument(control::message(shaperTitle(s), ": modes = ", s.modes, ": must be in [1, ",
                                                         engine::kMaxShaperModes, "]"));
        control::validateShaperSpec(s.spec);
    }
    if (evaluatedModes < 1 || evaluatedModes > engine::kMaxShaperModes)
        throw std::invalid_argument(control::message("evaluated modes = ", evaluatedModes, ": must be in [1, ",
                                                     engine::kMaxShaperModes, "]"));
    if (!(tolerableVibration > 0.0 && tolerableVibration <= control::kTolerableVibration.max))
        throw std::invalid_argument("V_tol = " + control::numberText(tolerableVibration) + ": must be in (0, "
                                    + control::numberText(control::kTolerableVibration.max) + "]");
    if (threads > 1024)
        throw std::invalid_argument(control::message("threads = ", threads, ": must be in [0, 1024]"));
    // The nonlinear runs are measured per step (settling, residual vibration): an excitation has none.
    const std::string why = experiment ? engine::stepsNotMeasured(experiment->reference.kind) : std::string();
    if (!why.empty())
        throw std::invalid_argument(control::message(experiment->source.toStdString(), ": the reference is an excitation (",
                                                     why, "), which has no steps to measure settling and residual "
                                                     "vibration on; give a stepwise experiment"));
}

Distribution distributionOf(const std::vector<double>& values)
{
    Distribution d;
    if (values.empty())
        return d;
    // NaN (a run that never settled) ranks above every number.
    const auto rank = [](double v) { return std::isnan(v) ? std::numeric_limits<double>::infinity() : v; };
    std::vector<double> sorted;
    for (std::size_t i = 0; i < values.size(); ++i) {
        d.missing += std::isnan(values[i]) ? 1 : 0;
        sorted.push_back(rank(values[i]));
        if (rank(values[i]) > rank(values[d.worstSample]))
            d.worstSample = i;
    }
    std::sort(sorted.begin(), sorted.end());
    const std::size_t n = sorted.size();
    const auto value = [](double v) { return std::isinf(v) ? kNaN : v; };
    d.median = value(n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]));
    d.p95 = value(sorted[static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(n))) - 1]);
    d.worst = value(sorted.back());
    return d;
}

std::vector<std::vector<double>> latinHypercube(const std::vector<qft::UncertainParameter>& box, std::size_t n,
                                                std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::vector<std::vector<double>> samples(n, std::vector<double>(box.size()));
    std::vector<std::size_t> strata(n);
    for (std::size_t d = 0; d < box.size(); ++d) {
        std::iota(strata.begin(), strata.end(), std::size_t{0});
        for (std::size_t i = n; i > 1; --i) // Fisher-Yates
            std::swap(strata[i - 1], strata[static_cast<std::size_t>(unitUniform(rng) * static_cast<double>(i))]);
        for (std::size_t i = 0; i < n; ++i) {
            const double u = (static_cast<double>(strata[i]) + unitUniform(rng)) / static_cast<double>(n);
            samples[i][d] = box[d].min + (box[d].max - box[d].min) * u;
        }
    }
    return samples;
}

RunMeasure runHeadless(const engine::RigConfig& rig, const engine::ExperimentConfig& experiment, const engine::Command* shaper)
{
    engine::Pipeline pipeline(rig, experiment);
    if (shaper) {
        pipeline.apply(*shaper);
        pipeline.apply(engine::Command::of(engine::Command::Kind::ShaperOn));
    }
    control::StepMeter meter(pipeline.sampleRateHz());
    RunMeasure measure;
    const auto take = [&](const control::StepMetrics& m) {
        measure.settlingTime = std::isnan(m.settlingTime) || std::isnan(measure.settlingTime)
                                   ? kNaN : std::max(measure.settlingTime, m.settlingTime);
        if (!std::isnan(m.residualAcceleration))
            measure.residualAcceleration = std::max(measure.residualAcceleration, m.residualAcceleration);
    };
    engine::Frame frame;
    while (!pipeline.finished()) {
        pipeline.step(frame);
        if ((frame.flags & engine::kRigFault) != 0)
            throw std::runtime_error(control::message("rig fault at tick ", frame.tick, ": ", pipeline.rig().faultMessage()));
        if (meter.add({frame.values[engine::kChanReference], frame.values[engine::kChanOutput],
                       frame.values[engine::kChanShapedReference], frame.values[engine::kChanAcceleration]}))
            take(meter.completed());
    }
    if (meter.finish())
        take(meter.completed());
    return measure;
}

StudyResult runStudy(const engine::RigConfig& rig, const StudyOptions& options, const StudyProgress& progress,
                     const std::atomic<bool>* cancel)
{
    options.validate(rig);
    StudyResult result;
    result.parameters = rig.uncertain;
    result.threads = options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
    result.samples = latinHypercube(rig.uncertain, options.samples, options.seed);
    result.nominalModes = engine::closedLoopModes(rig);
    const std::size_t modeCount = result.nominalModes.size();
    if (modeCount < options.evaluatedModes)
        throw std::invalid_argument(control::message("evaluated modes = ", options.evaluatedModes, ": the nominal rig has ",
                                                     modeCount, " underdamped closed-loop modes"));
    const std::size_t n = options.samples;
    const bool nonlinear = options.experiment.has_value();
    const std::size_t total = n * (nonlinear ? 1 + options.shapers.size() : 1);
    std::atomic<std::size_t> done{0};
    std::mutex progressMutex;
    const auto finishedOne = [&] {
        const std::size_t d = ++done;
        if (progress) {
            const std::lock_guard lock(progressMutex);
            progress(d, total);
        }
    };

    // The linearised closed-loop modes of every sample.
    result.modes.resize(n);
    parallelFor(n, result.threads, [&](std::size_t i) {
        std::vector<control::Mode> modes = engine::closedLoopModes(engine::rigSample(rig, result.samples[i]));
        modes.resize(std::min(modes.size(), modeCount));
        result.modes[i] = std::move(modes);
    }, finishedOne, cancel);
    if (cancel && cancel->load())
        return result;

    // The family's spread of each nominal mode.
    for (std::size_t k = 0; k < modeCount; ++k) {
        std::vector<double> w, z;
        for (const auto& modes : result.modes)
            if (k < modes.size()) {
                w.push_back(modes[k].naturalFrequency);
                z.push_back(modes[k].damping);
            }
        result.modeFrequency.push_back(distributionOf(w));
        result.modeDamping.push_back(distributionOf(z));
        result.modeFrequencyMin.push_back(w.empty() ? kNaN : *std::min_element(w.begin(), w.end()));
        result.modeFrequencyMax.push_back(w.empty() ? kNaN : *std::max_element(w.begin(), w.end()));
        result.modeDampingMin.push_back(z.empty() ? kNaN : *std::min_element(z.begin(), z.end()));
        result.modeDampingMax.push_back(z.empty() ? kNaN : *std::max_element(z.begin(), z.end()));
    }

    // Each shaper designed once on the nominal modes (SI: centred on the family's spread, as wide).
    for (const StudyShaper& s : options.shapers) {
        ShaperOutcome outcome;
        outcome.shaper = s;
        outcome.title = shaperTitle(s);
        if (s.spec.method == control::ShaperMethod::Off) {
            outcome.designModes.assign(result.nominalModes.begin(), result.nominalModes.begin() + 1);
        } else {
            const std::size_t m = std::min<std::size_t>(s.modes, modeCount);
            outcome.designModes.assign(result.nominalModes.begin(), result.nominalModes.begin() + static_cast<std::ptrdiff_t>(m));
            if (control::shaperMethodInfo(s.spec.method).usesInsensitivity) {
                // One program over the family's spread of every mode it shapes: omega and zeta ranges.
                control::SpecifiedInsensitivitySpec si;
                si.tolerableVibration = options.tolerableVibration;
                double width = 0.0;
                for (std::size_t k = 0; k < m; ++k) {
                    const auto damping = [](double z) { return std::clamp(z, 0.0, control::kMaxSiDamping); };
                    si.bands.push_back({result.modeFrequencyMin[k], result.modeFrequencyMax[k],
                                        damping(result.modeDampingMin[k]), damping(result.modeDampingMax[k])});
                    const double centre = 0.5 * (result.modeFrequencyMin[k] + result.modeFrequencyMax[k]);
                    outcome.designModes[k] = {centre, damping(0.5 * (result.modeDampingMin[k] + result.modeDampingMax[k]))};
                    width = std::max(width, (result.modeFrequencyMax[k] - result.modeFrequencyMin[k]) / centre);
                }
                outcome.shaper.spec.tolerableVibration = options.tolerableVibration;
                outcome.shaper.spec.insensitivity = std::min(width, control::kInsensitivity.max);
                outcome.sequence = control::designSpecifiedInsensitivity(si).sequence;
            } else {
                outcome.sequence = control::designShaper(outcome.shaper.spec, outcome.designModes);
            }
        }
        outcome.residualVibration.assign(n, kNaN);
        outcome.settlingTime.assign(n, kNaN);
        outcome.residualAcceleration.assign(n, kNaN);
        for (std::size_t i = 0; i < n; ++i) {
            double worst = 0.0;
            for (std::size_t k = 0; k < options.evaluatedModes; ++k)
                worst = k < result.modes[i].size() ? std::max(worst, control::residualVibration(outcome.sequence, result.modes[i][k]))
                                                   : kNaN;
            outcome.residualVibration[i] = worst;
        }
        result.shapers.push_back(std::move(outcome));
    }

    // The nonlinear runs: every sample with every shaper.
    if (nonlinear) {
        const std::size_t shaperCount = result.shapers.size();
        // The experiment without its own shaper or adaptation; each run gets the study's design at tick 0.
        engine::ExperimentConfig unshaped = *options.experiment;
        unshaped.shaper.enabled = false;
        unshaped.shaper.method = control::ShaperMethod::Off;
        unshaped.adaptive.enabled = false;
        std::vector<engine::Command> commands;
        for (const ShaperOutcome& o : result.shapers) {
            engine::Command c = engine::Command::of(engine::Command::Kind::SetShaper);
            c.shaper.method = o.shaper.spec.method;
            c.shaper.eiTolerance = o.shaper.spec.tolerableVibration;
            c.shaper.insensitivity = o.shaper.spec.insensitivity;
            c.shaper.modeCount = static_cast<std::uint32_t>(o.designModes.size());
            std::copy(o.designModes.begin(), o.designModes.end(), c.shaper.modes.begin());
            c.impulses = o.sequence;
            commands.push_back(c);
        }
        parallelFor(n * shaperCount, result.threads, [&](std::size_t job) {
            const std::size_t i = job / shaperCount;
            ShaperOutcome& outcome = result.shapers[job % shaperCount];
            const RunMeasure m = runHeadless(engine::rigSample(rig, result.samples[i]), unshaped,
                                             outcome.shaper.spec.method == control::ShaperMethod::Off ? nullptr : &commands[job % shaperCount]);
            outcome.settlingTime[i] = m.settlingTime;
            outcome.residualAcceleration[i] = m.residualAcceleration;
        }, finishedOne, cancel);
    }

    for (ShaperOutcome& o : result.shapers) {
        o.vibration = distributionOf(o.residualVibration);
        if (nonlinear) {
            o.settling = distributionOf(o.settlingTime);
            o.acceleration = distributionOf(o.residualAcceleration);
        }
    }
    for (std::size_t s = 0; s < result.shapers.size(); ++s) {
        const ShaperOutcome& o = result.shapers[s];
        if (o.shaper.spec.method == control::ShaperMethod::Off || !(o.vibration.p95 <= options.tolerableVibration))
            continue;
        if (!result.recommended || o.sequence.duration() < result.shapers[*result.recommended].sequence.duration())
            result.recommended = s;
    }
    return result;
}

} // namespace posicast::study
