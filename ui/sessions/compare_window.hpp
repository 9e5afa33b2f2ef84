#pragma once
// Two sessions side by side: their position and acceleration overlaid, each aligned at its first step of
// the reference (or its start), and a table of their response metrics (storage::sessionMetrics) with the
// ratio B/A. Acceleration can be zero-phase filtered before it is drawn and measured.
//
// Usage: (new CompareWindow(databasePath, idA, idB))->show(); own read-only connections.

#include "core/storage/session_metrics.hpp"
#include "ui/sessions/chart_data.hpp"

#include <QWidget>

#include <memory>

class QLabel;
class QLineSeries;
class QTableWidget;

namespace posicast::ui {

class FilterControls;

class CompareWindow : public QWidget {
    Q_OBJECT
public:
    CompareWindow(const QString& databasePath, qint64 sessionA, qint64 sessionB, QWidget* parent = nullptr);
    ~CompareWindow() override;

    bool isValid() const { return m_a && m_b; }
    QString errorText() const { return m_error; }
    QTableWidget* metricsTable() const { return m_table; }
    FilterControls* filterControls() const { return m_filter; }
    const control::ResponseMetrics& metricsA() const { return m_metricsA; }
    const control::ResponseMetrics& metricsB() const { return m_metricsB; }

private:
    void refresh();

    std::unique_ptr<storage::SessionReader> m_a;
    std::unique_ptr<storage::SessionReader> m_b;
    QString m_error;
    control::ResponseMetrics m_metricsA;
    control::ResponseMetrics m_metricsB;
    std::vector<TimeChart> m_charts;
    QLineSeries* m_positionA = nullptr;
    QLineSeries* m_positionB = nullptr;
    QLineSeries* m_reference = nullptr;
    QLineSeries* m_accelerationA = nullptr;
    QLineSeries* m_accelerationB = nullptr;
    QTableWidget* m_table = nullptr;
    FilterControls* m_filter = nullptr;
    QLabel* m_status = nullptr;
};

} // namespace posicast::ui
