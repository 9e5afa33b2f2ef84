#pragma once
// Any shaper of the registry, tuned from the estimate of A and B (seed 000 section 4): Eq. 17 with the
// guards gives the mode (wn, zeta); an impulse method redesigns its sequence for it (the designer turns
// it into sampled taps, the streaming shaper swaps them in keeping its input history, so a retune while
// the reference is at rest leaves the output where it is); the pole/zero shaper takes A and B directly
// (Eq. 12). This is the shaper stage of the engine's pipeline and the whole of its adaptation.
//
// Multi-mode: the estimated mode is convolved with fixed, known modes (identified offline or from the
// rig's model, e.g. the arm's higher modes, the pendulum's modes 2 and 3), all designed by the same
// method; adaptation re-tunes the first mode only.
//
// An estimate is used only where it means something: a non-finite one is refused; at a guard limit
// (A clamped to A_min, |zeta| to zeta_max) the impulse shaper holds its last good design, and the
// pole/zero shaper refuses A < A_min. update() says which (RetuneOutcome).

#include "core/control/delayed_input_tuning.hpp"
#include "core/control/impulse_shapers.hpp"
#include "core/control/pole_zero_shaper.hpp"
#include "core/control/shaper_registry.hpp"
#include "core/control/streaming_shaper.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace posicast::control {

struct AdaptiveTunerOptions {
    ShaperSpec spec;                // method and, for the EI family, the tolerable vibration V
    double sampleRate = 500.0;      // [Hz]
    double maxDuration = 3.0;       // [s] the longest shaper it holds (ring buffer); longer designs are refused
    std::vector<Mode> fixedModes;   // further modes convolved with the estimated one (at most kMaxFixedModes)
    ReferenceModel model;           // M of Eq. 10, as used by the estimator
    TuningGuards guards;            // A_min, zeta_max of Eq. 17-18
    // A new estimate retunes only if wn moved by more than this fraction or zeta by more than this
    // much (a 1e-3 change of T is a quarter of a sample for T = 0.25 s at 500 Hz).
    double retuneTolerance = 1e-3;
};

enum class RetuneOutcome : std::uint8_t {
    Unchanged, // nothing to do: the mode moved less than the tolerance, or the method is Off
    Retuned,   // new coefficients are in use
    Held,      // the estimate sits at a guard limit (A_min, zeta_max): the last good design stays
    Refused,   // a non-finite estimate, A < A_min for the pole/zero shaper, or a mode the method cannot
               // design for (negative zeta, EI beyond its damping range, longer than maxDuration):
               // the last good design stays
};

class AdaptiveShaperTuner {
public:
    static constexpr std::size_t kMaxFixedModes = 3;
    static constexpr std::size_t kMaxModes = kMaxFixedModes + 1;

    // Starts as the identity (no shaping until the first update or adopt). All storage (the ring buffer
    // for maxDuration) is allocated here. Throws std::invalid_argument for bad options (naming them).
    explicit AdaptiveShaperTuner(const AdaptiveTunerOptions& options);

    // Takes over a design made at design time, at a tick boundary: the method and its parameters, the
    // modes it was designed for (the first is the one adaptation re-tunes, the others stay fixed), and
    // its impulses (impulse methods, on continuous time) or A and B (pole/zero). Real-time safe.
    // Returns false, changing nothing, for more than kMaxModes modes, parameters out of the registry's
    // range, or impulses longer than maxDuration.
    bool adopt(const ShaperSpec& spec, std::span<const Mode> modes, const ImpulseSequence& impulses,
               const PoleZeroParameters& poleZero) noexcept;

    // From an estimate (A, B): map (Eq. 17-18 with the guards), then redesign as the header says.
    // Never allocates or throws.
    RetuneOutcome update(double a, double b) noexcept;

    // One sample through the active shaper. Both the streaming shaper and the pole/zero filter run
    // every sample, so that switching the method is bumpless too.
    double step(double reference) noexcept
    {
        const double impulse = m_shaper.step(reference);
        const double poleZero = m_poleZero.step(reference);
        switch (m_kind) {
        case ShaperKind::Impulse: return impulse;
        case ShaperKind::PoleZero: return poleZero;
        case ShaperKind::Passthrough: break;
        }
        return reference;
    }
    // At rest under `rest` (the output is then `rest`).
    void reset(double rest = 0.0) noexcept
    {
        m_shaper.reset(rest);
        m_poleZero.reset(rest);
    }

    const ShaperSpec& spec() const { return m_designer.spec(); }
    const DelayedInputTuning& tuning() const { return m_tuning; } // the last map result, guards included
    const DelayedInputMap& map() const { return m_map; }
    RetuneOutcome lastOutcome() const { return m_lastOutcome; }
    const ShaperTaps& taps() const { return m_shaper.taps(); }
    const PoleZeroShaper& poleZero() const { return m_poleZero; }
    // The modes of the design in use: [0] the tuned one, then the fixed ones.
    std::span<const Mode> modes() const { return {m_modes.data(), m_modeCount}; }
    const ShaperDesigner& designer() const { return m_designer; }

private:
    RetuneOutcome retuneImpulses() noexcept;
    RetuneOutcome retunePoleZero(double a, double b) noexcept;

    DelayedInputMap m_map;
    ShaperDesigner m_designer;
    StreamingShaper m_shaper;
    PoleZeroShaper m_poleZero;
    ShaperKind m_kind;
    std::array<Mode, kMaxModes> m_modes{}; // [0] estimated, then the fixed ones
    std::size_t m_modeCount;
    bool m_haveDesign = false;             // m_modes[0] is the mode of the taps in use
    double m_tolerance;
    DelayedInputTuning m_tuning{};
    RetuneOutcome m_lastOutcome = RetuneOutcome::Unchanged;
    ShaperTaps m_scratch; // designed into here, then handed to the shaper (no heap, no big stack frame)
};

} // namespace posicast::control
