#pragma once
// What `identify` and `calibrate` print: the identified modes with their uncertainties and the ranked
// shapers, as text (the JSON is core/io/identification_json.hpp, shared with the Calibrate window).

#include "core/ident/excitation.hpp"
#include "core/ident/identification.hpp"
#include "core/io/identification_json.hpp" // identificationJson, the JSON the Calibrate window exports too

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QJsonObject>
#include <QList>
#include <QString>

#include <span>

namespace posicast::cli {

// --from HZ, --to HZ, --max-modes N: the fit's band and order, as identify and calibrate take them.
struct FitBandOptions {
    QCommandLineOption from, to, maxModes;
    QList<QCommandLineOption> all() const { return {from, to, maxModes}; }
};
// forRecordings: the band defaults to a recorded calibration's own (identify).
FitBandOptions fitBandOptions(bool forRecordings = false);
// The band (its top kept under 0.45 fs) and the order; UsageError naming a bad value. An option not given
// takes recorded's band when there is one (a recorded calibration's excitation), else its default.
ident::IdentificationOptions readFitBand(const QCommandLineParser& parser, const FitBandOptions& band, double sampleRateHz,
                                         const ident::ExcitationSettings* recorded = nullptr);

// Runs the identification; an std::invalid_argument from it becomes a UsageError with its message.
ident::Identification identifyRecords(std::span<const double> input, std::span<const double> output, double sampleRateHz,
                                      const ident::IdentificationOptions& options);

void printIdentification(const ident::Identification& id);

} // namespace posicast::cli
