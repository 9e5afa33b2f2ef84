// The shaper registry: one table of every method, names in any case, one range check, the design
// function behind each entry.
#include "core/control/impulse_shapers.hpp"
#include "core/control/shaper_registry.hpp"
#include "core/control/streaming_shaper.hpp"
#include "tests/common/test_data.hpp"

#include <QTest>

#include <cctype>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

using namespace posicast::control;

class TestShaperRegistry : public QObject {
    Q_OBJECT
private slots:
    void everyNameParsesInAnyCase()
    {
        for (const ShaperMethodInfo& info : shaperMethods()) {
            std::string upper(info.name);
            for (char& c : upper)
                c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
            QCOMPARE(parseShaperMethod(info.name), std::optional<ShaperMethod>(info.method));
            QCOMPARE(parseShaperMethod(upper), std::optional<ShaperMethod>(info.method));
            QCOMPARE(shaperMethodName(info.method), info.name);
            QCOMPARE(&shaperMethodInfo(info.method), &info);
        }
        QCOMPARE(parseShaperMethod("Zvd"), std::optional<ShaperMethod>(ShaperMethod::Zvd));
        QVERIFY(!parseShaperMethod("zvdx").has_value());
        QVERIFY(!parseShaperMethod("").has_value());
        QVERIFY(!parseShaperMethod("zv ").has_value());
    }

    void namesAreKlippersWhereKlipperHasTheShaper()
    {
        // Klipper's shaper_defs.py: "zv", "mzv", "zvd", "ei", "2hump_ei", "3hump_ei"; the product's own:
        // "zvdd", "si", "pz", "off".
        QCOMPARE(shaperMethodNames(), std::string("off, zv, zvd, zvdd, ei, mzv, 2hump_ei, 3hump_ei, si, pz"));
        QCOMPARE(shaperMethodNames(true), std::string("zv, zvd, zvdd, ei, mzv, 2hump_ei, 3hump_ei, si"));
        QCOMPARE(parseShaperMethod("2HUMP_EI"), std::optional<ShaperMethod>(ShaperMethod::TwoHumpEi));
        QCOMPARE(parseShaperMethod("3Hump_EI"), std::optional<ShaperMethod>(ShaperMethod::ThreeHumpEi));
        QCOMPARE(parseShaperMethod("MZV"), std::optional<ShaperMethod>(ShaperMethod::Mzv));
        QVERIFY(isImpulseMethod(ShaperMethod::Ei));
        QVERIFY(!isImpulseMethod(ShaperMethod::Off));
        QVERIFY(!isImpulseMethod(ShaperMethod::PoleZero));
    }

    void impulsesPerModeIsWhatTheDesignFunctionMakes()
    {
        // ZV 2, ZVD 3, ZVDD 4 (the binomial (1 + K z)^(n+1)), EI 3 (Singhose), MZV 3, 2-hump EI 4, 3-hump EI 5
        // (Klipper) impulses per mode; on three distinct modes the convolution has the cube of it (no times
        // coincide for these frequencies).
        const std::map<ShaperMethod, int> literature{{ShaperMethod::Zv, 2},        {ShaperMethod::Zvd, 3},
                                                     {ShaperMethod::Zvdd, 4},      {ShaperMethod::Ei, 3},
                                                     {ShaperMethod::Mzv, 3},       {ShaperMethod::TwoHumpEi, 4},
                                                     {ShaperMethod::ThreeHumpEi, 5}};
        const Mode mode{10.0, 0.05};
        const std::vector<Mode> three{{3.22, 0.05}, {11.68, 0.02}, {19.87, 0.01}};
        for (const ShaperMethodInfo& info : shaperMethods()) {
            if (info.kind != ShaperKind::Impulse) {
                QCOMPARE(info.impulsesPerMode, 0);
                QVERIFY(info.designMode == nullptr);
                continue;
            }
            if (info.impulsesPerMode == 0) { // SI: as many as its program puts down (tst_control_specified_insensitivity)
                QVERIFY(designShaper({info.method}, mode).size() >= 2);
                continue;
            }
            QCOMPARE(info.impulsesPerMode, literature.at(info.method));
            const ImpulseSequence one = designShaper({info.method}, mode);
            QCOMPARE(int(one.size()), info.impulsesPerMode);
            QVERIFY(std::abs(one.amplitudeSum() - 1.0) < 1e-12);
            QCOMPARE(int(designShaper({info.method}, three).size()),
                     info.impulsesPerMode * info.impulsesPerMode * info.impulsesPerMode);
        }
    }

