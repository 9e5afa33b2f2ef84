#include "core/control/shaper_registry.hpp"

#include "core/control/impulse_shapers.hpp"
#include "core/control/number_text.hpp"
#include "core/control/specified_insensitivity.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <compare>
#include <complex>
#include <numbers>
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

// Klipper's modified ZV (klippy/extras/shaper_defs.py, get_mzv_shaper): three impulses over 3/4 of a
// damped period T_d, [1 - 1/sqrt2, (sqrt2 - 1) K, (1 - 1/sqrt2) K^2] at [0, 3/8, 3/4] T_d with the damping
// correction K = exp(-0.75 zeta pi / sqrt(1 - zeta^2)) (the decay over 3/8 T_d); unit sum.
ImpulseSequence mzv(const Mode& mode, const ShaperSpec&) noexcept
{
    const double k = std::exp(-0.75 * mode.damping * std::numbers::pi / std::sqrt(1.0 - mode.damping * mode.damping));
    const double dampedPeriod = 2.0 * halfPeriod(mode);
    const double outer = 1.0 - 1.0 / std::numbers::sqrt2;
    const double sum = outer + (std::numbers::sqrt2 - 1.0) * k + outer * k * k;
    const std::array<Impulse, 3> impulses{{{0.0, outer / sum},
                                           {0.375 * dampedPeriod, (std::numbers::sqrt2 - 1.0) * k / sum},
                                           {0.75 * dampedPeriod, outer * k * k / sum}}};
    ImpulseSequence result;
    ImpulseSequence::tryMake(impulses, result);
    return result;
}

// Singhose's undamped multi-hump EI amplitudes in closed form (W. Singhose, W. Seering, N. Singer,
// "Residual Vibration Reduction Using Vector Diagrams to Generate Shaping Inputs", ASME J. Mech. Design
// 116, 1994; Singhose's thesis, 1997, Tables 3.2-3.3), impulses at multiples of half a period.
// Two humps: X = (V^2 (sqrt(1 - V^2) + 1))^(1/3), A1 = A4 = (3X^2 + 2X + 3V^2) / (16X), A2 = A3 = 1/2 - A1.
std::array<double, 4> twoHumpUndamped(double v) noexcept
{
    const double x = std::cbrt(v * v * (std::sqrt(1.0 - v * v) + 1.0));
    const double a1 = x > 0.0 ? (3.0 * x * x + 2.0 * x + 3.0 * v * v) / (16.0 * x) : 0.125; // V -> 0: ZVDD
    return {a1, 0.5 - a1, 0.5 - a1, a1};
}
// Three humps: A1 = A5 = (1 + 3V + 2 sqrt(2V(V + 1))) / 16, A2 = A4 = (1 - V) / 4, A3 = 1 - 2(A1 + A2).
std::array<double, 5> threeHumpUndamped(double v) noexcept
{
    const double a1 = (1.0 + 3.0 * v + 2.0 * std::sqrt(2.0 * v * (v + 1.0))) / 16.0;
    const double a2 = (1.0 - v) / 4.0;
    return {a1, a2, 1.0 - 2.0 * (a1 + a2), a2, a1};
}

// Klipper's multi-hump EI shapers (shaper_defs.py, _get_shaper_from_expansion_coeffs): each impulse's
// time [in undamped periods 2 pi / omega_n] and amplitude a cubic in zeta, fitted to Singhose's damped
// solutions for V = 5 %. For another V the amplitudes are scaled by the undamped closed form's ratio
// A_i(V) / A_i(5 %) and the sum renormalised: exact at V = 5 % (Klipper's numbers) and at zeta = 0
// (Singhose's), an approximation between (docs/shapers.md states its accuracy).
template <std::size_t N>
ImpulseSequence multiHumpEi(const Mode& mode, const double (&timeCoefficients)[N][4],
                            const double (&amplitudeCoefficients)[N][4], const std::array<double, N>& undampedAtV,
                            const std::array<double, N>& undampedAtFivePercent) noexcept
{
    const double z = mode.damping;
    const auto cubic = [z](const double (&c)[4]) { return c[0] + z * (c[1] + z * (c[2] + z * c[3])); };
    const double period = 2.0 * std::numbers::pi / mode.naturalFrequency; // Klipper's tau = 1/f [s]
    std::array<Impulse, N> impulses{};
    double sum = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
        const double scale = undampedAtFivePercent[i] > 0.0 ? undampedAtV[i] / undampedAtFivePercent[i] : 1.0;
        impulses[i] = {cubic(timeCoefficients[i]) * period, cubic(amplitudeCoefficients[i]) * scale};
        sum += impulses[i].amplitude;
    }
    for (Impulse& p : impulses)
        p.amplitude /= sum;
    ImpulseSequence result;
    ImpulseSequence::tryMake(impulses, result);
    return result;
}

