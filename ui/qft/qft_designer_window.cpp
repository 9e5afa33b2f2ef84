#include "ui/qft/qft_designer_window.hpp"

#include "core/qft/frequency_grid.hpp"
#include "ui/qft/design_json.hpp"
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
#include <QSpinBox>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableWidget>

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

enum ElementColumn { ColKind, ColGain, ColOmega, ColOmega2, ColZeta, ColZeta2, ElementColumns };
enum SpecColumn { SpecColKind, SpecColLimit, SpecColFrom, SpecColTo, SpecColumns };

QString elementLabel(ElementKind kind)
{
    switch (kind) {
    case ElementKind::Gain: return QftDesignerWindow::tr("gain");
    case ElementKind::Integrator: return QftDesignerWindow::tr("integrator 1/s");
    case ElementKind::RealPole: return QftDesignerWindow::tr("real pole");
    case ElementKind::RealZero: return QftDesignerWindow::tr("real zero");
    case ElementKind::ComplexPole: return QftDesignerWindow::tr("complex pole pair");
    case ElementKind::ComplexZero: return QftDesignerWindow::tr("complex zero pair");
    case ElementKind::LeadLag: return QftDesignerWindow::tr("lead/lag");
    case ElementKind::Notch: return QftDesignerWindow::tr("notch");
    }
    return {};
}

QString specLabel(SpecKind kind)
{
    switch (kind) {
    case SpecKind::RobustStability: return QftDesignerWindow::tr("robust stability |T|");
    case SpecKind::OutputDisturbance: return QftDesignerWindow::tr("output disturbance |1/(1+L)|");
    case SpecKind::InputDisturbance: return QftDesignerWindow::tr("input disturbance |P/(1+L)|");
    case SpecKind::Tracking: return QftDesignerWindow::tr("tracking alpha..beta");
    case SpecKind::ControlEffort: return QftDesignerWindow::tr("control effort |G/(1+L)|");
    }
    return {};
}

QString quantityLabel(CheckQuantity q)
{
    switch (q) {
    case CheckQuantity::RobustStability: return QftDesignerWindow::tr("|T| max");
    case CheckQuantity::OutputDisturbance: return QftDesignerWindow::tr("|y/dO| max");
    case CheckQuantity::InputDisturbance: return QftDesignerWindow::tr("|y/dI| max");
    case CheckQuantity::TrackingSpread: return QftDesignerWindow::tr("tracking spread");
    case CheckQuantity::PrefilterBand: return QftDesignerWindow::tr("F T in [alpha, beta]");
    case CheckQuantity::ControlEffort: return QftDesignerWindow::tr("|G/(1+L)| max");
    }
    return {};
}

// Which element fields a kind has, by column.
bool hasField(ElementKind kind, int column)
{
    switch (column) {
    case ColGain: return kind == ElementKind::Gain;
    case ColOmega: return kind != ElementKind::Gain && kind != ElementKind::Integrator;
    case ColOmega2: return kind == ElementKind::LeadLag;
    case ColZeta:
        return kind == ElementKind::ComplexPole || kind == ElementKind::ComplexZero || kind == ElementKind::Notch;
    case ColZeta2: return kind == ElementKind::Notch;
    }
    return false;
}

double& field(Element& e, int column)
{
    switch (column) {
    case ColGain: return e.gain;
    case ColOmega2: return e.omega2;
    case ColZeta: return e.zeta;
    case ColZeta2: return e.zeta2;
    default: return e.omega;
    }
}

QString dbText(double v)
{
    if (std::isinf(v))
        return v > 0 ? QStringLiteral("+inf") : QStringLiteral("-inf");
    return QString::number(v, 'f', 2);
}

// A transfer function as typed in the spec table: descending coefficients, "numerator / denominator",
// e.g. "24.75 / 1 10 25" for 24.75/(s^2 + 10 s + 25).
QString rationalText(const Rational& r)
{
    const auto join = [](const std::vector<double>& c) {
        QStringList parts;
        for (double x : c)
            parts << QString::number(x, 'g', 8);
        return parts.join(QLatin1Char(' '));
    };
    return join(descending(r.numerator())) + QStringLiteral(" / ") + join(descending(r.denominator()));
}

