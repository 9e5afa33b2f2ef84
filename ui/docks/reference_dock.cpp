#include "ui/docks/reference_dock.hpp"

#include "ui/form_fields.hpp"
#include "ui/workbench/locale_number.hpp"

#include <QComboBox>
#include <QDial>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QStackedWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace posicast::ui {

namespace {
constexpr int kKnobSteps = 1000;       // knob resolution over its range
constexpr int kProgramEditsMs = 400;   // edits within this are one program change
constexpr double kProgramStartS = 1.0; // programs begin this long after the start or change
constexpr int kExcitationPage = 4;     // the page the three excitations share

bool isExcitation(ReferenceProgramChoice::Kind kind)
{
    using K = ReferenceProgramChoice::Kind;
    return kind == K::Sweep || kind == K::Multisine || kind == K::Pulses;
}
} // namespace

engine::ReferenceProgram ReferenceProgramChoice::toReferenceProgram(double initial) const
{
    using P = engine::ReferenceProgram::Kind;
    engine::ReferenceProgram r;
    r.initial = initial;
    switch (kind) {
    case Kind::Knob: r.kind = P::Knob; break;
    case Kind::Steps:
        // 0, +s, 0, -s, and again, for as long as the run lasts.
        r.kind = P::Steps;
        r.startS = kProgramStartS;
        r.intervalS = intervalS;
        r.levels = {stepSize, 0.0, -stepSize, 0.0};
        r.repeat = true;
        break;
    case Kind::SquareWave:
        r.kind = P::SquareWave;
        r.startS = kProgramStartS;
        // 0 <-> A, or -A <-> +A: the wave is offset + amplitude for the first half period, then offset.
        r.offset = symmetric ? -amplitude : 0.0;
        r.amplitude = symmetric ? 2.0 * amplitude : amplitude;
        r.periodS = periodS;
        break;
    case Kind::SetPoints:
        r.kind = P::SetPoints;
        r.setPoints = setPoints;
        break;
    case Kind::Sweep:
    case Kind::Multisine:
    case Kind::Pulses: {
        ident::ExcitationSettings e = excitation;
        e.kind = kind == Kind::Sweep       ? ident::ExcitationKind::Sweep
                 : kind == Kind::Multisine ? ident::ExcitationKind::Multisine
                                           : ident::ExcitationKind::Pulses;
        e.offset = initial;
        r = engine::excitationProgram(e);
        r.startS = kProgramStartS;
        break;
    }
    }
    return r;
}

