#pragma once
// An impulse shaper running on the sample grid, retunable while it runs.
//
//   design time                         tick boundary                    every tick
//   ShaperDesigner::design(modes) ----> ShaperTaps ---- retune(taps) --> StreamingShaper::step(r)
//
// ShaperTaps is a fixed-capacity value (no heap), so a tuner can design into one and hand it over on the
// real-time path. The StreamingShaper keeps its input history across retunes: after the reference has been
// constant for maxDelay() samples, a retune leaves the output at that constant (unit tap sum, no jump).

#include "core/control/impulse_sequence.hpp"
#include "core/control/impulse_shapers.hpp"
#include "core/control/mode.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace posicast::control {

struct Tap {
    std::uint32_t delay = 0; // [samples]
    double gain = 0.0;       // [-]
};

class ShaperTaps {
public:
    // Each impulse becomes at most two taps.
    static constexpr std::size_t kCapacity = 2 * ImpulseSequence::kCapacity;

    // The identity: one unit tap at delay 0.
    ShaperTaps() noexcept;

    // Puts each impulse on the grid of sampleRate [Hz]: an impulse at t = (k + f)/rate, 0 <= f < 1, becomes
    // (1 - f) A at k and f A at k + 1 (linear interpolation, never rounding); taps on the same sample add.
    // Throws std::invalid_argument for a rate that is not finite and positive.
    static ShaperTaps sample(const ImpulseSequence& sequence, double sampleRate);
    // noexcept form: false (out untouched) for a bad rate or a sequence whose last tap exceeds 2^31 samples.
    static bool trySample(const ImpulseSequence& sequence, double sampleRate, ShaperTaps& out) noexcept;

    std::span<const Tap> taps() const noexcept { return {m_taps.data(), m_count}; }
    std::size_t size() const noexcept { return m_count; }
    std::uint32_t maxDelay() const noexcept { return m_taps[m_count - 1].delay; } // [samples]
    double sampleRate() const noexcept { return m_sampleRate; }                   // [Hz], 0 for the identity
    double gainSum() const noexcept;
    // The taps as impulses at delay/rate [s] (for the residual vibration of the sampled shaper).
    ImpulseSequence sequence() const;

private:
    std::array<Tap, kCapacity> m_taps{};
    std::size_t m_count = 1;
    double m_sampleRate = 0.0;
};

// Designs sampled taps for a method at a fixed rate, bounded to a maximum duration so that whatever it
// produces fits the StreamingShaper built with the same bound.
class ShaperDesigner {
public:
    // sampleRate [Hz] > 0, maxDuration [s] > 0, spec's parameters in the registry's range; throws
    // std::invalid_argument naming the bad value.
    ShaperDesigner(const ShaperSpec& spec, double sampleRate, double maxDuration);

    // Another method or V at the same rate and bound (real-time safe); false (spec kept) for a V out of range.
    bool setSpec(const ShaperSpec& spec) noexcept;
    // Real-time safe: taps for the modes, or false (out untouched) when a mode cannot be designed for
    // (omega_n <= 0, zeta outside [0, 1) or outside the EI fit) or the taps exceed maxDelay().
    bool design(std::span<const Mode> modes, ShaperTaps& out) const noexcept;
    bool design(const Mode& mode, ShaperTaps& out) const noexcept { return design({&mode, 1}, out); }
    // Design time: the same, throwing std::invalid_argument naming the bad value.
    ShaperTaps designOrThrow(std::span<const Mode> modes) const;

    const ShaperSpec& spec() const noexcept { return m_spec; }
    double sampleRate() const noexcept { return m_sampleRate; }
    std::uint32_t maxDelay() const noexcept { return m_maxDelay; } // [samples]

private:
    ShaperSpec m_spec;
    double m_sampleRate;
    std::uint32_t m_maxDelay;
};

class StreamingShaper {
public:
    // maxDelay [samples]: the longest tap delay it will ever hold (its ring buffer is allocated here).
    // Starts with `taps` (default: pass-through) and a history of zeros. Throws std::invalid_argument if
    // taps.maxDelay() > maxDelay.
    explicit StreamingShaper(std::uint32_t maxDelay, const ShaperTaps& taps = ShaperTaps());
    // Sized for designer.maxDelay().
    explicit StreamingShaper(const ShaperDesigner& designer, const ShaperTaps& taps = ShaperTaps());

    // One sample in, one out: y[k] = sum_i g_i r[k - d_i]. O(number of taps), no allocation.
    double step(double r) noexcept;

    // Swaps in new taps at a tick boundary, keeping the input history. Returns false (old taps kept) if
    // they are longer than maxDelay() (a designer bounded to maxDelay() never produces such taps).
    bool retune(const ShaperTaps& taps) noexcept;

    // Fills the history with `value` (the output is then `value` for a unit-sum shaper).
    void reset(double value = 0.0) noexcept;

    const ShaperTaps& taps() const noexcept { return m_taps; }
    std::uint32_t maxDelay() const noexcept { return m_maxDelay; }

private:
    ShaperTaps m_taps;
    std::uint32_t m_maxDelay;
    std::vector<double> m_history; // ring buffer, power-of-two length > maxDelay
    std::size_t m_mask;
    std::size_t m_head = 0;        // where the next input goes
};

} // namespace posicast::control