// Parses rationalText's form; on failure returns nullopt and says why in error.
std::optional<Rational> parseRational(const QString& text, QString& error)
{
    const QStringList halves = text.split(QLatin1Char('/'));
    if (halves.size() != 2) {
        error = QftDesignerWindow::tr("'%1' is not 'numerator / denominator'").arg(text.trimmed());
        return std::nullopt;
    }
    std::vector<double> coefficients[2];
    for (int i = 0; i < 2; ++i)
        for (const QString& word : halves[i].split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
            bool ok = false;
            const double c = word.toDouble(&ok);
            if (!ok || !std::isfinite(c)) {
                error = QftDesignerWindow::tr("'%1' is not a number").arg(word);
                return std::nullopt;
            }
            coefficients[i].push_back(c);
        }
    try {
        return Rational::fromDescending(coefficients[0], coefficients[1]);
    } catch (const std::invalid_argument& e) {
        error = QString::fromUtf8(e.what());
        return std::nullopt;
    }
}

QTableWidgetItem* readOnly(const QString& text)
{
    auto* item = new QTableWidgetItem(text);
    item->setFlags(item->flags() & ~Qt::ItemIsEditable);
    return item;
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
    QAction* undoAction = bar->addAction(tr("Undo"), this, &QftDesignerWindow::undo);
    undoAction->setShortcut(QKeySequence::Undo);
    QAction* redoAction = bar->addAction(tr("Redo"), this, &QftDesignerWindow::redo);
    redoAction->setShortcut(QKeySequence::Redo);
    bar->addSeparator();
    auto* mCircles = new QCheckBox(tr("|T| contours"));
    mCircles->setObjectName(QStringLiteral("showContours"));
    bar->addWidget(mCircles);
    auto* templates = new QCheckBox(tr("Templates"));
    templates->setObjectName(QStringLiteral("showTemplates"));
    templates->setToolTip(tr("Show the loops P_i G of every sampled plant at each design frequency."));
    bar->addWidget(templates);
    bar->addSeparator();
    QAction* apply = bar->addAction(tr("Apply to rig"), this, [this] { emit designApplied(m_design.controller, m_design.prefilter); });
    apply->setObjectName(QStringLiteral("actionApplyDesign"));
    apply->setToolTip(tr("Send G and F to the running rig (taking effect at a tick boundary)."));

    m_chart = new NicholsChart;
    connect(mCircles, &QCheckBox::toggled, m_chart, &NicholsChart::setShowMCircles);
    connect(templates, &QCheckBox::toggled, m_chart, &NicholsChart::setShowTemplates);
    connect(m_chart, &NicholsChart::dragged, this, &QftDesignerWindow::onChartDragged);
    connect(m_chart, &NicholsChart::dragFinished, this, [this] { m_dragRemembered = false; });
    connect(m_chart, &NicholsChart::elementMenuRequested, this, [this](QPoint at, double omega) {
        QMenu menu;
        for (ElementKind k : {ElementKind::RealPole, ElementKind::RealZero, ElementKind::ComplexPole,
                              ElementKind::ComplexZero, ElementKind::LeadLag, ElementKind::Notch, ElementKind::Integrator})
            menu.addAction(tr("Add %1 at %2 rad/s").arg(elementLabel(k)).arg(omega, 0, 'g', 3),
                           this, [this, k, omega] { addElementAt(k, omega); });
        const int row = m_elements->currentRow();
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
        m_newElement->addItem(elementLabel(k), static_cast<int>(k));
    auto* add = new QPushButton(tr("Add"));
    auto* remove = new QPushButton(tr("Remove"));
    targetRow->addWidget(m_target);
    targetRow->addStretch();
    targetRow->addWidget(m_newElement);
    targetRow->addWidget(add);
    targetRow->addWidget(remove);
    cl->addLayout(targetRow);
    m_elements = makeTable({tr("Element"), tr("k"), tr("omega [rad/s]"), tr("omega2 [rad/s]"), tr("zeta"), tr("zeta2")});
    m_elements->setObjectName(QStringLiteral("elementsTable"));
    m_elements->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_elements->setSelectionMode(QAbstractItemView::SingleSelection);
    cl->addWidget(m_elements);
    connect(m_target, &QComboBox::currentIndexChanged, this, &QftDesignerWindow::fillElementTable);
    connect(add, &QPushButton::clicked, this, &QftDesignerWindow::addElement);
    connect(remove, &QPushButton::clicked, this, &QftDesignerWindow::removeElement);
    connect(m_elements, &QTableWidget::itemChanged, this, &QftDesignerWindow::onElementEdited);

    // specs
    auto* specPage = new QWidget;
    auto* sl = new QVBoxLayout(specPage);
    auto* specRow = new QHBoxLayout;
    m_newSpec = new QComboBox;
    for (SpecKind k : {SpecKind::RobustStability, SpecKind::OutputDisturbance, SpecKind::InputDisturbance,
                       SpecKind::ControlEffort, SpecKind::Tracking})
        m_newSpec->addItem(specLabel(k), static_cast<int>(k));
    auto* addSpecButton = new QPushButton(tr("Add"));
    auto* removeSpecButton = new QPushButton(tr("Remove"));
    specRow->addStretch();
    specRow->addWidget(m_newSpec);
    specRow->addWidget(addSpecButton);
    specRow->addWidget(removeSpecButton);
    sl->addLayout(specRow);
    m_specs = makeTable({tr("Specification"), tr("Limit [dB]"), tr("From [rad/s]"), tr("To [rad/s]")});
    m_specs->setObjectName(QStringLiteral("specsTable"));
    m_specs->setSelectionBehavior(QAbstractItemView::SelectRows);
    sl->addWidget(m_specs);
    connect(m_specs, &QTableWidget::itemChanged, this, &QftDesignerWindow::onSpecEdited);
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
    form->addRow(tr("Numerator (descending powers of s)"), m_numerator);
    form->addRow(tr("Denominator (descending powers of s)"), m_denominator);
    form->addRow(tr("Design frequencies [rad/s]"), m_frequencies);
    form->addRow(tr("Samples per parameter"), m_points);
    form->addRow(QString(), m_interior);
    pl->addLayout(form);
    connect(m_parameters, &QTableWidget::itemChanged, this, &QftDesignerWindow::onPlantEdited);
    for (QLineEdit* e : {m_numerator, m_denominator, m_frequencies})
        connect(e, &QLineEdit::editingFinished, this, &QftDesignerWindow::onPlantEdited);
    connect(m_points, &QSpinBox::valueChanged, this, &QftDesignerWindow::onPlantEdited);
    connect(m_interior, &QCheckBox::toggled, this, &QftDesignerWindow::onPlantEdited);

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
    try {
        design.validate();
    } catch (const std::invalid_argument& e) {
        showError(QString::fromStdString(e.what()));
        return false;
    }
    m_design = design;
    m_error->clear();
    fillElementTable();
    fillSpecTable();
    fillPlantEditor();
    recomputeBounds();
    return true;
}

bool QftDesignerWindow::loadDesignFrom(const QString& source)
{
    try {
        const Design d = loadDesign(source);
        if (!m_design.frequencies.empty())
            remember();
        return setDesign(d);
    } catch (const std::invalid_argument& e) {
        showError(QString::fromStdString(e.what()));
        return false;
    }
}

bool QftDesignerWindow::saveDesignTo(const QString& path)
{
    try {
        saveDesign(m_design, path);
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

void QftDesignerWindow::remember()
{
    m_undo.push_back(m_design);
    if (m_undo.size() > 200)
        m_undo.erase(m_undo.begin());
    m_redo.clear();
}

void QftDesignerWindow::undo()
{
    if (m_undo.empty())
        return;
    m_redo.push_back(m_design);
    const Design previous = m_undo.back();
    m_undo.pop_back();
    setDesign(previous);
}

void QftDesignerWindow::redo()
{
    if (m_redo.empty())
        return;
    m_undo.push_back(m_design);
    const Design next = m_redo.back();
    m_redo.pop_back();
    setDesign(next);
}

bool QftDesignerWindow::tryEdit(const Design& edited, bool boundsChange)
{
    try {
        edited.validate();
    } catch (const std::invalid_argument& e) {
        showError(QString::fromStdString(e.what()));
        return false;
    }
    if (!m_dragRemembered)
        remember();
    m_design = edited;
    m_error->clear();
    if (boundsChange)
        recomputeBounds();
    else
        recomputeLoop();
    return true;
}

void QftDesignerWindow::showError(const QString& message)
{
    m_error->setText(message);
}

Controller& QftDesignerWindow::editedController(Design& d) const
{
    return m_target->currentIndex() == 1 ? d.prefilter : d.controller;
}

void QftDesignerWindow::fillElementTable()
{
    m_filling = true;
    const auto& elements = m_target->currentIndex() == 1 ? m_design.prefilter.elements() : m_design.controller.elements();
    m_elements->setRowCount(static_cast<int>(elements.size()));
    for (int row = 0; row < static_cast<int>(elements.size()); ++row) {
        Element e = elements[static_cast<std::size_t>(row)];
        m_elements->setItem(row, ColKind, readOnly(elementLabel(e.kind)));
        for (int col = ColGain; col < ElementColumns; ++col) {
            if (hasField(e.kind, col))
                m_elements->setItem(row, col, new QTableWidgetItem(QString::number(field(e, col), 'g', 8)));
            else
                m_elements->setItem(row, col, readOnly(QString()));
        }
    }
    m_filling = false;
}

void QftDesignerWindow::onElementEdited(QTableWidgetItem* item)
{
    if (m_filling)
        return;
    Design d = m_design;
    auto& elements = editedController(d).elements();
    const auto row = static_cast<std::size_t>(item->row());
    if (row >= elements.size() || !hasField(elements[row].kind, item->column()))
        return;
    bool ok = false;
    const double value = item->text().trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(value)) {
        showError(tr("'%1' is not a number").arg(item->text()));
        fillElementTable();
        return;
    }
    field(elements[row], item->column()) = value;
    if (!tryEdit(d, false))
        fillElementTable();
}

void QftDesignerWindow::addElement()
{
    const double omega = m_design.frequencies.empty() ? 1.0 : m_design.frequencies[m_design.frequencies.size() / 2];
    addElementTo(m_target->currentIndex(), static_cast<ElementKind>(m_newElement->currentData().toInt()), omega);
}

void QftDesignerWindow::addElementAt(ElementKind kind, double omegaRadPerSec)
{
    m_target->setCurrentIndex(0);  // the chart shapes G
    addElementTo(0, kind, omegaRadPerSec);
}

void QftDesignerWindow::addElementTo(int target, ElementKind kind, double omegaRadPerSec)
{
    Design d = m_design;
    Element e;
    e.kind = kind;
    e.omega = omegaRadPerSec;
    e.omega2 = 10.0 * omegaRadPerSec;  // a lead/lag starts as a decade of lead
    (target == 1 ? d.prefilter : d.controller).elements().push_back(e);
    if (tryEdit(d, false)) {
        fillElementTable();
        m_elements->selectRow(m_elements->rowCount() - 1);
    }
}

void QftDesignerWindow::removeElement()
{
    const int row = m_elements->currentRow();
    Design d = m_design;
    auto& elements = editedController(d).elements();
    if (row < 0 || row >= static_cast<int>(elements.size()))
        return;
    elements.erase(elements.begin() + row);
    if (tryEdit(d, false))
        fillElementTable();
}

void QftDesignerWindow::onChartDragged(double deltaDb, double deltaPhaseDeg)
{
    Design d = m_design;
    Controller& g = d.controller;  // the chart shapes L0 = P0 G
    const int row = m_target->currentIndex() == 0 ? m_elements->currentRow() : -1;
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
    if (tryEdit(d, false)) {
        m_dragRemembered = true;
        if (m_target->currentIndex() == 0)
            fillElementTable();
        if (row >= 0)
            m_elements->selectRow(row);
    }
}

void QftDesignerWindow::fillSpecTable()
{
    m_filling = true;
    m_specs->setRowCount(static_cast<int>(m_design.specs.size()));
    for (int row = 0; row < static_cast<int>(m_design.specs.size()); ++row) {
        const Specification& s = m_design.specs[static_cast<std::size_t>(row)];
        m_specs->setItem(row, SpecColKind, readOnly(specLabel(s.kind)));
        if (s.kind == SpecKind::Tracking) {
            auto* item = new QTableWidgetItem(rationalText(s.alpha) + QStringLiteral(" ; ") + rationalText(s.beta));
            item->setToolTip(tr("alpha(s) ; beta(s), each as 'numerator / denominator' in descending powers of s"));
            m_specs->setItem(row, SpecColLimit, item);
        } else if (s.weight) {
            auto* item = new QTableWidgetItem(rationalText(*s.weight));
            item->setToolTip(tr("W(s) as 'numerator / denominator' in descending powers of s"));
            m_specs->setItem(row, SpecColLimit, item);
        } else
            m_specs->setItem(row, SpecColLimit, new QTableWidgetItem(QString::number(toDb(s.limit), 'g', 6)));
        m_specs->setItem(row, SpecColFrom, new QTableWidgetItem(QString::number(s.fromRadPerSec, 'g', 6)));
        m_specs->setItem(row, SpecColTo, new QTableWidgetItem(QString::number(s.toRadPerSec, 'g', 6)));
    }
    m_filling = false;
}

void QftDesignerWindow::onSpecEdited(QTableWidgetItem* item)
{
    if (m_filling)
        return;
    Design d = m_design;
    const auto row = static_cast<std::size_t>(item->row());
    if (row >= d.specs.size())
        return;
    Specification& s = d.specs[row];
    if (item->column() == SpecColLimit && (s.kind == SpecKind::Tracking || s.weight)) {
        // Transfer functions: alpha ; beta for tracking, W for a weighted limit.
        const QStringList parts = item->text().split(QLatin1Char(';'));
        QString error;
        std::optional<Rational> first = parseRational(parts.value(0), error);
        std::optional<Rational> second;
        if (first && s.kind == SpecKind::Tracking) {
            if (parts.size() != 2)
                error = tr("a tracking spec needs 'alpha ; beta'");
            else
                second = parseRational(parts[1], error);
        }
        if (!error.isEmpty()) {
            showError(error);
            fillSpecTable();
            return;
        }
        if (s.kind == SpecKind::Tracking) {
            s.alpha = *first;
            s.beta = *second;
        } else {
            s.weight = *first;
        }
        if (!tryEdit(d, true))
            fillSpecTable();
        return;
    }
    bool ok = false;
    const double value = item->text().trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(value)) {
        showError(tr("'%1' is not a number").arg(item->text()));
        fillSpecTable();
        return;
    }
    if (item->column() == SpecColLimit)
        s.limit = fromDb(value);
    else if (item->column() == SpecColFrom)
        s.fromRadPerSec = value;
    else if (item->column() == SpecColTo)
        s.toRadPerSec = value;
    if (!tryEdit(d, true))
        fillSpecTable();
}

void QftDesignerWindow::addSpec()
{
    Design d = m_design;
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
    if (tryEdit(d, true))
        fillSpecTable();
}

void QftDesignerWindow::removeSpec()
{
    const int row = m_specs->currentRow();
    Design d = m_design;
    if (row < 0 || row >= static_cast<int>(d.specs.size()))
        return;
    d.specs.erase(d.specs.begin() + row);
    if (tryEdit(d, true))
        fillSpecTable();
}

void QftDesignerWindow::fillPlantEditor()
{
    m_filling = true;
    const PlantFamily& f = m_design.plant;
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
    m_frequencies->setText(joinNumbers(m_design.frequencies));
    m_points->setValue(m_design.sampling.pointsPerParameter);
    m_interior->setChecked(m_design.sampling.interior);
    m_filling = false;
}

void QftDesignerWindow::onPlantEdited()
{
    if (m_filling)
        return;
    Design d = m_design;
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
    tryEdit(d, true);
}

void QftDesignerWindow::recomputeBounds()
{
    try {
        m_bounds = computeBounds(m_design);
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
    const double from = m_design.frequencies.front() / 10.0, to = m_design.frequencies.back() * 10.0;
    m_chart->setLoop(nominalLoop(m_design, logGridPerDecade(from, to, 100)), nominalLoop(m_design, m_design.frequencies));
    std::vector<std::vector<LoopPoint>> templateLoops;
    for (const FrequencyTemplate& t : designTemplates(m_design)) {
        const std::complex<double> g = m_design.controller.atFrequency(t.omegaRadPerSec);
        std::vector<LoopPoint> loops;
        for (const std::complex<double>& p : t.plants)
            loops.push_back({t.omegaRadPerSec, nicholsPhaseDeg(p * g), toDb(std::abs(p * g))});
        templateLoops.push_back(std::move(loops));
    }
    m_chart->setTemplates(templateLoops);
    const auto rows = familyCheck(m_design, m_design.frequencies);
    const auto margins = boundMargins(m_design);
    const auto dense = denseFamilyCheck(m_design, 50);
    fillMargins(rows, margins, dense);
    updatePrefilterChart(dense);
    updateSensitivityChart(dense);
    const auto stability = closedLoopStability(m_design);
    // long enough for the slowest closed-loop pole of the family to settle (about 8 time constants)
    double slowest = std::numeric_limits<double>::infinity();
    for (const auto& s : stability)
        for (const auto& pole : s.poles)
            if (std::abs(pole.real()) > 1e-9)
                slowest = std::min(slowest, std::abs(pole.real()));
    updateStepChart(std::isfinite(slowest) ? std::clamp(8.0 / slowest, 0.01, 1000.0) : 10.0);
    std::size_t stable = 0;
    for (const auto& s : stability)
        stable += s.stable ? 1 : 0;
    bool pass = stable == stability.size();
    for (const auto& r : rows)
        pass = pass && r.pass();
    for (const auto& r : dense)
        pass = pass && r.pass();
    m_lastUpdateMs = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
    m_lastUpdateCpuMs = 1000.0 * static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
    m_summary->setText(tr("%1 of %2 plants closed-loop stable (roots) | %3 | update %4 ms")
                           .arg(stable)
                           .arg(stability.size())
                           .arg(pass ? tr("all specs met") : tr("some specs FAIL"))
                           .arg(m_lastUpdateMs, 0, 'f', 1));
}

void QftDesignerWindow::fillMargins(const std::vector<CheckRow>& rows, const std::vector<BoundMargin>& margins,
                                    const std::vector<CheckRow>& dense)
{
    // the worst dense-grid point of each (spec, quantity) follows the design-frequency rows
    std::vector<CheckRow> worst;
    for (const CheckRow& r : dense) {
        auto it = std::find_if(worst.begin(), worst.end(), [&](const CheckRow& w) { return w.spec == r.spec && w.quantity == r.quantity; });
        if (it == worst.end())
            worst.push_back(r);
        else if (r.marginDb < it->marginDb)
            *it = r;
    }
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
        QString bound;
        for (const BoundMargin& m : margins)
            if (m.spec == r.spec && m.omegaRadPerSec == r.omegaRadPerSec && r.quantity != CheckQuantity::PrefilterBand)
                bound = dbText(m.marginDb);
        put(r, QString::number(r.omegaRadPerSec), bound);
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
    Design probe = m_design;
    Specification s;
    s.kind = SpecKind::OutputDisturbance;
    s.fromRadPerSec = m_design.frequencies.front();
    s.toRadPerSec = std::max(m_design.frequencies.back(), s.fromRadPerSec);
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
    for (const CheckRow& r : denseFamilyCheck(probe, 50)) {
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
        steps = familyStepResponses(m_design, durationS, 600);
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