ReferenceDock::ReferenceDock(QWidget* parent) : QDockWidget(tr("Reference"), parent)
{
    setObjectName(QStringLiteral("referenceDock"));
    auto* body = new QWidget(this);

    m_knob = new QDial(body);
    m_knob->setObjectName(QStringLiteral("referenceKnob"));
    m_knob->setRange(0, kKnobSteps);
    m_knob->setSingleStep(5);
    m_knob->setPageStep(50);
    m_knob->setNotchesVisible(true);
    m_knob->setNotchTarget(8.0);
    m_knob->setWrapping(false);
    m_knob->setMinimumSize(90, 90);
    m_knob->setAccessibleName(tr("Reference knob"));
    m_knob->setToolTip(tr("The operator's potentiometer: turning it sets the reference at once "
                          "(arrow keys and Page Up/Down when it has focus)."));
    m_knobValue = new QLabel(body);
    m_knobValue->setAlignment(Qt::AlignCenter);
    QFont big = m_knobValue->font();
    big.setPointSizeF(big.pointSizeF() * 1.3);
    m_knobValue->setFont(big);
    connect(m_knob, &QDial::valueChanged, this, [this](int) {
        updateKnobLabel();
        if (!m_silent)
            emit referenceSet(knobValue());
    });

    m_stepSize = quantitySpinBox(body, 0.001, 10.0, 3);   // its suffix and top are the rig's (setRange)
    m_stepSize->setObjectName(QStringLiteral("referenceStepSize"));
    m_stepSize->setValue(0.5);
    auto* stepUp = new QPushButton(tr("Step &+"), body);
    stepUp->setObjectName(QStringLiteral("referenceStepUp"));
    auto* stepDown = new QPushButton(tr("Step &−"), body);
    stepDown->setObjectName(QStringLiteral("referenceStepDown"));
    auto* zero = new QPushButton(tr("Zero"), body);
    connect(stepUp, &QPushButton::clicked, this, [this] { setKnobValue(knobValue() + m_stepSize->value()); emit referenceSet(knobValue()); });
    connect(stepDown, &QPushButton::clicked, this, [this] { setKnobValue(knobValue() - m_stepSize->value()); emit referenceSet(knobValue()); });
    connect(zero, &QPushButton::clicked, this, [this] { setKnobValue(0.0); emit referenceSet(knobValue()); });

    m_program = new QComboBox(body);
    m_program->setObjectName(QStringLiteral("referenceProgram"));
    m_program->addItem(tr("Knob only"), static_cast<int>(ReferenceProgramChoice::Kind::Knob));
    m_program->addItem(tr("Steps"), static_cast<int>(ReferenceProgramChoice::Kind::Steps));
    m_program->addItem(tr("Square wave"), static_cast<int>(ReferenceProgramChoice::Kind::SquareWave));
    m_program->addItem(tr("Set points"), static_cast<int>(ReferenceProgramChoice::Kind::SetPoints));
    m_program->addItem(tr("Sine sweep"), static_cast<int>(ReferenceProgramChoice::Kind::Sweep));
    m_program->addItem(tr("Multisine"), static_cast<int>(ReferenceProgramChoice::Kind::Multisine));
    m_program->addItem(tr("Pulse train"), static_cast<int>(ReferenceProgramChoice::Kind::Pulses));
    m_program->setToolTip(tr("What drives the reference; changed during a run it takes over from the next tick, "
                             "from the r then commanded. The knob takes over when moved. The sine sweep, "
                             "multisine and pulse train excite the rig for identification."));
    m_programPages = new QStackedWidget(body);
    auto page = [this](QFormLayout*& form) {
        auto* w = new QWidget(m_programPages);
        form = new QFormLayout(w);
        form->setContentsMargins(0, 0, 0, 0);
        m_programPages->addWidget(w);
    };
    auto seconds = [body](double value, double max) {
        QDoubleSpinBox* s = quantitySpinBox(body, 0.1, max, 1, tr(" s"));
        s->setValue(value);
        return s;
    };
    QFormLayout* form = nullptr;
    page(form);
    form->addRow(new QLabel(tr("The knob and the step buttons set the reference."), body));
    page(form);
    m_stepsInterval = seconds(4.0, 120.0);
    form->addRow(tr("Every:"), m_stepsInterval);
    form->addRow(new QLabel(tr("Levels 0, +step, 0, −step, … (step size above)"), body));
    page(form);
    m_squareAmplitude = quantitySpinBox(body, 0.001, 10.0, 3);
    m_squareAmplitude->setValue(0.5);
    m_squarePeriod = seconds(8.0, 120.0);
    m_squareShape = new QComboBox(body);
    m_squareShape->setObjectName(QStringLiteral("referenceSquareShape"));
    m_squareShape->addItem(tr("0 ↔ A"), false);
    m_squareShape->addItem(tr("−A ↔ +A"), true);
    form->addRow(tr("Levels:"), m_squareShape);
    form->addRow(tr("Amplitude:"), m_squareAmplitude);
    form->addRow(tr("Period:"), m_squarePeriod);
    page(form);
    m_setPoints = new QLineEdit(QStringLiteral("0:0, 2:0.5, 6:-0.5, 10:0"), body);
    m_setPoints->setToolTip(tr("Time [s] and value pairs, times ascending, e.g. 0:0, 2:0.5, 6:-0.5"));
    form->addRow(tr("t:value:"), m_setPoints);
    page(m_excitationForm);
    const auto hertz = [body](double value) {
        QDoubleSpinBox* s = quantitySpinBox(body, 0.01, 5000.0, 2, tr(" Hz"));
        s->setValue(value);
        return s;
    };
    m_excitationFrom = hertz(0.2);
    m_excitationFrom->setObjectName(QStringLiteral("referenceExcitationFrom"));
    m_excitationTo = hertz(20.0);
    m_excitationTo->setObjectName(QStringLiteral("referenceExcitationTo"));
    m_excitationTo->setToolTip(tr("The band's upper end: below half the rig's sample rate."));
    m_excitationAmplitude = quantitySpinBox(body, 0.001, 10.0, 3);
    m_excitationAmplitude->setObjectName(QStringLiteral("referenceExcitationAmplitude"));
    m_excitationAmplitude->setValue(0.1);
    m_excitationAmplitude->setToolTip(tr("The peak deviation from the level it swings about; the rig's excitation "
                                         "limit bounds it (0.5 rad on the arm, 0.3 m on the pendulum, unless the "
                                         "rig file says otherwise)."));
    m_excitationDuration = seconds(60.0, 3600.0);
    m_excitationDuration->setObjectName(QStringLiteral("referenceExcitationDuration"));
    m_excitationDuration->setToolTip(tr("How long the excitation lasts; then r rests at its level. At least four "
                                        "periods of the lower band edge."));
    const auto autoSeconds = [body](double max) {
        QDoubleSpinBox* s = quantitySpinBox(body, 0.0, max, 3, tr(" s"));
        s->setSingleStep(0.01);
        s->setSpecialValueText(tr("auto"));
        return s;
    };
    m_pulseWidth = autoSeconds(60.0);
    m_pulseWidth->setToolTip(tr("Width of each pulse; auto: half a period of the upper band edge."));
    m_pulsePeriod = autoSeconds(600.0);
    m_pulsePeriod->setToolTip(tr("Time from one pulse to the next; auto: five periods of the lower band edge, at "
                                 "most a quarter of the duration."));
    m_excitationForm->addRow(tr("From:"), m_excitationFrom);
    m_excitationForm->addRow(tr("To:"), m_excitationTo);
    m_excitationForm->addRow(tr("Amplitude:"), m_excitationAmplitude);
    m_excitationForm->addRow(tr("Duration:"), m_excitationDuration);
    m_excitationForm->addRow(tr("Pulse width:"), m_pulseWidth);
    m_excitationForm->addRow(tr("Pulse period:"), m_pulsePeriod);
    auto* cancelHint = new QLabel(tr("Stop (Shift+F5) or another program cancels it."), body);
    cancelHint->setWordWrap(true);
    m_excitationForm->addRow(cancelHint);
    connect(m_program, &QComboBox::currentIndexChanged, this, &ReferenceDock::showProgramPage);
    setProgramKind(ReferenceProgramChoice::Kind::Steps);   // seed 000's operator stepped the arm

    auto* resume = new QPushButton(tr("R&un program"), body);
    resume->setObjectName(QStringLiteral("referenceResume"));
    resume->setToolTip(tr("Hand the reference back to the program (it was started with the run)."));
    connect(resume, &QPushButton::clicked, this, &ReferenceDock::programResumed);
    m_programStatus = new QLabel(body);
    m_programStatus->setObjectName(QStringLiteral("referenceProgramStatus"));
    m_programStatus->setWordWrap(true);
    m_programStatus->hide();
    m_excitationProgress = new QProgressBar(body);
    m_excitationProgress->setObjectName(QStringLiteral("referenceExcitationProgress"));
    m_excitationProgress->setRange(0, 1000);
    m_excitationProgress->setAccessibleName(tr("Excitation progress"));
    m_excitationProgress->hide();
    m_programEdits = new QTimer(this);
    m_programEdits->setSingleShot(true);
    m_programEdits->setInterval(kProgramEditsMs);
    connect(m_programEdits, &QTimer::timeout, this, [this] {
        if (m_running)
            emit programChanged();
    });
    connect(m_program, &QComboBox::currentIndexChanged, this, &ReferenceDock::programEdited);
    connect(m_squareShape, &QComboBox::currentIndexChanged, this, &ReferenceDock::programEdited);
    for (QDoubleSpinBox* box : {m_stepsInterval, m_squareAmplitude, m_squarePeriod, m_excitationFrom, m_excitationTo,
                                m_excitationAmplitude, m_excitationDuration, m_pulseWidth, m_pulsePeriod})
        connect(box, &QDoubleSpinBox::valueChanged, this, &ReferenceDock::programEdited);
    // The step size also sizes Step +/-: it changes the program only when the program is the steps.
    connect(m_stepSize, &QDoubleSpinBox::valueChanged, this, [this] {
        if (programKind() == ReferenceProgramChoice::Kind::Steps)
            programEdited();
    });
    // Set points are sent when the text is finished (Enter or leaving the field), not at every key.
    connect(m_setPoints, &QLineEdit::editingFinished, this, [this] {
        if (m_setPoints->isModified()) {
            m_setPoints->setModified(false);
            programEdited();
        }
    });

    auto* layout = new QVBoxLayout(body);
    auto* knobRow = new QHBoxLayout;
    knobRow->addWidget(m_knob, 1);
    knobRow->addWidget(m_knobValue, 1);
    layout->addLayout(knobRow);
    auto* steps = new QGridLayout;
    auto* stepLabel = new QLabel(tr("Step si&ze:"), body);
    stepLabel->setBuddy(m_stepSize);
    steps->addWidget(stepLabel, 0, 0);
    steps->addWidget(m_stepSize, 0, 1, 1, 2);
    steps->addWidget(stepDown, 1, 0);
    steps->addWidget(zero, 1, 1);
    steps->addWidget(stepUp, 1, 2);
    layout->addLayout(steps);
    auto* programForm = new QFormLayout;
    programForm->addRow(tr("Pro&gram:"), m_program);
    layout->addLayout(programForm);
    layout->addWidget(m_programPages);
    layout->addWidget(resume);
    layout->addWidget(m_excitationProgress);
    layout->addWidget(m_programStatus);
    layout->addStretch();
    setWidget(body);
    setRange(-1.0, 1.0, tr("rad"));
    setKnobValue(0.0);   // the knob starts centred, at rest
}

