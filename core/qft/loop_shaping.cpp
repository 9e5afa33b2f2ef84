#include "core/qft/loop_shaping.hpp"

#include "core/qft/analysis.hpp"
#include "core/qft/frequency_grid.hpp"

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace posicast::qft {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMarginClampDb = 200.0;  // an empty set's -inf margin, finite for the optimiser

using Clock = std::chrono::steady_clock;

struct ConstraintFrequency {
    double omegaRadPerSec;
    std::complex<double> nominal;
    std::vector<BoundSolver> solvers;  // the specs that apply here
};

// L0's margin [dB] against the intersection of the bounds at c, at L0's exact phase
double marginAt(const ConstraintFrequency& c, const Controller& g)
{
    const std::complex<double> l0 = c.nominal * g.atFrequency(c.omegaRadPerSec);
    const double phaseDeg = nicholsPhaseDeg(l0);
    GainSet allowed = c.solvers.front().allowedAt(phaseDeg);
    for (std::size_t s = 1; s < c.solvers.size(); ++s)
        allowed = intersect(allowed, c.solvers[s].allowedAt(phaseDeg));
    return marginDb(allowed, toDb(std::abs(l0)));
}

class Problem {
public:
    Problem(const Design& design, const LoopShapingOptions& options, std::vector<double> omegas)
        : m_options(options), m_plants(design.plant.sample(design.sampling)), m_start(Clock::now())
    {
        const Rational nominal = design.plant.nominal();
        for (double w : omegas)
            addFrequency(design, nominal, w);
    }

    void addFrequency(const Design& design, const Rational& nominal, double w)
    {
        ConstraintFrequency c{w, nominal.frequencyResponse(w), {}};
        const FrequencyTemplate t{w, nominal.frequencyResponse(w), familyResponses(design, m_plants, w)};
        for (const Specification& s : design.specs)
            if (s.appliesAt(w))
                c.solvers.emplace_back(s, t);
        if (!c.solvers.empty())
            m_frequencies.push_back(std::move(c));
        m_best = {};  // the constraint set changed: the incumbent is re-established by the next stage
        m_haveBest = false;
    }

    const std::vector<ConstraintFrequency>& frequencies() const { return m_frequencies; }
    std::size_t constraintCount() const { return m_frequencies.size() + 1; }  // + stability

    // Constraint values (<= 0 is met) of x: requiredMargin - margin per frequency, then stability.
    void constraints(const double* x, double* out)
    {
        ++m_evaluations;
        const Controller g = m_options.structure.controller(x);
        for (std::size_t i = 0; i < m_frequencies.size(); ++i)
            out[i] = m_options.requiredMarginDb
                     - std::clamp(marginAt(m_frequencies[i], g), -kMarginClampDb, kMarginClampDb);
        const double maxRe = maxRealPart(g);
        out[m_frequencies.size()] = maxRe + m_options.stabilityMarginPerS;
        bool feasible = maxRe + m_options.stabilityMarginPerS <= 0.0;
        for (std::size_t i = 0; i < m_frequencies.size(); ++i)
            feasible = feasible && out[i] <= 0.0;
        if (feasible) {
            const double cost = objective(x);
            if (m_firstFeasibleEvaluation < 0) {
                m_firstFeasibleEvaluation = m_evaluations;
                m_firstFeasibleSeconds = std::chrono::duration<double>(Clock::now() - m_start).count();
            }
            if (!m_haveBest || cost < m_bestCost) {
                m_haveBest = true;
                m_bestCost = cost;
                m_best.assign(x, x + m_options.structure.parameterCount());
            }
        }
    }

    // log10 of the high-frequency gain: linear in the parameters
    double objective(const double* x) const
    {
        return std::log10(highFrequencyGain(m_options.structure.controller(x)));
    }

    double maxRealPart(const Controller& g) const
    {
        const Rational r = g.rational();
        double worst = -kInf;
        for (const Rational& p : m_plants) {
            const control::Polynomial characteristic = p.denominator() * r.denominator() + p.numerator() * r.numerator();
            for (const auto& z : characteristic.roots())
                worst = std::max(worst, z.real());
        }
        return std::isfinite(worst) ? worst : 0.0;
    }

    double worstMargin(const Controller& g) const
    {
        double worst = kInf;
        for (const ConstraintFrequency& c : m_frequencies)
            worst = std::min(worst, marginAt(c, g));
        return worst;
    }

    bool report(const char* stage)
    {
        if (!m_options.progress || m_evaluations - m_lastReport < 250)
            return true;
        m_lastReport = m_evaluations;
        return m_options.progress({stage, m_evaluations, m_haveBest,
                                   m_haveBest ? std::pow(10.0, m_bestCost) : kInf});
    }

    const LoopShapingOptions& m_options;
    std::vector<Rational> m_plants;
    std::vector<ConstraintFrequency> m_frequencies;
    Clock::time_point m_start;
    int m_evaluations = 0;
    int m_lastReport = 0;
    int m_firstFeasibleEvaluation = -1;
    double m_firstFeasibleSeconds = -1.0;
    bool m_haveBest = false;
    double m_bestCost = kInf;
    std::vector<double> m_best;
    bool m_cancelled = false;
    const char* m_stage = "global";
    nlopt_opt m_opt = nullptr;  // the running stage, for a cancel
};

// both stages are derivative-free: no gradient is asked for
double objectiveCallback(unsigned, const double* x, double*, void* data)
{
    return static_cast<Problem*>(data)->objective(x);
}

void constraintCallback(unsigned, double* result, unsigned, const double* x, double*, void* data)
{
    auto* p = static_cast<Problem*>(data);
    p->constraints(x, result);
    if (!p->report(p->m_stage)) {
        p->m_cancelled = true;
        nlopt_force_stop(p->m_opt);
    }
}

void runStage(Problem& problem, nlopt_algorithm algorithm, int maxEvaluations, const std::vector<double>& lower,
              const std::vector<double>& upper, std::vector<double>& x, const char* stage)
{
    const unsigned n = static_cast<unsigned>(x.size());
    nlopt_opt opt = nlopt_create(algorithm, n);
    nlopt_set_min_objective(opt, objectiveCallback, &problem);
    const std::vector<double> tolerances(problem.constraintCount(), 1e-9);
    nlopt_add_inequality_mconstraint(opt, static_cast<unsigned>(problem.constraintCount()), constraintCallback,
                                     &problem, tolerances.data());
    nlopt_set_lower_bounds(opt, lower.data());
    nlopt_set_upper_bounds(opt, upper.data());
    nlopt_set_maxeval(opt, maxEvaluations);
    nlopt_set_xtol_abs1(opt, 1e-7);
    if (algorithm == NLOPT_LN_COBYLA) {
        std::vector<double> step(n, 0.05);
        nlopt_set_initial_step(opt, step.data());
    }
    problem.m_stage = stage;
    problem.m_opt = opt;
    double value = 0.0;
    nlopt_optimize(opt, x.data(), &value);  // the best feasible point is tracked by the problem
    problem.m_opt = nullptr;
    nlopt_destroy(opt);
}

} // namespace

