// The shaper registry: one table of every method, names in any case, one range check, the design
// function behind each entry.
#include "core/control/impulse_shapers.hpp"
#include "core/control/shaper_registry.hpp"
#include "core/control/streaming_shaper.hpp"

#include <QTest>

#include <cctype>
#include <cmath>
#include <map>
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
        // Klipper's shaper_defs.py: "zv", "zvd", "ei"; the product's own: "zvdd", "si", "pz", "off".
        QCOMPARE(shaperMethodNames(), std::string("off, zv, zvd, zvdd, ei, si, pz"));
        QCOMPARE(shaperMethodNames(true), std::string("zv, zvd, zvdd, ei, si"));
        QVERIFY(isImpulseMethod(ShaperMethod::Ei));
        QVERIFY(!isImpulseMethod(ShaperMethod::Off));
        QVERIFY(!isImpulseMethod(ShaperMethod::PoleZero));
    }

    void impulsesPerModeIsWhatTheDesignFunctionMakes()
    {
        // ZV 2, ZVD 3, ZVDD 4 (the binomial (1 + K z)^(n+1)), EI 3 (Singhose) impulses per mode; on three
        // distinct modes the convolution has the cube of it (no times coincide for these frequencies).
        const std::map<ShaperMethod, int> literature{
            {ShaperMethod::Zv, 2}, {ShaperMethod::Zvd, 3}, {ShaperMethod::Zvdd, 4}, {ShaperMethod::Ei, 3}};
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
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, validateShaper({ShaperMethod::Ei}, {10.0, 0.31}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, validateShaper({ShaperMethod::Off}, {10.0, 0.1}));
    }
};

QTEST_APPLESS_MAIN(TestShaperRegistry)
#include "tst_shaper_registry.moc"
