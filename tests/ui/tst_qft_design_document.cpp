// The QFT design document and its table models, without a window: edits are validated, each is one named
// undo step (a drag's moves merge into one), undo and redo restore the design exactly, and the element
// and spec models parse, refuse and apply cell edits through the document.
#include "ui/qft/design_document.hpp"
#include "core/io/qft_design_json.hpp"
#include "ui/qft/design_tables.hpp"

#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include <cmath>

using namespace posicast::ui::qft;
using posicast::qft::Design;
using Change = DesignDocument::Change;

namespace {

Design pendulum() { return posicast::io::loadDesign(QStringLiteral("builtin:pendulum")); }

Design withGain(Design d, double gain)
{
    d.controller.elements()[0].gain = gain;
    return d;
}

} // namespace

class TestQftDesignDocument : public QObject {
    Q_OBJECT
private slots:
    void editsAreUndoSteps()
    {
        DesignDocument doc;
        QSignalSpy changed(&doc, &DesignDocument::changed);
        QVERIFY(doc.isEmpty());
        QVERIFY(doc.reset(pendulum()));
        QCOMPARE(doc.undoStack()->count(), 0);   // a new document has no history
        const double seed = doc.design().controller.elements()[0].gain;
        QVERIFY(doc.edit(withGain(doc.design(), 2.0), QStringLiteral("double"), Change::Loop));
        QVERIFY(doc.edit(withGain(doc.design(), 3.0), QStringLiteral("triple"), Change::Loop));
        QCOMPARE(doc.undoStack()->count(), 2);
        QCOMPARE(doc.undoStack()->undoText(), QStringLiteral("triple"));
        doc.undoStack()->undo();
        QCOMPARE(doc.design().controller.elements()[0].gain, 2.0);
        doc.undoStack()->undo();
        QCOMPARE(doc.design().controller.elements()[0].gain, seed);
        doc.undoStack()->redo();
        QCOMPARE(doc.design().controller.elements()[0].gain, 2.0);
        QCOMPARE(changed.count(), 1 + 2 + 3);    // reset, two edits, two undos and a redo
        QCOMPARE(changed.last().front().value<Change>(), Change::Loop);
    }

    void aBadEditIsRefusedAndLeavesNoStep()
    {
        DesignDocument doc;
        QVERIFY(doc.reset(pendulum()));
        QSignalSpy rejected(&doc, &DesignDocument::rejected);
        Design bad = doc.design();
        bad.frequencies = {3.0, 1.0};   // not ascending
        QVERIFY(!doc.edit(bad, QStringLiteral("bad"), Change::Bounds));
        QCOMPARE(rejected.count(), 1);
        QVERIFY(!rejected.front().front().toString().isEmpty());
        QCOMPARE(doc.undoStack()->count(), 0);
        QCOMPARE(doc.design().frequencies.front(), pendulum().frequencies.front());
    }

    void aDragIsOneStep()
    {
        DesignDocument doc;
        QVERIFY(doc.reset(pendulum()));
        const double seed = doc.design().controller.elements()[0].gain;
        for (double g : {1.0, 2.0, 3.0})
            QVERIFY(doc.edit(withGain(doc.design(), g), QStringLiteral("drag"), Change::Loop, DesignDocument::kDragMergeId));
        QCOMPARE(doc.undoStack()->count(), 1);
        doc.endMerge();
        QVERIFY(doc.edit(withGain(doc.design(), 4.0), QStringLiteral("drag"), Change::Loop, DesignDocument::kDragMergeId));
        QCOMPARE(doc.undoStack()->count(), 2);
        doc.undoStack()->undo();
        QCOMPARE(doc.design().controller.elements()[0].gain, 3.0);
        doc.undoStack()->undo();
        QCOMPARE(doc.design().controller.elements()[0].gain, seed);
    }

