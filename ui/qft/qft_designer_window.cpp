#include "ui/qft/qft_designer_window.hpp"

#include "core/qft/controller_structure.hpp"
#include "core/qft/frequency_grid.hpp"
#include "core/io/qft_design_json.hpp"
#include "core/qft/loop_shaping.hpp"
#include "core/qft/prefilter_shaping.hpp"
#include "core/qft/step_specs.hpp"
#include "ui/form_fields.hpp"
#include "ui/qft/design_tables.hpp"
#include "ui/qft/nichols_chart.hpp"

#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QGroupBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLegendMarker>
#include <QLineEdit>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QMenu>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QDoubleSpinBox>
#include <QSpinBox>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QThread>
#include <QUndoStack>

#include <optional>
#include <QToolBar>
#include <QValueAxis>
#include <QVBoxLayout>

#include <cmath>
#include <ctime>
#include <limits>

namespace posicast::ui::qft {

using namespace posicast::qft;

namespace {

constexpr int kDensePointsPerDecade = 50;
constexpr int kFromStep = 100;   // added to a spec kind in the "add spec" box: made from step figures   // the re-check between design frequencies, as qft check's default

QString quantityLabel(CheckQuantity q)
{
    switch (q) {
    case CheckQuantity::RobustStability: return QftDesignerWindow::tr("|T| max");
    case CheckQuantity::OutputDisturbance: return QftDesignerWindow::tr("|y/dO| max");
    case CheckQuantity::InputDisturbance: return QftDesignerWindow::tr("|y/dI| max");
    case CheckQuantity::TrackingSpread: return QftDesignerWindow::tr("tracking spread");
    case CheckQuantity::PrefilterBand: return QftDesignerWindow::tr("F T in [alpha, beta]");
    case CheckQuantity::ControlEffort: return QftDesignerWindow::tr("|G/(1+L)| max");
    case CheckQuantity::InputDisturbanceEffort: return QftDesignerWindow::tr("|u/dI| max");
    case CheckQuantity::SensorNoise: return QftDesignerWindow::tr("|u/n| max");
    case CheckQuantity::WeightedSensitivity: return QftDesignerWindow::tr("|W S| max");
    }
    return {};
}

QString dbText(double v)
{
    if (std::isinf(v))
        return v > 0 ? QStringLiteral("+inf") : QStringLiteral("-inf");
    return QString::number(v, 'f', 2);
}

// A frequency as read off a chart: three significant digits [rad/s].
QString omegaText(double omegaRadPerSec) { return QString::number(omegaRadPerSec, 'g', 3); }

// The lowest of 1, 2, 5 x 10^k at or above x (x > 0): a chart range that moves in steps, not with every edit.
double niceCeil(double x)
{
    const double decade = std::pow(10.0, std::floor(std::log10(x)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * decade >= x * (1 - 1e-12))
            return m * decade;
    return 10.0 * decade;
}

// A range change redraws every series of a chart: set it only when it changed.
void setAxisRange(QAbstractAxis* axis, double lo, double hi)
{
    if (auto* v = qobject_cast<QValueAxis*>(axis); v && v->min() == lo && v->max() == hi)
        return;
    if (auto* l = qobject_cast<QLogValueAxis*>(axis); l && l->min() == lo && l->max() == hi)
        return;
    axis->setRange(lo, hi);
}

// A dB axis from lo to hi rounded out to whole steps of 10 dB (20 beyond 80 dB), ticks on them.
void setDbAxis(QValueAxis* axis, double lowDb, double highDb)
{
    const double step = highDb - lowDb > 80.0 ? 20.0 : 10.0;
    axis->setTickType(QValueAxis::TicksDynamic);
    axis->setTickAnchor(0.0);
    axis->setTickInterval(step);
    axis->setLabelFormat(QStringLiteral("%.0f"));
    setAxisRange(axis, std::floor(lowDb / step) * step, std::ceil(highDb / step) * step);
}

// A frequency chart's axes: log ω [rad/s] along the bottom, magnitude [dB] up the left; {x, y}.
std::pair<QAbstractAxis*, QValueAxis*> addFrequencyAxes(QChart* chart)
{
    auto* x = new QLogValueAxis;
    x->setTitleText(QftDesignerWindow::tr("ω [rad/s]"));
    x->setLabelFormat(QStringLiteral("%g"));
    auto* y = new QValueAxis;
    y->setTitleText(QftDesignerWindow::tr("magnitude [dB]"));
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    return {x, y};
}

// A named line of chart, drawn against the axes x and y.
QLineSeries* addLineSeries(QChart* chart, const QString& name, const QPen& pen, QAbstractAxis* x, QAbstractAxis* y)
{
    auto* series = new QLineSeries;
    series->setName(name);
    series->setPen(pen);
    chart->addSeries(series);
    series->attachAxis(x);
    series->attachAxis(y);
    return series;
}

// The tracking band's pens, one per bound, told apart by colour and dash: alpha below, beta above.
QPen alphaPen() { return QPen(QColor(200, 100, 0), 2, Qt::DashLine); }
QPen betaPen() { return QPen(QColor(120, 40, 170), 2, Qt::DashDotLine); }

QString marginsText(const StabilityMargins& m)
{
    const QString gm = std::isfinite(m.gainMarginDb)
                           ? QftDesignerWindow::tr("GM %1 dB at %2 rad/s").arg(m.gainMarginDb, 0, 'f', 1).arg(omegaText(m.phaseCrossoverRadPerSec))
                           : QftDesignerWindow::tr("GM inf");
    const QString pm = std::isfinite(m.phaseMarginDeg)
                           ? QftDesignerWindow::tr("PM %1 deg at %2 rad/s").arg(m.phaseMarginDeg, 0, 'f', 1).arg(omegaText(m.gainCrossoverRadPerSec))
                           : QftDesignerWindow::tr("PM inf");
    return gm + QStringLiteral(", ") + pm;
}

QTableView* makeView(QAbstractTableModel* model)
{
    auto* view = new QTableView;
    view->setModel(model);
    view->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    view->horizontalHeader()->setStretchLastSection(true);
    view->verticalHeader()->setVisible(false);
    view->setSelectionBehavior(QAbstractItemView::SelectRows);
    return view;
}

// The right end of the row above an editable table: the choice of what to add, Add and Remove; {Add, Remove}.
std::pair<QPushButton*, QPushButton*> addChoiceButtons(QHBoxLayout* row, QComboBox* choice)
{
    auto* add = new QPushButton(QftDesignerWindow::tr("Add"));
    auto* remove = new QPushButton(QftDesignerWindow::tr("Remove"));
    row->addStretch();
    row->addWidget(choice);
    row->addWidget(add);
    row->addWidget(remove);
    return {add, remove};
}

QTableWidget* makeTable(const QStringList& headers)
{
    auto* t = new QTableWidget(0, static_cast<int>(headers.size()));
    t->setHorizontalHeaderLabels(headers);
    t->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    t->horizontalHeader()->setStretchLastSection(true);
    t->verticalHeader()->setVisible(false);
    return t;
}

QString joinNumbers(const std::vector<double>& v)
{
    QStringList parts;
    for (double x : v)
        parts << QString::number(x, 'g', 6);
    return parts.join(QStringLiteral(", "));
}

QString joinExpressions(const std::vector<std::string>& v)
{
    QStringList parts;
    for (const auto& s : v)
        parts << QString::fromStdString(s);
    return parts.join(QStringLiteral(", "));
}

} // namespace

QftDesignerWindow::QftDesignerWindow(QWidget* parent) : QMainWindow(parent)
{
    qRegisterMetaType<posicast::qft::Controller>();
    setWindowTitle(tr("QFT designer"));
    m_document = new DesignDocument(this);
    m_elementModel = new ElementTableModel(*m_document, this);
    m_specModel = new SpecTableModel(*m_document, this);
    connect(m_document, &DesignDocument::changed, this, &QftDesignerWindow::onDocumentChanged);
    connect(m_document, &DesignDocument::rejected, this, &QftDesignerWindow::showError);
    m_staleTabs.assign(4, false);
    buildUi();
    loadDesignFrom(QStringLiteral("builtin:pendulum"));
}

QftDesignerWindow::~QftDesignerWindow()
{
    if (m_shapingThread) {   // the worker holds this window's options: it ends first
        m_cancelShaping = true;
        m_shapingThread->wait();
    }
}

void QftDesignerWindow::buildUi()
{
    QToolBar* bar = addToolBar(tr("Design"));
    bar->setObjectName(QStringLiteral("qftToolBar"));
    bar->addAction(tr("Open..."), this, &QftDesignerWindow::openFile);
    bar->addAction(tr("Save..."), this, &QftDesignerWindow::saveFile);
    bar->addAction(tr("Pendulum (seed 001)"), this, [this] { loadDesignFrom(QStringLiteral("builtin:pendulum")); });
    bar->addSeparator();
    QAction* undoAction = m_document->undoStack()->createUndoAction(this, tr("Undo"));
    undoAction->setObjectName(QStringLiteral("actionUndo"));
    undoAction->setShortcut(QKeySequence::Undo);
    bar->addAction(undoAction);
    QAction* redoAction = m_document->undoStack()->createRedoAction(this, tr("Redo"));
    redoAction->setObjectName(QStringLiteral("actionRedo"));
    redoAction->setShortcut(QKeySequence::Redo);
    bar->addAction(redoAction);
    bar->addSeparator();
    auto* mCircles = new QCheckBox(tr("|T| contours"));
    mCircles->setObjectName(QStringLiteral("showContours"));
    bar->addWidget(mCircles);
    auto* templates = new QCheckBox(tr("Templates"));
    m_templatesBox = templates;
    templates->setObjectName(QStringLiteral("showTemplates"));
    templates->setToolTip(tr("Show the loops P_i G of every sampled plant at each design frequency "
                             "(measured plants are always shown, as squares)."));
    bar->addWidget(templates);
    bar->addSeparator();
    QAction* importMeasured = bar->addAction(tr("Import measured plant..."), this, &QftDesignerWindow::importMeasuredFiles);
    importMeasured->setObjectName(QStringLiteral("actionImportMeasured"));
    importMeasured->setToolTip(tr("Add plants given as frequency-response data: a CSV of frequency [rad/s], "
                                  "magnitude [dB], phase [deg] per plant case"));
    bar->addSeparator();
    QAction* apply = bar->addAction(tr("Apply to rig"), this, &QftDesignerWindow::applyToRig);
    apply->setObjectName(QStringLiteral("actionApplyDesign"));
    apply->setToolTip(tr("Send G and F to the running rig (taking effect at a tick boundary)."));

    m_chart = new NicholsChart;
    connect(mCircles, &QCheckBox::toggled, m_chart, &NicholsChart::setShowMCircles);
    connect(templates, &QCheckBox::toggled, m_chart, &NicholsChart::setShowTemplates);
    connect(m_chart, &NicholsChart::dragged, this, &QftDesignerWindow::onChartDragged);
    connect(m_chart, &NicholsChart::dragFinished, m_document, &DesignDocument::endMerge);
    connect(m_chart, &NicholsChart::elementMenuRequested, this, [this](QPoint at, double omega) {
        QMenu menu;
        for (ElementKind k : {ElementKind::RealPole, ElementKind::RealZero, ElementKind::ComplexPole,
                              ElementKind::ComplexZero, ElementKind::LeadLag, ElementKind::Notch, ElementKind::Integrator})
            menu.addAction(tr("Add %1 at %2 rad/s").arg(elementKindLabel(k)).arg(omega, 0, 'g', 3),
                           this, [this, k, omega] { addElementAt(k, omega); });
        const int row = m_elements->currentIndex().row();
        if (m_target->currentIndex() == 0 && row >= 0) {
            menu.addSeparator();
            menu.addAction(tr("Delete the selected element"), this, &QftDesignerWindow::removeElement);
        }
        menu.exec(at);
    });
    m_chart->setToolTip(tr("Drag up/down to change the gain of G; with a pole or zero selected in the table, "
                           "drag left/right to move it. Right click: add or delete an element. Wheel: zoom the "
                           "gain axis. Click the legend to hide a frequency."));

    // controller editor
    auto* controllerPage = new QWidget;
    auto* cl = new QVBoxLayout(controllerPage);
    auto* targetRow = new QHBoxLayout;
    m_target = new QComboBox;
    m_target->addItems({tr("Controller G"), tr("Prefilter F")});
    m_newElement = new QComboBox;
    for (ElementKind k : {ElementKind::Gain, ElementKind::Integrator, ElementKind::RealPole, ElementKind::RealZero,
                          ElementKind::ComplexPole, ElementKind::ComplexZero, ElementKind::LeadLag, ElementKind::Notch})
        m_newElement->addItem(elementKindLabel(k), static_cast<int>(k));
    targetRow->addWidget(m_target);
    const auto [add, remove] = addChoiceButtons(targetRow, m_newElement);
    cl->addLayout(targetRow);
    m_elements = makeView(m_elementModel);
    m_elements->setObjectName(QStringLiteral("elementsTable"));
    m_elements->setSelectionMode(QAbstractItemView::SingleSelection);
    cl->addWidget(m_elements);
    connect(m_target, &QComboBox::currentIndexChanged, this, [this](int index) {
        m_elementModel->setTarget(index == 1 ? ElementTableModel::Target::Prefilter : ElementTableModel::Target::Controller);
    });
    connect(add, &QPushButton::clicked, this, &QftDesignerWindow::addElement);
    connect(remove, &QPushButton::clicked, this, &QftDesignerWindow::removeElement);

    // automatic shaping of G and F
    auto* shaping = new QGroupBox(tr("Automatic shaping"));
    auto* shapingForm = new QFormLayout(shaping);
    auto* controllerRow = new QHBoxLayout;
    m_structure = new QLineEdit(QStringLiteral("z1p2"));
    m_structure->setObjectName(QStringLiteral("shapingStructure"));
    m_structure->setToolTip(tr("The structure of G: i integrators, z real zeros, p real poles, cz complex zero "
                               "pairs, cp complex pole pairs, each with its count (\"z1p2\", \"i1 z2 p3 cp1\")"));
    m_fromCurrent = new QCheckBox(tr("from the current G"));
    m_fromCurrent->setObjectName(QStringLiteral("shapingFromCurrent"));
    auto* shapeG = new QPushButton(tr("Shape G"));
    shapeG->setObjectName(QStringLiteral("shapeController"));
    shapeG->setToolTip(tr("Find the G of this structure that meets every bound, keeps every plant stable and "
                          "has the lowest high-frequency gain"));
    controllerRow->addWidget(m_structure);
    controllerRow->addWidget(m_fromCurrent);
    controllerRow->addWidget(shapeG);
    shapingForm->addRow(tr("Structure of G"), controllerRow);
    auto* prefilterRow = new QHBoxLayout;
    m_prefilterOrder = new QSpinBox;
    m_prefilterOrder->setObjectName(QStringLiteral("shapingPrefilterOrder"));
    m_prefilterOrder->setRange(-1, 8);
    m_prefilterOrder->setValue(-1);
    m_prefilterOrder->setSpecialValueText(tr("lowest sufficient"));
    auto* shapeF = new QPushButton(tr("Shape F"));
    shapeF->setObjectName(QStringLiteral("shapePrefilter"));
    shapeF->setToolTip(tr("Find F of this order that keeps |F T_i| of every plant between alpha and beta"));
    prefilterRow->addWidget(m_prefilterOrder);
    prefilterRow->addStretch();
    prefilterRow->addWidget(shapeF);
    shapingForm->addRow(tr("Order of F"), prefilterRow);
    cl->addWidget(shaping);
    connect(shapeG, &QPushButton::clicked, this, &QftDesignerWindow::startControllerShaping);
    connect(shapeF, &QPushButton::clicked, this, &QftDesignerWindow::startPrefilterShaping);

    // specs
    auto* specPage = new QWidget;
    auto* sl = new QVBoxLayout(specPage);
    auto* specRow = new QHBoxLayout;
    m_newSpec = new QComboBox;
    for (SpecKind k : {SpecKind::RobustStability, SpecKind::OutputDisturbance, SpecKind::InputDisturbance,
                       SpecKind::ControlEffort, SpecKind::Tracking, SpecKind::InputDisturbanceEffort,
                       SpecKind::SensorNoise, SpecKind::WeightedSensitivity})
        m_newSpec->addItem(specKindLabel(k), static_cast<int>(k));
    // step-response specs: the same kinds made from step figures (the item data is kind + kFromStep)
    m_newSpec->addItem(tr("tracking from a step response (Mp, tr, ts)"), static_cast<int>(SpecKind::Tracking) + kFromStep);
    m_newSpec->addItem(tr("output disturbance from a step response (peak, ts)"),
                       static_cast<int>(SpecKind::OutputDisturbance) + kFromStep);
    m_newSpec->addItem(tr("input disturbance from a step response (peak, ts)"),
                       static_cast<int>(SpecKind::InputDisturbance) + kFromStep);
    const auto [addSpecButton, removeSpecButton] = addChoiceButtons(specRow, m_newSpec);
    sl->addLayout(specRow);
    m_specs = makeView(m_specModel);
    m_specs->setObjectName(QStringLiteral("specsTable"));
    sl->addWidget(m_specs);
    connect(addSpecButton, &QPushButton::clicked, this, &QftDesignerWindow::addSpec);
    connect(removeSpecButton, &QPushButton::clicked, this, &QftDesignerWindow::removeSpec);

    // plant and uncertainty
    auto* plantPage = new QWidget;
    auto* pl = new QVBoxLayout(plantPage);
    m_parameters = makeTable({tr("Parameter"), tr("Min"), tr("Max"), tr("Nominal")});
    m_parameters->setObjectName(QStringLiteral("parametersTable"));
    auto* parameterRow = new QHBoxLayout;
    auto* addParameter = new QPushButton(tr("Add parameter"));
    auto* removeParameter = new QPushButton(tr("Remove parameter"));
    parameterRow->addStretch();
    parameterRow->addWidget(addParameter);
    parameterRow->addWidget(removeParameter);
    pl->addLayout(parameterRow);
    pl->addWidget(m_parameters);
    connect(addParameter, &QPushButton::clicked, this, [this] {
        m_filling = true;
        const int row = m_parameters->rowCount();
        m_parameters->insertRow(row);
        const QString cells[] = {QStringLiteral("p%1").arg(row + 1), QStringLiteral("1"), QStringLiteral("1"), QStringLiteral("1")};
        for (int col = 0; col < 4; ++col)
            m_parameters->setItem(row, col, new QTableWidgetItem(cells[col]));
        m_filling = false;
        onPlantEdited();
    });
    connect(removeParameter, &QPushButton::clicked, this, [this] {
        const int row = m_parameters->currentRow();
        if (row < 0)
            return;
        m_parameters->removeRow(row);
        onPlantEdited();
    });
    auto* form = new QFormLayout;
    m_numerator = new QLineEdit;
    m_denominator = new QLineEdit;
    m_frequencies = new QLineEdit;
    m_points = new QSpinBox;
    m_points->setRange(2, 50);
    m_interior = new QCheckBox(tr("include the interior of the box"));
    m_phaseStep = quantitySpinBox(nullptr, 0.1, 10.0, 2);
    m_phaseStep->setObjectName(QStringLiteral("phaseStep"));
    m_phaseStep->setSingleStep(0.5);
    m_phaseStep->setKeyboardTracking(false);  // recompute the bounds when the value is complete
    m_phaseStep->setToolTip(tr("The phase grid of the bounds on -360..0 deg: finer is smoother and slower"));
    form->addRow(tr("Numerator (descending powers of s)"), m_numerator);
    form->addRow(tr("Denominator (descending powers of s)"), m_denominator);
    form->addRow(tr("Design frequencies [rad/s]"), m_frequencies);
    form->addRow(tr("Samples per parameter"), m_points);
    form->addRow(QString(), m_interior);
    form->addRow(tr("Phase step of the bounds [deg]"), m_phaseStep);
    pl->addLayout(form);
    auto* measuredRow = new QHBoxLayout;
    auto* importButton = new QPushButton(tr("Import measured plant..."));
    importButton->setObjectName(QStringLiteral("importMeasured"));
    auto* removeMeasured = new QPushButton(tr("Remove measured plant"));
    measuredRow->addWidget(new QLabel(tr("Measured plants")));
    measuredRow->addStretch();
    measuredRow->addWidget(importButton);
    measuredRow->addWidget(removeMeasured);
    pl->addLayout(measuredRow);
    m_measured = makeTable({tr("Name"), tr("From [rad/s]"), tr("To [rad/s]"), tr("Points")});
    m_measured->setObjectName(QStringLiteral("measuredTable"));
    m_measured->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_measured->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_measured->setMaximumHeight(120);
    pl->addWidget(m_measured);
    connect(importButton, &QPushButton::clicked, this, &QftDesignerWindow::importMeasuredFiles);
    connect(removeMeasured, &QPushButton::clicked, this, &QftDesignerWindow::removeMeasuredPlant);
    connect(m_parameters, &QTableWidget::itemChanged, this, &QftDesignerWindow::onPlantEdited);
    for (QLineEdit* e : {m_numerator, m_denominator, m_frequencies})
        connect(e, &QLineEdit::editingFinished, this, &QftDesignerWindow::onPlantEdited);
    connect(m_points, &QSpinBox::valueChanged, this, &QftDesignerWindow::onPlantEdited);
    connect(m_interior, &QCheckBox::toggled, this, &QftDesignerWindow::onPlantEdited);
    connect(m_phaseStep, &QDoubleSpinBox::valueChanged, this, &QftDesignerWindow::onPlantEdited);

    // analysis
    m_margins = makeTable({tr("ω [rad/s]"), tr("Quantity"), tr("Worst [dB]"), tr("Limit [dB]"), tr("Margin [dB]"),
                           tr("L0 vs bound [dB]")});
    m_margins->setObjectName(QStringLiteral("marginsTable"));
    m_margins->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_margins->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
    auto makeChart = [](QChart*& chart) {
        chart = new QChart;
        chart->setLocalizeNumbers(true);   // axis labels in the locale, as the tables
        chart->legend()->setAlignment(Qt::AlignBottom);
        auto* view = new QChartView(chart);
        view->setRenderHint(QPainter::Antialiasing);
        return view;
    };
    QChartView* prefilterView = makeChart(m_prefilterChart);
    QChartView* stepView = makeChart(m_stepChart);
    QChartView* sensitivityView = makeChart(m_sensitivityChart);
    m_stepChart->setTitle(tr("Step responses of the family"));
    m_stepChart->setMargins(QMargins(6, 6, 6, 6));

    auto* editors = new QTabWidget;
    editors->addTab(controllerPage, tr("Controller"));
    editors->addTab(specPage, tr("Specifications"));
    editors->addTab(plantPage, tr("Plant"));
    m_analysis = new QTabWidget;
    m_analysis->setObjectName(QStringLiteral("analysisTabs"));
    m_analysis->addTab(m_margins, tr("Margins"));
    m_analysis->addTab(prefilterView, tr("Prefilter"));
    m_analysis->addTab(sensitivityView, tr("|S|"));
    m_analysis->addTab(stepView, tr("Steps"));
    connect(m_analysis, &QTabWidget::currentChanged, this, &QftDesignerWindow::refreshAnalysisTab);
    m_stabilityMargins = new QLabel;
    m_stabilityMargins->setObjectName(QStringLiteral("stabilityMarginsLabel"));
    m_stabilityMargins->setWordWrap(true);
    m_stabilityMargins->setToolTip(tr("Classical margins of L = P G: the nominal plant, and the smallest gain and "
                                      "phase margins over the sampled family"));
    auto* analysisPage = new QWidget;
    auto* al = new QVBoxLayout(analysisPage);
    al->setContentsMargins(0, 0, 0, 0);
    al->addWidget(m_stabilityMargins);
    al->addWidget(m_analysis);

    auto* right = new QSplitter(Qt::Vertical);
    right->addWidget(editors);
    right->addWidget(analysisPage);
    auto* main = new QSplitter(Qt::Horizontal);
    main->addWidget(m_chart);
    main->addWidget(right);
    main->setStretchFactor(0, 3);
    main->setStretchFactor(1, 2);
    setCentralWidget(main);

    m_summary = new QLabel;
    m_summary->setObjectName(QStringLiteral("summaryLabel"));
    m_error = new QLabel;
    m_error->setStyleSheet(QStringLiteral("color: #b00000"));
    m_applyResult = new QLabel;
    m_applyResult->setObjectName(QStringLiteral("applyResultLabel"));
    statusBar()->addWidget(m_summary);
    statusBar()->addPermanentWidget(m_error, 1);
    statusBar()->addPermanentWidget(m_applyResult);
    resize(1400, 860);
}

bool QftDesignerWindow::setDesign(const Design& design)
{
    return m_document->isEmpty() ? m_document->reset(design) : m_document->edit(design, tr("Replace the design"),
                                                                                   DesignDocument::Change::Bounds);
}

bool QftDesignerWindow::loadDesignFrom(const QString& source)
{
    try {
        const Design d = io::loadDesign(source);
        const bool loaded = m_document->isEmpty() ? m_document->reset(d)
                                                  : m_document->edit(d, tr("Open %1").arg(source), DesignDocument::Change::Bounds);
        if (loaded)   // automatic shaping starts from the design's own structure of G
            m_structure->setText(QString::fromStdString(ControllerStructure::of(d.controller).text()));
        return loaded;
    } catch (const std::invalid_argument& e) {
        showError(QString::fromStdString(e.what()));
        return false;
    }
}

bool QftDesignerWindow::saveDesignTo(const QString& path)
{
    try {
        io::saveDesign(design(), path);
        statusBar()->showMessage(tr("Saved %1").arg(path), 4000);
        return true;
    } catch (const std::exception& e) {
        showError(QString::fromStdString(e.what()));
        return false;
    }
}

void QftDesignerWindow::openFile()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open QFT design"), QString(), tr("QFT designs (*.json)"));
    if (!path.isEmpty())
        loadDesignFrom(path);
}

void QftDesignerWindow::saveFile()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Save QFT design"), QString(), tr("QFT designs (*.json)"));
    if (!path.isEmpty())
        saveDesignTo(path);
}

