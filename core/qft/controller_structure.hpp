#pragma once
// The structure of a controller for automatic shaping: how many integrators, real zeros and poles and
// complex zero and pole pairs it has (every element in corner form, unit DC gain, as in controller.hpp),
// and the map between a parameter vector and the Controller. The parameters are log10 of the gain and of
// every corner or natural frequency [rad/s], and each pair's damping: the optimisers search in decades.

#include "core/qft/controller.hpp"

#include <string>
#include <vector>

namespace posicast::qft {

struct ControllerStructure {
    int integrators = 0;
    int realZeros = 0;
    int realPoles = 0;
    int complexZeros = 0;  // pairs
    int complexPoles = 0;  // pairs

    // "z1p2", "i1 z2 p3 cp1", "cz1,cp1", "k" (the gain alone; it is always there): i integrators, z/p real zeros/poles, cz/cp complex zero/pole
    // pairs, each with its count (a letter without a count is 1). Throws std::invalid_argument naming the
    // bad token.
    static ControllerStructure parse(const std::string& text);
    // The structure of an existing controller (a lead/lag counts as a zero and a pole, a notch as a
    // complex zero and a complex pole pair).
    static ControllerStructure of(const Controller& controller);
    std::string text() const;  // canonical form, e.g. "z1p2"

    int parameterCount() const { return 1 + realZeros + realPoles + 2 * (complexZeros + complexPoles); }
    int poleCount() const { return integrators + realPoles + 2 * complexPoles; }
    int zeroCount() const { return realZeros + 2 * complexZeros; }
    bool isComplexDamping(int parameter) const;  // whether parameter index holds a damping (else a log10)

    // x: parameterCount() values, {log10 k, log10 w of each real zero, then pole, then (log10 wn, zeta)
    // of each complex zero pair, then pole pair}. The result has a gain element first.
    Controller controller(const double* x) const;
    // The inverse for a controller of this structure (lead/lag and notch split into their parts); throws
    // std::invalid_argument if the controller has another structure or a non-positive gain.
    std::vector<double> parameters(const Controller& controller) const;

    friend bool operator==(const ControllerStructure&, const ControllerStructure&) = default;
};

// The high-frequency gain of G, lim_{s -> inf} |s^r G(s)| with r the relative degree: the cost of
// feedback (sensor noise amplified into the control signal at high frequency).
double highFrequencyGain(const Controller& controller);
int relativeDegree(const Controller& controller);

} // namespace posicast::qft
