#pragma once
// Table models over a DesignDocument: the elements of G or F, and the specifications. A cell edit is
// parsed and validated, then applied as one undo step of the document; a bad cell is refused with the
// reason (DesignDocument::rejected) and the table keeps showing the design as it is.

#include "core/qft/controller.hpp"
#include "core/qft/specification.hpp"

#include <QAbstractTableModel>

namespace posicast::ui::qft {

class DesignDocument;

QString elementKindLabel(posicast::qft::ElementKind kind);
QString specKindLabel(posicast::qft::SpecKind kind);

// What both tables share: rows that follow the document (a redraw that keeps the selection while the
// number of rows stays, a reset when it changes), a fixed set of titled columns, selectable cells of which
// some are editable.
class DesignTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const final;
    Qt::ItemFlags flags(const QModelIndex& index) const final;

protected:
    DesignTableModel(DesignDocument& document, int columns, QObject* parent);
    virtual int documentRows() const = 0;   // rows the document has now
    virtual QString columnTitle(int column) const = 0;
    virtual bool isEditable(const QModelIndex& index) const = 0;   // a cell of a row in range
    void follow();                          // the document changed
    bool inRange(const QModelIndex& index) const { return index.isValid() && index.row() < m_rows; }

    DesignDocument& m_document;

private:
    int m_columns;
    int m_rows = 0;
};

class ElementTableModel : public DesignTableModel {
    Q_OBJECT
public:
    enum Column { Kind, Gain, Omega, Omega2, Zeta, Zeta2, ColumnCount };
    enum class Target { Controller, Prefilter };   // G or F

    explicit ElementTableModel(DesignDocument& document, QObject* parent = nullptr);

    Target target() const { return m_target; }
    void setTarget(Target target);

    QVariant data(const QModelIndex& index, int role) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;

private:
    int documentRows() const override { return static_cast<int>(elements().size()); }
    QString columnTitle(int column) const override;
    bool isEditable(const QModelIndex& index) const override;
    const std::vector<posicast::qft::Element>& elements() const;

    Target m_target = Target::Controller;
};

class SpecTableModel : public DesignTableModel {
    Q_OBJECT
public:
    enum Column { Kind, Limit, From, To, ColumnCount };

    explicit SpecTableModel(DesignDocument& document, QObject* parent = nullptr);

    QVariant data(const QModelIndex& index, int role) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;

private:
    int documentRows() const override;
    QString columnTitle(int column) const override;
    bool isEditable(const QModelIndex& index) const override;
};

} // namespace posicast::ui::qft