LoopShapingResult shapeLoop(const Design& design, const LoopShapingOptions& options)
{
    design.validate().orThrow();
    const ControllerStructure& structure = options.structure;
    const int n = structure.parameterCount();
    if (structure.poleCount() < structure.zeroCount())
        throw std::invalid_argument("controller structure " + structure.text()
                                    + " has more zeros than poles: G would be improper");
    if (design.specs.empty())
        throw std::invalid_argument("the design has no specs: there are no bounds to shape the loop against");

    // constraint frequencies: the design frequencies and a log grid over the specs' range
    double from = kInf, to = 0.0;
    for (const Specification& s : design.specs) {
        from = std::min(from, s.fromRadPerSec);
        to = std::max(to, s.toRadPerSec);
    }
    std::vector<double> omegas = design.frequencies;
    if (to > from && options.pointsPerDecade > 0) {
        const auto grid = logGridPerDecade(from, to, options.pointsPerDecade);
        omegas.insert(omegas.end(), grid.begin(), grid.end());
    }
    std::sort(omegas.begin(), omegas.end());
    omegas.erase(std::unique(omegas.begin(), omegas.end()), omegas.end());

    // the parameter box: corners two decades beyond the design frequencies, dampings 0.05..1, the gain
    // over 16 decades around 1/|P0| at the geometric middle of the design frequencies
    const double lgLo = std::log10(design.frequencies.front()) - 2.0;
    const double lgHi = std::log10(design.frequencies.back()) + 2.0;
    const double middle = std::sqrt(design.frequencies.front() * design.frequencies.back());
    const double lgGain = -std::log10(std::abs(design.plant.nominal().frequencyResponse(middle)));
    std::vector<double> lower(n), upper(n);
    for (int p = 0; p < n; ++p) {
        const bool damping = structure.isComplexDamping(p);
        lower[p] = damping ? 0.05 : lgLo;
        upper[p] = damping ? 1.0 : lgHi;
    }
    lower[0] = lgGain - 8.0;
    upper[0] = lgGain + 8.0;

    Problem problem(design, options, omegas);
    std::vector<double> x(n);
    if (options.fromCurrent) {
        x = structure.parameters(design.controller);
        for (int p = 0; p < n; ++p) {  // widen the box to hold the start
            lower[p] = std::min(lower[p], x[p]);
            upper[p] = std::max(upper[p], x[p]);
        }
    } else {
        for (int p = 0; p < n; ++p)
            x[p] = 0.5 * (lower[p] + upper[p]);
    }

    const auto start = Clock::now();
    nlopt_srand(options.seed);
    if (!options.fromCurrent)
        runStage(problem, NLOPT_GN_ISRES, options.globalEvaluations, lower, upper, x, "global");
    if (!problem.m_cancelled) {
        // dense re-check rounds: refine locally, add the frequency where the family check fails
        for (int round = 0; round < 4 && !problem.m_cancelled; ++round) {
            std::vector<double> local = problem.m_haveBest ? problem.m_best : x;
            runStage(problem, NLOPT_LN_COBYLA, options.localEvaluations, lower, upper, local, "local");
            if (!problem.m_haveBest)
                break;
            Design candidate = design;
            candidate.controller = structure.controller(problem.m_best.data());
            const CheckRow* worst = nullptr;
            const auto rows = denseFamilyCheck(candidate, 50);
            for (const CheckRow& r : rows)
                if (r.quantity != CheckQuantity::PrefilterBand && !r.pass() && (!worst || r.marginDb < worst->marginDb))
                    worst = &r;
            if (!worst)
                break;
            const std::vector<double> keep = problem.m_best;
            problem.addFrequency(design, design.plant.nominal(), worst->omegaRadPerSec);
            omegas.push_back(worst->omegaRadPerSec);
            x = keep;
        }
    }

    LoopShapingResult r;
    const std::vector<double>& best = problem.m_haveBest ? problem.m_best : x;
    r.controller = structure.controller(best.data());
    r.feasible = problem.m_haveBest;
    r.cancelled = problem.m_cancelled;
    r.highFrequencyGain = highFrequencyGain(r.controller);
    r.worstBoundMarginDb = problem.worstMargin(r.controller);
    r.maxRealPart = problem.maxRealPart(r.controller);
    r.evaluations = problem.m_evaluations;
    r.evaluationsToFirstFeasible = problem.m_firstFeasibleEvaluation;
    r.secondsToFirstFeasible = problem.m_firstFeasibleSeconds;
    r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    std::sort(omegas.begin(), omegas.end());
    r.constraintFrequencies = omegas;
    return r;
}

} // namespace posicast::qft
