#include "core/qft/bounds.hpp"

#include "core/control/number_text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace posicast::qft {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDegToRad = std::numbers::pi / 180.0;

// An interval of linear gains g >= 0 (hi may be +inf).
struct Span {
    double lo;
    double hi;
};

// {g >= 0 : a g^2 + b g + c >= 0} as at most two spans, written to out; returns their count.
int solveQuadratic(double a, double b, double c, Span out[2])
{
    if (a == 0.0) {  // linear
        if (b == 0.0)
            return c >= 0.0 ? (out[0] = {0.0, kInf}, 1) : 0;
        const double g = -c / b;
        if (b > 0.0)
            return (out[0] = {std::max(g, 0.0), kInf}, 1);
        return g >= 0.0 ? (out[0] = {0.0, g}, 1) : 0;
    }
    const double disc = b * b - 4.0 * a * c;
    if (disc < 0.0)
        return a > 0.0 ? (out[0] = {0.0, kInf}, 1) : 0;
    // Roots without cancellation: q = -(b + sign(b) sqrt(disc))/2, roots q/a and c/q.
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    double g1 = q / a;
    double g2 = q != 0.0 ? c / q : g1;
    if (g1 > g2)
        std::swap(g1, g2);
    if (a > 0.0) {  // allowed outside the roots
        int n = 0;
        if (g1 >= 0.0)
            out[n++] = {0.0, g1};
        out[n++] = {std::max(g2, 0.0), kInf};
        return n;
    }
    if (g2 < 0.0)  // allowed between the roots
        return 0;
    return (out[0] = {std::max(g1, 0.0), g2}, 1);
}

// acc := acc intersected with the spans s[0..n); scratch is reused to avoid allocation per point.
void intersectInPlace(std::vector<Span>& acc, const Span* s, int n, std::vector<Span>& scratch)
{
    scratch.clear();
    std::size_t i = 0;
    int k = 0;
    while (i < acc.size() && k < n) {
        const double lo = std::max(acc[i].lo, s[k].lo);
        const double hi = std::min(acc[i].hi, s[k].hi);
        if (lo <= hi)
            scratch.push_back({lo, hi});
        if (acc[i].hi < s[k].hi)
            ++i;
        else
            ++k;
    }
    acc.swap(scratch);
}

// Indices of the vertices of the convex hull of points (Andrew's monotone chain); every index when there
// are fewer than three distinct points.
std::vector<std::size_t> hullVertices(const std::vector<std::complex<double>>& points)
{
    std::vector<std::size_t> order(points.size());
    for (std::size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return points[a].real() < points[b].real() || (points[a].real() == points[b].real() && points[a].imag() < points[b].imag());
    });
    auto cross = [&](std::size_t o, std::size_t a, std::size_t b) {
        const std::complex<double> u = points[a] - points[o], v = points[b] - points[o];
        return u.real() * v.imag() - u.imag() * v.real();
    };
    std::vector<std::size_t> hull(2 * order.size());
    std::size_t k = 0;
    for (std::size_t i : order) {  // lower chain
        while (k >= 2 && cross(hull[k - 2], hull[k - 1], i) <= 0.0)
            --k;
        hull[k++] = i;
    }
    for (std::size_t j = order.size() - 1, lower = k + 1; j-- > 0;) {  // upper chain
        const std::size_t i = order[j];
        while (k >= lower && cross(hull[k - 2], hull[k - 1], i) <= 0.0)
            --k;
        hull[k++] = i;
    }
    hull.resize(k > 1 ? k - 1 : k);  // the last point repeats the first
    if (hull.size() < 3)
        return order;
    return hull;
}

// The phase-independent part of each template point, and the per-phase solve.
class SpecSolver {
public:
    SpecSolver(const Specification& spec, const FrequencyTemplate& tmpl) : m_spec(spec)
    {
        spec.validate();
        const double p0 = std::abs(tmpl.nominal);
        if (!(p0 > 0.0) || !std::isfinite(p0))
            throw std::invalid_argument("the nominal plant is zero or infinite at omega = "
                                        + control::numberText(tmpl.omegaRadPerSec) + " rad/s");
        if (tmpl.plants.empty())
            throw std::invalid_argument("the template is empty");
        m_w = spec.limitAt(tmpl.omegaRadPerSec);
        m_invP0Squared = 1.0 / (p0 * p0);
        std::vector<std::complex<double>> inverses;  // 1/q_i
        for (const auto& p : tmpl.plants) {
            const std::complex<double> q = p / tmpl.nominal;
            m_points.push_back({std::abs(q), std::cos(std::arg(q)), std::sin(std::arg(q)), std::abs(p)});
            inverses.push_back(1.0 / q);
        }
        if (spec.kind == SpecKind::Tracking) {
            m_smallestT = hullVertices(inverses);
            m_inverses = std::move(inverses);
        }
    }