void QftDesignerWindow::onDocumentChanged(DesignDocument::Change change)
{
    m_error->clear();
    if (change == DesignDocument::Change::Bounds) {
        if (!m_editingPlant)
            fillPlantEditor();
        recomputeBounds();
    } else {
        recomputeLoop();
    }
}

void QftDesignerWindow::showError(const QString& message)
{
    m_error->setText(message);
}

void QftDesignerWindow::addElement()
{
    const std::vector<double>& frequencies = design().frequencies;
    const double omega = frequencies.empty() ? 1.0 : frequencies[frequencies.size() / 2];
    addElementTo(m_target->currentIndex(), static_cast<ElementKind>(m_newElement->currentData().toInt()), omega);
}

void QftDesignerWindow::addElementAt(ElementKind kind, double omegaRadPerSec)
{
    m_target->setCurrentIndex(0);  // the chart shapes G
    addElementTo(0, kind, omegaRadPerSec);
}

void QftDesignerWindow::addElementTo(int target, ElementKind kind, double omegaRadPerSec)
{
    Design d = design();
    Element e;
    e.kind = kind;
    e.omega = omegaRadPerSec;
    e.omega2 = 10.0 * omegaRadPerSec;  // a lead/lag starts as a decade of lead
    (target == 1 ? d.prefilter : d.controller).elements().push_back(e);
    if (m_document->edit(d, tr("Add %1").arg(elementKindLabel(kind)), DesignDocument::Change::Loop))
        m_elements->selectRow(m_elementModel->rowCount() - 1);
}

