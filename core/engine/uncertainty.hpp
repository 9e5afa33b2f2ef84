#pragma once
// The uncertain parameters of a simulated rig: which parameters of a rig file may be declared uncertain
// (the "uncertain" list of a rig file: name, min, max, nominal, the same description as a QFT plant
// family's parameters), and a rig with some of them set to other values (one sample of the family).

#include "core/engine/experiment.hpp"
#include "core/qft/plant_family.hpp"

#include <span>
#include <string_view>
#include <vector>

namespace posicast::engine {

// The parameter keys of the rig's "parameters" object that may be uncertain (the physical ones).
std::vector<std::string_view> uncertainParameterNames(RigKind kind);

// The parameter of rig named by a key of the rig file, or nullptr for a name that is not uncertain-capable.
double* rigParameter(RigConfig& rig, std::string_view name);

// rig with rig.uncertain[i] set to values[i] (the pendulum's payload drawn as that exact value), validated.
// Throws std::invalid_argument naming the parameter and value the rig refuses.
RigConfig rigSample(const RigConfig& rig, std::span<const double> values);

} // namespace posicast::engine
