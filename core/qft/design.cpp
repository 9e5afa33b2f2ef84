#include "core/qft/design.hpp"

#include "core/control/parameter_range.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace posicast::qft {

control::Status Design::validate() const
{
    using control::Status;
    if (frequencies.empty() || frequencies.size() > kMaxFrequencies)
        return Status::failure("frequencies", control::message("needs 1 to ", kMaxFrequencies, " design frequencies, got ",
                                                                frequencies.size()));
    for (std::size_t i = 0; i < frequencies.size(); ++i) {
        const std::string key = control::message("frequencies[", i, "]");
        if (Status s = control::checkRange(key.c_str(), frequencies[i], kFrequencyRadS); !s)
            return s;
        if (i > 0 && frequencies[i] <= frequencies[i - 1])
            return Status::failure(key, control::message("design frequencies must ascend; ", frequencies[i],
                                                         " rad/s follows ", frequencies[i - 1], " rad/s"));
    }
    if (Status s = control::checkRange("phaseStepDeg", phaseStepDeg, kPhaseStepDeg); !s)
        return s;
    if (Status s = control::checkRange("pointsPerParameter", sampling.pointsPerParameter, TemplateSampling::kPointsPerParameter); !s)
        return s.within("sampling");
    // Each part validates itself by exception (they are also built one by one in the designer).
    const auto part = [](const std::string& key, const auto& check) -> Status {
        try {
            check();
            return {};
        } catch (const std::invalid_argument& e) {
            return Status::failure(key, e.what());
        }
    };
    for (std::size_t i = 0; i < specs.size(); ++i)
        if (Status s = part(control::message("specs[", i, "]"), [&] { specs[i].validate(); }); !s)
            return s;
    if (Status s = part("controller", [&] { controller.validate(); }); !s)
        return s;
    if (Status s = part("prefilter", [&] { prefilter.validatePrefilter(); }); !s)
        return s;
    // The sampling's plant count is derived from its points, the interior flag and the plant's parameters.
    if (Status s = part("sampling", [&] { plant.sample(sampling); }); !s)   // also validates every sampled plant
        return s;
    for (std::size_t i = 0; i < measured.size(); ++i) {
        const std::string key = control::message("plant.measured[", i, "]");
        if (Status s = part(key, [&] { measured[i].validate(); }); !s)
            return s;
        for (double w : frequencies)
            if (!measured[i].covers(w))
                return Status::failure(key, control::message("measured plant '", measured[i].name,
                                                             "' has no data at the design frequency ", w, " rad/s"));
    }
    return {};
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
    design.validate().orThrow();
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
