#include "ui/qft/design_tables.hpp"

#include "core/qft/rational.hpp"
#include "core/qft/step_specs.hpp"
#include "ui/qft/design_document.hpp"

#include <QStringList>

#include <cmath>
#include <optional>

namespace posicast::ui::qft {

using namespace posicast::qft;

namespace {

// Which element fields a kind has, by column.
bool hasField(ElementKind kind, int column)
{
    switch (column) {
    case ElementTableModel::Gain: return kind == ElementKind::Gain;
    case ElementTableModel::Omega: return kind != ElementKind::Gain && kind != ElementKind::Integrator;
    case ElementTableModel::Omega2: return kind == ElementKind::LeadLag;
    case ElementTableModel::Zeta:
        return kind == ElementKind::ComplexPole || kind == ElementKind::ComplexZero || kind == ElementKind::Notch;
    case ElementTableModel::Zeta2: return kind == ElementKind::Notch;
    }
    return false;
}

double& field(Element& e, int column)
{
    switch (column) {
    case ElementTableModel::Gain: return e.gain;
    case ElementTableModel::Omega2: return e.omega2;
    case ElementTableModel::Zeta: return e.zeta;
    case ElementTableModel::Zeta2: return e.zeta2;
    default: return e.omega;
    }
}

// A transfer function as typed in the spec table: descending coefficients, "numerator / denominator",
// e.g. "24.75 / 1 10 25" for 24.75/(s^2 + 10 s + 25).
QString rationalText(const Rational& r)
{
    const auto join = [](const std::vector<double>& c) {
        QStringList parts;
        for (double x : c)
            parts << QString::number(x, 'g', 8);
        return parts.join(QLatin1Char(' '));
    };
    return join(descending(r.numerator())) + QStringLiteral(" / ") + join(descending(r.denominator()));
}

// Parses rationalText's form; on failure returns nullopt and says why in error.
std::optional<Rational> parseRational(const QString& text, QString& error)
{
    const QStringList halves = text.split(QLatin1Char('/'));
    if (halves.size() != 2) {
        error = SpecTableModel::tr("'%1' is not 'numerator / denominator'").arg(text.trimmed());
        return std::nullopt;
    }
    std::vector<double> coefficients[2];
    for (int i = 0; i < 2; ++i)
        for (const QString& word : halves[i].split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
            bool ok = false;
            const double c = word.toDouble(&ok);
            if (!ok || !std::isfinite(c)) {
                error = SpecTableModel::tr("'%1' is not a number").arg(word);
                return std::nullopt;
            }
            coefficients[i].push_back(c);
        }
    try {
        return Rational::fromDescending(coefficients[0], coefficients[1]);
    } catch (const std::invalid_argument& e) {
        error = QString::fromUtf8(e.what());
        return std::nullopt;
    }
}

// Step figures as shown and typed in the Limit cell: "Mp 10 %, tr 0.8 s, ts 1.5 s" for tracking,
// "peak 0.1, ts 2 s" for a disturbance.
QString stepText(const Specification& s)
{
    const StepRequirement& f = *s.step;
    if (s.kind == SpecKind::Tracking)
        return SpecTableModel::tr("Mp %1 %, tr %2 s, ts %3 s")
            .arg(QString::number(100.0 * f.overshoot, 'g', 4), QString::number(f.riseTimeS, 'g', 4),
                 QString::number(f.settlingTimeS, 'g', 4));
    return SpecTableModel::tr("peak %1, ts %2 s").arg(QString::number(f.peak, 'g', 4), QString::number(f.settlingTimeS, 'g', 4));
}

// Parses stepText's form (the keys in any order, units optional); nullopt and why in error.
std::optional<StepRequirement> parseStep(SpecKind kind, const QString& text, QString& error)
{
    StepRequirement f;
    bool haveMp = false, haveTr = false, haveTs = false, havePeak = false;
    for (const QString& part : text.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        const QStringList words = part.trimmed().split(QLatin1Char(' '), Qt::SkipEmptyParts);
        bool ok = false;
        const double v = words.size() >= 2 ? words[1].toDouble(&ok) : 0.0;
        if (!ok || !std::isfinite(v)) {
            error = SpecTableModel::tr("'%1' is not 'name value' (Mp, tr, ts or peak)").arg(part.trimmed());
            return std::nullopt;
        }
        const QString key = words[0].toLower();
        if (key == QLatin1String("mp")) {
            f.overshoot = v / 100.0;
            haveMp = true;
        } else if (key == QLatin1String("tr")) {
            f.riseTimeS = v;
            haveTr = true;
        } else if (key == QLatin1String("ts")) {
            f.settlingTimeS = v;
            haveTs = true;
        } else if (key == QLatin1String("peak")) {
            f.peak = v;
            havePeak = true;
        } else {
            error = SpecTableModel::tr("unknown step figure '%1' (Mp, tr, ts or peak)").arg(words[0]);
            return std::nullopt;
        }
    }
    const bool complete = kind == SpecKind::Tracking ? haveMp && haveTr && haveTs : havePeak && haveTs;
    if (!complete) {
        error = kind == SpecKind::Tracking ? SpecTableModel::tr("a tracking step spec needs Mp [%], tr [s] and ts [s]")
                                           : SpecTableModel::tr("a disturbance step spec needs peak and ts [s]");
        return std::nullopt;
    }
    return f;
}

// A finite number typed in a cell, or nullopt (and the document told why).
std::optional<double> parseNumber(DesignDocument& document, const QVariant& value)
{
    bool ok = false;
    const double v = value.toString().trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(v)) {
        document.reject(ElementTableModel::tr("'%1' is not a number").arg(value.toString()));
        return std::nullopt;
    }
    return v;
}

} // namespace

