#pragma once
// The QFT design being edited: one qft::Design and its undo history (a QUndoStack of edits, each named
// for the Edit menu). Every change goes through edit(), which validates first, so the document never holds
// a design that cannot be evaluated. Views (the designer window, the element and spec table models) draw
// the design and listen to changed().

#include "core/qft/design.hpp"

#include <QObject>
#include <QString>

class QUndoStack;

namespace posicast::ui::qft {

class DesignDocument : public QObject {
    Q_OBJECT
public:
    // What an edit invalidates: the loop only (G or F changed), or the bounds too (plant, frequencies, specs).
    enum class Change { Loop, Bounds };
    // Edits with the same merge id follow each other into one undo step (a drag on the chart) until
    // endMerge(); 0 never merges.
    static constexpr int kDragMergeId = 1;

    explicit DesignDocument(QObject* parent = nullptr);
    ~DesignDocument() override;

    const posicast::qft::Design& design() const { return m_design; }
    QUndoStack* undoStack() const { return m_undo; }

    // A new document: design (validated) with no history. false (and rejected(why)) when it is bad.
    bool reset(const posicast::qft::Design& design);
    bool isEmpty() const { return m_design.frequencies.empty(); }   // before the first reset()
    // Replaces the design with edited as one undo step named text. false (and rejected(why), the
    // design unchanged) when edited does not validate.
    bool edit(const posicast::qft::Design& edited, const QString& text, Change change, int mergeId = 0);
    void endMerge() { ++m_mergeGeneration; }
    // Says why an edit a view made could not be applied (a table cell that is not a number, say).
    void reject(const QString& why) { emit rejected(why); }

signals:
    void changed(posicast::ui::qft::DesignDocument::Change change);   // after an edit, an undo or a redo
    void rejected(const QString& why);

private:
    class EditCommand;
    void apply(const posicast::qft::Design& design, Change change);

    posicast::qft::Design m_design;
    QUndoStack* m_undo;
    int m_mergeGeneration = 0;
};

} // namespace posicast::ui::qft
