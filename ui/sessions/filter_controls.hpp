#pragma once
// The zero-phase filter's controls for replayed acceleration: on/off, Butterworth order and cut-off
// (defaults from the seed: order 5, 50 Hz, forward-backward).

#include "core/control/zero_phase_filter.hpp"

#include <QWidget>

#include <optional>

class QCheckBox;
class QDoubleSpinBox;
class QSpinBox;

namespace posicast::ui {

class FilterControls : public QWidget {
    Q_OBJECT
public:
    // sampleRateHz bounds the cut-off below Nyquist.
    explicit FilterControls(double sampleRateHz, QWidget* parent = nullptr);

    void setFilter(bool on, int order, double cutoffHz);
    bool isOn() const;
    int order() const;
    double cutoffHz() const;
    // The designed filter when on, else empty.
    std::optional<control::Sos> filter() const;

signals:
    void changed();

private:
    double m_rateHz;
    QCheckBox* m_on;
    QSpinBox* m_order;
    QDoubleSpinBox* m_cutoff;
};

} // namespace posicast::ui
