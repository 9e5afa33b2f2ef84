#pragma once
// The options that name an impulse shaper, shared by `shaper` and `sensitivity`:
// --method (an impulse shaper of the registry, any case), --vtol V (the EI family and SI), --mode WN,ZETA
// (repeatable; WN in rad/s), and for SI --width I (the band around each mode) or --band W0,W1[,Z0[,Z1]]
// (repeatable: the bands themselves, designed together in one program).

#include "core/control/impulse_shapers.hpp"
#include "core/control/shaper_registry.hpp"
#include "core/control/specified_insensitivity.hpp"

#include <QCommandLineOption>
#include <QCommandLineParser>

#include <vector>

namespace posicast::cli {

struct ShaperChoice {
    control::ShaperSpec spec;
    std::vector<control::Mode> modes;
    control::ImpulseSequence sequence; // designed for all modes
    // SI with --band: the bands (modes then holds each band's centre) and the worst V over each.
    std::vector<control::InsensitivityBand> bands;
    std::vector<double> bandWorstVibration;
};

class ShaperOptions {
public:
    explicit ShaperOptions(QCommandLineParser& parser); // adds the options to parser
    // Reads and designs; UsageError for a missing or malformed option, std::invalid_argument (exit 2 too)
    // from the designer for a value it refuses, each naming the value.
    ShaperChoice read(const QCommandLineParser& parser) const;

private:
    QCommandLineOption m_method;
    QCommandLineOption m_vtol;
    QCommandLineOption m_mode;
    QCommandLineOption m_width;
    QCommandLineOption m_band;
};

// "ZVD" etc., for headings; "zvd" etc., as files and --json spell it.
QString methodTitle(control::ShaperMethod method);
QString methodName(control::ShaperMethod method);
// The registry's method names for help and messages: "off, zv, ..." (impulseOnly: the impulse shapers).
QString methodNames(bool impulseOnly = false);
// --shaper of run and sessions whatif: any method of the registry (UsageError naming the text otherwise).
control::ShaperMethod parseShaperOption(const QString& option, const QString& text);

} // namespace posicast::cli
