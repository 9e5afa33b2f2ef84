#include "core/control/shaper_registry.hpp"

#include "core/control/impulse_shapers.hpp"
#include "core/control/number_text.hpp"
#include "core/control/specified_insensitivity.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <compare>
#include <complex>
#include <map>
#include <mutex>
#include <stdexcept>

// Marks a label for lupdate (app/CMakeLists.txt aliases it to QT_TRANSLATE_NOOP); no Qt in this layer.
#define POSICAST_TRANSLATE_NOOP(context, text) text

namespace posicast::control {

namespace {

ImpulseSequence zv(const Mode& mode, const ShaperSpec&) noexcept { return zvDnImpulses(mode, 0); }
ImpulseSequence zvd(const Mode& mode, const ShaperSpec&) noexcept { return zvDnImpulses(mode, 1); }
ImpulseSequence zvdd(const Mode& mode, const ShaperSpec&) noexcept { return zvDnImpulses(mode, 2); }

// The damped EI shaper: (0, A1), (t2, A2), (T_d, A3), T_d = 2 pi / omega_d, with V(omega_n) = V and zero
// vibration at two frequencies either side. A1 and t2 from Singhose's curve fit in zeta and V (W. Singhose,
// "Command Generation for Flexible Systems", MIT PhD thesis, 1997; valid for 0 <= zeta <= 0.3,
// 0 <= V <= 0.15). A3 then solves V(omega_n) = V exactly: with the times fixed the vector sum is affine in
// A3 (A2 = 1 - A1 - A3), so |p + A3 q| = V is a quadratic; the larger root is the EI one.
ImpulseSequence ei(const Mode& mode, const ShaperSpec& spec) noexcept
{
    const double v = spec.tolerableVibration;
    const double z = mode.damping;
    const double z2 = z * z;
    const double z3 = z2 * z;
    const double a1 = 0.24968 + 0.24961 * v + 0.80008 * z + 1.23328 * v * z + 0.49599 * z2 + 3.17316 * v * z2;
    const double t2Fraction = 0.49990 + 0.46159 * v * z + 4.26169 * v * z2 + 1.75237 * v * z3
                              + 8.57843 * v * v * z - 108.644 * v * v * z2 + 336.989 * v * v * z3;
    const double dampedPeriod = 2.0 * halfPeriod(mode);
    const double t2 = t2Fraction * dampedPeriod;
    // Vector of a unit impulse at t on the mode, relative to the last impulse at T_d.
    const auto unit = [&](double t) {
        return std::exp(z * mode.naturalFrequency * (t - dampedPeriod)) * std::polar(1.0, dampedFrequency(mode) * t);
    };
    const std::complex<double> p = a1 * unit(0.0) + (1.0 - a1) * unit(t2);
    const std::complex<double> q = unit(dampedPeriod) - unit(t2);
    const double a = std::norm(q);
    const double b = 2.0 * (p * std::conj(q)).real();
    const double c = std::norm(p) - v * v;
    const double a3 = (-b + std::sqrt(std::max(0.0, b * b - 4.0 * a * c))) / (2.0 * a);
    const std::array<Impulse, 3> impulses{{{0.0, a1}, {t2, 1.0 - a1 - a3}, {dampedPeriod, a3}}};
    ImpulseSequence result;
    ImpulseSequence::tryMake(impulses, result);
    return result;
}

// The SI shaper for one mode: V <= V_tol over omega_n [1 - I/2, 1 + I/2] at the mode's damping, the
// shortest sequence on a grid of a 64th of the band top's damped period (specified_insensitivity.hpp).
// checkShaper() has passed, so V > 0 for I > 0 and a sequence exists within the search; should the
// program fail regardless, the ZVD sequence (the narrow-band limit) stands in rather than no shaping.
// Designs are kept (a few dozen, exact keys): the same nominal mode is designed for again by every run of
// a study and by every pipeline built for it, and a program takes milliseconds.
struct SiKey {
    double omega, zeta, vibration, insensitivity;
    auto operator<=>(const SiKey&) const = default;
};

ImpulseSequence si(const Mode& mode, const ShaperSpec& spec) noexcept
{
    static std::mutex cacheMutex;
    static std::map<SiKey, ImpulseSequence> cache;
    const SiKey key{mode.naturalFrequency, mode.damping, spec.tolerableVibration, spec.insensitivity};
    try {
        {
            const std::lock_guard lock(cacheMutex);
            if (const auto it = cache.find(key); it != cache.end())
                return it->second;
        }
        SpecifiedInsensitivitySpec design;
        design.bands = {{mode.naturalFrequency * (1.0 - 0.5 * spec.insensitivity),
                         mode.naturalFrequency * (1.0 + 0.5 * spec.insensitivity), mode.damping, mode.damping}};
        design.tolerableVibration = spec.tolerableVibration;
        const ImpulseSequence sequence = designSpecifiedInsensitivity(design).sequence;
        const std::lock_guard lock(cacheMutex);
        if (cache.size() >= 64)
            cache.clear();
        cache.emplace(key, sequence);
        return sequence;
    } catch (...) {
        return zvDnImpulses(mode, 1);
    }
}

constexpr double kAnyDamping = 1.0; // every zeta a mode can have, [0, 1)

// The table. Order = the enum's order.
constexpr std::array<ShaperMethodInfo, 7> kMethods{{
    {ShaperMethod::Off, "off", "Off", POSICAST_TRANSLATE_NOOP("posicast::control", "Off"), ShaperKind::Passthrough, 0,
     kAnyDamping, false, nullptr},
    {ShaperMethod::Zv, "zv", "ZV", POSICAST_TRANSLATE_NOOP("posicast::control", "ZV / delayed input"),
     ShaperKind::Impulse, 2, kAnyDamping, false, zv},
    {ShaperMethod::Zvd, "zvd", "ZVD", POSICAST_TRANSLATE_NOOP("posicast::control", "ZVD"), ShaperKind::Impulse, 3,
     kAnyDamping, false, zvd},
    {ShaperMethod::Zvdd, "zvdd", "ZVDD", POSICAST_TRANSLATE_NOOP("posicast::control", "ZVDD"), ShaperKind::Impulse, 4,
     kAnyDamping, false, zvdd},
    {ShaperMethod::Ei, "ei", "EI", POSICAST_TRANSLATE_NOOP("posicast::control", "EI (extra insensitive)"),
     ShaperKind::Impulse, 3, 0.3, true, ei},
    {ShaperMethod::Si, "si", "SI", POSICAST_TRANSLATE_NOOP("posicast::control", "SI (specified insensitivity)"),
     ShaperKind::Impulse, 0, kMaxSiDamping, true, si, true},
    {ShaperMethod::PoleZero, "pz", "Pole/zero", POSICAST_TRANSLATE_NOOP("posicast::control", "Pole/zero cancellation"),
     ShaperKind::PoleZero, 0, kAnyDamping, false, nullptr},
}};

constexpr bool inEnumOrder()
{
    for (std::size_t i = 0; i < kMethods.size(); ++i)
        if (static_cast<std::size_t>(kMethods[i].method) != i)
            return false;
    return true;
}
static_assert(inEnumOrder(), "kMethods must list the methods in the order of enum ShaperMethod");

bool sameIgnoringCase(std::string_view a, std::string_view b) noexcept
{
    const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [&](char x, char y) { return lower(x) == lower(y); });
}

std::string rangeText(const ShaperParameterInfo& p)
{
    return "[" + numberText(p.min) + ", " + numberText(p.max) + "]";
}

} // namespace