void QftDesignerWindow::removeElement()
{
    const int row = m_elements->currentIndex().row();
    Design d = design();
    auto& elements = (m_elementModel->target() == ElementTableModel::Target::Prefilter ? d.prefilter : d.controller).elements();
    if (row < 0 || row >= static_cast<int>(elements.size()))
        return;
    const ElementKind kind = elements[static_cast<std::size_t>(row)].kind;
    elements.erase(elements.begin() + row);
    m_document->edit(d, tr("Remove %1").arg(elementKindLabel(kind)), DesignDocument::Change::Loop);
}

void QftDesignerWindow::onChartDragged(double deltaDb, double deltaPhaseDeg)
{
    Design d = design();
    Controller& g = d.controller;  // the chart shapes L0 = P0 G
    const int row = m_target->currentIndex() == 0 ? m_elements->currentIndex().row() : -1;
    const bool moveElement = row >= 0 && row < static_cast<int>(g.elements().size())
                             && g.elements()[static_cast<std::size_t>(row)].kind != ElementKind::Gain
                             && g.elements()[static_cast<std::size_t>(row)].kind != ElementKind::Integrator
                             && std::abs(deltaPhaseDeg) > 0.0;
    if (moveElement) {
        // right (more phase) moves a zero down and a pole up: both add phase lead at the markers
        Element& e = g.elements()[static_cast<std::size_t>(row)];
        const bool poleLike = e.kind == ElementKind::RealPole || e.kind == ElementKind::ComplexPole;
        const double factor = std::pow(10.0, (poleLike ? 1.0 : -1.0) * deltaPhaseDeg / 100.0);
        e.omega *= factor;
        e.omega2 *= factor;
    }
    g.scaleGain(fromDb(deltaDb));
    // One undo step per drag: the document merges the drag's edits until the chart says it ended.
    m_document->edit(d, tr("Drag the loop"), DesignDocument::Change::Loop, DesignDocument::kDragMergeId);
}

