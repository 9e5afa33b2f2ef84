// Butterworth design (as sections) and zero-phase filtering against scipy.signal.butter + filtfilt
// (tests/control/data/make_filtfilt.py wrote filtfilt_reference.csv: the transfer function's b and a, which
// the sections must multiply out to), plus closed-form checks.
#include "core/control/zero_phase_filter.hpp"
#include "tests/common/test_data.hpp"

#include <QTest>

#include <cmath>
#include <complex>
#include <numbers>

using namespace posicast::control;

namespace {
struct Case {
    int order = 0;
    double cutoffHz = 0, rateHz = 0;
    std::vector<double> b, a, x, y;
};

std::vector<double> numbers(const QList<QByteArray>& fields, qsizetype from)
{
    std::vector<double> v;
    for (qsizetype i = from; i < fields.size(); ++i)
        v.push_back(fields[i].toDouble());
    return v;
}

std::vector<Case> readCases()
{
    std::vector<Case> cases;
    for (const QList<QByteArray>& fields : posicast::test::csvRows("filtfilt_reference.csv")) {
        if (fields[0] == "case") {
            cases.push_back({fields[1].toInt(), fields[2].toDouble(), fields[3].toDouble(), {}, {}, {}, {}});
        } else if (fields[0] == "b") {
            cases.back().b = numbers(fields, 1);
        } else if (fields[0] == "a") {
            cases.back().a = numbers(fields, 1);
        } else {
            cases.back().x.push_back(fields[0].toDouble());
            cases.back().y.push_back(fields[1].toDouble());
        }
    }
    return cases;
}

std::complex<double> response(const Sos& f, double frequencyHz)
{
    return frequencyResponse(f, 2.0 * std::numbers::pi * frequencyHz);
}
} // namespace

class TestZeroPhaseFilter : public QObject {
    Q_OBJECT
private slots:
    void coefficientsMatchScipy()
    {
        for (const Case& c : readCases()) {
            const Sos sos = butterworthLowPass(c.order, c.cutoffHz, c.rateHz);
            // ceil(N / 2) sections, one of them first order when N is odd.
            QCOMPARE(sos.sections.size(), static_cast<std::size_t>((c.order + 1) / 2));
            QCOMPARE(sos.samplePeriod, 1.0 / c.rateHz);
            const DiscreteTransferFunction f = toDiscreteTransferFunction(sos);
            QCOMPARE(f.b.size(), c.b.size());
            QCOMPARE(f.a.size(), c.a.size());
            for (std::size_t i = 0; i < c.b.size(); ++i) {
                QVERIFY2(std::abs(f.b[i] - c.b[i]) <= 1e-12 * (1 + std::abs(c.b[i])), qPrintable(QString::number(i)));
                QVERIFY2(std::abs(f.a[i] - c.a[i]) <= 1e-10 * (1 + std::abs(c.a[i])), qPrintable(QString::number(i)));
            }
        }
    }
    void filtfiltMatchesScipy()
    {
        for (const Case& c : readCases()) {
            const std::vector<double> y = zeroPhaseFilter(butterworthLowPass(c.order, c.cutoffHz, c.rateHz), c.x);
            QCOMPARE(y.size(), c.y.size());
            double worst = 0;
            for (std::size_t i = 0; i < y.size(); ++i)
                worst = std::max(worst, std::abs(y[i] - c.y[i]));
            QVERIFY2(worst < 1e-9, qPrintable(QStringLiteral("order %1: max deviation %2").arg(c.order).arg(worst)));
        }
    }
    void butterworthMagnitudeIsHalfPowerAtCutoff()
    {
        // |H(e^{j 2 pi fc / fs})| = 1/sqrt(2) for every order (the pre-warped cut-off), |H(1)| = 1, H(-1) = 0.
        for (int order = 1; order <= 10; ++order) {
            const Sos f = butterworthLowPass(order, 50.0, 1000.0);
            const double atCutoff = std::abs(response(f, 50.0));
            // As sections every order keeps its digits (one transfer function of order 10 kept only 1e-7).
            QVERIFY2(std::abs(atCutoff - std::sqrt(0.5)) < 1e-13, qPrintable(QStringLiteral("order %1: %2").arg(order).arg(atCutoff, 0, 'g', 17)));
            QVERIFY(std::abs(std::abs(response(f, 0.0)) - 1.0) < 1e-13);
            QVERIFY(std::abs(response(f, 500.0)) < 1e-9);
        }
    }
    void constantPassesAndToneIsScaledWithoutShift()
    {
        // The steady state start makes a constant pass without a transient.
        const auto flat = zeroPhaseFilter(butterworthLowPass(5, 50.0, 1000.0), std::vector<double>(300, 0.25));
        for (const double v : flat)
            QVERIFY(std::abs(v - 0.25) < 1e-12);
        // A tone at f comes out in phase, scaled by |H|^2 = 1 / (1 + (tan(pi f/fs) / tan(pi fc/fs))^(2N))
        // (the bilinear Butterworth magnitude), once the start and end transients have died away.
        const double fs = 1000.0, fc = 50.0, f = 40.0;
        const int order = 5;
        std::vector<double> tone(3000);
        for (std::size_t k = 0; k < tone.size(); ++k)
            tone[k] = std::sin(2.0 * std::numbers::pi * f * static_cast<double>(k) / fs);
        const auto y = zeroPhaseFilter(butterworthLowPass(order, fc, fs), tone);
        const double ratio = std::tan(std::numbers::pi * f / fs) / std::tan(std::numbers::pi * fc / fs);
        const double gain = 1.0 / (1.0 + std::pow(ratio, 2 * order));
        for (std::size_t k = 1000; k < 2000; ++k)
            QVERIFY2(std::abs(y[k] - gain * tone[k]) < 1e-6, qPrintable(QString::number(k)));
    }
    void refusesBadDesigns()
    {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, butterworthLowPass(0, 50.0, 1000.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, butterworthLowPass(11, 50.0, 1000.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, butterworthLowPass(5, 500.0, 1000.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, butterworthLowPass(5, -1.0, 1000.0));
        try {
            butterworthLowPass(5, 600.0, 1000.0);
        } catch (const std::invalid_argument& e) {
            QVERIFY(QString::fromUtf8(e.what()).contains(QStringLiteral("600")));
        }
    }
};

QTEST_GUILESS_MAIN(TestZeroPhaseFilter)
#include "tst_zero_phase_filter.moc"