std::span<const ShaperMethodInfo> shaperMethods() noexcept { return kMethods; }

const ShaperMethodInfo& shaperMethodInfo(ShaperMethod method) noexcept
{
    return kMethods[static_cast<std::size_t>(method)];
}

std::string_view shaperMethodName(ShaperMethod method) noexcept { return shaperMethodInfo(method).name; }

std::optional<ShaperMethod> parseShaperMethod(std::string_view name) noexcept
{
    for (const ShaperMethodInfo& m : kMethods)
        if (sameIgnoringCase(name, m.name))
            return m.method;
    return std::nullopt;
}

std::string shaperMethodNames(bool impulseOnly)
{
    std::string names;
    for (const ShaperMethodInfo& m : kMethods) {
        if (impulseOnly && m.kind != ShaperKind::Impulse)
            continue;
        if (!names.empty())
            names += ", ";
        names += m.name;
    }
    return names;
}

namespace {

bool inRange(double value, const ShaperParameterInfo& p) noexcept { return value >= p.min && value <= p.max; }

bool validVibration(const ShaperSpec& spec) noexcept
{
    return !shaperMethodInfo(spec.method).usesTolerableVibration || inRange(spec.tolerableVibration, kTolerableVibration);
}

bool validInsensitivity(const ShaperSpec& spec) noexcept
{
    return !shaperMethodInfo(spec.method).usesInsensitivity || inRange(spec.insensitivity, kInsensitivity);
}

bool bandNeedsVibration(const ShaperSpec& spec) noexcept
{
    return shaperMethodInfo(spec.method).usesInsensitivity && spec.insensitivity > 0.0 && spec.tolerableVibration == 0.0;
}

} // namespace