void QftDesignerWindow::addSpec()
{
    Design d = design();
    const int choice = m_newSpec->currentData().toInt();
    if (choice >= kFromStep) {   // figures to start from (docs/qft.md's example); edited in the table
        const auto kind = static_cast<SpecKind>(choice - kFromStep);
        const StepRequirement figures = kind == SpecKind::Tracking ? StepRequirement{0.1, 0.8, 0.0, 1.5}
                                        : kind == SpecKind::OutputDisturbance ? StepRequirement{0.0, 0.0, 0.1, 2.0}
                                                                              : StepRequirement{0.0, 0.0, 0.05, 3.0};
        d.specs.push_back(specFromStep(kind, figures, d.frequencies.front(), d.frequencies.back()));
        m_document->edit(d, tr("Add %1 from a step response").arg(specKindLabel(kind)), DesignDocument::Change::Bounds);
        return;
    }
    Specification s;
    s.kind = static_cast<SpecKind>(choice);
    s.fromRadPerSec = d.frequencies.front();
    s.toRadPerSec = d.frequencies.back();
    s.limit = s.kind == SpecKind::RobustStability ? fromDb(2.3) : 1.0;  // 2.3 dB: about 45 deg phase margin
    if (s.kind == SpecKind::Tracking) {   // seed 001's band to start from; edited in the table
        s.alpha = Rational::fromDescending({24.75}, {1.0, 10.0, 25.0});
        s.beta = Rational::fromDescending({101.0}, {1.0, 14.0, 100.0});
    }
    d.specs.push_back(s);
    m_document->edit(d, tr("Add %1").arg(specKindLabel(s.kind)), DesignDocument::Change::Bounds);
}

