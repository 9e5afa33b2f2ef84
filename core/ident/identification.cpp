#include "core/ident/identification.hpp"

namespace posicast::ident {

Identification identify(std::span<const double> input, std::span<const double> output, double sampleRateHz,
                        const IdentificationOptions& options)
{
    Identification id;
    id.spectra = welch(input, output, sampleRateHz, options.welch);
    id.points = frfPoints(id.spectra, options.fit);
    const WelchTaper taper{id.spectra.segmentLength, hannLagWeights(id.spectra.segmentLength)};
    id.fit = fitModes(id.points, sampleRateHz, options.fit, &taper);
    id.ranking = recommendShapers(id.points, id.fit.modes, options.recommendation);
    return id;
}

} // namespace posicast::ident
