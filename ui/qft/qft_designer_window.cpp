#include "ui/qft/qft_designer_window.hpp"

#include "core/qft/frequency_grid.hpp"
#include "core/io/qft_design_json.hpp"
#include "ui/qft/design_tables.hpp"
#include "ui/qft/nichols_chart.hpp"

#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLegendMarker>
#include <QLineEdit>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QMenu>
#include <QPushButton>
#include <QDoubleSpinBox>
#include <QSpinBox>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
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

constexpr int kDensePointsPerDecade = 50;   // the re-check between design frequencies, as qft check's default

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
        parts << QString::number(x, 'g', 10);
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
    buildUi();
    loadDesignFrom(QStringLiteral("builtin:pendulum"));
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
    templates->setObjectName(QStringLiteral("showTemplates"));
    templates->setToolTip(tr("Show the loops P_i G of every sampled plant at each design frequency."));
    bar->addWidget(templates);
    bar->addSeparator();
    QAction* apply = bar->addAction(tr("Apply to rig"), this, [this] { emit designApplied(design().controller, design().prefilter); });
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
    auto* add = new QPushButton(tr("Add"));
    auto* remove = new QPushButton(tr("Remove"));
    targetRow->addWidget(m_target);
    targetRow->addStretch();
    targetRow->addWidget(m_newElement);
    targetRow->addWidget(add);
    targetRow->addWidget(remove);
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

    // specs
    auto* specPage = new QWidget;
    auto* sl = new QVBoxLayout(specPage);
    auto* specRow = new QHBoxLayout;
    m_newSpec = new QComboBox;
    for (SpecKind k : {SpecKind::RobustStability, SpecKind::OutputDisturbance, SpecKind::InputDisturbance,
                       SpecKind::ControlEffort, SpecKind::Tracking, SpecKind::InputDisturbanceEffort,
                       SpecKind::SensorNoise, SpecKind::WeightedSensitivity})
        m_newSpec->addItem(specKindLabel(k), static_cast<int>(k));
    auto* addSpecButton = new QPushButton(tr("Add"));
    auto* removeSpecButton = new QPushButton(tr("Remove"));
    specRow->addStretch();
    specRow->addWidget(m_newSpec);
    specRow->addWidget(addSpecButton);
    specRow->addWidget(removeSpecButton);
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
    m_phaseStep = new QDoubleSpinBox;
    m_phaseStep->setObjectName(QStringLiteral("phaseStep"));
    m_phaseStep->setRange(0.1, 10.0);
    m_phaseStep->setDecimals(2);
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
    connect(m_parameters, &QTableWidget::itemChanged, this, &QftDesignerWindow::onPlantEdited);
    for (QLineEdit* e : {m_numerator, m_denominator, m_frequencies})
        connect(e, &QLineEdit::editingFinished, this, &QftDesignerWindow::onPlantEdited);
    connect(m_points, &QSpinBox::valueChanged, this, &QftDesignerWindow::onPlantEdited);
    connect(m_interior, &QCheckBox::toggled, this, &QftDesignerWindow::onPlantEdited);
    connect(m_phaseStep, &QDoubleSpinBox::valueChanged, this, &QftDesignerWindow::onPlantEdited);

    // analysis
    m_margins = makeTable({tr("omega [rad/s]"), tr("Quantity"), tr("Worst [dB]"), tr("Limit [dB]"), tr("Margin [dB]"),
                           tr("L0 vs bound [dB]")});
    m_margins->setObjectName(QStringLiteral("marginsTable"));
    m_margins->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_margins->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
    auto makeChart = [](QChart*& chart) {
        chart = new QChart;
        chart->legend()->setAlignment(Qt::AlignBottom);
        auto* view = new QChartView(chart);
        view->setRenderHint(QPainter::Antialiasing);
        return view;
    };
    QChartView* prefilterView = makeChart(m_prefilterChart);
    QChartView* stepView = makeChart(m_stepChart);
    QChartView* sensitivityView = makeChart(m_sensitivityChart);
    m_stepChart->setTitle(tr("Step responses of the family"));

    auto* editors = new QTabWidget;
    editors->addTab(controllerPage, tr("Controller"));
    editors->addTab(specPage, tr("Specifications"));
    editors->addTab(plantPage, tr("Plant"));
    auto* analysis = new QTabWidget;
    analysis->setObjectName(QStringLiteral("analysisTabs"));
    analysis->addTab(m_margins, tr("Margins"));
    analysis->addTab(prefilterView, tr("Prefilter"));
    analysis->addTab(sensitivityView, tr("|S|"));
    analysis->addTab(stepView, tr("Steps"));

    auto* right = new QSplitter(Qt::Vertical);
    right->addWidget(editors);
    right->addWidget(analysis);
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
    statusBar()->addWidget(m_summary);
    statusBar()->addPermanentWidget(m_error, 1);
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
        return m_document->isEmpty() ? m_document->reset(d)
                                     : m_document->edit(d, tr("Open %1").arg(source), DesignDocument::Change::Bounds);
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
    Specification s;
    s.kind = static_cast<SpecKind>(m_newSpec->currentData().toInt());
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
        m_parameters->setItem(row, 1, new QTableWidgetItem(QString::number(p.min, 'g', 8)));
        m_parameters->setItem(row, 2, new QTableWidgetItem(QString::number(p.max, 'g', 8)));
        m_parameters->setItem(row, 3, new QTableWidgetItem(QString::number(p.nominal, 'g', 8)));
    }
    m_numerator->setText(joinExpressions(f.numeratorExpressions()));
    m_denominator->setText(joinExpressions(f.denominatorExpressions()));
    m_numerator->setEnabled(f.isParametric());
    m_denominator->setEnabled(f.isParametric());
    m_frequencies->setText(joinNumbers(design().frequencies));
    m_points->setValue(design().sampling.pointsPerParameter);
    m_interior->setChecked(design().sampling.interior);
    m_phaseStep->setValue(design().phaseStepDeg);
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
    std::vector<std::vector<LoopPoint>> templateLoops;
    for (const FrequencyTemplate& t : designTemplates(design())) {
        const std::complex<double> g = design().controller.atFrequency(t.omegaRadPerSec);
        std::vector<LoopPoint> loops;
        for (const std::complex<double>& p : t.plants)
            loops.push_back({t.omegaRadPerSec, nicholsPhaseDeg(p * g), toDb(std::abs(p * g))});
        templateLoops.push_back(std::move(loops));
    }
    m_chart->setTemplates(templateLoops);
    const Evaluation evaluation = evaluate(design(), kDensePointsPerDecade);
    fillMargins(evaluation);
    updatePrefilterChart(evaluation.dense);
    updateSensitivityChart(evaluation.dense);
    updateStepChart(evaluation.settlingHorizonS());
    m_lastUpdateMs = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
    m_lastUpdateCpuMs = 1000.0 * static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
    m_summary->setText(tr("%1 of %2 plants closed-loop stable (roots) | %3 | update %4 ms")
                           .arg(evaluation.stablePlants)
                           .arg(evaluation.stability.size())
                           .arg(evaluation.pass() ? tr("all specs met") : tr("some specs FAIL"))
                           .arg(m_lastUpdateMs, 0, 'f', 1));
}