void QftDesignerWindow::removeSpec()
{
    const int row = m_specs->currentIndex().row();
    Design d = design();
    if (row < 0 || row >= static_cast<int>(d.specs.size()))
        return;
    const SpecKind kind = d.specs[static_cast<std::size_t>(row)].kind;
    d.specs.erase(d.specs.begin() + row);
    m_document->edit(d, tr("Remove %1").arg(specKindLabel(kind)), DesignDocument::Change::Bounds);
}

void QftDesignerWindow::fillPlantEditor()
{
    m_filling = true;
    const PlantFamily& f = design().plant;
    m_parameters->setRowCount(static_cast<int>(f.parameters().size()));
    for (int row = 0; row < static_cast<int>(f.parameters().size()); ++row) {
        const UncertainParameter& p = f.parameters()[static_cast<std::size_t>(row)];
        m_parameters->setItem(row, 0, new QTableWidgetItem(QString::fromStdString(p.name)));
        m_parameters->setItem(row, 1, new QTableWidgetItem(QString::number(p.min, 'g', 6)));
        m_parameters->setItem(row, 2, new QTableWidgetItem(QString::number(p.max, 'g', 6)));
        m_parameters->setItem(row, 3, new QTableWidgetItem(QString::number(p.nominal, 'g', 6)));
    }
    m_numerator->setText(joinExpressions(f.numeratorExpressions()));
    m_denominator->setText(joinExpressions(f.denominatorExpressions()));
    m_numerator->setEnabled(f.isParametric());
    m_denominator->setEnabled(f.isParametric());
    m_frequencies->setText(joinNumbers(design().frequencies));
    m_points->setValue(design().sampling.pointsPerParameter);
    m_interior->setChecked(design().sampling.interior);
    m_phaseStep->setValue(design().phaseStepDeg);
    m_measured->setRowCount(static_cast<int>(design().measured.size()));
    for (int row = 0; row < m_measured->rowCount(); ++row) {
        const MeasuredPlant& m = design().measured[static_cast<std::size_t>(row)];
        const QString cells[] = {QString::fromStdString(m.name), omegaText(m.omegaRadPerSec.front()),
                                 omegaText(m.omegaRadPerSec.back()), QString::number(m.omegaRadPerSec.size())};
        for (int col = 0; col < 4; ++col)
            m_measured->setItem(row, col, new QTableWidgetItem(cells[col]));
    }
    m_filling = false;
}

void QftDesignerWindow::onPlantEdited()
{
    if (m_filling)
        return;
    Design d = design();
    std::vector<UncertainParameter> parameters;
    for (int row = 0; row < m_parameters->rowCount(); ++row) {
        UncertainParameter p;
        p.name = m_parameters->item(row, 0)->text().trimmed().toStdString();
        double* targets[] = {&p.min, &p.max, &p.nominal};
        for (int col = 1; col <= 3; ++col) {
            bool ok = false;
            const double v = m_parameters->item(row, col)->text().trimmed().toDouble(&ok);
            if (!ok) {
                showError(tr("'%1' is not a number").arg(m_parameters->item(row, col)->text()));
                return;
            }
            *targets[col - 1] = v;
        }
        parameters.push_back(p);
    }
    std::vector<double> frequencies;
    for (const QString& part : m_frequencies->text().split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        bool ok = false;
        frequencies.push_back(part.trimmed().toDouble(&ok));
        if (!ok) {
            showError(tr("design frequency '%1' is not a number").arg(part.trimmed()));
            return;
        }
    }
    d.frequencies = frequencies;
    d.sampling.pointsPerParameter = m_points->value();
    d.sampling.interior = m_interior->isChecked();
    d.phaseStepDeg = m_phaseStep->value();
    try {
        if (d.plant.isParametric()) {
            auto split = [](const QString& text) {
                std::vector<std::string> out;
                for (const QString& part : text.split(QLatin1Char(','), Qt::SkipEmptyParts))
                    out.push_back(part.trimmed().toStdString());
                return out;
            };
            d.plant = PlantFamily(parameters, split(m_numerator->text()), split(m_denominator->text()), d.plant.extraCases());
        }
    } catch (const std::invalid_argument& e) {
        showError(QString::fromStdString(e.what()));
        return;
    }
    m_editingPlant = true;   // the editor shows the edit already: it is not refilled from under its own signal
    m_document->edit(d, tr("Edit the plant"), DesignDocument::Change::Bounds);
    m_editingPlant = false;
}

void QftDesignerWindow::recomputeBounds()
{
    try {
        m_bounds = computeBounds(design());
    } catch (const std::invalid_argument& e) {
        showError(QString::fromStdString(e.what()));
        m_bounds.clear();
    }
    m_chart->setBounds(m_bounds);
    recomputeLoop();
}

void QftDesignerWindow::recomputeLoop()
{
    QElapsedTimer timer;
    timer.start();
    const std::clock_t cpuStart = std::clock();
    const double from = design().frequencies.front() / 10.0, to = design().frequencies.back() * 10.0;
    m_chart->setLoop(nominalLoop(design(), logGridPerDecade(from, to, 100)), nominalLoop(design(), design().frequencies));
    // the template points: the sampled plants first, then the measured ones that cover the frequency
    const std::size_t sampledCount = design().plant.sample(design().sampling).size();
    std::vector<std::vector<LoopPoint>> sampledLoops, measuredLoops;
    for (const FrequencyTemplate& t : designTemplates(design())) {
        const std::complex<double> g = design().controller.atFrequency(t.omegaRadPerSec);
        std::vector<LoopPoint> sampled, measured;
        for (std::size_t i = 0; i < t.plants.size(); ++i) {
            const std::complex<double> l = t.plants[i] * g;
            (i < sampledCount ? sampled : measured).push_back({t.omegaRadPerSec, nicholsPhaseDeg(l), toDb(std::abs(l))});
        }
        sampledLoops.push_back(std::move(sampled));
        measuredLoops.push_back(std::move(measured));
    }
    m_chart->setTemplates(sampledLoops, measuredLoops);
    try {
        m_evaluation = evaluate(design(), kDensePointsPerDecade);
        m_familyMargins = familyMargins(design());
    } catch (const std::invalid_argument& e) {
        m_evaluation.reset();
        m_familyMargins.reset();
        showError(QString::fromStdString(e.what()));
        return;
    }
    fillMargins(*m_evaluation);
    fillStabilityMargins();
    // the charts wait until their tab is shown; the one in front is drawn now
    std::fill(m_staleTabs.begin(), m_staleTabs.end(), true);
    refreshAnalysisTab(m_analysis->currentIndex());
    m_lastUpdateMs = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
    m_lastUpdateCpuMs = 1000.0 * static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
    const Evaluation& evaluation = *m_evaluation;
    const QString verdict = evaluation.pass() ? tr("all specs met") : failingSummary();
    m_summary->setText(tr("%1 of %2 plants closed-loop stable (roots) | %3 | update %4 ms")
                           .arg(evaluation.stablePlants)
                           .arg(evaluation.stability.size())
                           .arg(verdict)
                           .arg(m_lastUpdateMs, 0, 'f', 1));
    m_summary->setStyleSheet(evaluation.pass() ? QString() : QStringLiteral("color: #b00000; font-weight: bold"));
}

