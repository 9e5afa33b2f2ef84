#include "core/control/impulse_sequence.hpp"

#include "core/control/number_text.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace posicast::control {

static_assert(ImpulseSequence::kCapacity == 256, "the capacity is spelled out in problem()'s message");

ImpulseSequence::ImpulseSequence() noexcept { m_impulses[0] = {0.0, 1.0}; }

ImpulseSequence::ImpulseSequence(std::span<const Impulse> impulses)
{
    std::size_t index = 0;
    if (const char* what = problem(impulses, index)) {
        std::string message = "impulse sequence: ";
        if (index < impulses.size())
            message += "impulse " + control::numberText(index + 1) + " (t = " + numberText(impulses[index].time)
                       + " s, A = " + numberText(impulses[index].amplitude) + "): ";
        throw std::invalid_argument(message + what);
    }
    std::copy(impulses.begin(), impulses.end(), m_impulses.begin());
    m_count = impulses.size();
}

ImpulseSequence::ImpulseSequence(std::initializer_list<Impulse> impulses)
    : ImpulseSequence(std::span<const Impulse>(impulses.begin(), impulses.size()))
{
}

const char* ImpulseSequence::problem(std::span<const Impulse> impulses, std::size_t& index) noexcept
{
    index = impulses.size();
    if (impulses.empty())
        return "it has no impulse";
    if (impulses.size() > kCapacity)
        return "more impulses than the capacity of 256"; // kCapacity
    double sum = 0.0;
    for (std::size_t i = 0; i < impulses.size(); ++i) {
        index = i;
        const Impulse& p = impulses[i];
        if (!std::isfinite(p.time) || !std::isfinite(p.amplitude))
            return "time and amplitude must be finite";
        if (i == 0 && p.time < 0.0)
            return "the first time must not be negative";
        if (i > 0 && !(p.time > impulses[i - 1].time))
            return "times must increase strictly";
        sum += p.amplitude;
    }
    index = impulses.size();
    if (sum == 0.0)
        return "the amplitudes sum to zero";
    return nullptr;
}

bool ImpulseSequence::tryMake(std::span<const Impulse> impulses, ImpulseSequence& out) noexcept
{
    std::size_t index = 0;
    if (problem(impulses, index))
        return false;
    std::copy(impulses.begin(), impulses.end(), out.m_impulses.begin());
    out.m_count = impulses.size();
    return true;
}

double ImpulseSequence::amplitudeSum() const noexcept
{
    double sum = 0.0;
    for (const Impulse& p : impulses())
        sum += p.amplitude;
    return sum;
}

bool ImpulseSequence::tryConvolve(const ImpulseSequence& a, const ImpulseSequence& b, ImpulseSequence& out) noexcept
{
    // Insert every pairwise product into a sorted list, adding it to an impulse already within
    // kMergeTolerance of its time. Design-time cost O((na nb)^2) at worst; no allocation.
    ImpulseSequence result;
    result.m_count = 0;
    for (const Impulse& p : a.impulses()) {
        for (const Impulse& q : b.impulses()) {
            const Impulse r{p.time + q.time, p.amplitude * q.amplitude};
            auto* begin = result.m_impulses.data();
            auto* end = begin + result.m_count;
            auto* at = std::lower_bound(begin, end, r.time - kMergeTolerance,
                                        [](const Impulse& x, double t) { return x.time < t; });
            if (at != end && std::abs(at->time - r.time) <= kMergeTolerance) {
                at->amplitude += r.amplitude;
                continue;
            }
            if (result.m_count == kCapacity)
                return false;
            std::move_backward(at, end, end + 1);
            *at = r;
            ++result.m_count;
        }
    }
    out = result;
    return true;
}

ImpulseSequence convolve(const ImpulseSequence& a, const ImpulseSequence& b)
{
    ImpulseSequence result;
    if (!ImpulseSequence::tryConvolve(a, b, result))
        throw std::invalid_argument("convolved sequence: " + control::numberText(a.size()) + " x "
                                    + control::numberText(b.size()) + " impulses exceed the capacity of "
                                    + control::numberText(ImpulseSequence::kCapacity));
    return result;
}

} // namespace posicast::control
