#include "ui/qft/design_document.hpp"

#include <QUndoCommand>
#include <QUndoStack>

#include <stdexcept>

namespace posicast::ui::qft {

using posicast::qft::Design;

// One edit: the design before and after it. A drag's successive edits merge into one.
class DesignDocument::EditCommand : public QUndoCommand {
public:
    EditCommand(DesignDocument& document, Design before, Design after, const QString& text, Change change, int mergeId,
                int generation)
        : QUndoCommand(text), m_document(document), m_before(std::move(before)), m_after(std::move(after)),
          m_change(change), m_mergeId(mergeId), m_generation(generation)
    {
    }

    void undo() override { m_document.apply(m_before, m_change); }
    void redo() override { m_document.apply(m_after, m_change); }
    int id() const override { return m_mergeId > 0 ? m_mergeId : -1; }
    bool mergeWith(const QUndoCommand* other) override
    {
        const auto* next = static_cast<const EditCommand*>(other);
        if (next->m_generation != m_generation)
            return false;   // a new drag
        m_after = next->m_after;
        if (next->m_change == Change::Bounds)
            m_change = Change::Bounds;
        return true;
    }

private:
    DesignDocument& m_document;
    Design m_before;
    Design m_after;
    Change m_change;
    int m_mergeId;
    int m_generation;
};

DesignDocument::DesignDocument(QObject* parent) : QObject(parent), m_undo(new QUndoStack(this))
{
    m_undo->setUndoLimit(200);
}

DesignDocument::~DesignDocument() = default;

bool DesignDocument::reset(const Design& design)
{
    try {
        design.validate().orThrow();
    } catch (const std::invalid_argument& e) {
        emit rejected(QString::fromStdString(e.what()));
        return false;
    }
    m_undo->clear();
    apply(design, Change::Bounds);
    return true;
}

bool DesignDocument::edit(const Design& edited, const QString& text, Change change, int mergeId)
{
    try {
        edited.validate().orThrow();
    } catch (const std::invalid_argument& e) {
        emit rejected(QString::fromStdString(e.what()));
        return false;
    }
    m_undo->push(new EditCommand(*this, m_design, edited, text, change, mergeId, m_mergeGeneration));   // redo()s it
    return true;
}

void DesignDocument::apply(const Design& design, Change change)
{
    m_design = design;
    emit changed(change);
}

} // namespace posicast::ui::qft
