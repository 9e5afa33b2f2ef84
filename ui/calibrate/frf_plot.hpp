#pragma once
// The Calibrate window's graph: a measured frequency response on a logarithmic frequency axis, in three
// panels that share it — magnitude [dB] (|H| with the fitted model, or the acceleration PSD) with what every
// candidate shaper leaves of it (|H(f)| V(f), or S_yy(f) V(f)², the view Klipper users know; the selected
// one emphasised) and the identified modes marked; phase [deg]; coherence γ². A legend beside the panels
// names each shaper with its predicted vibration and duration. Drawn with QPainter so that the same drawing
// goes to the screen, a PNG and an SVG.

#include "core/control/shaper_registry.hpp"

#include <QColor>
#include <QIcon>
#include <QString>
#include <QWidget>

#include <complex>
#include <vector>

namespace posicast::ui {

// One candidate shaper: what it leaves of the response at the measured bins.
struct ShaperCurve {
    QString label;                  // the legend's text (method's short title, designed for, predicted vibration, duration)
    std::vector<double> vibration;  // V(f) at FrfCurves::frequencyHz [-]
    QColor colour;                  // shaperColour of its method
    bool allModes = false;          // designed for every identified mode (dashed), not the dominant one
};

struct FrfCurves {
    std::vector<double> frequencyHz;                // measured bins, ascending [Hz]
    std::vector<std::complex<double>> measured;     // H1 at those bins
    std::vector<double> coherence;                  // γ² at those bins [-]
    std::vector<double> outputPsd;                  // S_yy at those bins [output unit² / Hz]
    std::vector<double> fittedHz;                   // the fitted model's grid [Hz]
    std::vector<std::complex<double>> fitted;
    std::vector<ShaperCurve> shapers;               // in the ranking's order
    std::vector<double> modeHz;                     // identified modes [Hz]
    QString responseUnit;                           // the unit of |H|, e.g. "g/m"
    QString outputUnit;                             // the output's, e.g. "g"
};

class FrfPlot : public QWidget {
    Q_OBJECT
public:
    // What the first panel shows.
    enum class Magnitude { Response, OutputPsd };

    explicit FrfPlot(QWidget* parent = nullptr);

    void setCurves(FrfCurves curves);
    void clear();
    const FrfCurves& curves() const { return m_curves; }

    void setMagnitude(Magnitude magnitude);
    Magnitude magnitude() const { return m_magnitude; }
    // The emphasised shaper (drawn thick, on top, bold in the legend); -1: none.
    void setSelectedShaper(int index);
    int selectedShaper() const { return m_selected; }
    // Every candidate, or only the selected one.
    void setShowAllShapers(bool all);
    bool showsAllShapers() const { return m_showAll; }

    // The shapers drawn and listed in the legend (indices into curves().shapers), in the ranking's order.
    std::vector<std::size_t> shownShapers() const;
    // Shaper i's curve on the first panel at curves().frequencyHz: |H| V, or S_yy V² [linear, not dB].
    std::vector<double> shaperCurve(std::size_t i) const;
    // Its line in the legend (and the ranking table's swatch).
    QIcon shaperIcon(std::size_t i) const;
    // A method's colour, the same in every calibration.
    static QColor shaperColour(control::ShaperMethod method);

    // Draws the three panels and the legend into rect (the screen, a PNG or an SVG).
    void draw(QPainter& painter, const QRectF& rect) const;
    // PNG or SVG by the suffix; false when the file cannot be written.
    bool save(const QString& path) const;

    QSize sizeHint() const override { return {980, 560}; }
    QSize minimumSizeHint() const override { return {560, 360}; }

protected:
    void paintEvent(QPaintEvent*) override;

private:
    QPen shaperPen(std::size_t i) const;

    FrfCurves m_curves;
    Magnitude m_magnitude = Magnitude::Response;
    int m_selected = -1;
    bool m_showAll = true;
};

} // namespace posicast::ui
