#include "app/cli/identification_output.hpp"

#include "app/cli/cli_support.hpp"

#include <algorithm>
#include <stdexcept>

namespace posicast::cli {

// Unqualified names in the definitions below, so that lupdate files their strings under posicast::cli.
using IdentificationOptions = ident::IdentificationOptions;
using Identification = ident::Identification;

FitBandOptions fitBandOptions(bool forRecordings)
{
    const QString fromHelp = forRecordings ? tr("Lower end of the band [Hz] (default: a recorded calibration's own, else 0.2).")
                                           : tr("Lower end of the band [Hz] (default 0.2).");
    const QString toHelp = forRecordings ? tr("Upper end of the band [Hz], at most 0.45 of the sample rate (default: a recorded calibration's own, else 50, cut there).")
                                         : tr("Upper end of the band [Hz], at most 0.45 of the sample rate (default 50, cut there).");
    return {{QStringLiteral("from"), fromHelp, QStringLiteral("HZ"), QStringLiteral("0.2")},
            {QStringLiteral("to"), toHelp, QStringLiteral("HZ"), QStringLiteral("50")},
            {QStringLiteral("max-modes"), tr("The most modes the fit tries (default 6)."), tr("N"), QStringLiteral("6")}};
}

IdentificationOptions readFitBand(const QCommandLineParser& parser, const FitBandOptions& band, double sampleRateHz,
                                  const ident::ExcitationSettings* recorded)
{
    const double fromHz = recorded && !parser.isSet(band.from) ? recorded->fromHz
                                                                : parseNumber(QStringLiteral("--from"), parser.value(band.from));
    // The fit's band ends at 0.45 of the sample rate: the default (and a recorded calibration's band) is cut
    // there, a --to above it is refused rather than cut silently.
    const double bandEndHz = 0.45 * sampleRateHz;
    double toHz = recorded && !parser.isSet(band.to) ? recorded->toHz : parseNumber(QStringLiteral("--to"), parser.value(band.to));
    if (parser.isSet(band.to) && toHz > bandEndHz)
        throw UsageError(tr("--to: %1 Hz is above %2 Hz, 0.45 of the sample rate (%3 Hz)").arg(toHz).arg(bandEndHz).arg(sampleRateHz));
    toHz = std::min(toHz, bandEndHz);
    const int modes = parseInteger(QStringLiteral("--max-modes"), parser.value(band.maxModes));
    if (!(fromHz >= 0.0) || !(toHz > fromHz))
        throw UsageError(tr("--from %1 --to %2: the band must satisfy 0 <= from < to [Hz]").arg(fromHz).arg(toHz));
    if (modes < 1 || modes > 20)
        throw UsageError(tr("--max-modes %1: must be in [1, 20]").arg(modes));
    IdentificationOptions o;
    o.fit.fromHz = fromHz;
    o.fit.toHz = toHz;
    o.fit.maxModes = modes;
    return o;
}

Identification identifyRecords(std::span<const double> input, std::span<const double> output, double sampleRateHz,
                               const IdentificationOptions& options)
{
    try {
        return ident::identify(input, output, sampleRateHz, options);
    } catch (const std::invalid_argument& e) {
        throw UsageError(tr("cannot identify: %1").arg(QString::fromUtf8(e.what())));
    }
}

void printIdentification(const Identification& id)
{
    out() << tr("Welch: %1 segments of %2 s (resolution %3 Hz); fit: %4 pole pairs on %5 points, normalised error %6")
                 .arg(id.spectra.segments)
                 .arg(double(id.spectra.segmentLength) / id.spectra.sampleRateHz)
                 .arg(id.spectra.sampleRateHz / double(id.spectra.segmentLength), 0, 'g', 3)
                 .arg(id.fit.polePairs)
                 .arg(id.fit.points)
                 .arg(id.fit.normalisedError, 0, 'g', 3)
          << '\n';
    out() << tr("Identified modes:") << '\n';
    if (id.fit.modes.empty())
        out() << "  " << tr("(none)") << '\n';
    for (const ident::IdentifiedMode& m : id.fit.modes) {
        out() << QStringLiteral("  wn %1 \u00b1 %2 rad/s (%3 Hz)  zeta %4 \u00b1 %5")
                     .arg(m.mode.naturalFrequency, 8, 'f', 3)
                     .arg(m.naturalFrequencySigma, 0, 'f', 3)
                     .arg(m.frequencyHz(), 7, 'f', 3)
                     .arg(m.mode.damping, 6, 'f', 4)
                     .arg(m.dampingSigma, 0, 'f', 4);
        if (m.halfPowerDamping)
            out() << "  " << tr("half-power zeta %1").arg(*m.halfPowerDamping, 0, 'f', 4);
        out() << '\n';
    }
    out() << tr("Shapers, best first:") << '\n';
    for (std::size_t i = 0; i < id.ranking.size(); ++i)
        out() << QStringLiteral("  %1. ").arg(i + 1, 2) << QString::fromStdString(id.ranking[i].reason) << '\n';
}

} // namespace posicast::cli
