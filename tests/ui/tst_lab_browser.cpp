// The lab browser on a PostgreSQL cluster of the test's own: sessions of two benches with their bench and
// user, the filters, replay of a fetched copy, an unreachable server shown as a state, and the publish
// button publishing in the background. POSICAST_SCREENSHOT_DIR=FOLDER saves the browser as
// FOLDER/lab-browser.png (docs/lab-library.md).
#include "core/storage/lab_library.hpp"
#include "core/storage/lab_publisher.hpp"
#include "tests/common/postgres_cluster.hpp"
#include "tests/ui/sessions_fixture.hpp"
#include "ui/sessions/lab_browser.hpp"
#include "ui/sessions/replay_window.hpp"

#include <QApplication>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

using namespace posicast;
using namespace posicast::storage;
namespace fx = posicast::ui::testing;

class TestLabBrowser : public QObject {
    Q_OBJECT
private:
    test::PostgresCluster m_cluster;
    QTemporaryDir m_dir;
    QString m_benchA, m_benchB;

    int rowsWith(const ui::LabBrowser& browser, int column, const QString& text) const
    {
        int n = 0;
        for (int row = 0; row < browser.table()->rowCount(); ++row)
            n += browser.table()->item(row, column)->text() == text ? 1 : 0;
        return n;
    }
    QString cacheIn() const { return m_dir.filePath(QStringLiteral("cache.posicast")); }

private slots:
    void initTestCase()
    {
        POSICAST_START_POSTGRES(m_cluster);
        QString error;
        LabLibrary(m_cluster.url(QStringLiteral("admin"))).initialise();
        for (const char* bench : {"bench_a", "bench_b"})
            QVERIFY2(m_cluster.addBench(QString::fromLatin1(bench), &error), qPrintable(error));
        m_benchA = m_dir.filePath(QStringLiteral("a.posicast"));
        m_benchB = m_dir.filePath(QStringLiteral("b.posicast"));
        fx::recordStep(m_benchA.toStdString(), "arm step, unshaped", false);
        fx::recordStep(m_benchA.toStdString(), "arm step, ZV", true);
        fx::recordStep(m_benchB.toStdString(), "payload 100 g, ZV", true);
        for (const auto& [library, role, user] : {std::tuple{m_benchA, "bench_a", "alice"}, std::tuple{m_benchB, "bench_b", "bob"}}) {
            LabLibrary lab(m_cluster.url(QString::fromLatin1(role)));
            publishSessions(library.toStdString(), lab, unpublishedSessions(library.toStdString(), lab), {user});
        }
    }

    void showsTheSessionsOfTwoBenches()
    {
        ui::LabBrowser browser(QString::fromStdString(m_cluster.url(QStringLiteral("bench_b"))), m_benchB);
        browser.setCachePath(cacheIn());
        QVERIFY2(browser.isConnected(), qPrintable(browser.stateText()));
        QVERIFY(browser.stateText().contains(QLatin1String("bench_b")));
        QCOMPARE(browser.table()->rowCount(), 3);
        QCOMPARE(rowsWith(browser, 2, QStringLiteral("bench_a")), 2);
        QCOMPARE(rowsWith(browser, 2, QStringLiteral("bench_b")), 1);
        QCOMPARE(rowsWith(browser, 3, QStringLiteral("alice")), 2);
        QCOMPARE(rowsWith(browser, 3, QStringLiteral("bob")), 1);

        browser.filter("bench")->setText(QStringLiteral("bench_a"));
        browser.reload();
        QCOMPARE(browser.table()->rowCount(), 2);
        browser.filter("method")->setText(QStringLiteral("zv"));
        browser.reload();
        QCOMPARE(browser.table()->rowCount(), 1);
        QCOMPARE(browser.table()->item(0, 0)->text(), QStringLiteral("arm step, ZV"));
        browser.filter("bench")->clear();
        browser.filter("method")->clear();
        browser.filter("since")->setText(QDate::currentDate().addDays(1).toString(Qt::ISODate));
        browser.reload();
        QCOMPARE(browser.table()->rowCount(), 0);
        browser.filter("since")->clear();
        browser.reload();

        if (const QString folder = qEnvironmentVariable("POSICAST_SCREENSHOT_DIR"); !folder.isEmpty()) {
            browser.resize(1500, 560);
            browser.show();
            browser.selectRows({1});
            QTest::qWait(300);
            QVERIFY(browser.grab().save(QDir(folder).filePath(QStringLiteral("lab-browser.png"))));
        }
    }

