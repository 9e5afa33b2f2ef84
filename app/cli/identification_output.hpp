#pragma once
// What `identify` and `calibrate` print: the identified modes with their uncertainties and the ranked
// shapers, as text or as JSON.

#include "core/ident/identification.hpp"

#include <QJsonObject>
#include <QString>

#include <span>

namespace posicast::cli {

// --from HZ, --to HZ, --max-modes N: the fit's band and order (UsageError naming a bad value).
ident::IdentificationOptions identificationOptions(double fromHz, double toHz, int maxModes);

// Runs the identification; an std::invalid_argument from it becomes a UsageError with its message.
ident::Identification identifyRecords(std::span<const double> input, std::span<const double> output, double sampleRateHz,
                                      const ident::IdentificationOptions& options);

// modes: [{naturalFrequency [rad/s], naturalFrequencySigma, frequencyHz, frequencyHzSigma, damping,
// dampingSigma, halfPowerDamping|null}], shapers: ranked [{method, modes, predictedVibration, durationS,
// smoothingS, reason, impulses}], and the spectra's resolution.
QJsonObject identificationJson(const ident::Identification& id);
void printIdentification(const ident::Identification& id);

} // namespace posicast::cli
