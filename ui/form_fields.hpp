#pragma once
// The fields the windows and docks build their forms of, set up one way: a spin box for a quantity with
// its unit, and a combo box's item chosen by the value it carries (its item data).

#include <QString>
#include <QVariant>

class QComboBox;
class QDoubleSpinBox;
class QWidget;

namespace posicast::ui {

// A spin box for a quantity in [low, high] shown with `decimals` digits, its unit as the suffix (" Hz").
QDoubleSpinBox* quantitySpinBox(QWidget* parent, double low, double high, int decimals, const QString& suffix = {});

// Makes box's current item the one whose data is value; false, the choice unchanged, when none is.
bool selectItemWithData(QComboBox* box, const QVariant& value);

} // namespace posicast::ui