void ReferenceDock::setRange(double minimum, double maximum, const QString& unit)
{
    const double current = knobValue();
    m_min = minimum;
    m_max = maximum;
    m_unit = unit;
    for (QDoubleSpinBox* s : {m_stepSize, m_squareAmplitude, m_excitationAmplitude}) {
        s->setSuffix(QLatin1Char(' ') + unit);
        s->setMaximum(maximum - minimum);
    }
    setKnobValue(std::clamp(current, minimum, maximum));
    updateKnobLabel();
}

int ReferenceDock::toKnob(double value) const
{
    return static_cast<int>(std::lround((value - m_min) / (m_max - m_min) * kKnobSteps));
}

double ReferenceDock::fromKnob(int position) const
{
    return m_min + (m_max - m_min) * static_cast<double>(position) / kKnobSteps;
}

ReferenceProgramChoice::Kind ReferenceDock::programKind() const
{
    return static_cast<ReferenceProgramChoice::Kind>(m_program->currentData().toInt());
}

void ReferenceDock::setProgramKind(ReferenceProgramChoice::Kind kind)
{
    selectItemWithData(m_program, static_cast<int>(kind));
}

void ReferenceDock::showProgramPage()
{
    const ReferenceProgramChoice::Kind kind = programKind();
    m_programPages->setCurrentIndex(isExcitation(kind) ? kExcitationPage : m_program->currentIndex());
    const bool pulses = kind == ReferenceProgramChoice::Kind::Pulses;
    m_excitationForm->setRowVisible(m_pulseWidth, pulses);
    m_excitationForm->setRowVisible(m_pulsePeriod, pulses);
}