void QftDesignerWindow::fillMargins(const Evaluation& evaluation)
{
    // the worst dense-grid point of each (spec, quantity) follows the design-frequency rows
    const std::vector<CheckRow>& rows = evaluation.atDesignFrequencies;
    const std::vector<CheckRow>& worst = evaluation.denseWorst;
    // Items are reused and the columns sized once per shape change: a visible table that resizes to its
    // contents on every new item takes hundreds of milliseconds here.
    const int rowCount = static_cast<int>(rows.size() + worst.size());
    const bool reshaped = m_margins->rowCount() != rowCount;
    m_margins->setUpdatesEnabled(false);
    m_margins->setRowCount(rowCount);
    int row = 0;
    auto put = [&](const CheckRow& r, const QString& omegaText, const QString& boundText) {
        const QColor background = r.pass() ? QColor(220, 245, 220) : QColor(255, 215, 215);
        const QString cells[] = {omegaText, quantityLabel(r.quantity), dbText(r.worstDb), dbText(r.limitDb),
                                 dbText(r.marginDb), boundText};
        for (int col = 0; col < 6; ++col) {
            QTableWidgetItem* item = m_margins->item(row, col);
            if (!item) {
                item = new QTableWidgetItem;
                m_margins->setItem(row, col, item);
            }
            item->setText(cells[col]);
            item->setBackground(background);
        }
        ++row;
    };
    for (const CheckRow& r : rows) {
        const BoundMargin* m = evaluation.boundMarginOf(r);
        put(r, QString::number(r.omegaRadPerSec), m ? dbText(m->marginDb) : QString());
    }
    for (const CheckRow& r : worst)
        put(r, tr("dense: %1").arg(r.omegaRadPerSec, 0, 'g', 4), QString());
    if (reshaped)
        m_margins->resizeColumnsToContents();
    m_margins->setUpdatesEnabled(true);
}

