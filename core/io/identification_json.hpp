#pragma once
// A calibration as JSON, one schema for `posicast-cli identify --json`, `posicast-cli calibrate --json` and
// the Calibrate window's export (docs/identification.md, "Command line").

#include "core/ident/excitation.hpp"
#include "core/ident/identification.hpp"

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

// identificationJson with what was run: rig, excitation, fromHz, toHz, durationS, amplitude.
QJsonObject calibrationJson(const ident::Identification& id, const QString& rig, const ident::ExcitationSettings& excitation);

} // namespace posicast::io