void ReferenceDock::followProgram(const engine::ReferenceProgram& program, double tS)
{
    m_excitationLengthS = program.isExcitation() ? program.excitation.durationS : 0.0;
    m_excitationBeginS = tS + program.startS;
    m_excitationProgress->setVisible(m_excitationLengthS > 0.0);
    showRunTime(tS);
}

void ReferenceDock::showRunTime(double tS)
{
    if (!(m_excitationLengthS > 0.0))
        return;
    const double doneS = std::clamp(tS - m_excitationBeginS, 0.0, m_excitationLengthS);
    // Rounded down: the bar is full only when the excitation is done (and says so).
    m_excitationProgress->setValue(static_cast<int>(std::floor(1000.0 * doneS / m_excitationLengthS)));
    if (tS < m_excitationBeginS)
        m_excitationProgress->setFormat(tr("Excitation begins in %1 s").arg(localeNumber(m_excitationBeginS - tS, 'f', 1)));
    else if (doneS < m_excitationLengthS)
        m_excitationProgress->setFormat(tr("Excitation: %1 s of %2 s")
                                            .arg(localeNumber(doneS, 'f', 1), localeNumber(m_excitationLengthS, 'f', 0)));
    else
        m_excitationProgress->setFormat(tr("Excitation done: r rests at its level"));
}

void ReferenceDock::setSetPointsText(const QString& text) { m_setPoints->setText(text); }

void ReferenceDock::setExcitation(const ident::ExcitationSettings& e)
{
    m_excitationFrom->setValue(e.fromHz);
    m_excitationTo->setValue(e.toHz);
    m_excitationAmplitude->setValue(e.amplitude);
    m_excitationDuration->setValue(e.durationS);
    m_pulseWidth->setValue(e.pulseWidthS);
    m_pulsePeriod->setValue(e.pulsePeriodS);
}

double ReferenceDock::knobValue() const { return fromKnob(m_knob->value()); }

