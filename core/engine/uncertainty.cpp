#include "core/engine/uncertainty.hpp"

#include "core/control/status.hpp"

#include <stdexcept>
#include <string>

namespace posicast::engine {

namespace {

struct Field {
    std::string_view name;
    double rig::FlexibleArmParameters::*arm;
    double rig::PendulumParameters::*pendulum;
};

// The physical parameters (masses, inertias, friction, stiffness, damping, gains); not the rate, limits,
// sensors or noise, which are the lab's choice rather than uncertain plant.
constexpr Field kFields[] = {
    {"hubInertiaKgM2", &rig::FlexibleArmParameters::hubInertiaKgM2, nullptr},
    {"hubFrictionNmS", &rig::FlexibleArmParameters::hubFrictionNmS, nullptr},
    {"kpNmPerRad", &rig::FlexibleArmParameters::kpNmPerRad, nullptr},
    {"kdNmSPerRad", &rig::FlexibleArmParameters::kdNmSPerRad, nullptr},
    {"beamThicknessM", &rig::FlexibleArmParameters::beamThicknessM, nullptr},
    {"youngsModulusPa", &rig::FlexibleArmParameters::youngsModulusPa, nullptr},
    {"densityKgM3", &rig::FlexibleArmParameters::densityKgM3, nullptr},
    {"beamModalDamping", &rig::FlexibleArmParameters::beamModalDamping, nullptr},
    {"sliderMassKg", nullptr, &rig::PendulumParameters::sliderMassKg},
    {"link1MassKg", nullptr, &rig::PendulumParameters::link1MassKg},
    {"link2MassKg", nullptr, &rig::PendulumParameters::link2MassKg},
    {"payloadMassKg", nullptr, &rig::PendulumParameters::payloadMassKg},
    {"link1InertiaKgM2", nullptr, &rig::PendulumParameters::link1InertiaKgM2},
    {"link2InertiaKgM2", nullptr, &rig::PendulumParameters::link2InertiaKgM2},
    {"payloadInertiaKgM2", nullptr, &rig::PendulumParameters::payloadInertiaKgM2},
    {"sliderFrictionKgS", nullptr, &rig::PendulumParameters::sliderFrictionKgS},
    {"link1FrictionKgS", nullptr, &rig::PendulumParameters::link1FrictionKgS},
    {"link2FrictionKgS", nullptr, &rig::PendulumParameters::link2FrictionKgS},
};

} // namespace

std::vector<std::string_view> uncertainParameterNames(RigKind kind)
{
    std::vector<std::string_view> names;
    for (const Field& f : kFields)
        if (kind == RigKind::Arm ? f.arm != nullptr : f.pendulum != nullptr)
            names.push_back(f.name);
    return names;
}

double* rigParameter(RigConfig& rig, std::string_view name)
{
    for (const Field& f : kFields)
        if (f.name == name) {
            if (rig.kind == RigKind::Arm && f.arm)
                return &(rig.arm.*f.arm);
            if (rig.kind == RigKind::Pendulum && f.pendulum)
                return &(rig.pendulum.*f.pendulum);
        }
    return nullptr;
}

RigConfig rigSample(const RigConfig& rig, std::span<const double> values)
{
    if (values.size() != rig.uncertain.size())
        throw std::invalid_argument(control::message("rig sample: ", values.size(), " values for ", rig.uncertain.size(),
                                                     " uncertain parameters"));
    RigConfig sample = rig;
    for (std::size_t i = 0; i < values.size(); ++i) {
        double* field = rigParameter(sample, rig.uncertain[i].name);
        if (!field)
            throw std::invalid_argument(control::message("rig sample: ", rig.uncertain[i].name, " is not an uncertain parameter of this rig"));
        *field = values[i];
    }
    // The payload is this value, not a draw of the run's seed.
    sample.pendulum.payloadMassMinKg = sample.pendulum.payloadMassMaxKg = sample.pendulum.payloadMassKg;
    if (const control::Status valid = sample.kind == RigKind::Arm ? sample.arm.validate() : sample.pendulum.validate(); !valid) {
        std::string valuesText;
        for (std::size_t i = 0; i < values.size(); ++i)
            valuesText += control::message(i ? ", " : "", rig.uncertain[i].name, " = ", values[i]);
        throw std::invalid_argument(control::message("rig sample (", valuesText, "): ", valid.error().text()));
    }
    return sample;
}

} // namespace posicast::engine
