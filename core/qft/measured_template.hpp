#pragma once
// Plants given as frequency-response data (an FRF from identification, or a CSV of frequency, magnitude,
// phase per plant case), used beside the parametric plants in templates, bounds and the family check.
// Between measured frequencies the response is interpolated linearly in log10(omega): the magnitude in
// dB and the unwrapped phase. Outside the measured range there is no response.

#include <complex>
#include <string>
#include <vector>

namespace posicast::qft {

struct MeasuredPlant {
    std::string name;
    std::vector<double> omegaRadPerSec;           // ascending, > 0
    std::vector<std::complex<double>> response;   // P(j omega), one per frequency, non-zero

    // Throws std::invalid_argument naming the plant and the bad row.
    void validate() const;
    bool covers(double omega) const;
    // P(j omega) interpolated; throws std::invalid_argument outside the measured range.
    std::complex<double> at(double omega) const;

    // CSV rows "frequency [rad/s], magnitude [dB], phase [deg]" (commas, semicolons or blanks between
    // the columns; a first line that is not numbers is a header; '#' starts a comment).
    static MeasuredPlant fromCsv(const std::string& text, const std::string& name);
    std::string toCsv() const;
};

} // namespace posicast::qft
