#pragma once
// A QFT design as one plain value: the plant family and its sampling, the design frequencies, the specs,
// the controller G and the prefilter F. JSON (de)serialisation lives in core/io/qft_design_json (Qt Core).

#include "core/qft/bounds.hpp"
#include "core/qft/controller.hpp"
#include "core/qft/measured_template.hpp"
#include "core/qft/plant_family.hpp"
#include "core/qft/specification.hpp"

#include <string>
#include <vector>

namespace posicast::qft {

struct Design {
    std::string name;
    std::string note;  // free text: where the problem comes from, what was tried
    PlantFamily plant;
    TemplateSampling sampling;
    std::vector<MeasuredPlant> measured;  // plants as frequency-response data, beside the sampled ones
    std::vector<double> frequencies;  // design frequencies [rad/s], ascending
    static constexpr control::Range kFrequencyRadS{1e-3, 1e5, "rad/s"};
    static constexpr std::size_t kMaxFrequencies = 200;
    double phaseStepDeg = 1.0;        // the bounds' phase grid on -360..0 deg, within kPhaseStepDeg
    std::vector<Specification> specs;
    Controller controller;            // G
    Controller prefilter;             // F

    // The first bad value, its key as the design file spells it ("frequencies[2]", "phaseStepDeg",
    // "sampling.pointsPerParameter", "specs[1]", "controller[0]", "plant").
    control::Status validate() const;
};

// The template at each design frequency (nominal, the sampled family, then the measured plants).
std::vector<FrequencyTemplate> designTemplates(const Design& design);
FrequencyTemplate templateFor(const std::vector<Rational>& plants, const Rational& nominal, double omegaRadPerSec);
// P_i(j omega) of every plant: the sampled ones, then the measured ones that cover omega.
std::vector<std::complex<double>> familyResponses(const Design& design, const std::vector<Rational>& sampled,
                                                  double omegaRadPerSec);

struct FrequencyBounds {
    double omegaRadPerSec = 0.0;
    std::vector<Bound> perSpec;  // the specs that apply at this frequency
    Bound combined;              // their intersection (Unconstrained if none applies)
};

std::vector<FrequencyBounds> computeBounds(const Design& design);

} // namespace posicast::qft