QString elementKindLabel(ElementKind kind)
{
    switch (kind) {
    case ElementKind::Gain: return ElementTableModel::tr("gain");
    case ElementKind::Integrator: return ElementTableModel::tr("integrator 1/s");
    case ElementKind::RealPole: return ElementTableModel::tr("real pole");
    case ElementKind::RealZero: return ElementTableModel::tr("real zero");
    case ElementKind::ComplexPole: return ElementTableModel::tr("complex pole pair");
    case ElementKind::ComplexZero: return ElementTableModel::tr("complex zero pair");
    case ElementKind::LeadLag: return ElementTableModel::tr("lead/lag");
    case ElementKind::Notch: return ElementTableModel::tr("notch");
    }
    return {};
}

QString specKindLabel(SpecKind kind)
{
    switch (kind) {
    case SpecKind::RobustStability: return SpecTableModel::tr("robust stability |T|");
    case SpecKind::OutputDisturbance: return SpecTableModel::tr("output disturbance |1/(1+L)|");
    case SpecKind::InputDisturbance: return SpecTableModel::tr("input disturbance |P/(1+L)|");
    case SpecKind::Tracking: return SpecTableModel::tr("tracking α..β");
    case SpecKind::ControlEffort: return SpecTableModel::tr("control effort |G/(1+L)|");
    case SpecKind::InputDisturbanceEffort: return SpecTableModel::tr("effort from input disturbance |GP/(1+L)|");
    case SpecKind::SensorNoise: return SpecTableModel::tr("sensor noise at u |G/(1+L)|");
    case SpecKind::WeightedSensitivity: return SpecTableModel::tr("weighted sensitivity |W/(1+L)| <= 1");
    }
    return {};
}

// ---- both tables ---------------------------------------------------------------------------------------

DesignTableModel::DesignTableModel(DesignDocument& document, int columns, QObject* parent)
    : QAbstractTableModel(parent), m_document(document), m_columns(columns)
{
    connect(&m_document, &DesignDocument::changed, this, &DesignTableModel::follow);
}

void DesignTableModel::follow()
{
    const int rows = documentRows();
    if (rows != m_rows) {
        beginResetModel();
        m_rows = rows;
        endResetModel();
    } else if (rows > 0) {
        emit dataChanged(index(0, 0), index(rows - 1, m_columns - 1));
    }
}

QVariant DesignTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole || section < 0 || section >= m_columns)
        return {};
    return columnTitle(section);
}

Qt::ItemFlags DesignTableModel::flags(const QModelIndex& index) const
{
    if (!inRange(index))
        return Qt::NoItemFlags;
    const Qt::ItemFlags base = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    return isEditable(index) ? base | Qt::ItemIsEditable : base;
}

int DesignTableModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : m_rows; }

int DesignTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : m_columns; }

// ---- elements ----------------------------------------------------------------------------------------------

ElementTableModel::ElementTableModel(DesignDocument& document, QObject* parent)
    : DesignTableModel(document, ColumnCount, parent)
{
    follow();
}

void ElementTableModel::setTarget(Target target)
{
    if (target == m_target)
        return;
    m_target = target;
    follow();
}

const std::vector<Element>& ElementTableModel::elements() const
{
    const Design& d = m_document.design();
    return m_target == Target::Prefilter ? d.prefilter.elements() : d.controller.elements();
}

QVariant ElementTableModel::data(const QModelIndex& index, int role) const
{
    if (!inRange(index) || (role != Qt::DisplayRole && role != Qt::EditRole))
        return {};
    Element e = elements()[static_cast<std::size_t>(index.row())];
    if (index.column() == Kind)
        return elementKindLabel(e.kind);
    if (!hasField(e.kind, index.column()))
        return QString();
    // shown to four digits, what a corner frequency or a damping means; edited with all of them
    return QString::number(field(e, index.column()), 'g', role == Qt::EditRole ? 10 : 4);
}

QString ElementTableModel::columnTitle(int column) const
{
    switch (column) {
    case Kind: return tr("Element");
    case Gain: return tr("k");
    case Omega: return tr("\u03c9 [rad/s]");
    case Omega2: return tr("omega2 [rad/s]");
    case Zeta: return tr("zeta");
    case Zeta2: return tr("zeta2");
    }
    return {};
}

bool ElementTableModel::isEditable(const QModelIndex& index) const
{
    return hasField(elements()[static_cast<std::size_t>(index.row())].kind, index.column());
}