QString QftDesignerWindow::failingSummary() const
{
    if (!m_evaluation || m_evaluation->pass())
        return {};
    const Evaluation& e = *m_evaluation;
    QStringList parts;
    if (!e.stable())
        parts << tr("%n plant(s) unstable", nullptr, static_cast<int>(e.stability.size() - e.stablePlants));
    // the worst row of each failing spec, worst first (Evaluation::failing is sorted by margin)
    std::vector<int> named;
    int specs = 0;
    for (const CheckRow& r : e.failing) {
        if (std::find(named.begin(), named.end(), r.spec) != named.end())
            continue;
        named.push_back(r.spec);
        ++specs;
        if (specs <= 3)
            parts << tr("spec %1 %2 at %3 rad/s by %4 dB")
                         .arg(r.spec + 1)
                         .arg(quantityLabel(r.quantity), omegaText(r.omegaRadPerSec))
                         .arg(-r.marginDb, 0, 'f', 2);
    }
    if (specs > 3)
        parts << tr("%n more", nullptr, specs - 3);
    return tr("FAIL: %1").arg(parts.join(QStringLiteral("; ")));
}

void QftDesignerWindow::refreshAnalysisTab(int index)
{
    if (!m_evaluation || index < 1 || index >= static_cast<int>(m_staleTabs.size()) || !m_staleTabs[static_cast<std::size_t>(index)])
        return;   // the margins table (tab 0) is always filled
    m_staleTabs[static_cast<std::size_t>(index)] = false;
    if (index == 1)
        updatePrefilterChart(m_evaluation->dense);
    else if (index == 2)
        updateSensitivityChart(m_evaluation->dense);
    else
        updateStepChart(m_evaluation->settlingHorizonS());
}

void QftDesignerWindow::fillStabilityMargins()
{
    if (!m_familyMargins)
        return;
    const FamilyMargins& m = *m_familyMargins;
    QString text = tr("Nominal plant: %1").arg(marginsText(m.nominal));
    if (m.worstGainPlant >= 0)
        text += QStringLiteral("  |  ")
                + tr("Worst plant: GM %1 (plant %2), PM %3 (plant %4)")
                      .arg(std::isfinite(m.worstGain.gainMarginDb) ? tr("%1 dB").arg(m.worstGain.gainMarginDb, 0, 'f', 1) : tr("inf"))
                      .arg(m.worstGainPlant + 1)
                      .arg(std::isfinite(m.worstPhase.phaseMarginDeg) ? tr("%1 deg").arg(m.worstPhase.phaseMarginDeg, 0, 'f', 1) : tr("inf"))
                      .arg(m.worstPhasePlant + 1);
    m_stabilityMargins->setText(text);
}

void QftDesignerWindow::fillMargins(const Evaluation& evaluation)
{
    // Failing rows first, worst first (the design frequencies' and the dense grid's worst point of each
    // spec); then the passing design-frequency rows in order; then the dense grid's passing worst points.
    struct Line {
        const CheckRow* row;
        bool dense;
    };
    std::vector<Line> lines;
    for (const CheckRow& r : evaluation.atDesignFrequencies)
        if (!r.pass())
            lines.push_back({&r, false});
    for (const CheckRow& r : evaluation.denseWorst)
        if (!r.pass())
            lines.push_back({&r, true});
    std::stable_sort(lines.begin(), lines.end(), [](const Line& a, const Line& b) { return a.row->marginDb < b.row->marginDb; });
    for (const CheckRow& r : evaluation.atDesignFrequencies)
        if (r.pass())
            lines.push_back({&r, false});
    for (const CheckRow& r : evaluation.denseWorst)
        if (r.pass())
            lines.push_back({&r, true});
    // Items are reused and the columns sized once per shape change: a visible table that resizes to its
    // contents on every new item takes hundreds of milliseconds here.
    const int rowCount = static_cast<int>(lines.size());
    const bool reshaped = m_margins->rowCount() != rowCount;
    m_margins->setUpdatesEnabled(false);
    m_margins->setRowCount(rowCount);
    for (int row = 0; row < rowCount; ++row) {
        const CheckRow& r = *lines[static_cast<std::size_t>(row)].row;
        const bool dense = lines[static_cast<std::size_t>(row)].dense;
        const BoundMargin* bound = dense ? nullptr : evaluation.boundMarginOf(r);
        const QColor background = r.pass() ? QColor(220, 245, 220) : QColor(255, 200, 200);
        const QString cells[] = {dense ? tr("dense: %1").arg(omegaText(r.omegaRadPerSec)) : QString::number(r.omegaRadPerSec),
                                 tr("%1 (spec %2)").arg(quantityLabel(r.quantity)).arg(r.spec + 1),
                                 dbText(r.worstDb), dbText(r.limitDb), dbText(r.marginDb),
                                 bound ? dbText(bound->marginDb) : QString()};
        for (int col = 0; col < 6; ++col) {
            QTableWidgetItem* item = m_margins->item(row, col);
            if (!item) {
                item = new QTableWidgetItem;
                m_margins->setItem(row, col, item);
            }
            item->setText(cells[col]);
            item->setBackground(background);
            QFont font = item->font();
            font.setBold(!r.pass());
            item->setFont(font);
        }
    }
    if (reshaped)
        m_margins->resizeColumnsToContents();
    m_margins->setUpdatesEnabled(true);
}

void QftDesignerWindow::updatePrefilterChart(const std::vector<CheckRow>& dense)
{
    if (m_prefilterSeries.empty()) {  // alpha, beta, min and max of |F T_i|, made once
        const QString names[] = {tr("α"), tr("β"), tr("min |F T_i|"), tr("max |F T_i|")};
        const QPen pens[] = {alphaPen(), betaPen(), QPen(QColor(0, 80, 200), 2), QPen(QColor(0, 150, 220), 2)};
        const auto [x, y] = addFrequencyAxes(m_prefilterChart);
        for (int i = 0; i < 4; ++i)
            m_prefilterSeries.push_back(addLineSeries(m_prefilterChart, names[i], pens[i], x, y));
    }
    QList<QPointF> points[4];
    double lowest = 0.0;
    for (const CheckRow& r : dense)
        if (r.quantity == CheckQuantity::PrefilterBand) {
            const double values[] = {r.alphaDb, r.betaDb, r.familyMinDb, r.familyMaxDb};
            for (int i = 0; i < 4; ++i)
                points[i].append(QPointF(r.omegaRadPerSec, values[i]));
            lowest = std::min({lowest, r.alphaDb, r.familyMinDb});
        }
    if (!points[0].isEmpty()) {
        setAxisRange(m_prefilterChart->axes(Qt::Horizontal).front(), points[0].front().x(), points[0].back().x());
        setDbAxis(qobject_cast<QValueAxis*>(m_prefilterChart->axes(Qt::Vertical).front()), std::max(lowest, -80.0), 10.0);
    }
    for (int i = 0; i < 4; ++i)
        m_prefilterSeries[static_cast<std::size_t>(i)]->replace(points[i]);
    m_prefilterChart->setTitle(points[0].isEmpty() ? tr("Prefilter fit: the design has no tracking spec")
                                                   : tr("Prefilter fit: |F T_i| over the family against α and β"));
}

