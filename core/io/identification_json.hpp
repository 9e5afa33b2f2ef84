#pragma once
// A calibration as JSON, one schema for `posicast-cli identify --json`, `posicast-cli calibrate --json` and
// the Calibrate window's export (docs/identification.md, "Command line").

#include "core/ident/excitation.hpp"
#include "core/ident/identification.hpp"
#include "core/io/json_reader.hpp"

#include <QJsonObject>
#include <QString>

namespace posicast::io {

// modes: [{naturalFrequency [rad/s], naturalFrequencySigma, frequencyHz, frequencyHzSigma, damping,
// dampingSigma, peakGain, halfPowerDamping|null}], shapers: ranked [{method, modes, predictedVibration,
// durationS, smoothingS, reason, impulses, tolerableVibration (EI family)}], the spectra's resolution and
// the fit's order.
QJsonObject identificationJson(const ident::Identification& id);

// The registry's name of an excitation kind: sweep, multisine, pulses.
QString excitationName(ident::ExcitationKind kind);

// What was run: excitation (its name), fromHz, toHz, durationS, amplitude.
QJsonObject excitationJson(const ident::ExcitationSettings& excitation);
// Those keys read strictly (all required, no others; the kind one of the names, the numbers as
// validateExcitation wants them at sampleRateHz); FileError "FILE: path.KEY: why".
ident::ExcitationSettings readExcitation(const JsonReader& reader, const QJsonObject& o, const QString& path,
                                         double sampleRateHz);

// identificationJson with the rig and excitationJson.
QJsonObject calibrationJson(const ident::Identification& id, const QString& rig, const ident::ExcitationSettings& excitation);

} // namespace posicast::io
