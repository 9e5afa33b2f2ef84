#include "core/qft/specification.hpp"

#include "core/control/enum_names.hpp"
#include "core/control/number_text.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace posicast::qft {

namespace {
constexpr control::EnumName<SpecKind> kNames[] = {{SpecKind::RobustStability, "robustStability"},
              {SpecKind::OutputDisturbance, "outputDisturbance"},
              {SpecKind::InputDisturbance, "inputDisturbance"},
              {SpecKind::Tracking, "tracking"},
              {SpecKind::ControlEffort, "controlEffort"},
              {SpecKind::InputDisturbanceEffort, "inputDisturbanceEffort"},
              {SpecKind::SensorNoise, "sensorNoise"},
              {SpecKind::WeightedSensitivity, "weightedSensitivity"}};
} // namespace

const char* specKindName(SpecKind kind)
{
    return control::enumName(kNames, kind);
}

std::optional<SpecKind> specKindFromName(const std::string& name)
{
    return control::enumFromName(kNames, name);
}

double Specification::limitAt(double omegaRadPerSec) const
{
    if (kind == SpecKind::Tracking)
        return std::abs(beta.frequencyResponse(omegaRadPerSec)) / std::abs(alpha.frequencyResponse(omegaRadPerSec));
    const double w = weight ? std::abs(weight->frequencyResponse(omegaRadPerSec)) : limit;
    return kind == SpecKind::WeightedSensitivity ? 1.0 / w : w;
}

void Specification::validate() const
{
    const std::string name = specKindName(kind);
    if (!(std::isfinite(fromRadPerSec) && std::isfinite(toRadPerSec) && fromRadPerSec > 0
          && toRadPerSec >= fromRadPerSec))
        throw std::invalid_argument(name + ": frequency range needs 0 < from <= to [rad/s], got "
                                    + control::numberText(fromRadPerSec) + " .. " + control::numberText(toRadPerSec));
    if (kind == SpecKind::Tracking) {
        if (alpha.denominator().isZero() || beta.denominator().isZero() || alpha.numerator().isZero() || beta.numerator().isZero())
            throw std::invalid_argument("tracking: alpha and beta must be non-zero transfer functions");
        return;
    }
    if (weight) {
        if (weight->denominator().isZero() || weight->numerator().isZero())
            throw std::invalid_argument(name + ": the weight W(s) must be a non-zero transfer function");
    } else if (!(std::isfinite(limit) && limit > 0)) {
        throw std::invalid_argument(name + ": the limit must be a positive finite magnitude, got "
                                    + control::numberText(limit));
    }
}

Specification robustStabilityFromMargins(double gainMarginDb, double phaseMarginDeg, double fromRadPerSec,
                                         double toRadPerSec)
{
    double w = std::numeric_limits<double>::infinity();
    if (gainMarginDb > 0)
        w = std::min(w, 1.0 / (fromDb(gainMarginDb) - 1.0));
    if (phaseMarginDeg > 0) {
        if (phaseMarginDeg >= 180)
            throw std::invalid_argument("phase margin must be below 180 deg, got " + control::numberText(phaseMarginDeg));
        w = std::min(w, 1.0 / (2.0 * std::sin(phaseMarginDeg * std::numbers::pi / 360.0)));
    }
    if (!std::isfinite(w))
        throw std::invalid_argument("robust stability needs a positive gain margin [dB] or phase margin [deg]");
    Specification s;
    s.kind = SpecKind::RobustStability;
    s.fromRadPerSec = fromRadPerSec;
    s.toRadPerSec = toRadPerSec;
    s.limit = w;
    s.validate();
    return s;
}

} // namespace posicast::qft
