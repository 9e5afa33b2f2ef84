#include "ui/sessions/filter_controls.hpp"

#include "ui/form_fields.hpp"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>

#include <algorithm>

namespace posicast::ui {

FilterControls::FilterControls(double sampleRateHz, QWidget* parent)
    : QWidget(parent), m_rateHz(sampleRateHz), m_on(new QCheckBox(tr("Zero-phase filter acceleration"))),
      m_order(new QSpinBox), m_cutoff(quantitySpinBox(nullptr, 0.1, std::max(0.2, 0.49 * sampleRateHz), 1, tr(" Hz")))
{
    m_on->setToolTip(tr("Butterworth low-pass run forward and backward (no phase lag), as the seed did"));
    m_order->setRange(1, 10);
    m_order->setValue(5);
    m_order->setPrefix(tr("order "));
    m_cutoff->setValue(std::min(50.0, 0.49 * sampleRateHz));
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_on);
    layout->addWidget(m_order);
    layout->addWidget(new QLabel(tr("cut-off")));
    layout->addWidget(m_cutoff);
    connect(m_on, &QCheckBox::toggled, this, &FilterControls::changed);
    connect(m_order, &QSpinBox::valueChanged, this, &FilterControls::changed);
    connect(m_cutoff, &QDoubleSpinBox::valueChanged, this, &FilterControls::changed);
}

void FilterControls::setFilter(bool on, int order, double cutoffHz)
{
    {
        const QSignalBlocker a(m_on), b(m_order), c(m_cutoff);
        m_on->setChecked(on);
        m_order->setValue(order);
        m_cutoff->setValue(cutoffHz);
    }
    emit changed();
}

bool FilterControls::isOn() const
{
    return m_on->isChecked();
}

int FilterControls::order() const
{
    return m_order->value();
}

double FilterControls::cutoffHz() const
{
    return m_cutoff->value();
}

std::optional<control::Sos> FilterControls::filter() const
{
    if (!isOn())
        return std::nullopt;
    return control::butterworthLowPass(order(), cutoffHz(), m_rateHz);
}

} // namespace posicast::ui
