#include "core/control/zero_phase_filter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace posicast::control {
namespace {

// The steady state of every section for a constant input u at the cascade's input (sosfilt_zi times u):
// each section sees the DC gain of those before it.
void startFrom(const std::vector<SecondOrderSection>& sections, double u, std::vector<SectionState>& state)
{
    for (std::size_t i = 0; i < sections.size(); ++i) {
        state[i] = steadyState(sections[i], u);
        u *= dcGain(sections[i]);
    }
}

void run(const std::vector<SecondOrderSection>& sections, std::vector<SectionState>& state, std::vector<double>& x)
{
    for (double& v : x)
        for (std::size_t i = 0; i < sections.size(); ++i)
            v = stepSection(sections[i], state[i], v);
}

} // namespace

std::vector<double> zeroPhaseFilter(const Sos& sos, const std::vector<double>& x)
{
    for (const SecondOrderSection& c : sos.sections)
        if (!std::isfinite(dcGain(c)))
            throw std::invalid_argument("zero-phase filter: a section has a pole at z = 1 (no steady state)");
    if (x.size() < 2)
        return x;
    const auto sections = static_cast<std::ptrdiff_t>(sos.sections.size());
    const auto firstOrderB = std::count_if(sos.sections.begin(), sos.sections.end(), [](const auto& c) { return c.b2 == 0.0; });
    const auto firstOrderA = std::count_if(sos.sections.begin(), sos.sections.end(), [](const auto& c) { return c.a2 == 0.0; });
    const auto taps = static_cast<std::size_t>(2 * sections + 1 - std::min(firstOrderB, firstOrderA));
    const std::size_t pad = std::min(3 * taps, x.size() - 1);
    std::vector<double> ext;
    ext.reserve(x.size() + 2 * pad);
    for (std::size_t i = pad; i >= 1; --i)
        ext.push_back(2.0 * x.front() - x[i]);
    ext.insert(ext.end(), x.begin(), x.end());
    for (std::size_t i = 1; i <= pad; ++i)
        ext.push_back(2.0 * x.back() - x[x.size() - 1 - i]);

    std::vector<SectionState> state(sos.sections.size());
    startFrom(sos.sections, ext.front(), state);
    run(sos.sections, state, ext);
    std::reverse(ext.begin(), ext.end());
    startFrom(sos.sections, ext.front(), state);
    run(sos.sections, state, ext);
    std::reverse(ext.begin(), ext.end());
    return {ext.begin() + static_cast<std::ptrdiff_t>(pad), ext.end() - static_cast<std::ptrdiff_t>(pad)};
}

} // namespace posicast::control
