#pragma once
// Identification in one call: Welch spectra of an input and an output record, the H1 estimate with its
// coherence, the output's PSD (the acceleration PSD when the output is an accelerometer), the modal fit
// and the ranked shapers.

#include "core/ident/modal_fit.hpp"
#include "core/ident/recommendation.hpp"
#include "core/ident/spectra.hpp"

#include <span>
#include <vector>

namespace posicast::ident {

struct IdentificationOptions {
    WelchOptions welch;
    ModalFitOptions fit;
    RecommendationOptions recommendation;
};

struct Identification {
    Spectra spectra;                      // S_uu, S_yy (the output PSD), S_uy; H1 and coherence from them
    std::vector<FrfPoint> points;         // the H1 points the fit used
    ModalFit fit;
    std::vector<ShaperCandidate> ranking; // best first
};

// Throws std::invalid_argument (from the steps) naming what is wrong with the records or the options.
Identification identify(std::span<const double> input, std::span<const double> output, double sampleRateHz,
                        const IdentificationOptions& options = {});

} // namespace posicast::ident