void QftDesignerWindow::updateSensitivityChart(const std::vector<CheckRow>& dense)
{
    // max_i |1/(1 + P_i G)| over the design range: the family check of a probe |S| <= 0 dB spec
    Design probe = design();
    Specification s;
    s.kind = SpecKind::OutputDisturbance;
    s.fromRadPerSec = design().frequencies.front();
    s.toRadPerSec = std::max(design().frequencies.back(), s.fromRadPerSec);
    probe.specs = {s};
    if (m_sensitivitySeries.empty()) {
        const auto [x, y] = addFrequencyAxes(m_sensitivityChart);
        m_sensitivitySeries.push_back(addLineSeries(m_sensitivityChart, tr("max |S_i|"), QPen(QColor(0, 80, 200), 2), x, y));
        m_sensitivitySeries.push_back(addLineSeries(m_sensitivityChart, tr("output-disturbance limit"),
                                                    QPen(QColor(200, 0, 0), 2, Qt::DashLine), x, y));
        m_sensitivityChart->setTitle(tr("Sensitivity over the family"));
    }
    QList<QPointF> worst, limit;
    double low = 0.0, high = 0.0;
    for (const CheckRow& r : denseFamilyCheck(probe, kDensePointsPerDecade)) {
        worst.append(QPointF(r.omegaRadPerSec, r.worstDb));
        low = std::min(low, r.worstDb);
        high = std::max(high, r.worstDb);
    }
    for (const CheckRow& r : dense)
        if (r.quantity == CheckQuantity::OutputDisturbance) {
            limit.append(QPointF(r.omegaRadPerSec, r.limitDb));
            high = std::max(high, r.limitDb);
        }
    if (!worst.isEmpty()) {
        setAxisRange(m_sensitivityChart->axes(Qt::Horizontal).front(), worst.front().x(),
                     std::max(worst.back().x(), worst.front().x() * 1.01));
        setDbAxis(qobject_cast<QValueAxis*>(m_sensitivityChart->axes(Qt::Vertical).front()), std::max(low, -80.0), high + 3.0);
    }
    m_sensitivitySeries[0]->replace(worst);
    m_sensitivitySeries[1]->replace(limit);
}

void QftDesignerWindow::updateStepChart(double durationS)
{
    FamilyStepResponses steps;
    try {
        // the horizon in 1-2-5 steps: the time axis does not move (and redraw every curve) on each edit
        steps = familyStepResponses(design(), niceCeil(durationS), 400);
    } catch (const std::invalid_argument& e) {
        showError(QString::fromStdString(e.what()));
        return;
    }
    const bool bounds = !steps.alpha.empty();
    const std::size_t count = steps.outputs.size() + (bounds ? 2 : 0);
    if (m_stepSeries.size() != count) {  // (re)made only when the family or the spec list changes shape
        m_stepChart->removeAllSeries();
        m_stepSeries.clear();
        for (QAbstractAxis* a : m_stepChart->axes())
            m_stepChart->removeAxis(a);
        auto* x = new QValueAxis;
        x->setTitleText(tr("t [s]"));
        x->setLabelFormat(QStringLiteral("%g"));
        auto* y = new QValueAxis;
        y->setTitleText(tr("y (unit step)"));
        y->setTickType(QValueAxis::TicksDynamic);
        y->setTickAnchor(0.0);
        y->setTickInterval(0.2);
        y->setLabelFormat(QStringLiteral("%.1f"));
        m_stepChart->addAxis(x, Qt::AlignBottom);
        m_stepChart->addAxis(y, Qt::AlignLeft);
        for (std::size_t i = 0; i < count; ++i) {
            const bool family = i < steps.outputs.size();
            const bool alpha = i == steps.outputs.size();
            QLineSeries* series
                = addLineSeries(m_stepChart, family ? tr("family") : (alpha ? tr("α") : tr("β")),
                                family ? QPen(QColor(0, 90, 200, 140), 1.2) : (alpha ? alphaPen() : betaPen()), x, y);
            if (family && i > 0)  // one legend entry for the whole family
                m_stepChart->legend()->markers(series).front()->setVisible(false);
            m_stepSeries.push_back(series);
        }
    }
    // The axes first, then the points: a range change redraws every series, so it comes before the
    // one redraw that each replace() costs.
    double top = 1.2;
    std::vector<QList<QPointF>> curves;
    curves.reserve(count);
    auto curve = [&](const std::vector<double>& v) {
        QList<QPointF> points;
        points.reserve(static_cast<qsizetype>(v.size()));
        for (std::size_t k = 0; k < v.size(); ++k) {
            // an unstable member diverges: keep its curve on the chart at +-5 (NaN counts as above)
            const double value = std::isnan(v[k]) ? 5.0 : std::clamp(v[k], -5.0, 5.0);
            points.append(QPointF(steps.timeS[k], value));
            top = std::max(top, std::min(v[k], 5.0) * 1.05);
        }
        curves.push_back(std::move(points));
    };
    for (const std::vector<double>& output : steps.outputs)
        curve(output);
    if (bounds) {
        curve(steps.alpha);
        curve(steps.beta);
    }
    setAxisRange(m_stepChart->axes(Qt::Horizontal).front(), 0.0, steps.timeS.back());
    auto* y = qobject_cast<QValueAxis*>(m_stepChart->axes(Qt::Vertical).front());
    const double yTop = std::ceil(top / 0.2) * 0.2;
    y->setTickInterval(yTop > 3.0 ? 1.0 : 0.2);
    setAxisRange(y, -0.2, yTop);
    for (std::size_t i = 0; i < count; ++i)
        m_stepSeries[i]->replace(curves[i]);
}

// ---- Apply ----------------------------------------------------------------------------------------------

void QftDesignerWindow::applyToRig()
{
    if (m_rigRunning && m_evaluation && !m_evaluation->pass()) {
        QMessageBox box(QMessageBox::Warning, tr("Apply a failing design?"),
                        tr("This design does not meet its specifications:\n%1\n\nSend G and F to the running rig anyway?")
                            .arg(failingSummary()),
                        QMessageBox::Yes | QMessageBox::No, this);
        box.setObjectName(QStringLiteral("confirmFailingApply"));
        box.setDefaultButton(QMessageBox::No);
        box.button(QMessageBox::Yes)->setText(tr("Send anyway"));
        box.button(QMessageBox::No)->setText(tr("Keep the rig's loop"));
        if (box.exec() != QMessageBox::Yes) {
            showApplyResult(false, tr("Not applied: the design fails its specs; the rig keeps its loop."));
            return;
        }
    }
    m_applyResult->clear();
    emit designApplied(design().controller, design().prefilter);
}

void QftDesignerWindow::showApplyResult(bool applied, const QString& text)
{
    m_applyResult->setText(text);
    m_applyResult->setStyleSheet(applied ? QStringLiteral("color: #106010") : QStringLiteral("color: #b00000"));
}

QString QftDesignerWindow::applyResultText() const { return m_applyResult->text(); }

// ---- automatic shaping ------------------------------------------------------------------------------------

void QftDesignerWindow::setShapingBudget(int globalEvaluations, int localEvaluations)
{
    m_globalEvaluations = globalEvaluations;
    m_localEvaluations = localEvaluations;
}

template <typename Result>
void QftDesignerWindow::runShaping(const QString& title, std::function<Result()> shape, std::function<void(const Result&)> finish)
{
    auto result = std::make_shared<std::optional<Result>>();
    auto error = std::make_shared<QString>();
    startShapingThread(
        title,
        [shape = std::move(shape), result, error] {
            try {
                *result = shape();
            } catch (const std::exception& e) {
                *error = QString::fromStdString(e.what());
            }
        },
        [this, result, error, finish = std::move(finish)] {
            if (!*result) {
                showError(tr("Automatic shaping failed: %1").arg(*error));
                emit shapingFinished(false, *error);
                return;
            }
            finish(**result);
        });
}

void QftDesignerWindow::endShaping(bool applied, const QString& text, int shownMs)
{
    statusBar()->showMessage(text, shownMs);
    emit shapingFinished(applied, text);
}

