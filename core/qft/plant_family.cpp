#include "core/qft/plant_family.hpp"

#include "core/control/number_text.hpp"

#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace posicast::qft {

namespace {

std::vector<double> evaluateAll(const std::vector<UncertainParameter>& parameters,
                                const std::vector<std::string>& expressions, std::vector<double> values,
                                const char* what)
{
    mu::Parser parser;
    for (std::size_t i = 0; i < parameters.size(); ++i) {
        try {
            parser.DefineVar(parameters[i].name, &values[i]);
        } catch (const mu::Parser::exception_type& ex) {
            // muparser's own name rules (letters, digits, '_'; not a built-in function's name).
            throw std::invalid_argument("parameter name '" + parameters[i].name + "': " + ex.GetMsg());
        }
    }
    std::vector<double> out;
    out.reserve(expressions.size());
    for (const std::string& e : expressions) {
        try {
            parser.SetExpr(e);
            out.push_back(parser.Eval());
        } catch (const mu::Parser::exception_type& ex) {
            throw std::invalid_argument(std::string(what) + " coefficient '" + e + "': " + ex.GetMsg());
        }
        if (!std::isfinite(out.back()))
            throw std::invalid_argument(std::string(what) + " coefficient '" + e + "' is not finite");
    }
    return out;
}

} // namespace

PlantFamily::PlantFamily(std::vector<UncertainParameter> parameters, std::vector<std::string> numerator,
                         std::vector<std::string> denominator, std::vector<Rational> extraCases)
    : m_parameters(std::move(parameters)), m_numerator(std::move(numerator)),
      m_denominator(std::move(denominator)), m_extraCases(std::move(extraCases))
{
    std::set<std::string> names;
    for (const auto& p : m_parameters) {
        if (p.name.empty() || !names.insert(p.name).second)
            throw std::invalid_argument("parameter name '" + p.name + "' is empty or used twice");
        if (!(std::isfinite(p.min) && std::isfinite(p.max) && p.min <= p.nominal && p.nominal <= p.max))
            throw std::invalid_argument("parameter '" + p.name + "' needs finite min <= nominal <= max");
    }
    if (m_numerator.empty() || m_denominator.empty())
        throw std::invalid_argument("plant numerator and denominator need at least one coefficient each");
    nominal(); // validates every expression at the nominal values
    // Each parameter alone at its min and max (the others nominal): every coefficient finite there, and the
    // denominator's leading one of the nominal's sign. A sign change means it is zero somewhere in between,
    // where the plant loses its order (a mass range reaching down to -1 kg).
    std::vector<double> values;
    for (const auto& p : m_parameters)
        values.push_back(p.nominal);
    const double leading = evaluateAll(m_parameters, m_denominator, values, "denominator").front();
    for (std::size_t i = 0; i < m_parameters.size(); ++i) {
        const UncertainParameter& p = m_parameters[i];
        for (const auto& [end, value] : {std::pair{"min", p.min}, std::pair{"max", p.max}}) {
            std::vector<double> at = values;
            at[i] = value;
            double lead = 0.0;
            try {
                evaluateAll(m_parameters, m_numerator, at, "numerator");
                lead = evaluateAll(m_parameters, m_denominator, at, "denominator").front();
            } catch (const std::invalid_argument& e) {
                throw std::invalid_argument(control::message("parameter '", p.name, "' at its ", end, " ", value, ": ", e.what()));
            }
            if (!(lead * leading > 0.0))
                throw std::invalid_argument(control::message(
                    "parameter '", p.name, "' at its ", end, " ", value, ": the denominator's leading coefficient '",
                    m_denominator.front(), "' is ", lead, ", at the nominal ", p.nominal, " it is ", leading,
                    ": it is zero in between, where the plant loses its order"));
        }
    }
    for (const Rational& r : m_extraCases)
        if (r.denominator().isZero())
            throw std::invalid_argument("a plant case has a zero denominator");
}

PlantFamily PlantFamily::fromCases(std::vector<Rational> cases)
{
    if (cases.empty())
        throw std::invalid_argument("a plant family needs at least one plant case");
    PlantFamily f;
    f.m_extraCases = std::move(cases);
    return f;
}

