#include "ui/form_fields.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>

namespace posicast::ui {

QDoubleSpinBox* quantitySpinBox(QWidget* parent, double low, double high, int decimals, const QString& suffix)
{
    auto* box = new QDoubleSpinBox(parent);
    box->setDecimals(decimals);
    box->setRange(low, high);
    box->setSuffix(suffix);
    return box;
}

bool selectItemWithData(QComboBox* box, const QVariant& value)
{
    const int index = box->findData(value);
    if (index >= 0)
        box->setCurrentIndex(index);
    return index >= 0;
}

} // namespace posicast::ui
