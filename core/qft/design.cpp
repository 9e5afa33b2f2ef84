#include "core/qft/design.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace posicast::qft {

void Design::validate() const
{
    if (frequencies.empty())
        throw std::invalid_argument("the design needs at least one design frequency");
    for (std::size_t i = 0; i < frequencies.size(); ++i) {
        if (!(std::isfinite(frequencies[i]) && frequencies[i] > 0.0))
            throw std::invalid_argument("design frequency " + std::to_string(frequencies[i])
                                        + " rad/s is not positive and finite");
        if (i > 0 && frequencies[i] <= frequencies[i - 1])
            throw std::invalid_argument("design frequencies must ascend; " + std::to_string(frequencies[i])
                                        + " rad/s follows " + std::to_string(frequencies[i - 1]) + " rad/s");
    }
    if (!(phaseStepDeg > 0.0 && phaseStepDeg <= 90.0))
        throw std::invalid_argument("phase step must be in (0, 90] deg, got " + std::to_string(phaseStepDeg));
    for (const Specification& s : specs)
        s.validate();
    controller.validate();
    prefilter.validate();
    plant.sample(sampling);  // validates the sampling and every sampled plant
    for (const MeasuredPlant& m : measured) {
        m.validate();
        for (double w : frequencies)
            if (!m.covers(w))
                throw std::invalid_argument("measured plant '" + m.name + "' has no data at the design frequency "
                                            + std::to_string(w) + " rad/s");
    }
}

std::vector<std::complex<double>> familyResponses(const Design& design, const std::vector<Rational>& sampled,
                                                  double omegaRadPerSec)
{
    std::vector<std::complex<double>> r = templateAt(sampled, omegaRadPerSec);
    for (const MeasuredPlant& m : design.measured)
        if (m.covers(omegaRadPerSec))
            r.push_back(m.at(omegaRadPerSec));
    return r;
}

FrequencyTemplate templateFor(const std::vector<Rational>& plants, const Rational& nominal, double omegaRadPerSec)
{
    return {omegaRadPerSec, nominal.frequencyResponse(omegaRadPerSec), templateAt(plants, omegaRadPerSec)};
}

std::vector<FrequencyTemplate> designTemplates(const Design& design)
{
    const std::vector<Rational> plants = design.plant.sample(design.sampling);
    const Rational nominal = design.plant.nominal();
    std::vector<FrequencyTemplate> out;
    for (double w : design.frequencies)
        out.push_back({w, nominal.frequencyResponse(w), familyResponses(design, plants, w)});
    return out;
}

std::vector<FrequencyBounds> computeBounds(const Design& design)
{
    design.validate();
    std::vector<FrequencyBounds> out;
    for (const FrequencyTemplate& t : designTemplates(design)) {
        FrequencyBounds fb;
        fb.omegaRadPerSec = t.omegaRadPerSec;
        for (std::size_t s = 0; s < design.specs.size(); ++s)
            if (design.specs[s].appliesAt(t.omegaRadPerSec))
                fb.perSpec.push_back(computeBound(design.specs[s], t, design.phaseStepDeg, static_cast<int>(s)));
        if (fb.perSpec.empty()) {  // no spec here: every gain allowed at every phase
            fb.combined.omegaRadPerSec = t.omegaRadPerSec;
            fb.combined.phasesDeg = phaseGridDeg(design.phaseStepDeg);
            fb.combined.allowed.assign(fb.combined.phasesDeg.size(),
                                       GainSet{{-std::numeric_limits<double>::infinity(),
                                                std::numeric_limits<double>::infinity()}});
        } else {
            fb.combined = intersectBounds(fb.perSpec);
        }
        out.push_back(std::move(fb));
    }
    return out;
}

} // namespace posicast::qft
