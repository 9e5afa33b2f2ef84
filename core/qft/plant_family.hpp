#pragma once
// The uncertain plant: a transfer function whose coefficients are expressions (muparser syntax) in
// named uncertain parameters, each with a range and a nominal value, plus explicit plant cases.
// Seed 001 Eq. 8: P(s) = 1/(M s^2 + c s) with M and c each +-10 %.

#include "core/control/parameter_range.hpp"
#include "core/qft/rational.hpp"

#include <complex>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace posicast::qft {

struct UncertainParameter {
    std::string name;
    double min = 0.0;
    double max = 0.0;
    double nominal = 0.0;  // min <= nominal <= max
};

// How the parameter box is sampled for templates and family checks: pointsPerParameter values per
// parameter, equally spaced from min to max; only the box's boundary (edges, where the template's worst
// case lies) unless interior is set.
struct TemplateSampling {
    int pointsPerParameter = 5;
    static constexpr control::Range kPointsPerParameter{2, 100, "points"};
    bool interior = false;
};

// At most this many plants per template (box samples and cases): bounds and family checks take time in
// proportion to it, and more plants than this only repeat what the boundary already shows.
inline constexpr std::size_t kMaxTemplatePlants = 2000;

class PlantFamily {
public:
    PlantFamily() = default;  // the plant 1, no uncertainty
    // Coefficient expressions in descending powers of s, e.g. numerator {"1"}, denominator {"M", "c", "0"}.
    // Validates names, ranges and expressions (evaluated at the nominal values); throws
    // std::invalid_argument naming the bad parameter or expression.
    PlantFamily(std::vector<UncertainParameter> parameters, std::vector<std::string> numerator,
                std::vector<std::string> denominator, std::vector<Rational> extraCases = {});
    // A family given only as explicit cases; the first is the nominal plant.
    static PlantFamily fromCases(std::vector<Rational> cases);

    const std::vector<UncertainParameter>& parameters() const { return m_parameters; }
    const std::vector<std::string>& numeratorExpressions() const { return m_numerator; }
    const std::vector<std::string>& denominatorExpressions() const { return m_denominator; }
    const std::vector<Rational>& extraCases() const { return m_extraCases; }
    bool isParametric() const { return !m_numerator.empty(); }

    // The plant at the given parameter values (one per parameter, in order).
    Rational evaluate(const std::vector<double>& values) const;
    Rational nominal() const;
    // How many plants sample(sampling) gives, without evaluating them.
    double sampledPlantCount(const TemplateSampling& sampling) const;
    // Every sampled plant (box samples, then the explicit cases). The last sampling's plants are kept
    // (a family does not change once made), so the designer's every edit does not parse them again.
    std::vector<Rational> sample(const TemplateSampling& sampling) const;

private:
    std::vector<Rational> sampleUncached(const TemplateSampling& sampling) const;

    // Shared by copies of the family (they are the same family); the mutex makes it safe to sample one
    // family from a worker thread and the GUI at once.
    struct SampleCache {
        std::mutex mutex;
        std::optional<TemplateSampling> sampling;
        std::vector<Rational> plants;
    };
    std::shared_ptr<SampleCache> m_sampleCache = std::make_shared<SampleCache>();
    std::vector<UncertainParameter> m_parameters;
    std::vector<std::string> m_numerator;
    std::vector<std::string> m_denominator;
    std::vector<Rational> m_extraCases;
};

// The template at omega [rad/s]: P_i(j omega) for every plant.
std::vector<std::complex<double>> templateAt(const std::vector<Rational>& plants, double omegaRadPerSec);

} // namespace posicast::qft