    void elementModelEditsThroughTheDocument()
    {
        DesignDocument doc;
        QVERIFY(doc.reset(pendulum()));
        ElementTableModel model(doc);
        QSignalSpy rejected(&doc, &DesignDocument::rejected);
        // The seed's G (pendulum.json): a gain, a real zero and two real poles.
        QCOMPARE(model.rowCount(), 4);
        QCOMPARE(model.columnCount(), int(ElementTableModel::ColumnCount));
        const QModelIndex gain = model.index(0, ElementTableModel::Gain);
        QVERIFY(model.flags(gain) & Qt::ItemIsEditable);
        QVERIFY(!(model.flags(model.index(0, ElementTableModel::Omega)) & Qt::ItemIsEditable));   // a gain has no omega
        QVERIFY(model.setData(gain, QStringLiteral("12.5"), Qt::EditRole));
        QCOMPARE(doc.design().controller.elements()[0].gain, 12.5);
        QCOMPARE(model.data(gain, Qt::DisplayRole).toString(), QStringLiteral("12.5"));
        QCOMPARE(doc.undoStack()->count(), 1);
        QVERIFY(doc.undoStack()->undoText().contains(QStringLiteral("gain")));
        QVERIFY(!model.setData(gain, QStringLiteral("abc"), Qt::EditRole));
        QCOMPARE(rejected.count(), 1);
        QVERIFY(rejected.front().front().toString().contains(QStringLiteral("abc")));
        QCOMPARE(doc.undoStack()->count(), 1);
        // The prefilter F = 6.0688/(s + 6.069): a gain and a real pole at 6.069 rad/s.
        model.setTarget(ElementTableModel::Target::Prefilter);
        QCOMPARE(model.rowCount(), 2);
        QCOMPARE(model.data(model.index(1, ElementTableModel::Omega), Qt::DisplayRole).toString(), QStringLiteral("6.069"));
        // Undo brings the gain back, and the model shows it (after switching back to G).
        doc.undoStack()->undo();
        model.setTarget(ElementTableModel::Target::Controller);
        QCOMPARE(doc.design().controller.elements()[0].gain, pendulum().controller.elements()[0].gain);
        QCOMPARE(model.data(gain, Qt::DisplayRole).toString(), QStringLiteral("6.206"));   // shown to 4 digits
        QCOMPARE(model.data(gain, Qt::EditRole).toString(), QStringLiteral("6.205646279"));   // edited with 10
    }

    void specModelParsesLimitsAndBands()
    {
        DesignDocument doc;
        QVERIFY(doc.reset(pendulum()));
        SpecTableModel model(doc);
        QCOMPARE(model.rowCount(), static_cast<int>(doc.design().specs.size()));
        // Row 0 is delta_dI = -15 dB (pendulum.json); typed as -14 dB its linear limit is 10^(-14/20).
        const QModelIndex limit = model.index(0, SpecTableModel::Limit);
        QCOMPARE(model.data(limit, Qt::DisplayRole).toString(), QStringLiteral("-15"));
        QVERIFY(model.setData(limit, QStringLiteral("-14"), Qt::EditRole));
        QVERIFY(std::abs(doc.design().specs[0].limit - std::pow(10.0, -14.0 / 20.0)) < 1e-15);
        QVERIFY(!(model.flags(model.index(0, SpecTableModel::Kind)) & Qt::ItemIsEditable));
        // A tracking band needs both alpha and beta.
        int tracking = -1;
        for (int r = 0; r < model.rowCount(); ++r)
            if (doc.design().specs[static_cast<std::size_t>(r)].kind == posicast::qft::SpecKind::Tracking)
                tracking = r;
        QVERIFY(tracking >= 0);
        QVERIFY(!model.setData(model.index(tracking, SpecTableModel::Limit), QStringLiteral("1 / 1 1"), Qt::EditRole));
        QVERIFY(model.setData(model.index(tracking, SpecTableModel::Limit), QStringLiteral("1 / 1 1 ; 2 / 1 2"), Qt::EditRole));
        QCOMPARE(model.data(model.index(tracking, SpecTableModel::Limit), Qt::DisplayRole).toString(),
                 QStringLiteral("1 / 1 1 ; 2 / 1 2"));
        QCOMPARE(doc.undoStack()->count(), 2);
    }
};

QTEST_GUILESS_MAIN(TestQftDesignDocument)
#include "tst_qft_design_document.moc"