void QftDesignerWindow::updatePrefilterChart(const std::vector<CheckRow>& dense)
{
    if (m_prefilterSeries.empty()) {  // alpha, beta, min and max of |F T_i|, made once
        const QString names[] = {tr("alpha"), tr("beta"), tr("min |F T_i|"), tr("max |F T_i|")};
        const QPen pens[] = {QPen(QColor(200, 0, 0), 2, Qt::DashLine), QPen(QColor(200, 0, 0), 2, Qt::DotLine),
                             QPen(QColor(0, 80, 200), 2), QPen(QColor(0, 150, 220), 2)};
        auto* x = new QLogValueAxis;
        x->setTitleText(tr("omega [rad/s]"));
        x->setLabelFormat(QStringLiteral("%g"));
        auto* y = new QValueAxis;
        y->setTitleText(tr("magnitude [dB]"));
        m_prefilterChart->addAxis(x, Qt::AlignBottom);
        m_prefilterChart->addAxis(y, Qt::AlignLeft);
        for (int i = 0; i < 4; ++i) {
            auto* series = new QLineSeries;
            series->setName(names[i]);
            series->setPen(pens[i]);
            m_prefilterChart->addSeries(series);
            series->attachAxis(x);
            series->attachAxis(y);
            m_prefilterSeries.push_back(series);
        }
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
    for (int i = 0; i < 4; ++i)
        m_prefilterSeries[static_cast<std::size_t>(i)]->replace(points[i]);
    if (!points[0].isEmpty()) {
        m_prefilterChart->axes(Qt::Horizontal).front()->setRange(points[0].front().x(), points[0].back().x());
        auto* y = qobject_cast<QValueAxis*>(m_prefilterChart->axes(Qt::Vertical).front());
        y->setRange(std::floor(std::max(lowest, -80.0) / 10.0) * 10.0, 10.0);
        y->applyNiceNumbers();
    }
    m_prefilterChart->setTitle(points[0].isEmpty() ? tr("Prefilter fit: the design has no tracking spec")
                                                   : tr("Prefilter fit: |F T_i| over the family against alpha and beta"));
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
        auto* x = new QLogValueAxis;
        x->setTitleText(tr("omega [rad/s]"));
        x->setLabelFormat(QStringLiteral("%g"));
        auto* y = new QValueAxis;
        y->setTitleText(tr("magnitude [dB]"));
        m_sensitivityChart->addAxis(x, Qt::AlignBottom);
        m_sensitivityChart->addAxis(y, Qt::AlignLeft);
        const QString names[] = {tr("max |S_i|"), tr("output-disturbance limit")};
        const QPen pens[] = {QPen(QColor(0, 80, 200), 2), QPen(QColor(200, 0, 0), 2, Qt::DashLine)};
        for (int i = 0; i < 2; ++i) {
            auto* series = new QLineSeries;
            series->setName(names[i]);
            series->setPen(pens[i]);
            m_sensitivityChart->addSeries(series);
            series->attachAxis(x);
            series->attachAxis(y);
            m_sensitivitySeries.push_back(series);
        }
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
    m_sensitivitySeries[0]->replace(worst);
    m_sensitivitySeries[1]->replace(limit);
    if (!worst.isEmpty()) {
        m_sensitivityChart->axes(Qt::Horizontal).front()->setRange(worst.front().x(), std::max(worst.back().x(), worst.front().x() * 1.01));
        auto* y = qobject_cast<QValueAxis*>(m_sensitivityChart->axes(Qt::Vertical).front());
        y->setRange(std::max(low, -80.0), high + 3.0);
        y->applyNiceNumbers();
    }
}

void QftDesignerWindow::updateStepChart(double durationS)
{
    FamilyStepResponses steps;
    try {
        steps = familyStepResponses(design(), durationS, 600);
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
        x->setTitleText(tr("time [s]"));
        auto* y = new QValueAxis;
        y->setTitleText(tr("output y (unit step)"));
        m_stepChart->addAxis(x, Qt::AlignBottom);
        m_stepChart->addAxis(y, Qt::AlignLeft);
        for (std::size_t i = 0; i < count; ++i) {
            auto* series = new QLineSeries;
            const bool family = i < steps.outputs.size();
            series->setName(family ? tr("family") : (i == steps.outputs.size() ? tr("alpha") : tr("beta")));
            series->setPen(family ? QPen(QColor(0, 90, 200, 140), 1.2)
                                  : QPen(QColor(200, 0, 0), 2, i == steps.outputs.size() ? Qt::DashLine : Qt::DotLine));
            m_stepChart->addSeries(series);
            series->attachAxis(x);
            series->attachAxis(y);
            if (family && i > 0)  // one legend entry for the whole family
                m_stepChart->legend()->markers(series).front()->setVisible(false);
            m_stepSeries.push_back(series);
        }
    }
    double top = 1.2;
    auto fill = [&](QLineSeries* series, const std::vector<double>& v) {
        QList<QPointF> points;
        points.reserve(static_cast<qsizetype>(v.size()));
        for (std::size_t k = 0; k < v.size(); ++k) {
            // an unstable member diverges: keep its curve on the chart at +-5 (NaN counts as above)
            const double value = std::isnan(v[k]) ? 5.0 : std::clamp(v[k], -5.0, 5.0);
            points.append(QPointF(steps.timeS[k], value));
            top = std::max(top, std::min(v[k], 5.0) * 1.05);
        }
        series->replace(points);
    };
    for (std::size_t i = 0; i < steps.outputs.size(); ++i)
        fill(m_stepSeries[i], steps.outputs[i]);
    if (bounds) {
        fill(m_stepSeries[steps.outputs.size()], steps.alpha);
        fill(m_stepSeries[steps.outputs.size() + 1], steps.beta);
    }
    m_stepChart->axes(Qt::Horizontal).front()->setRange(0.0, steps.timeS.back());
    auto* y = qobject_cast<QValueAxis*>(m_stepChart->axes(Qt::Vertical).front());
    y->setRange(-0.05, top);
    y->applyNiceNumbers();
}

} // namespace posicast::ui::qft