void QftDesignerWindow::startShapingThread(const QString& title, std::function<void()> work, std::function<void()> finish)
{
    m_cancelShaping = false;
    m_progress = new QProgressDialog(title, tr("Cancel"), 0, 100, this);
    m_progress->setObjectName(QStringLiteral("shapingProgress"));
    m_progress->setWindowTitle(title);
    m_progress->setWindowModality(Qt::WindowModal);   // the design stays as it is until the result comes
    m_progress->setMinimumDuration(0);
    m_progress->setAutoClose(false);
    m_progress->setAutoReset(false);
    connect(m_progress, &QProgressDialog::canceled, this, [this] { m_cancelShaping = true; });
    m_progress->show();
    m_shapingThread = QThread::create(std::move(work));
    connect(m_shapingThread, &QThread::finished, this, [this, finish = std::move(finish)] {
        m_shapingThread->deleteLater();
        m_shapingThread = nullptr;
        m_progress->deleteLater();
        m_progress = nullptr;
        finish();
    });
    m_shapingThread->start();
}

void QftDesignerWindow::reportShapingProgress(int percent, const QString& text)
{
    if (!m_progress)
        return;
    m_progress->setLabelText(text);
    // Last: setValue() of a modal dialog processes events, and the shaping's end among them drops m_progress.
    m_progress->setValue(std::clamp(percent, 0, 99));
}

bool QftDesignerWindow::startControllerShaping()
{
    if (isShaping())
        return false;
    LoopShapingOptions options;
    try {
        options.structure = ControllerStructure::parse(m_structure->text().trimmed().toStdString());
        if (m_fromCurrent->isChecked())
            options.structure.parameters(design().controller);   // throws when G has another structure
    } catch (const std::invalid_argument& e) {
        showError(tr("Automatic shaping: %1").arg(QString::fromStdString(e.what())));
        return false;
    }
    options.fromCurrent = m_fromCurrent->isChecked();
    options.globalEvaluations = m_globalEvaluations;
    options.localEvaluations = m_localEvaluations;
    const int budget = options.globalEvaluations + options.localEvaluations;
    options.progress = [this, budget](const LoopShapingProgress& p) {
        const QString text = p.feasible ? tr("%1 stage: %2 evaluations; best feasible G so far: high-frequency gain %3")
                                              .arg(QString::fromLatin1(p.stage)).arg(p.evaluations)
                                              .arg(p.bestHighFrequencyGain, 0, 'g', 4)
                                        : tr("%1 stage: %2 evaluations; no feasible G yet")
                                              .arg(QString::fromLatin1(p.stage)).arg(p.evaluations);
        const int percent = static_cast<int>(100.0 * p.evaluations / budget);
        QMetaObject::invokeMethod(this, [this, percent, text] { reportShapingProgress(percent, text); }, Qt::QueuedConnection);
        return !m_cancelShaping.load();
    };
    const Design start = design();   // the worker's own copy
    runShaping<LoopShapingResult>(
        tr("Shaping G"), [start, options] { return shapeLoop(start, options); },
        [this](const LoopShapingResult& r) {
            if (r.cancelled) {
                endShaping(false, tr("Automatic shaping of G cancelled after %1 evaluations; G unchanged.").arg(r.evaluations),
                           8000);
                return;
            }
            Design d = design();
            d.controller = r.controller;
            const QString text = r.feasible
                                     ? tr("G shaped (%1): every bound met, high-frequency gain %2, %3 evaluations in %4 s")
                                           .arg(QString::fromStdString(ControllerStructure::of(r.controller).text()))
                                           .arg(r.highFrequencyGain, 0, 'g', 4).arg(r.evaluations).arg(r.seconds, 0, 'f', 1)
                                     : tr("G shaped, but no G of this structure meets every bound (worst bound margin %1 dB): "
                                          "try more poles and zeros")
                                           .arg(r.worstBoundMarginDb, 0, 'f', 2);
            endShaping(m_document->edit(d, tr("Shape G automatically"), DesignDocument::Change::Loop), text, 15000);
        });
    return true;
}

bool QftDesignerWindow::startPrefilterShaping()
{
    if (isShaping())
        return false;
    if (std::none_of(design().specs.begin(), design().specs.end(), [](const Specification& s) { return s.kind == SpecKind::Tracking; })) {
        showError(tr("Automatic shaping of F needs a tracking spec"));
        return false;
    }
    PrefilterShapingOptions options;
    options.order = m_prefilterOrder->value();
    options.progress = [this](const PrefilterShapingProgress& p) {
        const QString text = tr("Order %1, %2 fits; best band margin so far %3 dB")
                                 .arg(p.order).arg(p.starts)
                                 .arg(std::isfinite(p.bestMarginDb) ? QString::number(p.bestMarginDb, 'f', 2) : QStringLiteral("-"));
        const int percent = static_cast<int>(100.0 * p.order / 5.0);
        QMetaObject::invokeMethod(this, [this, percent, text] { reportShapingProgress(percent, text); }, Qt::QueuedConnection);
        return !m_cancelShaping.load();
    };
    const Design start = design();
    runShaping<PrefilterShapingResult>(
        tr("Shaping F"), [start, options] { return posicast::qft::shapePrefilter(start, options); },
        [this](const PrefilterShapingResult& r) {
            if (r.cancelled) {
                endShaping(false, tr("Automatic shaping of F cancelled; F unchanged."), 8000);
                return;
            }
            Design d = design();
            d.prefilter = r.prefilter;
            const QString text = tr("F shaped (%1 poles): band margin %2 dB%3")
                                     .arg(r.structure.poleCount())
                                     .arg(r.marginDb, 0, 'f', 2)
                                     .arg(r.feasible ? QString() : tr(", still outside the band somewhere"));
            endShaping(m_document->edit(d, tr("Shape F automatically"), DesignDocument::Change::Loop), text, 15000);
        });
    return true;
}

// ---- measured plants ----------------------------------------------------------------------------------------

void QftDesignerWindow::importMeasuredFiles()
{
    const QStringList paths = QFileDialog::getOpenFileNames(this, tr("Import measured plants"), QString(),
                                                            tr("Frequency responses (*.csv *.txt);;All files (*)"));
    if (!paths.isEmpty())
        importMeasuredPlants(paths);
}

bool QftDesignerWindow::importMeasuredPlants(const QStringList& paths)
{
    Design d = design();
    for (const QString& path : paths) {
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
            showError(tr("Cannot read %1: %2").arg(path, file.errorString()));
            return false;
        }
        try {
            d.measured.push_back(MeasuredPlant::fromCsv(file.readAll().toStdString(), QFileInfo(path).completeBaseName().toStdString()));
        } catch (const std::invalid_argument& e) {
            showError(tr("%1: %2").arg(path, QString::fromStdString(e.what())));
            return false;
        }
    }
    const bool imported = m_document->edit(d, tr("Import %n measured plant(s)", nullptr, static_cast<int>(paths.size())),
                                           DesignDocument::Change::Bounds);
    if (imported)
        statusBar()->showMessage(tr("%n measured plant(s) added to the templates (squares on the chart)", nullptr,
                                    static_cast<int>(paths.size())), 8000);
    return imported;
}

void QftDesignerWindow::removeMeasuredPlant()
{
    const int row = m_measured->currentRow();
    Design d = design();
    if (row < 0 || row >= static_cast<int>(d.measured.size()))
        return;
    const QString name = QString::fromStdString(d.measured[static_cast<std::size_t>(row)].name);
    d.measured.erase(d.measured.begin() + row);
    m_document->edit(d, tr("Remove measured plant %1").arg(name), DesignDocument::Change::Bounds);
}

} // namespace posicast::ui::qft