Rational PlantFamily::evaluate(const std::vector<double>& values) const
{
    if (values.size() != m_parameters.size())
        throw std::invalid_argument("expected " + control::numberText(m_parameters.size()) + " parameter values");
    return Rational::fromDescending(evaluateAll(m_parameters, m_numerator, values, "numerator"),
                                    evaluateAll(m_parameters, m_denominator, values, "denominator"));
}

Rational PlantFamily::nominal() const
{
    if (!isParametric())
        return m_extraCases.empty() ? Rational{} : m_extraCases.front();
    std::vector<double> values;
    for (const auto& p : m_parameters)
        values.push_back(p.nominal);
    return evaluate(values);
}

double PlantFamily::sampledPlantCount(const TemplateSampling& sampling) const
{
    double box = 0.0;
    if (isParametric()) {
        const double free = static_cast<double>(std::count_if(m_parameters.begin(), m_parameters.end(),
                                                             [](const UncertainParameter& p) { return p.min < p.max; }));
        const double k = sampling.pointsPerParameter;
        box = free == 0.0 ? 1.0 : sampling.interior ? std::pow(k, free) : std::pow(k, free) - std::pow(k - 2.0, free);
    }
    return box + static_cast<double>(m_extraCases.size());
}

std::vector<Rational> PlantFamily::sample(const TemplateSampling& sampling) const
{
    control::checkRange("pointsPerParameter", sampling.pointsPerParameter, TemplateSampling::kPointsPerParameter).orThrow();
    if (sampledPlantCount(sampling) > static_cast<double>(kMaxTemplatePlants))
        throw std::invalid_argument(control::message(sampling.pointsPerParameter, " points on each of ", m_parameters.size(),
                                                     " parameters", sampling.interior ? " with the interior" : "", " give ",
                                                     sampledPlantCount(sampling), " plants, more than ", kMaxTemplatePlants));
    const std::lock_guard<std::mutex> lock(m_sampleCache->mutex);
    SampleCache& cache = *m_sampleCache;
    if (!cache.sampling || cache.sampling->pointsPerParameter != sampling.pointsPerParameter
        || cache.sampling->interior != sampling.interior) {
        cache.plants = sampleUncached(sampling);   // a throw leaves the cache as it was
        cache.sampling = sampling;
    }
    return cache.plants;
}

std::vector<Rational> PlantFamily::sampleUncached(const TemplateSampling& sampling) const
{
    std::vector<Rational> plants;
    if (isParametric()) {
        const std::size_t n = m_parameters.size();
        const int k = sampling.pointsPerParameter;
        std::vector<int> index(n, 0);
        std::vector<double> values(n);
        for (bool more = true; more;) {
            bool onEdge = n == 0;
            for (std::size_t i = 0; i < n; ++i) {
                const auto& p = m_parameters[i];
                const bool fixed = p.min == p.max;
                values[i] = fixed ? p.min : p.min + (p.max - p.min) * index[i] / (k - 1);
                onEdge = onEdge || (!fixed && (index[i] == 0 || index[i] == k - 1));
            }
            if (onEdge || sampling.interior)
                plants.push_back(evaluate(values));
            // next grid point (a fixed parameter takes one value only)
            more = false;
            for (std::size_t i = 0; i < n; ++i) {
                const int last = m_parameters[i].min == m_parameters[i].max ? 0 : k - 1;
                if (index[i] < last) {
                    ++index[i];
                    more = true;
                    break;
                }
                index[i] = 0;
            }
        }
        if (plants.empty()) // every parameter fixed
            plants.push_back(nominal());
    }
    plants.insert(plants.end(), m_extraCases.begin(), m_extraCases.end());
    return plants;
}

std::vector<std::complex<double>> templateAt(const std::vector<Rational>& plants, double omegaRadPerSec)
{
    std::vector<std::complex<double>> t;
    t.reserve(plants.size());
    for (const Rational& p : plants)
        t.push_back(p.frequencyResponse(omegaRadPerSec));
    return t;
}

} // namespace posicast::qft