bool ElementTableModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (role != Qt::EditRole || !(flags(index) & Qt::ItemIsEditable))
        return false;
    const std::optional<double> v = parseNumber(m_document, value);
    if (!v)
        return false;
    Design d = m_document.design();
    Controller& c = m_target == Target::Prefilter ? d.prefilter : d.controller;
    Element& e = c.elements()[static_cast<std::size_t>(index.row())];
    field(e, index.column()) = *v;
    return m_document.edit(d, tr("Edit %1 of %2 %3").arg(columnTitle(index.column()), elementKindLabel(e.kind))
                                  .arg(index.row() + 1),
                           DesignDocument::Change::Loop);
}

// ---- specifications ------------------------------------------------------------------------------------

SpecTableModel::SpecTableModel(DesignDocument& document, QObject* parent)
    : DesignTableModel(document, ColumnCount, parent)
{
    follow();
}

int SpecTableModel::documentRows() const { return static_cast<int>(m_document.design().specs.size()); }

QVariant SpecTableModel::data(const QModelIndex& index, int role) const
{
    if (!inRange(index))
        return {};
    const Specification& s = m_document.design().specs[static_cast<std::size_t>(index.row())];
    if (role == Qt::ToolTipRole && index.column() == Limit) {
        if (s.step)
            return s.kind == SpecKind::Tracking
                       ? tr("From the step response: overshoot Mp [%], 10-90 % rise time tr [s], 2 % settling time ts [s]")
                       : tr("From the step response: peak of y after a unit disturbance step, 2 % settling time ts [s]");
        if (s.kind == SpecKind::Tracking)
            return tr("alpha(s) ; beta(s), each as 'numerator / denominator' in descending powers of s");
        if (s.weight)
            return tr("W(s) as 'numerator / denominator' in descending powers of s");
        return {};
    }
    if (role != Qt::DisplayRole && role != Qt::EditRole)
        return {};
    switch (index.column()) {
    case Kind: return specKindLabel(s.kind);
    case Limit:
        if (s.step)
            return stepText(s);
        if (s.kind == SpecKind::Tracking)
            return rationalText(s.alpha) + QStringLiteral(" ; ") + rationalText(s.beta);
        if (s.weight)
            return rationalText(*s.weight);
        return QString::number(toDb(s.limit), 'g', 6);
    case From: return QString::number(s.fromRadPerSec, 'g', 6);
    case To: return QString::number(s.toRadPerSec, 'g', 6);
    }
    return {};
}

QString SpecTableModel::columnTitle(int column) const
{
    switch (column) {
    case Kind: return tr("Specification");
    case Limit: return tr("Limit [dB]");
    case From: return tr("From [rad/s]");
    case To: return tr("To [rad/s]");
    }
    return {};
}

bool SpecTableModel::isEditable(const QModelIndex& index) const { return index.column() != Kind; }

bool SpecTableModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (role != Qt::EditRole || !(flags(index) & Qt::ItemIsEditable))
        return false;
    Design d = m_document.design();
    Specification& s = d.specs[static_cast<std::size_t>(index.row())];
    const QString what = tr("Edit %1 of spec %2").arg(columnTitle(index.column())).arg(index.row() + 1);
    if (index.column() == Limit && s.step) {   // step figures: the models are made again from them
        QString error;
        const std::optional<StepRequirement> figures = parseStep(s.kind, value.toString(), error);
        if (!figures) {
            m_document.reject(error);
            return false;
        }
        try {
            s = specFromStep(s.kind, *figures, s.fromRadPerSec, s.toRadPerSec);
        } catch (const std::invalid_argument& e) {
            m_document.reject(QString::fromUtf8(e.what()));
            return false;
        }
        return m_document.edit(d, what, DesignDocument::Change::Bounds);
    }
    if (index.column() == Limit && (s.kind == SpecKind::Tracking || s.weight)) {
        // Transfer functions: alpha ; beta for tracking, W for a weighted limit.
        const QStringList parts = value.toString().split(QLatin1Char(';'));
        QString error;
        std::optional<Rational> first = parseRational(parts.value(0), error);
        std::optional<Rational> second;
        if (first && s.kind == SpecKind::Tracking) {
            if (parts.size() != 2)
                error = tr("a tracking spec needs 'alpha ; beta'");
            else
                second = parseRational(parts[1], error);
        }
        if (!error.isEmpty()) {
            m_document.reject(error);
            return false;
        }
        if (s.kind == SpecKind::Tracking) {
            s.alpha = *first;
            s.beta = *second;
        } else {
            s.weight = *first;
        }
        return m_document.edit(d, what, DesignDocument::Change::Bounds);
    }
    const std::optional<double> v = parseNumber(m_document, value);
    if (!v)
        return false;
    if (index.column() == Limit)
        s.limit = fromDb(*v);
    else if (index.column() == From)
        s.fromRadPerSec = *v;
    else
        s.toRadPerSec = *v;
    return m_document.edit(d, what, DesignDocument::Change::Bounds);
}

} // namespace posicast::ui::qft
