#pragma once
// Two sessions side by side on the live view's plots (TimePlot): the measured channel the user picks
// (the payload by default on the pendulum) and the acceleration of both, each aligned at its first step
// of the reference (or its start), legends carrying each session's name, id and start time, and a table
// of their response metrics on that channel (storage::sessionMetrics) with the ratio B/A and the settling
// band stated. A session whose reference is not stepwise (an excitation: ResponseMetrics::stepsNotMeasured)
// has no step rows: its cells and a note say so and point to its identification (Open in Calibrate). Acceleration
// can be zero-phase filtered before it is drawn and measured.
//
// Usage: CompareWindow::open(databasePath, idA, idB); own read-only connections.

#include "core/storage/session_metrics.hpp"
#include "ui/plots/sample_history.hpp"

#include <QWidget>

#include <memory>

class QComboBox;
class QLabel;
class QTableWidget;

namespace posicast::ui {

class FilterControls;
class PlotTimeline;
class TimePlot;

class CompareWindow : public QWidget {
    Q_OBJECT
public:
    CompareWindow(const QString& databasePath, qint64 sessionA, qint64 sessionB, QWidget* parent = nullptr);
    ~CompareWindow() override;

    // A comparison in a window of its own, shown, deleted when closed.
    static CompareWindow* open(const QString& databasePath, qint64 sessionA, qint64 sessionB);

    bool isValid() const { return m_a && m_b; }
    QString errorText() const { return m_error; }
    QTableWidget* metricsTable() const { return m_table; }
    // Why a session has no step rows (empty when both were measured).
    QString stepsNote() const;
    FilterControls* filterControls() const { return m_filter; }
    const control::ResponseMetrics& metricsA() const { return m_metricsA; }
    const control::ResponseMetrics& metricsB() const { return m_metricsB; }
    const std::vector<TimePlot*>& plots() const { return m_plots; }

    // The channel the position plot draws and the metrics measure ("out", "y", ...).
    QString measuredChannel() const;
    void setMeasuredChannel(const QString& channel);
    // "A: NAME (#ID, HH:MM:SS)", as the legends and the table call a session.
    QString legendA() const { return m_legendA; }
    QString legendB() const { return m_legendB; }

private:
    void refresh();

    std::unique_ptr<storage::SessionReader> m_a;
    std::unique_ptr<storage::SessionReader> m_b;
    QString m_error;
    QString m_legendA;
    QString m_legendB;
    control::ResponseMetrics m_metricsA;
    control::ResponseMetrics m_metricsB;
    SampleHistory m_history;
    PlotTimeline* m_timeline = nullptr;
    std::vector<TimePlot*> m_plots;
    QComboBox* m_channel = nullptr;
    QTableWidget* m_table = nullptr;
    QLabel* m_tableTitle = nullptr;
    QLabel* m_stepsNote = nullptr;
    FilterControls* m_filter = nullptr;
    QLabel* m_status = nullptr;
};

} // namespace posicast::ui
