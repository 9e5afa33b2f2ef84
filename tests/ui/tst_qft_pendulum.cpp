// The built-in seed 001 pendulum design checked against tests/qft/data/pendulum_check.txt, written by
// tests/qft/data/make_pendulum_check.py (numpy, independent of the code under test), in-process and
// through posicast-cli qft check.
#include "core/qft/analysis.hpp"
#include "core/io/qft_design_json.hpp"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTest>

#include <cmath>
#include <map>

using namespace posicast::qft;

namespace {
// One line of the reference per design frequency: w, dI worst, dI margin, dO worst, dO margin, spread,
// spread limit, spread margin, F T min, alpha, F T max, beta, prefilter margin.
std::map<double, std::vector<double>> reference(double& maxRealPart)
{
    QFile f(QStringLiteral(POSICAST_SOURCE_DIR "/tests/qft/data/pendulum_check.txt"));
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot open pendulum_check.txt");
    std::map<double, std::vector<double>> rows;
    for (const QByteArray& line : f.readAll().split('\n')) {
        const QList<QByteArray> cols = line.simplified().split(' ');
        if (line.startsWith('#') || cols.size() < 2)
            continue;
        if (cols[0] == "maxRealPart") {
            maxRealPart = cols[1].toDouble();
            continue;
        }
        std::vector<double> v;
        for (const auto& c : cols)
            v.push_back(c.toDouble());
        rows[v[0]] = v;
    }
    return rows;
}

struct Result {
    int exitCode;
    QByteArray out;
    QString err;
};
Result cli(const QStringList& args)
{
    QProcess p;
    p.start(QStringLiteral(POSICAST_CLI_PATH), args);
    p.waitForFinished(60000);
    return {p.exitCode(), p.readAllStandardOutput(), QString::fromUtf8(p.readAllStandardError())};
}
} // namespace

class TestQftPendulum : public QObject {
    Q_OBJECT
private slots:
    void builtinIsTheSeedsProblem()
    {
        const Design d = posicast::io::loadDesign(QStringLiteral("builtin:pendulum"));
        const Rational p = d.plant.nominal();  // 1/(0.6 s^2 + s)
        QCOMPARE(p.denominator().coefficient(2), 0.6);
        QCOMPARE(p.denominator().coefficient(1), 1.0);
        QCOMPARE(d.plant.sample(d.sampling).size(), std::size_t{16});
        // G = 1955.8085 (s + 1.616)/((s + 17.46)(s + 29.17)), F = 6.0688/(s + 6.069)
        const Rational g = d.controller.rational();
        const double lg = g.denominator().leading();
        QVERIFY(std::abs(g.numerator().coefficient(1) / lg - 1955.8085) < 1e-9);
        QVERIFY(std::abs(g.numerator().coefficient(0) / lg - 1955.8085 * 1.616) < 1e-8);
        QVERIFY(std::abs(g.denominator().coefficient(1) / lg - 46.63) < 1e-12);
        QVERIFY(std::abs(g.denominator().coefficient(0) / lg - 17.46 * 29.17) < 1e-10);
        const Rational f = d.prefilter.rational();
        QVERIFY(std::abs(f.numerator().coefficient(0) / f.denominator().leading() - 6.0688) < 1e-12);
        QVERIFY(std::abs(f.denominator().coefficient(0) / f.denominator().leading() - 6.069) < 1e-12);
        QCOMPARE(d.specs.size(), std::size_t{3});
        QVERIFY(std::abs(toDb(d.specs[0].limit) + 15.0) < 1e-12);
        QVERIFY(std::abs(toDb(d.specs[1].limit) - 4.0) < 1e-12);
    }

    void familyCheckMatchesTheIndependentScript()
    {
        double maxReal = 0;
        const auto ref = reference(maxReal);
        const Design d = posicast::io::loadDesign(QStringLiteral("builtin:pendulum"));
        QCOMPARE(ref.size(), d.frequencies.size());
        const auto rows = familyCheck(d, d.frequencies);
        QCOMPARE(rows.size(), 4 * d.frequencies.size());
        for (const CheckRow& r : rows) {
            const auto& v = ref.at(r.omegaRadPerSec);
            auto near = [](double a, double b) { return std::abs(a - b) < 2e-6; };
            switch (r.quantity) {
            case CheckQuantity::InputDisturbance: QVERIFY(near(r.worstDb, v[1]) && near(r.marginDb, v[2])); break;
            case CheckQuantity::OutputDisturbance: QVERIFY(near(r.worstDb, v[3]) && near(r.marginDb, v[4])); break;
            case CheckQuantity::TrackingSpread:
                QVERIFY(near(r.worstDb, v[5]) && near(r.limitDb, v[6]) && near(r.marginDb, v[7]));
                break;
            case CheckQuantity::PrefilterBand:
                QVERIFY(near(r.familyMinDb, v[8]) && near(r.alphaDb, v[9]) && near(r.familyMaxDb, v[10])
                        && near(r.betaDb, v[11]) && near(r.marginDb, v[12]));
                break;
            default: QFAIL("unexpected quantity");
            }
            // The seed's G meets delta_dI, delta_dO and the tracking spread at every design frequency.
            // Its F keeps |F T_i| inside [alpha, beta] up to 10 rad/s; above, F T rolls off faster than
            // the second-order alpha: below alpha by 0.607 dB at 20, 12.354 dB at 50, 23.242 dB at 100 rad/s.
            const bool expectedPass = r.quantity != CheckQuantity::PrefilterBand || r.omegaRadPerSec <= 10.0;
            QVERIFY2(r.pass() == expectedPass, qPrintable(QStringLiteral("%1 at %2").arg(checkQuantityName(r.quantity)).arg(r.omegaRadPerSec)));
        }
        // every member closed-loop stable by its roots, the slowest at the script's -1.52042
        const auto stability = closedLoopStability(d);
        QCOMPARE(stability.size(), std::size_t{16});
        double worst = -INFINITY;
        for (const auto& s : stability) {
            QVERIFY(s.stable);
            QCOMPARE(s.poles.size(), std::size_t{4});
            worst = std::max(worst, s.maxRealPart);
        }
        QVERIFY(std::abs(worst - maxReal) < 2e-6);
    }

