#pragma once
// The Calibrate window's graph: a measured frequency response on a logarithmic frequency axis, in three
// panels that share it — magnitude [dB] with the fitted model, the response left by a chosen shaper
// (|H(f)| V(f), the view Klipper users know) and the identified modes marked; phase [deg]; coherence γ².
// Drawn with QPainter so that the same drawing goes to the screen, a PNG and an SVG.

#include <QString>
#include <QWidget>

#include <complex>
#include <vector>

namespace posicast::ui {

struct FrfCurves {
    std::vector<double> frequencyHz;                // measured bins, ascending [Hz]
    std::vector<std::complex<double>> measured;     // H1 at those bins
    std::vector<double> coherence;                  // γ² at those bins [-]
    std::vector<double> fittedHz;                   // the fitted model's grid [Hz]
    std::vector<std::complex<double>> fitted;
    std::vector<double> shapedMagnitude;            // |H| V of the chosen shaper at frequencyHz (empty: none)
    QString shapedName;
    std::vector<double> modeHz;                     // identified modes [Hz]
    QString responseUnit;                           // the unit of |H|, e.g. "g/m"
};

class FrfPlot : public QWidget {
    Q_OBJECT
public:
    explicit FrfPlot(QWidget* parent = nullptr);

    void setCurves(FrfCurves curves);
    void setShaped(std::vector<double> magnitude, const QString& name);
    void clear();
    const FrfCurves& curves() const { return m_curves; }

    // Draws the three panels into rect (the screen, a PNG or an SVG).
    void draw(QPainter& painter, const QRectF& rect) const;
    // PNG or SVG by the suffix; false when the file cannot be written.
    bool save(const QString& path) const;

    QSize sizeHint() const override { return {760, 560}; }
    QSize minimumSizeHint() const override { return {420, 360}; }

protected:
    void paintEvent(QPaintEvent*) override;

private:
    FrfCurves m_curves;
};

} // namespace posicast::ui
