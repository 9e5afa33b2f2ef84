#include "core/qft/measured_template.hpp"
#include "core/control/number_text.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace posicast::qft {

namespace {
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
} // namespace

void MeasuredPlant::validate() const
{
    if (omegaRadPerSec.size() < 2 || omegaRadPerSec.size() != response.size())
        throw std::invalid_argument("measured plant '" + name + "' needs at least 2 frequencies, each with a response");
    for (std::size_t i = 0; i < omegaRadPerSec.size(); ++i) {
        if (!(std::isfinite(omegaRadPerSec[i]) && omegaRadPerSec[i] > 0.0)
            || (i > 0 && !(omegaRadPerSec[i] > omegaRadPerSec[i - 1])))
            throw std::invalid_argument("measured plant '" + name + "', row " + control::numberText(i + 1) + ": frequency "
                                        + control::numberText(omegaRadPerSec[i]) + " rad/s is not positive and ascending");
        if (!(std::isfinite(std::abs(response[i])) && std::abs(response[i]) > 0.0))
            throw std::invalid_argument("measured plant '" + name + "', row " + control::numberText(i + 1)
                                        + ": the response is zero or not finite");
    }
}

bool MeasuredPlant::covers(double omega) const
{
    return !omegaRadPerSec.empty() && omega >= omegaRadPerSec.front() * (1 - 1e-12)
           && omega <= omegaRadPerSec.back() * (1 + 1e-12);
}

std::complex<double> MeasuredPlant::at(double omega) const
{
    if (!covers(omega))
        throw std::invalid_argument("measured plant '" + name + "' has no data at " + control::numberText(omega)
                                    + " rad/s (measured from " + control::numberText(omegaRadPerSec.front()) + " to "
                                    + control::numberText(omegaRadPerSec.back()) + " rad/s)");
    const auto it = std::lower_bound(omegaRadPerSec.begin(), omegaRadPerSec.end(), omega);
    const std::size_t hi = std::clamp<std::size_t>(static_cast<std::size_t>(it - omegaRadPerSec.begin()), 1, omegaRadPerSec.size() - 1);
    const std::size_t lo = hi - 1;
    const double f = std::clamp((std::log(omega) - std::log(omegaRadPerSec[lo]))
                                    / (std::log(omegaRadPerSec[hi]) - std::log(omegaRadPerSec[lo])), 0.0, 1.0);
    const double logMag = (1 - f) * std::log(std::abs(response[lo])) + f * std::log(std::abs(response[hi]));
    const double phaseLo = std::arg(response[lo]);
    double phaseHi = std::arg(response[hi]);
    phaseHi += 2 * std::numbers::pi * std::round((phaseLo - phaseHi) / (2 * std::numbers::pi));  // unwrap the step
    return std::polar(std::exp(logMag), (1 - f) * phaseLo + f * phaseHi);
}

MeasuredPlant MeasuredPlant::fromCsv(const std::string& text, const std::string& name)
{
    MeasuredPlant m;
    m.name = name;
    std::istringstream lines(text);
    std::string line;
    int row = 0;
    bool first = true;
    while (std::getline(lines, line)) {
        ++row;
        if (const auto hash = line.find('#'); hash != std::string::npos)
            line.erase(hash);
        std::replace_if(line.begin(), line.end(), [](char c) { return c == ',' || c == ';' || c == '\t' || c == '\r'; }, ' ');
        std::istringstream cells(line);
        std::vector<double> v;
        std::string cell;
        bool numeric = true;
        while (cells >> cell) {
            try {
                std::size_t used = 0;
                v.push_back(std::stod(cell, &used));
                numeric = numeric && used == cell.size();
            } catch (const std::exception&) {
                numeric = false;
            }
        }
        if (v.empty() && numeric)
            continue;  // blank or comment
        if (!numeric && first) {
            first = false;
            continue;  // header
        }
        first = false;
        if (!numeric || v.size() != 3)
            throw std::invalid_argument("measured plant '" + name + "', line " + control::numberText(row)
                                        + ": expected frequency [rad/s], magnitude [dB], phase [deg]");
        m.omegaRadPerSec.push_back(v[0]);
        m.response.push_back(std::polar(std::pow(10.0, v[1] / 20.0), v[2] / kDegPerRad));
    }
    m.validate();
    return m;
}

std::string MeasuredPlant::toCsv() const
{
    std::ostringstream out;
    out.precision(17);
    out << "frequency [rad/s], magnitude [dB], phase [deg]\n";
    for (std::size_t i = 0; i < omegaRadPerSec.size(); ++i)
        out << omegaRadPerSec[i] << ", " << 20.0 * std::log10(std::abs(response[i])) << ", "
            << std::arg(response[i]) * kDegPerRad << '\n';
    return out.str();
}

} // namespace posicast::qft
