#pragma once
// What `identify` and `calibrate` print: the identified modes with their uncertainties and the ranked
// shapers, as text (the JSON is core/io/identification_json.hpp, shared with the Calibrate window).

#include "core/ident/identification.hpp"
#include "core/io/identification_json.hpp" // identificationJson, the JSON the Calibrate window exports too

#include <QJsonObject>
#include <QString>

#include <span>

namespace posicast::cli {

// --from HZ, --to HZ, --max-modes N: the fit's band and order (UsageError naming a bad value).
ident::IdentificationOptions identificationOptions(double fromHz, double toHz, int maxModes);

// Runs the identification; an std::invalid_argument from it becomes a UsageError with its message.
ident::Identification identifyRecords(std::span<const double> input, std::span<const double> output, double sampleRateHz,
                                      const ident::IdentificationOptions& options);

void printIdentification(const ident::Identification& id);

} // namespace posicast::cli