    void boundMarginAgreesWithTheCheckWhereTheTemplateSetsIt()
    {
        // At 0.1 rad/s L0's gain sits on the input-disturbance bound's lower branch, where a dB of |L0|
        // is (nearly) a dB of |y/d_I|: the bound margin equals the script's 0.870 dB to 0.01 dB.
        double maxReal = 0;
        const auto ref = reference(maxReal);
        const Design d = posicast::io::loadDesign(QStringLiteral("builtin:pendulum"));
        for (const BoundMargin& m : boundMargins(d))
            if (m.omegaRadPerSec == 0.1 && m.spec == 0)
                QVERIFY(std::abs(m.marginDb - ref.at(0.1)[2]) < 0.01);
    }

    void cliCheckReportsWhereTheDesignFails()
    {
        const Result r = cli({QStringLiteral("qft"), QStringLiteral("check"), QStringLiteral("--design"),
                              QStringLiteral("builtin:pendulum"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 1);  // the prefilter band fails above 10 rad/s
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.value(QLatin1String("pass")).toBool(true), false);
        QStringList failing;
        for (const QJsonValue& v : o.value(QLatin1String("checks")).toArray())
            if (!v.toObject().value(QLatin1String("pass")).toBool())
                failing << QStringLiteral("%1@%2").arg(v.toObject().value(QLatin1String("quantity")).toString())
                               .arg(v.toObject().value(QLatin1String("omega")).toDouble());
        QCOMPARE(failing, (QStringList{QStringLiteral("prefilterBand@20"), QStringLiteral("prefilterBand@50"),
                                       QStringLiteral("prefilterBand@100")}));
        for (const QJsonValue& v : o.value(QLatin1String("stability")).toArray())
            QVERIFY(v.toObject().value(QLatin1String("stable")).toBool());
        const Result text = cli({QStringLiteral("qft"), QStringLiteral("check"), QStringLiteral("--design"),
                                 QStringLiteral("builtin:pendulum")});
        QVERIFY(text.out.contains("16 of 16 plants stable"));
    }

    void cliBoundsGivesEveryPhase()
    {
        const Result r = cli({QStringLiteral("qft"), QStringLiteral("bounds"), QStringLiteral("--design"),
                              QStringLiteral("builtin:pendulum"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.value(QLatin1String("phasesDeg")).toArray().size(), 361);
        const QJsonArray freqs = o.value(QLatin1String("frequencies")).toArray();
        QCOMPARE(freqs.size(), 12);
        for (const QJsonValue& f : freqs)
            QCOMPARE(f.toObject().value(QLatin1String("combined")).toObject().value(QLatin1String("allowedDb")).toArray().size(), 361);
    }

    void cliErrorsExitTwoWithOneLine()
    {
        const QString dir = QDir::tempPath();
        QFile bad(dir + QStringLiteral("/posicast_qft_bad.json"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("{\"format\": ");
        bad.close();
        QFile badSpec(dir + QStringLiteral("/posicast_qft_badspec.json"));
        QFile builtin(QStringLiteral(POSICAST_SOURCE_DIR "/resources/qft/pendulum.json"));
        QVERIFY(builtin.open(QIODevice::ReadOnly) && badSpec.open(QIODevice::WriteOnly));
        badSpec.write(builtin.readAll().replace("\"kind\": \"outputDisturbance\"", "\"kind\": \"outputDisturbence\""));
        badSpec.close();
        const struct {
            QString design;
            QString mustName;
        } cases[] = {{QStringLiteral("/no/such/design.json"), QStringLiteral("/no/such/design.json")},
                     {bad.fileName(), QStringLiteral("not valid JSON")},
                     {badSpec.fileName(), QStringLiteral("specs[1].kind")},
                     {QStringLiteral("builtin:nope"), QStringLiteral("'nope'")}};
        for (const auto& c : cases) {
            for (const char* sub : {"bounds", "check"}) {
                const Result r = cli({QStringLiteral("qft"), QLatin1String(sub), QStringLiteral("--design"), c.design});
                QCOMPARE(r.exitCode, 2);
                QCOMPARE(r.err.trimmed().count(QLatin1Char('\n')), 0);
                QVERIFY2(r.err.contains(c.mustName), qPrintable(r.err));
            }
        }
    }
};

QTEST_GUILESS_MAIN(TestQftPendulum)
#include "tst_qft_pendulum.moc"
