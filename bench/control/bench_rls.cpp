// One estimator tick (seed 000 Eq. 14-16): the regressor filters on u and y and one RLS update with the
// stabilised forgetting, as Estimator::step does it with fixed-size 2x2 Eigen types, against a baseline
// doing the same arithmetic the naive way: dynamic-size Eigen::MatrixXd/VectorXd everywhere (heap
// temporaries each step). Same process, same data (a recorded square-wave run of a 2 Hz plant); both
// must agree on the estimate before anything is timed. Prints ns per tick and the ratio.
#include "core/control/estimator.hpp"
#include "bench/cpu_time_reporter.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numbers>
#include <string>
#include <vector>

namespace {
using namespace posicast::control;

constexpr double kH = 0.002;

// u, y of an open-loop square wave through wn = 4 pi, zeta = 0.05 (ZOH-exact), 20 s at 500 Hz.
struct Data {
    std::vector<double> u, y;
};
const Data& data()
{
    static const Data d = [] {
        Data out;
        const double wn = 4.0 * std::numbers::pi, zeta = 0.05;
        const StateSpace plant{(Eigen::MatrixXd(2, 2) << 0, 1, -wn * wn, -2 * zeta * wn).finished(),
                               (Eigen::MatrixXd(2, 1) << 0, wn * wn).finished(), (Eigen::MatrixXd(1, 2) << 1, 0).finished(),
                               Eigen::MatrixXd::Zero(1, 1)};
        const DiscreteStateSpace p = discretiseZoh(plant, kH);
        Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
        for (int k = 0; k < 10000; ++k) {
            const double u = std::fmod(k * kH, 4.0) < 2.0 ? 1.0 : 0.0;
            out.u.push_back(u);
            out.y.push_back(x(0));
            x = p.A * x + p.B * u;
        }
        return out;
    }();
    return d;
}

// The baseline: the same filters and the same RLS, in dynamic-size Eigen.
class NaiveEstimator {
public:
    NaiveEstimator()
    {
        const ReferenceModel m;
        const DiscreteStateSpace y = discretiseTustin(m.stateSpace(), kH);
        const DiscreteStateSpace u = discretiseZoh(m.stateSpace(), kH);
        m_ay = y.A, m_by = y.B.col(0), m_cy = y.C, m_dy = y.D.col(0);
        m_au = u.A, m_bu = u.B.col(0), m_cu = u.C, m_du = u.D.col(0);
        m_xy = Eigen::VectorXd::Zero(2), m_xu = Eigen::VectorXd::Zero(2);
        m_theta = Eigen::VectorXd::Zero(2);
        m_theta(0) = 1.0;
        m_p = Eigen::MatrixXd::Identity(2, 2) * 10.0;
        m_lambda = std::exp(-kH / 2.0);
    }
    void step(double u, double y)
    {
        const Eigen::VectorXd fy = m_cy * m_xy + m_dy * y;
        const Eigen::VectorXd fu = m_cu * m_xu + m_du * u;
        m_xy = m_ay * m_xy + m_by * y;
        m_xu = m_au * m_xu + m_bu * u;
        Eigen::VectorXd phi(2);
        phi(0) = y - fy(0);
        phi(1) = fy(1);
        const double z = fu(0) - fy(0);
        const Eigen::VectorXd pPhi = m_p * phi;
        const double r = phi.dot(pPhi);
        const double e = z - phi.dot(m_theta);
        const Eigen::MatrixXd outer = pPhi * pPhi.transpose();
        bool forgot = false;
        if (r > 0.0) {
            const Eigen::MatrixXd candidate = m_p - ((1.0 - (1.0 - m_lambda) / r) / (m_lambda + r)) * outer;
            if (candidate.trace() <= 20.0) {
                m_p = candidate;
                m_theta += pPhi * (e / (m_lambda + r));
                forgot = true;
            }
        }
        if (!forgot) {
            m_p -= outer / (1.0 + r);
            m_theta += pPhi * (e / (1.0 + r));
        }
        m_p = 0.5 * (m_p + m_p.transpose()).eval();
    }
    const Eigen::VectorXd& theta() const { return m_theta; }

private:
    Eigen::MatrixXd m_ay, m_cy, m_au, m_cu, m_p;
    Eigen::VectorXd m_by, m_dy, m_bu, m_du, m_xy, m_xu, m_theta;
    double m_lambda;
};

void checkSameEstimate()
{
    Estimator fixed;
    NaiveEstimator naive;
    for (std::size_t k = 0; k < data().u.size(); ++k) {
        fixed.step(data().u[k], data().y[k]);
        naive.step(data().u[k], data().y[k]);
    }
    if (std::abs(fixed.a() - naive.theta()(0)) > 1e-9 || std::abs(fixed.b() - naive.theta()(1)) > 1e-9) {
        std::fprintf(stderr, "bench_rls: the estimators disagree: A %.12g vs %.12g, B %.12g vs %.12g\n", fixed.a(),
                     naive.theta()(0), fixed.b(), naive.theta()(1));
        std::exit(1);
    }
    std::printf("both estimators reach A = %.6f, B = %.6f after %zu samples\n", fixed.a(), fixed.b(), data().u.size());
}

void estimatorStepFixedSize(benchmark::State& state)
{
    Estimator est;
    const Data& d = data();
    std::size_t k = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(est.step(d.u[k], d.y[k]));
        k = k + 1 == d.u.size() ? 0 : k + 1;
    }
}
BENCHMARK(estimatorStepFixedSize);

void naiveDynamicBaseline(benchmark::State& state)
{
    NaiveEstimator est;
    const Data& d = data();
    std::size_t k = 0;
    for (auto _ : state) {
        est.step(d.u[k], d.y[k]);
        benchmark::DoNotOptimize(est.theta().data());
        k = k + 1 == d.u.size() ? 0 : k + 1;
    }
}
BENCHMARK(naiveDynamicBaseline);

} // namespace

int main(int argc, char** argv)
{
    checkSameEstimate();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    posicast::bench::CpuTimeReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    const double fixed = reporter.cpuTime("estimatorStepFixedSize"), naive = reporter.cpuTime("naiveDynamicBaseline");
    std::printf("estimator tick: %.1f ns CPU, naive dynamic-size baseline: %.1f ns CPU, ratio baseline/fixed = %.1f\n",
                fixed, naive, naive / fixed);
    benchmark::Shutdown();
    return 0;
}
