#pragma once
// The console reporter of Posicast's benchmarks: it prints as Google Benchmark's does and keeps each
// benchmark's CPU time per iteration (CPU time: the machine is shared; the mean when repeated, else the
// single run), so that a benchmark can print its ratio against a baseline run in the same process.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace posicast::bench {

class CpuTimeReporter : public benchmark::ConsoleReporter {
public:
    void ReportRuns(const std::vector<Run>& runs) override
    {
        ConsoleReporter::ReportRuns(runs);
        for (const Run& r : runs)
            if (r.run_type == Run::RT_Iteration || r.aggregate_name == "mean")
                m_cpu[r.run_name.function_name] = r.GetAdjustedCPUTime();   // a mean comes after its runs
    }
    // The CPU time per iteration of the benchmark function `name`, in its unit; NaN if it did not run.
    double cpuTime(const std::string& name) const
    {
        const auto it = m_cpu.find(name);
        return it == m_cpu.end() ? std::nan("") : it->second;
    }
    // Prints "slow / fast = R (CPU time)" when both ran.
    void printRatio(const std::string& fast, const std::string& slow) const
    {
        const double ratio = cpuTime(slow) / cpuTime(fast);
        if (std::isfinite(ratio))
            std::printf("%s / %s = %.1f (CPU time)\n", slow.c_str(), fast.c_str(), ratio);
    }

private:
    std::map<std::string, double> m_cpu;
};

} // namespace posicast::bench