constexpr double kKlipperVibrationTolerance = 0.05; // the V Klipper's multi-hump fits were made for

ImpulseSequence twoHumpEi(const Mode& mode, const ShaperSpec& spec) noexcept
{
    static constexpr double t[4][4] = {{0.0, 0.0, 0.0, 0.0},
                                       {0.49890, 0.16270, -0.54262, 6.16180},
                                       {0.99748, 0.18382, -1.58270, 8.17120},
                                       {1.49920, -0.09297, -0.28338, 1.85710}};
    static constexpr double a[4][4] = {{0.16054, 0.76699, 2.26560, -1.22750},
                                       {0.33911, 0.45081, -2.58080, 1.73650},
                                       {0.34089, -0.61533, -0.68765, 0.42261},
                                       {0.15997, -0.60246, 1.00280, -0.93145}};
    return multiHumpEi(mode, t, a, twoHumpUndamped(spec.tolerableVibration),
                       twoHumpUndamped(kKlipperVibrationTolerance));
}

ImpulseSequence threeHumpEi(const Mode& mode, const ShaperSpec& spec) noexcept
{
    static constexpr double t[5][4] = {{0.0, 0.0, 0.0, 0.0},
                                       {0.49974, 0.23834, 0.44559, 12.4720},
                                       {0.99849, 0.29808, -2.36460, 23.3990},
                                       {1.49870, 0.10306, -2.01390, 17.0320},
                                       {1.99960, -0.28231, 0.61536, 5.40450}};
    static constexpr double a[5][4] = {{0.11275, 0.76632, 3.29160, -1.44380},
                                       {0.23698, 0.61164, -2.57850, 4.85220},
                                       {0.30008, -0.19062, -2.14560, 0.13744},
                                       {0.23775, -0.73297, 0.46885, -2.08650},
                                       {0.11244, -0.45439, 0.96382, -1.46000}};
    return multiHumpEi(mode, t, a, threeHumpUndamped(spec.tolerableVibration),
                       threeHumpUndamped(kKlipperVibrationTolerance));
}

// The SI shaper for one mode: V <= V_tol over omega_n [1 - I/2, 1 + I/2] at the mode's damping, the
// shortest sequence on a grid of a 64th of the band top's damped period (specified_insensitivity.hpp).
// checkShaper() has passed, so V > 0 for I > 0; a program that still finds no sequence within its search
// (a wide band at a tiny V) is an error naming why, never another shaper in SI's place.
// Designs are kept (a few dozen, exact keys): the same nominal mode is designed for again by every run of
// a study and by every pipeline built for it, and a program takes milliseconds.
struct SiKey {
    double omega, zeta, vibration, insensitivity;
    auto operator<=>(const SiKey&) const = default;
};

ImpulseSequence si(const Mode& mode, const ShaperSpec& spec)
{
    static std::mutex cacheMutex;
    static std::map<SiKey, ImpulseSequence> cache;
    const SiKey key{mode.naturalFrequency, mode.damping, spec.tolerableVibration, spec.insensitivity};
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
}

constexpr double kAnyDamping = 1.0; // every zeta a mode can have, [0, 1)

// The table. Order = the enum's order.
constexpr std::array<ShaperMethodInfo, 10> kMethods{{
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
    {ShaperMethod::Mzv, "mzv", "MZV", POSICAST_TRANSLATE_NOOP("posicast::control", "MZV (modified ZV)"),
     ShaperKind::Impulse, 3, kAnyDamping, false, mzv},
    {ShaperMethod::TwoHumpEi, "2hump_ei", "2-hump EI", POSICAST_TRANSLATE_NOOP("posicast::control", "2-hump EI"),
     ShaperKind::Impulse, 4, 0.3, true, twoHumpEi},
    {ShaperMethod::ThreeHumpEi, "3hump_ei", "3-hump EI", POSICAST_TRANSLATE_NOOP("posicast::control", "3-hump EI"),
     ShaperKind::Impulse, 5, 0.2, true, threeHumpEi},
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
    // Mode's ranges (mode.hpp), the one check of a mode.
    if (!Mode::kNaturalFrequencyRadS.contains(mode.naturalFrequency))
        return ShaperProblem::NaturalFrequency;
    if (!Mode::kDampingRatio.contains(mode.damping))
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