    void solve(double phaseRad, std::vector<Span>& acc, std::vector<Span>& scratch) const
    {
        acc.assign(1, {0.0, kInf});
        Span s[2];
        const double w2 = m_w * m_w;
        const double cosPhi = std::cos(phaseRad), sinPhi = std::sin(phaseRad);
        if (m_spec.kind == SpecKind::Tracking) {
            // |T_i| <= Delta |T_k| for every ordered pair; Delta = |beta|/|alpha| (seed Eq. 5). Only the
            // k that can hold min |T| are needed: 1/|T_k| = |1 + 1/(L0 q_k)| is the distance of the point
            // 1/q_k, scaled and turned by 1/L0, from -1; a distance is convex, so its maximum over the
            // points lies on a vertex of their convex hull, whatever L0 is (a similarity keeps the hull).
            // Likewise only the i that can hold max |T_i|: those nearest to -L0 = g u, u = -e^{j phi},
            // for some g >= 0, found on the ray (nearestAlongRay).
            m_cos.resize(m_points.size());
            for (std::size_t i = 0; i < m_points.size(); ++i)
                m_cos[i] = cosPsi(m_points[i], cosPhi, sinPhi);
            nearestAlongRay(-std::complex<double>(cosPhi, sinPhi), m_largestT);
            for (std::size_t i : m_largestT) {
                const Point& pi = m_points[i];
                const double ci = m_cos[i];
                for (std::size_t k : m_smallestT) {
                    if (i == k)
                        continue;
                    const Point& pk = m_points[k];
                    const double ck = m_cos[k];
                    const double a = (w2 - 1.0) * pi.r * pi.r * pk.r * pk.r;
                    const double b = 2.0 * pi.r * pk.r * (w2 * pk.r * ci - pi.r * ck);
                    const double c = w2 * pk.r * pk.r - pi.r * pi.r;
                    intersectInPlace(acc, s, solveQuadratic(a, b, c, s), scratch);
                    if (acc.empty())
                        return;
                }
            }
            return;
        }
        for (const Point& p : m_points) {
            const double cosPsi = SpecSolver::cosPsi(p, cosPhi, sinPhi);
            double a = 0, b = 0, c = 0;
            switch (m_spec.kind) {
            case SpecKind::RobustStability:  // |L/(1+L)| <= W
            case SpecKind::InputDisturbanceEffort:  // |G P/(1+L)| = |L/(1+L)| <= W
                a = (w2 - 1.0) * p.r * p.r, b = 2.0 * w2 * p.r * cosPsi, c = w2;
                break;
            case SpecKind::OutputDisturbance:  // |1/(1+L)| <= W (seed Eq. 4)
            case SpecKind::WeightedSensitivity:  // |W_s/(1+L)| <= 1: W = 1/|W_s| (limitAt)
                a = p.r * p.r, b = 2.0 * p.r * cosPsi, c = 1.0 - 1.0 / w2;
                break;
            case SpecKind::InputDisturbance:  // |P/(1+L)| <= W (seed Eq. 3)
                a = p.r * p.r, b = 2.0 * p.r * cosPsi, c = 1.0 - p.magnitude * p.magnitude / w2;
                break;
            case SpecKind::ControlEffort:  // |G/(1+L)| <= W, |G| = g/|P0|
            case SpecKind::SensorNoise:
                a = w2 * p.r * p.r - m_invP0Squared, b = 2.0 * w2 * p.r * cosPsi, c = w2;
                break;
            case SpecKind::Tracking:
                break;
            }
            intersectInPlace(acc, s, solveQuadratic(a, b, c, s), scratch);
            if (acc.empty())
                return;
        }
    }

private:
    // Indices of the points 1/q_i that are nearest to t u for some t >= 0 (|u| = 1). |1/q_i - t u|^2 =
    // c_i - 2 a_i t + t^2 with c_i = |1/q_i|^2, a_i = Re(conj(u)/q_i): the lower envelope of the lines
    // c_i - 2 a_i t, walked from t = 0 to the line of the largest a_i, one crossing at a time.
    void nearestAlongRay(std::complex<double> u, std::vector<std::size_t>& out) const
    {
        out.clear();
        const std::size_t n = m_inverses.size();
        m_a.resize(n);
        std::size_t current = 0;
        for (std::size_t i = 0; i < n; ++i) {
            m_a[i] = (std::conj(u) * m_inverses[i]).real();
            const double ci = std::norm(m_inverses[i]), cc = std::norm(m_inverses[current]);
            if (ci < cc || (ci == cc && m_a[i] > m_a[current]))
                current = i;
        }
        double t = 0.0;
        for (;;) {
            out.push_back(current);
            const double cc = std::norm(m_inverses[current]);
            std::size_t next = n;
            double tNext = kInf;
            for (std::size_t i = 0; i < n; ++i) {
                if (!(m_a[i] > m_a[current]))
                    continue;
                // where line i crosses the current one (it is below after that)
                const double crossing = std::max(t, (std::norm(m_inverses[i]) - cc) / (2.0 * (m_a[i] - m_a[current])));
                if (crossing < tNext || (crossing == tNext && m_a[i] > m_a[next]))
                    tNext = crossing, next = i;
            }
            if (next == n)
                return;
            t = tNext;
            current = next;
        }
    }

