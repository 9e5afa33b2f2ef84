// The session browser: lists the library newest first with interrupted sessions marked, searches, saves
// name, tags and notes, deletes only after confirmation, and refuses a file that is not a library.
#include "tests/ui/sessions_fixture.hpp"

#include "core/control/number_text.hpp"
#include "ui/sessions/session_browser.hpp"

#include <QAbstractButton>
#include <QApplication>
#include <QFile>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <sqlite3.h>

using namespace posicast;
using namespace posicast::ui;
namespace fx = posicast::ui::testing;

namespace {
// Answers the next modal question with `button` once it is up.
void answerNextQuestion(QMessageBox::StandardButton button)
{
    QTimer::singleShot(50, [button] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        if (box)
            box->button(button)->click();
    });
}
} // namespace

class TestSessionsBrowser : public QObject {
    Q_OBJECT
private slots:
    void listsSearchesEditsAndDeletes()
    {
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("lib.posicast"));
        const std::int64_t a = fx::recordStep(db.toStdString(), "unshaped step", false, 1.0);
        const std::int64_t b = fx::recordStep(db.toStdString(), "ZV step", true, 1.0);
        { // a third whose end was never written, as after a crash
            const std::int64_t c = fx::recordStep(db.toStdString(), "crashed", false, 0.5);
            sqlite3* raw = nullptr;
            sqlite3_open(db.toUtf8().constData(), &raw);
            sqlite3_exec(raw, ("UPDATE session SET ended_utc = NULL WHERE id = " + posicast::control::numberText(c)).c_str(), nullptr,
                         nullptr, nullptr);
            sqlite3_close(raw);
        }
        SessionBrowser browser(db);
        QVERIFY2(browser.isValid(), qPrintable(browser.errorText()));
        QTableWidget* table = browser.table();
        QCOMPARE(table->rowCount(), 3);
        QCOMPARE(table->item(0, 0)->text(), QStringLiteral("crashed"));
        QCOMPARE(table->item(0, 4)->text(), QStringLiteral("interrupted"));
        QCOMPARE(table->item(1, 4)->text(), QStringLiteral("complete"));
        QCOMPARE(table->item(1, 3)->text(), QStringLiteral("1.0"));

        browser.setSearch(QStringLiteral("zv"));
        QCOMPARE(table->rowCount(), 1); // by tag and name
        QCOMPARE(table->item(0, 0)->text(), QStringLiteral("ZV step"));
        browser.setSearch(QString());
        QCOMPARE(table->rowCount(), 3);

        browser.selectSessions({b});
        QCOMPARE(browser.nameEdit()->text(), QStringLiteral("ZV step"));
        browser.nameEdit()->setText(QStringLiteral("ZV step, payload 100 g"));
        browser.tagsEdit()->setText(QStringLiteral("zv, payload , good"));
        browser.notesEdit()->setPlainText(QStringLiteral("residual vibration gone"));
        browser.saveDetails();
        storage::SessionStore store(db.toStdString());
        const storage::SessionSummary saved = store.get(b);
        QCOMPARE(saved.name, std::string("ZV step, payload 100 g"));
        QCOMPARE(saved.tags, (std::vector<std::string>{"good", "payload", "zv"}));
        QCOMPARE(saved.notes, std::string("residual vibration gone"));
        browser.setSearch(QStringLiteral("vibration gone")); // notes are searched too
        QCOMPARE(table->rowCount(), 1);
        browser.setSearch(QString());

        QSignalSpy replay(&browser, &SessionBrowser::replayRequested);
        QSignalSpy compare(&browser, &SessionBrowser::compareRequested);
        browser.selectSessions({a, b});
        QCOMPARE(browser.selectedSessions(), (QList<qint64>{a, b}));
        browser.compareSelected();
        QCOMPARE(compare.size(), 1);
        QCOMPARE(compare.front().at(0).toLongLong(), a);
        browser.selectSessions({a});
        browser.replaySelected();
        QCOMPARE(replay.size(), 1);
        for (QWidget* w : QApplication::topLevelWidgets()) // the windows they opened
            if (w != &browser)
                w->close();

        answerNextQuestion(QMessageBox::Cancel);
        browser.deleteSelected();
        QCOMPARE(store.list().size(), 3u);
        answerNextQuestion(QMessageBox::Yes);
        browser.deleteSelected();
        QCOMPARE(store.list().size(), 2u);
        QCOMPARE(table->rowCount(), 2);
    }

    void refusesAForeignFileUntouched()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("notes.txt"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QByteArray("my notes\n").repeated(200));
        f.close();
        SessionBrowser browser(path);
        QVERIFY(!browser.isValid());
        QVERIFY(browser.errorText().contains(path));
        QFile again(path);
        QVERIFY(again.open(QIODevice::ReadOnly));
        QCOMPARE(again.readAll(), QByteArray("my notes\n").repeated(200));
    }
};

QTEST_MAIN(TestSessionsBrowser)
#include "tst_sessions_browser.moc"