    void theTolerableVibrationIsCheckedInOnePlace()
    {
        // V in [0, 0.15] (Singhose's EI fit); the designer, the sampled designer and the spec check agree.
        QVERIFY(isValidShaperSpec({ShaperMethod::Ei, 0.0}));
        QVERIFY(isValidShaperSpec({ShaperMethod::Ei, 0.15}));
        QVERIFY(!isValidShaperSpec({ShaperMethod::Ei, 0.1500001}));
        QVERIFY(!isValidShaperSpec({ShaperMethod::Ei, -0.01}));
        QVERIFY(!isValidShaperSpec({ShaperMethod::Ei, std::nan("")}));
        QVERIFY(isValidShaperSpec({ShaperMethod::Zvd, 0.5})); // V means nothing to ZVD
        const ShaperSpec bad{ShaperMethod::Ei, 0.2};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, validateShaperSpec(bad));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, designShaper(bad, Mode{10.0, 0.05}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (ShaperDesigner{bad, 500.0, 1.0}));
        QVERIFY(!tryDesignShaper(bad, std::vector<Mode>{{10.0, 0.05}}).has_value());
        try {
            validateShaperSpec(bad);
        } catch (const std::invalid_argument& e) {
            const QString message = QString::fromUtf8(e.what());
            QVERIFY2(message.contains(QStringLiteral("0.2")) && message.contains(QStringLiteral("[0, 0.15]")),
                     qPrintable(message));
        }
        ShaperDesigner designer({ShaperMethod::Ei, 0.05}, 500.0, 1.0);
        QVERIFY(!designer.setSpec(bad));
        QCOMPARE(designer.spec().tolerableVibration, 0.05);
        QVERIFY(designer.setSpec({ShaperMethod::Ei, 0.1}));
        QCOMPARE(designer.spec().tolerableVibration, 0.1);
    }

    void klippersShapersMatchTheirPublishedFormulas()
    {
        // Rows: method, omega_n, zeta, V, index, time, amplitude from data/make_klipper_shapers.py (Klipper's
        // shaper_defs.py and Singhose's closed forms, re-implemented there in plain Python).
        std::map<std::string, std::vector<QList<QByteArray>>> cases;
        for (const QList<QByteArray>& row : posicast::test::csvRows("klipper_shapers_reference.csv", 1))
            cases[(row[0] + ',' + row[1] + ',' + row[2] + ',' + row[3]).toStdString()].push_back(row);
        QVERIFY(cases.size() >= 20);
        for (const auto& [key, rows] : cases) {
            const ShaperMethod method = *parseShaperMethod(rows.front()[0].toStdString());
            const Mode mode{rows.front()[1].toDouble(), rows.front()[2].toDouble()};
            const ImpulseSequence s = designShaper({method, rows.front()[3].toDouble()}, mode);
            QCOMPARE(s.size(), rows.size());
            for (std::size_t i = 0; i < rows.size(); ++i) {
                QVERIFY2(std::abs(s[i].time - rows[i][5].toDouble()) < 1e-12, key.c_str());
                QVERIFY2(std::abs(s[i].amplitude - rows[i][6].toDouble()) < 1e-12, key.c_str());
            }
        }
    }

    void klippersShapersDoWhatTheyAreFor()
    {
        // MZV: zero vibration at the design mode for any zeta (the vector sum of [1 - 1/sqrt2, (sqrt2 - 1)K,
        // (1 - 1/sqrt2)K^2] at 0, 135, 270 degrees with K the decay over 3/8 T_d vanishes exactly).
        for (const double zeta : {0.0, 0.05, 0.2, 0.5})
            QVERIFY(residualVibration(designShaper({ShaperMethod::Mzv}, Mode{10.0, zeta}), {10.0, zeta}) < 1e-12);
        // Klipper's 2-hump EI for V = 5 %: near zero at omega_n, never above V by more than Klipper's fit
        // error between its outer zeros (0.72-1.28 omega_n); 3-hump EI: V at omega_n within the fit's error and
        // below V + fit error over 0.6-1.4 omega_n.
        for (const double zeta : {0.0, 0.05, 0.1, 0.2}) {
            const Mode mode{10.0, zeta};
            const ImpulseSequence two = designShaper({ShaperMethod::TwoHumpEi, 0.05}, mode);
            const ImpulseSequence three = designShaper({ShaperMethod::ThreeHumpEi, 0.05}, mode);
            QVERIFY(residualVibration(two, mode) < 0.005);
            QVERIFY(std::abs(residualVibration(three, mode) - 0.05) < 0.008);
            for (double r = 0.6; r <= 1.4; r += 0.005) {
                if (r >= 0.72 && r <= 1.28)
                    QVERIFY(residualVibration(two, {r * 10.0, zeta}) < 0.056);
                QVERIFY(residualVibration(three, {r * 10.0, zeta}) < 0.058);
            }
            // Wider than EI's band below 5 %: the 2-hump keeps V < 5.6 % at 0.72 omega_n, EI does not.
            QVERIFY(residualVibration(designShaper({ShaperMethod::Ei, 0.05}, mode), {0.72 * 10.0, zeta}) > 0.056);
        }
        // Undamped, any V: Singhose's closed forms exactly, so the 3-hump's vibration at omega_n is V.
        for (const double v : {0.02, 0.1, 0.15})
            QVERIFY(std::abs(residualVibration(designShaper({ShaperMethod::ThreeHumpEi, v}, Mode{10.0, 0.0}), {10.0, 0.0}) - v)
                    < 0.002);
    }

    // A design program that finds nothing is an error naming why, never another shaper in SI's place (it
    // was ZVD, silently). The registry's SI design function is handed a spec no program can meet - V = 0
    // over a band of finite width - which checkShaper() keeps from every caller: what it does with a
    // failed program, cheaply (a search that runs out of length takes minutes of linear programs).
    void aFailedSiDesignIsAnErrorNotAnotherShaper()
    {
        const ShaperMethodInfo& si = shaperMethodInfo(ShaperMethod::Si);
        const ShaperSpec impossible{ShaperMethod::Si, 0.0, 0.4};
        const Mode mode{10.0, 0.05};
        QVERIFY(checkShaper(impossible, mode) != ShaperProblem::None);
        try {
            const ImpulseSequence s = si.designMode(mode, impossible);
            QFAIL(qPrintable(QStringLiteral("designed %1 impulses over %2 s").arg(s.size()).arg(s.duration())));
        } catch (const std::invalid_argument& e) {
            const QString message = QString::fromUtf8(e.what());
            QVERIFY2(message.contains(QStringLiteral("V = 0")) && message.contains(QStringLiteral("band")), qPrintable(message));
        }
        // A design that can be met is the program's, not ZVD's: V <= 5 % over +-20 % of omega_n.
        const ImpulseSequence met = designShaper({ShaperMethod::Si, 0.05, 0.4}, mode);
        QVERIFY(met.size() != 3 || std::abs(met.duration() - 2.0 * std::numbers::pi / (10.0 * std::sqrt(1 - 0.0025))) > 1e-9);
        QVERIFY(residualVibration(met, {8.0, 0.05}) <= 0.05 + 1e-9);
        QVERIFY(residualVibration(met, {12.0, 0.05}) <= 0.05 + 1e-9);
    }

    void dampingLimitsAreTheTables()
    {
        // EI's fit holds to zeta = 0.3; the ZV family designs for any zeta < 1.
        QCOMPARE(shaperMethodInfo(ShaperMethod::Ei).maxDamping, 0.3);
        QCOMPARE(checkShaper({ShaperMethod::Ei}, {10.0, 0.3}), ShaperProblem::None);
        QCOMPARE(checkShaper({ShaperMethod::Ei}, {10.0, 0.31}), ShaperProblem::MethodDamping);
        QCOMPARE(checkShaper({ShaperMethod::Zvd}, {10.0, 0.95}), ShaperProblem::None);
        QCOMPARE(checkShaper({ShaperMethod::Zvd}, {10.0, 1.0}), ShaperProblem::Damping);
        QCOMPARE(checkShaper({ShaperMethod::Zv}, {10.0, -0.1}), ShaperProblem::Damping);
        QCOMPARE(checkShaper({ShaperMethod::PoleZero}, {10.0, 0.1}), ShaperProblem::NotImpulse);
        // Klipper's limits for its multi-hump fits: 0.3 (2 humps), 0.2 (3 humps); MZV any zeta.
        QCOMPARE(checkShaper({ShaperMethod::TwoHumpEi}, {10.0, 0.31}), ShaperProblem::MethodDamping);
        QCOMPARE(checkShaper({ShaperMethod::ThreeHumpEi}, {10.0, 0.2}), ShaperProblem::None);
        QCOMPARE(checkShaper({ShaperMethod::ThreeHumpEi}, {10.0, 0.21}), ShaperProblem::MethodDamping);
        QCOMPARE(checkShaper({ShaperMethod::Mzv}, {10.0, 0.9}), ShaperProblem::None);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, validateShaper({ShaperMethod::Ei}, {10.0, 0.31}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, validateShaper({ShaperMethod::Off}, {10.0, 0.1}));
    }
};

QTEST_APPLESS_MAIN(TestShaperRegistry)
#include "tst_shaper_registry.moc"