    struct Point {
        double r;          // |P_i/P0|
        double cosTheta;   // theta = arg(P_i/P0)
        double sinTheta;
        double magnitude;  // |P_i|
    };
    const Specification& m_spec;
    double m_w = 1.0;
    double m_invP0Squared = 1.0;
    std::vector<Point> m_points;
    // cos(phi + theta) without a cos per point and phase
    static double cosPsi(const Point& p, double cosPhi, double sinPhi) { return cosPhi * p.cosTheta - sinPhi * p.sinTheta; }

    std::vector<std::size_t> m_smallestT;  // tracking: the points that can hold min_k |T_k| (hull of 1/q)
    std::vector<std::complex<double>> m_inverses;  // tracking: 1/q_i
    mutable std::vector<std::size_t> m_largestT;   // tracking, per phase: the points that can hold max_i |T_i|
    mutable std::vector<double> m_a;
    mutable std::vector<double> m_cos;  // cos(phi + theta_i) of the phase being solved (tracking pairs)
};

GainSet toDbSet(const std::vector<Span>& spans)
{
    GainSet out;
    out.reserve(spans.size());
    for (const Span& s : spans)
        out.push_back({toDb(s.lo), s.hi == kInf ? kInf : toDb(s.hi)});  // toDb(0) = -inf
    return out;
}

} // namespace

const char* boundShapeName(BoundShape shape)
{
    switch (shape) {
    case BoundShape::Unconstrained: return "unconstrained";
    case BoundShape::Lower: return "lower";
    case BoundShape::Upper: return "upper";
    case BoundShape::Closed: return "closed";
    case BoundShape::Empty: return "empty";
    case BoundShape::Mixed: return "mixed";
    }
    return "?";
}

GainSet allowedGains(const Specification& spec, const FrequencyTemplate& tmpl, double phaseDeg)
{
    return BoundSolver(spec, tmpl).allowedAt(phaseDeg);
}

struct BoundSolver::Impl {
    Impl(const Specification& s, const FrequencyTemplate& t) : spec(s), solver(spec, t) {}
    Specification spec;  // the solver refers to this copy
    SpecSolver solver;
    std::vector<Span> acc, scratch;
};

BoundSolver::BoundSolver(const Specification& spec, const FrequencyTemplate& tmpl)
    : m_impl(std::make_unique<Impl>(spec, tmpl))
{
}
BoundSolver::BoundSolver(BoundSolver&&) noexcept = default;
BoundSolver& BoundSolver::operator=(BoundSolver&&) noexcept = default;
BoundSolver::~BoundSolver() = default;

