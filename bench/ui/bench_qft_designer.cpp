// Cost of one edit in the QFT designer window (seed 001's pendulum, the window shown offscreen at its
// default 1400x860): the gain of G changed through the document (as a table edit or a drag does), the
// window's views updated (L0 on the Nichols chart, margins, the verdict, the analysis tab in view) and
// the whole window painted, once with the Margins tab and once with the Steps tab in front. Baseline, in
// the same process: the same window painted without an edit. Also one qft::evaluate of the design (the
// verdict every edit needs at the least). Prints the ratios (of CPU time) after the table.
#include "core/qft/evaluation.hpp"
#include "ui/qft/design_document.hpp"
#include "ui/qft/qft_designer_window.hpp"
#include "bench/cpu_time_reporter.hpp"

#include <benchmark/benchmark.h>

#include <QApplication>
#include <QTabWidget>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

namespace {

using posicast::ui::qft::DesignDocument;
using posicast::ui::qft::QftDesignerWindow;

void editAndPaint(benchmark::State& state, int tab)
{
    QftDesignerWindow window;
    window.findChild<QTabWidget*>(QStringLiteral("analysisTabs"))->setCurrentIndex(tab);
    window.show();
    QApplication::processEvents();
    double factor = 1.01;
    for (auto _ : state) {
        posicast::qft::Design d = window.design();
        d.controller.scaleGain(factor);
        factor = 1.0 / factor;   // up and down: the design stays where it is
        window.document()->edit(d, QStringLiteral("bench"), DesignDocument::Change::Loop);
        window.repaint();        // synchronous: the chart, the tables and the tab in view
    }
    state.counters["windowUpdate_ms"] = window.lastUpdateCpuMs();
}

void editMarginsTab(benchmark::State& state) { editAndPaint(state, 0); }
void editStepsTab(benchmark::State& state) { editAndPaint(state, 3); }

void repaintBaseline(benchmark::State& state)
{
    QftDesignerWindow window;
    window.show();
    QApplication::processEvents();
    for (auto _ : state)
        window.repaint();
}

void evaluateOnly(benchmark::State& state)
{
    QftDesignerWindow window;   // the same design the window opens with
    const posicast::qft::Design d = window.design();
    for (auto _ : state)
        benchmark::DoNotOptimize(posicast::qft::evaluate(d, 50));
}

BENCHMARK(editMarginsTab)->Unit(benchmark::kMillisecond);
BENCHMARK(editStepsTab)->Unit(benchmark::kMillisecond);
BENCHMARK(repaintBaseline)->Unit(benchmark::kMillisecond);
BENCHMARK(evaluateOnly)->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char** argv)
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    posicast::bench::CpuTimeReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    const double paint = reporter.cpuTime("repaintBaseline");
    if (std::isfinite(reporter.cpuTime("editMarginsTab") / paint) && std::isfinite(reporter.cpuTime("editStepsTab") / paint))
        std::printf("edit + paint against a paint without an edit (CPU): Margins tab %.2fx, Steps tab %.2fx\n",
                    reporter.cpuTime("editMarginsTab") / paint, reporter.cpuTime("editStepsTab") / paint);
    benchmark::Shutdown();
    return 0;
}