    void replaysAFetchedCopyOfAnotherBenchsSession()
    {
        ui::LabBrowser browser(QString::fromStdString(m_cluster.url(QStringLiteral("bench_b"))), m_benchB);
        browser.setCachePath(cacheIn());
        browser.filter("user")->setText(QStringLiteral("alice"));
        browser.reload();
        QCOMPARE(browser.table()->rowCount(), 2);
        browser.selectRows({0});
        browser.replaySelected();
        ui::ReplayWindow* replay = nullptr;
        for (QWidget* w : QApplication::topLevelWidgets())
            if (auto* r = qobject_cast<ui::ReplayWindow*>(w))
                replay = r;
        QVERIFY2(replay, qPrintable(browser.stateText()));
        const SessionReader copy(cacheIn().toStdString(), 1);
        QCOMPARE(copy.summary().frameCount, std::int64_t(6000));
        replay->close();
    }

    void anUnreachableServerIsAState()
    {
        ui::LabBrowser browser(QStringLiteral("host=%1 dbname=posicast").arg(m_dir.filePath(QStringLiteral("nowhere"))), m_benchA);
        QVERIFY(!browser.isConnected());
        QVERIFY2(browser.stateText().contains(QLatin1String("unreachable")), qPrintable(browser.stateText()));
        QCOMPARE(browser.table()->rowCount(), 0);
    }

    // 1500 sessions of one rig: pages of 1000 with the total shown, every session on one of them once.
    void pagesThroughFifteenHundredSessions()
    {
        const auto exec = [this](const std::string& sql) {
            QString error;
            return m_cluster.exec(sql, &error) ? QString() : error;
        };
        ui::LabBrowser browser(QString::fromStdString(m_cluster.url(QStringLiteral("bench_b"))), m_benchB);
        QCOMPARE(browser.pageText(), QStringLiteral("3 session(s)"));
        QCOMPARE(exec("INSERT INTO posicast.session(uid, bench, user_name, local_id, name, started_utc, started, rig, app_version, "
                      "sample_rate_hz) SELECT gen_random_uuid(), 'bench_a', 'pager', g, 'page ' || g, 'x', "
                      "now() - g * interval '1 minute', 'pager-rig', 'x', 1000 FROM generate_series(1, 1500) g"), QString());
        browser.filter("rig")->setText(QStringLiteral("pager-rig"));
        browser.reload();
        QStringList names;
        const auto take = [&] {
            for (int row = 0; row < browser.table()->rowCount(); ++row)
                names << browser.table()->item(row, 0)->text();
        };
        QCOMPARE(browser.table()->rowCount(), 1000);
        QCOMPARE(browser.pageText(), QStringLiteral("Sessions 1–1000 of 1500"));
        take();
        browser.nextPage();
        QCOMPARE(browser.table()->rowCount(), 500);
        QCOMPARE(browser.pageText(), QStringLiteral("Sessions 1001–1500 of 1500"));
        take();
        browser.nextPage();   // there is no further page
        QCOMPARE(browser.pageText(), QStringLiteral("Sessions 1001–1500 of 1500"));
        names.removeDuplicates();
        QCOMPARE(names.size(), 1500);
        QCOMPARE(names.first(), QStringLiteral("page 1"));   // newest first
        QCOMPARE(names.last(), QStringLiteral("page 1500"));
        browser.previousPage();
        QCOMPARE(browser.table()->item(0, 0)->text(), QStringLiteral("page 1"));
        QCOMPARE(exec("DELETE FROM posicast.session WHERE rig = 'pager-rig'"), QString());
    }

    void publishRunsInTheBackground()
    {
        fx::recordStep(m_benchA.toStdString(), "arm step, ZV again", true, 2.0);
        ui::LabBrowser browser(QString::fromStdString(m_cluster.url(QStringLiteral("bench_a"))), m_benchA);
        browser.setCachePath(cacheIn());
        QCOMPARE(browser.table()->rowCount(), 3);
        browser.publishLocalSessions();
        QTRY_VERIFY_WITH_TIMEOUT(browser.stateText().startsWith(QLatin1String("Every session is published")), 20000);
        QTRY_COMPARE_WITH_TIMEOUT(browser.table()->rowCount(), 4, 5000);
        QCOMPARE(rowsWith(browser, 0, QStringLiteral("arm step, ZV again")), 1);
    }
};

QTEST_MAIN(TestLabBrowser)
#include "tst_lab_browser.moc"