GainSet BoundSolver::allowedAt(double phaseDeg) const
{
    m_impl->solver.solve(phaseDeg * kDegToRad, m_impl->acc, m_impl->scratch);
    return toDbSet(m_impl->acc);
}

std::vector<double> phaseGridDeg(double phaseStepDeg)
{
    control::checkRange("phaseStepDeg", phaseStepDeg, kPhaseStepDeg).orThrow();
    const int n = static_cast<int>(std::round(360.0 / phaseStepDeg));
    std::vector<double> phases(static_cast<std::size_t>(n) + 1);
    for (int i = 0; i <= n; ++i)
        phases[static_cast<std::size_t>(i)] = -360.0 + 360.0 * i / n;
    return phases;
}

Bound computeBound(const Specification& spec, const FrequencyTemplate& tmpl, double phaseStepDeg, int specIndex)
{
    Bound bound;
    bound.phasesDeg = phaseGridDeg(phaseStepDeg);
    const SpecSolver solver(spec, tmpl);
    bound.omegaRadPerSec = tmpl.omegaRadPerSec;
    bound.spec = specIndex;
    bound.allowed.reserve(bound.phasesDeg.size());
    std::vector<Span> acc, scratch;
    for (double phase : bound.phasesDeg) {
        solver.solve(phase * kDegToRad, acc, scratch);
        bound.allowed.push_back(toDbSet(acc));
    }
    bound.shape = classifyBound(bound.allowed);
    return bound;
}

GainSet intersect(const GainSet& a, const GainSet& b)
{
    GainSet out;
    std::size_t i = 0, k = 0;
    while (i < a.size() && k < b.size()) {
        const double lo = std::max(a[i].loDb, b[k].loDb);
        const double hi = std::min(a[i].hiDb, b[k].hiDb);
        if (lo <= hi)
            out.push_back({lo, hi});
        if (a[i].hiDb < b[k].hiDb)
            ++i;
        else
            ++k;
    }
    return out;
}

Bound intersectBounds(const std::vector<Bound>& bounds)
{
    if (bounds.empty())
        throw std::invalid_argument("no bounds to intersect");
    Bound out = bounds.front();
    out.spec = -1;
    for (std::size_t b = 1; b < bounds.size(); ++b) {
        if (bounds[b].phasesDeg.size() != out.phasesDeg.size())
            throw std::invalid_argument("bounds to intersect are on different phase grids");
        for (std::size_t p = 0; p < out.allowed.size(); ++p)
            out.allowed[p] = intersect(out.allowed[p], bounds[b].allowed[p]);
    }
    out.shape = classifyBound(out.allowed);
    return out;
}

BoundShape classifyBound(const std::vector<GainSet>& allowed)
{
    bool lower = false, upper = false, hole = false, other = false, empty = false, full = false;
    for (const GainSet& s : allowed) {
        if (s.empty()) {
            empty = true;
        } else if (s.size() == 1 && s[0].loDb == -kInf && s[0].hiDb == kInf) {
            full = true;
        } else if (s.size() == 1 && s[0].hiDb == kInf) {
            lower = true;
        } else if (s.size() == 1 && s[0].loDb == -kInf) {
            upper = true;
        } else if (s.size() == 2 && s[0].loDb == -kInf && s[1].hiDb == kInf) {
            hole = true;
        } else {
            other = true;
        }
    }
    if (empty && !(lower || upper || hole || other || full))
        return BoundShape::Empty;
    if (empty || other || lower + upper + hole > 1)
        return BoundShape::Mixed;
    if (hole)
        return BoundShape::Closed;
    if (lower)
        return BoundShape::Lower;
    if (upper)
        return BoundShape::Upper;
    return BoundShape::Unconstrained;
}

double marginDb(const GainSet& allowed, double gainDb)
{
    if (allowed.empty())
        return -kInf;
    double best = -kInf;
    for (const GainInterval& s : allowed) {
        const double m = std::min(gainDb - s.loDb, s.hiDb - gainDb);  // > 0 inside, < 0 outside
        best = std::max(best, m);
    }
    return best;
}

double nicholsPhaseDeg(std::complex<double> z)
{
    double deg = std::arg(z) * 180.0 / std::numbers::pi;  // (-180, 180]
    if (deg > 0.0)
        deg -= 360.0;
    return deg;
}

} // namespace posicast::qft