void ReferenceDock::setKnobValue(double value)
{
    m_silent = true;
    m_knob->setValue(toKnob(std::clamp(value, m_min, m_max)));
    m_silent = false;
    updateKnobLabel();
}

void ReferenceDock::updateKnobLabel() { showReadout(knobValue()); }

void ReferenceDock::showReadout(double r)
{
    m_knobValue->setText(tr("r = %1 %2").arg(localeNumber(std::abs(r) < 5e-4 ? 0.0 : r, 'f', 3), m_unit));
}

void ReferenceDock::showCommandedReference(double r)
{
    if (!std::isfinite(r))
        return;
    if (!m_knob->isSliderDown() && toKnob(std::clamp(r, m_min, m_max)) != m_knob->value()) {
        m_silent = true;
        m_knob->setValue(toKnob(std::clamp(r, m_min, m_max)));
        m_silent = false;
    }
    showReadout(r);
}

void ReferenceDock::setRunning(bool running)
{
    m_running = running;
    m_programEdits->stop();
    m_programStatus->hide();
    if (!running && m_excitationLengthS > 0.0 && m_excitationProgress->value() < m_excitationProgress->maximum())
        m_excitationProgress->setFormat(tr("Excitation stopped at %1 s of %2 s")
                                            .arg(localeNumber(m_excitationLengthS * m_excitationProgress->value() / 1000.0, 'f', 1),
                                                 localeNumber(m_excitationLengthS, 'f', 0)));
    m_excitationLengthS = 0.0;   // a new run follows its own program
}

void ReferenceDock::programEdited()
{
    if (m_running)
        m_programEdits->start();   // (again): the change is sent once the edits pause
}

void ReferenceDock::showProgramApplied(double tS)
{
    m_programStatus->setStyleSheet(QString());
    m_programStatus->setText(tr("Program changed at t = %1 s: it runs from the r then commanded (steps, square "
                                "waves and excitations begin 1 s later, an excitation about that r; set-point times "
                                "count from the change).")
                                 .arg(localeNumber(tS, 'f', 1)));
    m_programStatus->show();
}

void ReferenceDock::showProgramRefused(const QString& why)
{
    m_programStatus->setStyleSheet(QStringLiteral("color: #c62828;"));
    m_programStatus->setText(tr("Program not changed: %1").arg(why));
    m_programStatus->show();
}

bool ReferenceDock::parseSetPoints(const QString& text, std::vector<std::pair<double, double>>& out, QString& error)
{
    out.clear();
    const QStringList entries = text.split(QLatin1Char(','), Qt::SkipEmptyParts);
    for (const QString& raw : entries) {
        const QString entry = raw.trimmed();
        const QStringList parts = entry.split(QLatin1Char(':'));
        bool okT = false;
        bool okV = false;
        const double t = parts.size() == 2 ? parts[0].trimmed().toDouble(&okT) : 0.0;
        const double v = parts.size() == 2 ? parts[1].trimmed().toDouble(&okV) : 0.0;
        if (!okT || !okV || !std::isfinite(t) || !std::isfinite(v)) {
            error = tr("Set point \"%1\" is not time:value.").arg(entry);
            return false;
        }
        if (t < 0.0 || (!out.empty() && t <= out.back().first)) {
            error = tr("Set point \"%1\": times must be >= 0 and ascending.").arg(entry);
            return false;
        }
        out.emplace_back(t, v);
    }
    if (out.empty()) {
        error = tr("No set points given: write time:value pairs, e.g. 0:0, 2:0.5.");
        return false;
    }
    return true;
}

bool ReferenceDock::program(ReferenceProgramChoice& out, QString& error) const
{
    out = {};
    out.kind = programKind();
    out.stepSize = m_stepSize->value();
    out.intervalS = m_stepsInterval->value();
    out.amplitude = m_squareAmplitude->value();
    out.symmetric = m_squareShape->currentData().toBool();
    out.periodS = m_squarePeriod->value();
    out.excitation.fromHz = m_excitationFrom->value();
    out.excitation.toHz = m_excitationTo->value();
    out.excitation.amplitude = m_excitationAmplitude->value();
    out.excitation.durationS = m_excitationDuration->value();
    out.excitation.pulseWidthS = m_pulseWidth->value();
    out.excitation.pulsePeriodS = m_pulsePeriod->value();
    if (out.kind == ReferenceProgramChoice::Kind::SetPoints)
        return parseSetPoints(m_setPoints->text(), out.setPoints, error);
    return true;
}

} // namespace posicast::ui