bool isValidShaperSpec(const ShaperSpec& spec) noexcept
{
    return validVibration(spec) && validInsensitivity(spec) && !bandNeedsVibration(spec);
}

void validateShaperSpec(const ShaperSpec& spec)
{
    const std::string title(shaperMethodInfo(spec.method).title);
    if (!validVibration(spec))
        throw std::invalid_argument(std::string(kTolerableVibration.symbol) + " = " + numberText(spec.tolerableVibration)
                                    + ": the tolerable vibration of the " + title + " shaper must be in "
                                    + rangeText(kTolerableVibration));
    if (!validInsensitivity(spec))
        throw std::invalid_argument(std::string(kInsensitivity.symbol) + " = " + numberText(spec.insensitivity)
                                    + ": the insensitivity of the " + title + " shaper must be in "
                                    + rangeText(kInsensitivity));
    if (bandNeedsVibration(spec))
        throw std::invalid_argument(std::string(kTolerableVibration.symbol) + " = 0: the " + title
                                    + " shaper needs V > 0 for a band of width I = " + numberText(spec.insensitivity)
                                    + " (V = 0 only with I = 0)");
}

ShaperProblem checkShaper(const ShaperSpec& spec, const Mode& mode) noexcept
{
    const ShaperMethodInfo& info = shaperMethodInfo(spec.method);
    if (info.kind != ShaperKind::Impulse)
        return ShaperProblem::NotImpulse;
    if (!(std::isfinite(mode.naturalFrequency) && mode.naturalFrequency > 0.0))
        return ShaperProblem::NaturalFrequency;
    if (!(mode.damping >= 0.0 && mode.damping < 1.0))
        return ShaperProblem::Damping;
    if (!isValidShaperSpec(spec))
        return ShaperProblem::Parameter;
    if (mode.damping > info.maxDamping)
        return ShaperProblem::MethodDamping;
    return ShaperProblem::None;
}

void validateShaper(const ShaperSpec& spec, const Mode& mode)
{
    const ShaperMethodInfo& info = shaperMethodInfo(spec.method);
    switch (checkShaper(spec, mode)) {
    case ShaperProblem::None:
        return;
    case ShaperProblem::NotImpulse:
        throw std::invalid_argument("method " + std::string(info.name) + ": not an impulse shaper (one of "
                                    + shaperMethodNames(true) + ")");
    case ShaperProblem::NaturalFrequency:
    case ShaperProblem::Damping:
        validateMode(mode);
        return;
    case ShaperProblem::Parameter:
        validateShaperSpec(spec);
        return;
    case ShaperProblem::MethodDamping:
        throw std::invalid_argument("zeta = " + numberText(mode.damping) + ": outside the range [0, "
                                    + numberText(info.maxDamping) + "] the " + std::string(info.title)
                                    + " shaper designs for");
    }
}

// (1 + K z)^(n+1) / (1 + K)^(n+1) at multiples of T = pi/omega_d (seed 001 Eq. 1-2, DESIGN.md).
ImpulseSequence zvDnImpulses(const Mode& mode, int derivatives) noexcept
{
    const double k = halfPeriodDecay(mode);
    const double t = halfPeriod(mode);
    const int n = derivatives + 1;
    std::array<Impulse, kMaxDerivatives + 2> impulses{};
    double binomial = 1.0; // C(n, i)
    double power = 1.0;    // K^i
    for (int i = 0; i <= n; ++i) {
        impulses[static_cast<std::size_t>(i)] = {i * t, binomial * power / std::pow(1.0 + k, n)};
        binomial = binomial * (n - i) / (i + 1);
        power *= k;
    }
    ImpulseSequence result;
    ImpulseSequence::tryMake({impulses.data(), static_cast<std::size_t>(n + 1)}, result);
    return result;
}

} // namespace posicast::control
