#pragma once
// Zero-phase (forward-backward) filtering of a whole record, beside the filter family (iir.hpp). The seed
// filtered its measured acceleration with a 5th-order Butterworth at 50 Hz forward and backward; replay,
// comparison and the session metrics do the same. Offline only: it sees the whole record.

#include "core/control/iir.hpp"

#include <vector>

namespace posicast::control {

// Forward-backward filtering as scipy.signal.sosfiltfilt(sos, x) with its defaults (and, for the same
// filter, scipy.signal.filtfilt(b, a, x) and MATLAB's filtfilt): x extended at both ends by odd reflection
// over padlen = 3 (2 n + 1 - min(#b2 = 0, #a2 = 0)) samples (n sections; 3 (N + 1) for an order-N
// Butterworth), each pass started from the cascade's steady state for its first sample (sosfilt_zi), the
// result trimmed back to x's length. Zero phase, magnitude |H|^2. Records shorter than padlen + 1 are padded
// by len(x) - 1 (scipy refuses them). Throws std::invalid_argument for a cascade with a pole at z = 1.
std::vector<double> zeroPhaseFilter(const Sos& sos, const std::vector<double>& x);

} // namespace posicast::control
