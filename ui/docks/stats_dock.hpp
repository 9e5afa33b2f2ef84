#pragma once
// Run statistics dock: how well the real-time loop keeps its deadlines (wake-up lateness percentiles and
// a small histogram, compute time, the wait for the rig, missed deadlines and skipped ticks, the
// scheduling the worker got), what the UI could not keep up with, and the worker's real-time settings
// for the next run (policy, priority, CPU, spin tail).

#include "core/engine/engine.hpp"
#include "core/rig/realtime.hpp"

#include <QDockWidget>
#include <QWidget>

#include <array>
#include <cstdint>

class QCheckBox;
class QComboBox;
class QFormLayout;
class QLabel;
class QSpinBox;

namespace posicast::ui {

// The wake-up lateness histogram on engine::TimingStatistics::kLatenessEdgesNs, bars on a log scale.
class LatenessHistogram : public QWidget {
    Q_OBJECT
public:
    using Counts = std::array<std::uint64_t, engine::TimingStatistics::kLatenessEdgesNs.size()>;
    explicit LatenessHistogram(QWidget* parent = nullptr);
    void setCounts(const Counts& counts);
    const Counts& counts() const { return m_counts; }
    QSize sizeHint() const override { return {240, 80}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    Counts m_counts{};
};

class StatsDock : public QDockWidget {
    Q_OBJECT
public:
    explicit StatsDock(QWidget* parent = nullptr);
    void showStatistics(const engine::EngineStatistics& s);
    void clear();
    QString text() const;   // everything shown, one "name: value" a line (tests, copying)

    // The worker's real-time settings the user chose here, for the next run.
    rig::RealTimeSettings realTimeSettings() const;
    void setRealTimeSettings(const rig::RealTimeSettings& settings);

private:
    QFormLayout* m_form;
    QLabel* m_rate;
    QLabel* m_jitter;
    QLabel* m_overruns;
    QLabel* m_dropped;
    QLabel* m_step;
    QLabel* m_ticks;
    QLabel* m_policy;
    QLabel* m_lateness;
    QLabel* m_compute;
    QLabel* m_wait;
    LatenessHistogram* m_histogram;
    QComboBox* m_policyChoice;
    QSpinBox* m_priority;
    QSpinBox* m_cpu;
    QSpinBox* m_spinTailUs;
    QCheckBox* m_holdCpuLatency;
};

} // namespace posicast::ui
