#include "control_panel.h"

#include "core_text.h"
#include "expression_edit.h"
#include "language.h"
#include "slider_spin.h"
#include "text_fit.h"

#include <zermelo/fields/expression_field.hpp>
#include <zermelo/fields/gridded_field.hpp>
#include <zermelo/base/scenario.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace zermelo::ui {

namespace {

QDoubleSpinBox* coordinateBox(QWidget* parent, const QString& tip)
{
    auto* box = new QDoubleSpinBox(parent);
    box->setRange(-kMaxCoordinate, kMaxCoordinate); // as the scenario allows: a drag far out still shows
    box->setDecimals(3);
    box->setSingleStep(0.1);
    box->setSuffix(QObject::tr(" km"));
    box->setKeyboardTracking(false);
    box->setToolTip(tip);
    return box;
}

/// The slider's sweep for a parameter: a window around the default within the allowed range.
SliderSpin* parameterWidget(const FieldPreset& preset, const ParameterSpec& spec, QWidget* parent)
{
    const double d = spec.defaultValue;
    const double span = 4.0 * std::max(1.0, std::abs(d));
    double lo = std::max(spec.minValue, d - span), hi = std::min(spec.maxValue, d + span);
    bool log = false;
    if (spec.key == "h" || spec.key == "r0" || (spec.minValue > 0.0 && d > 0.0)) {
        lo = std::max(spec.minValue > 0 ? spec.minValue : 1e-3, d / 20.0);
        hi = std::min(spec.maxValue, d * 20.0);
        log = true;
    }
    if (!(hi > lo))
        hi = lo + 1.0;
    auto* w = new SliderSpin(lo, hi, log, spec.minValue, spec.maxValue, 3, QString(), parent);
    w->setToolTip(model::parameterDescription(preset, spec));
    return w;
}

/// The departure on the wind's clock: hours and minutes (h:mm), typed as h:mm or as hours, stepped
/// by whole ten minutes (from a time between two steps, to the next one on the clock's grid).
class ClockSpinBox final : public QDoubleSpinBox {
public:
    explicit ClockSpinBox(QWidget* parent)
        : QDoubleSpinBox(parent)
    {
        setRange(-kMaxDepart, kMaxDepart); // as the core allows
        setDecimals(9); // a departure from a file is kept, not rounded to the box's text
        setSingleStep(1.0 / 6.0);
        setKeyboardTracking(false);
        setAccelerated(true);
    }

    QString textFromValue(double value) const override { return model::formatClock(value); }

    double valueFromText(const QString& text) const override
    {
        const std::optional<double> v = model::parseClock(stripped(text));
        return v ? std::clamp(*v, minimum(), maximum()) : value();
    }

    QValidator::State validate(QString& input, int&) const override
    {
        QString t = stripped(input);
        t.replace(QChar(0x2212), QLatin1Char('-')); // the minus sign
        if (const std::optional<double> v = model::parseClock(t))
            return std::abs(*v) <= maximum() ? QValidator::Acceptable : QValidator::Invalid;
        // What may still become a time: digits, one sign in front, one colon, a decimal point.
        static const QRegularExpression partial(QStringLiteral("^[-+]?\\d*(:\\d{0,2})?([.,]\\d*)?$"));
        return partial.match(t).hasMatch() ? QValidator::Intermediate : QValidator::Invalid;
    }

    void stepBy(int steps) override
    {
        // Whole ten minutes on the clock's grid: 0:07 steps up to 0:10, not to 0:17.
        const double tenths = value() * 6.0;
        const double on = steps > 0 ? std::floor(tenths + 1e-6) : std::ceil(tenths - 1e-6);
        setValue(std::clamp((on + steps) / 6.0, minimum(), maximum()));
    }

private:
    QString stripped(const QString& text) const
    {
        QString t = text.trimmed();
        const QString unit = suffix().trimmed();
        if (!unit.isEmpty() && t.endsWith(unit))
            t.chop(unit.size());
        return t.trimmed();
    }
};

} // namespace

ControlPanel::ControlPanel(model::ScenarioDocument* document, QWidget* parent)
    : QWidget(parent)
    , m_doc(document)
{
    setObjectName(QStringLiteral("controlPanel"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(buildFieldGroup());
    layout->addWidget(buildShipGroup());
    layout->addWidget(buildOverlayGroup());
    fitBoxes();
    layout->addStretch(1);
    connectCustomWind();
    connectControls();
    connect(m_doc, &model::ScenarioDocument::scenarioChanged, this, &ControlPanel::syncFromDocument);
    syncFromDocument();
}

QWidget* ControlPanel::buildFieldGroup()
{
    auto* fieldGroup = new QGroupBox(tr("Wind field"), this);
    auto* fieldLayout = new QVBoxLayout(fieldGroup);
    m_fieldCombo = new QComboBox(fieldGroup);
    m_fieldCombo->setObjectName(QStringLiteral("fieldCombo"));
    m_fieldCombo->setToolTip(tr("The wind w(x, y, t) = (u, v): steady, or changing with time (the tidal stream, the drifting vortex, the double gyre, a custom wind that uses t)"));
    // As narrow as a side bar asks; the list opens as wide as its entries.
    m_fieldCombo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_fieldCombo->setMinimumContentsLength(12);
    for (const FieldPreset& p : fieldPresets())
        m_fieldCombo->addItem(model::presetTitle(p), QString::fromStdString(p.name));
    m_fieldCombo->addItem(tr("Custom: u(x, y), v(x, y)"), QString::fromLatin1(kExpressionFieldName));
    m_formula = new QLabel(fieldGroup);
    m_formula->setObjectName(QStringLiteral("fieldFormula"));
    m_formula->setWordWrap(true);
    m_formula->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_paramLayout = new QFormLayout();
    // A long name (omega) puts its slider under it in a narrow side bar rather than widen the bar.
    m_paramLayout->setRowWrapPolicy(QFormLayout::WrapLongRows);
    fieldLayout->addWidget(m_fieldCombo);
    fieldLayout->addWidget(m_formula);
    fieldLayout->addLayout(m_paramLayout);

    fieldLayout->addWidget(buildCustomWind(fieldGroup));
    return fieldGroup;
}

QWidget* ControlPanel::buildCustomWind(QWidget* parentGroup)
{
    m_custom = new QWidget(parentGroup);
    m_custom->setObjectName(QStringLiteral("customWind"));
    auto* custom = new QGridLayout(m_custom);
    custom->setContentsMargins(0, 0, 0, 0);
    custom->setVerticalSpacing(2);
    const auto errorLabel = [this](const char* name) {
        auto* l = new QLabel(m_custom);
        l->setObjectName(QString::fromLatin1(name));
        l->setStyleSheet(QStringLiteral("color: #a00000"));
        l->setWordWrap(true);
        l->setTextFormat(Qt::PlainText);
        l->setTextInteractionFlags(Qt::TextSelectableByMouse);
        l->setVisible(false);
        return l;
    };
    m_uEdit = new ExpressionEdit(m_custom);
    m_uEdit->setObjectName(QStringLiteral("uExpression"));
    m_uEdit->setToolTip(tr("The eastward wind u(x, y) in km/h, with x and y in km"));
    m_vEdit = new ExpressionEdit(m_custom);
    m_vEdit->setObjectName(QStringLiteral("vExpression"));
    m_vEdit->setToolTip(tr("The northward wind v(x, y) in km/h, with x and y in km"));
    m_paramsEdit = new QLineEdit(m_custom);
    m_paramsEdit->setObjectName(QStringLiteral("expressionParameters"));
    m_paramsEdit->setPlaceholderText(tr("e.g. k = 8, r0 = 1"));
    m_paramsEdit->setToolTip(tr("Named constants for the expressions: name = value, separated by commas"));
    m_uError = errorLabel("uExpressionError");
    m_vError = errorLabel("vExpressionError");
    m_paramsError = errorLabel("expressionParametersError");
    m_exprWarning = new QLabel(m_custom);
    m_exprWarning->setObjectName(QStringLiteral("expressionWarning"));
    m_exprWarning->setStyleSheet(QStringLiteral("color: #9a5b00"));
    m_exprWarning->setWordWrap(true);
    m_exprWarning->setVisible(false);
    auto* hint = new QLabel(tr("x, y in km, wind in km/h; pi, e, + − * / ^, sin, cos, exp, log, sqrt, abs, "
                               "atan2(y, x), hypot(a, b), min, max, c ? a : b"),
                            m_custom);
    hint->setWordWrap(true);
    hint->setStyleSheet(QStringLiteral("color: palette(mid)"));
    custom->addWidget(new QLabel(tr("u ="), m_custom), 0, 0, Qt::AlignTop);
    custom->addWidget(m_uEdit, 0, 1);
    custom->addWidget(m_uError, 1, 1);
    custom->addWidget(new QLabel(tr("v ="), m_custom), 2, 0, Qt::AlignTop);
    custom->addWidget(m_vEdit, 2, 1);
    custom->addWidget(m_vError, 3, 1);
    custom->addWidget(new QLabel(tr("with"), m_custom), 4, 0);
    custom->addWidget(m_paramsEdit, 4, 1);
    custom->addWidget(m_paramsError, 5, 1);
    custom->addWidget(m_exprWarning, 6, 0, 1, 2);
    custom->addWidget(hint, 7, 0, 1, 2);
    custom->setColumnStretch(1, 1);
    return m_custom;
}

void ControlPanel::connectCustomWind()
{
    m_synced = CustomWind{QString::fromLatin1(model::DefaultExpressions::u), QString::fromLatin1(model::DefaultExpressions::v),
                          model::DefaultExpressions::parameters()};
    m_uEdit->setTextSilently(m_synced.u);
    m_vEdit->setTextSilently(m_synced.v);
    m_paramsEdit->setText(formatParameterText(m_synced.parameters));
    m_validateTimer.setSingleShot(true);
    m_validateTimer.setInterval(kValidationDelayMs);
    connect(&m_validateTimer, &QTimer::timeout, this, &ControlPanel::validateCustom);
    const auto edited = [this] { m_validateTimer.start(); };
    connect(m_uEdit, &QPlainTextEdit::textChanged, this, edited);
    connect(m_vEdit, &QPlainTextEdit::textChanged, this, edited);
    connect(m_paramsEdit, &QLineEdit::textEdited, this, edited);
    connect(m_doc, &model::ScenarioDocument::fieldWarningChanged, this, &ControlPanel::updateExpressionWarning);
}

QWidget* ControlPanel::buildShipGroup()
{
    auto* shipGroup = new QGroupBox(tr("Airship and points"), this);
    auto* grid = new QGridLayout(shipGroup);
    m_airspeed = new SliderSpin(1.0, 50.0, false, 0.01, 10000.0, 2, tr(" km/h"), shipGroup);
    m_airspeed->setObjectName(QStringLiteral("airspeed"));
    m_airspeed->setToolTip(tr("Airspeed V: the airship's speed relative to the air (km/h)"));
    grid->addWidget(new QLabel(tr("V"), shipGroup), 0, 0);
    grid->addWidget(m_airspeed, 0, 1, 1, 3);
    // The departure on the wind's clock: it matters for a wind that changes with time only, and
    // stays (in effect and in the file) when the wind is switched to a steady one and back.
    m_depart = new ClockSpinBox(shipGroup);
    m_depart->setObjectName(QStringLiteral("depart"));
    m_depart->setSuffix(tr(" h"));
    m_depart->setToolTip(tr("Departure from A on the wind's clock, hours:minutes (type 1:30 or 1.5); the arrows "
                            "step by ten minutes. It matters for a wind that changes with time."));
    m_depart->setAccessibleName(tr("Departure time"));
    m_depart->setAccessibleDescription(tr("The time the airship leaves A on the wind's clock, in hours and minutes"));
    auto* departLabel = new QLabel(tr("Departure"), shipGroup);
    departLabel->setBuddy(m_depart);
    // In a row of its own across the grid: the label's width does not widen the column of V, A and B.
    auto* departRow = new QHBoxLayout();
    departRow->addWidget(departLabel);
    departRow->addWidget(m_depart, 1);
    grid->addLayout(departRow, 1, 0, 1, 4);
    m_windLabel = new QLabel(shipGroup);
    m_windLabel->setObjectName(QStringLiteral("windTimeLabel"));
    m_windLabel->setWordWrap(true); // as narrow as a side bar asks
    m_windSlider = new QSlider(Qt::Horizontal, shipGroup);
    m_windSlider->setObjectName(QStringLiteral("windTime"));
    m_windSlider->setRange(0, kWindSliderSteps);
    m_windSlider->setToolTip(tr("The wind drawn (arrows, |w| map, |w| > V region) at a time between the departure "
                                "and the arrival; in Fly it follows the airship's clock"));
    m_windSlider->setAccessibleName(tr("Wind time"));
    m_windSlider->setAccessibleDescription(tr("The time after the departure at which the wind is drawn"));
    m_windLabel->setBuddy(m_windSlider);
    grid->addWidget(m_windLabel, 2, 0, 1, 4);
    grid->addWidget(m_windSlider, 3, 0, 1, 4);
    m_ax = coordinateBox(shipGroup, tr("Start A, x (km)"));
    m_ay = coordinateBox(shipGroup, tr("Start A, y (km)"));
    m_bx = coordinateBox(shipGroup, tr("Target B, x (km)"));
    m_by = coordinateBox(shipGroup, tr("Target B, y (km)"));
    m_ax->setObjectName(QStringLiteral("startX"));
    m_ay->setObjectName(QStringLiteral("startY"));
    m_bx->setObjectName(QStringLiteral("targetX"));
    m_by->setObjectName(QStringLiteral("targetY"));
    m_shipGrid = grid;
    grid->addWidget(new QLabel(tr("A"), shipGroup), kPointsRow, 0);
    m_targetLabel = new QLabel(tr("B"), shipGroup);
    placeCoordinateBoxes();
    return shipGroup;
}

QWidget* ControlPanel::buildOverlayGroup()
{
    auto* overlayGroup = new QGroupBox(tr("Show"), this);
    auto* ov = new QGridLayout(overlayGroup);
    m_overlayGrid = ov;
    const auto check = [&](const char* name, const QString& text, const QString& tip, int row, int col) {
        auto* c = new QCheckBox(text, overlayGroup);
        c->setObjectName(QString::fromLatin1(name));
        c->setToolTip(tip);
        ov->addWidget(c, row, col);
        m_overlayBoxes.push_back(c);
        connect(c, &QCheckBox::toggled, this, &ControlPanel::pushOverlays);
        return c;
    };
    m_quiver = check("showQuiver", tr("Wind arrows"), tr("The wind as a quiver of arrows"), 0, 0);
    m_speed = check("showWindSpeed", tr("Wind speed map"), tr("Colour map of the wind speed |w|"), 0, 1);
    m_fast = check("showFastRegion", tr("|w| > V region"), tr("Hatch the region where the wind is faster than the airship"), 1, 0);
    m_others = check("showOtherExtremals", tr("Other extremals"), tr("Extremals through A and B that are not the fastest"), 1, 1);
    m_backward = check("showBackwardFamily", tr("Extremals into B"), tr("The backward family of extremals ending at B"), 2, 0);
    m_fan = check("showForwardFan", tr("Extremals from A"), tr("The forward fan of extremals starting at A"), 2, 1);
    m_fronts = check("showWavefronts", tr("Wavefronts"), tr("Points reachable from A at the chosen times (fronts of the forward fan)"), 3, 0);
    m_map = check("showTimeToGo", tr("Time-to-go map"), tr("The least time to B from every point, with isochrones (computed in the background)"), 3, 1);
    m_baselines = check("showBaselines", tr("Baselines"), tr("Pursuit (always point at B) and straight ground track"), 4, 0);
    m_caustic = check("showCaustic", tr("Caustic"), tr("Where neighbouring extremals from A focus (their conjugate points): past it an extremal is no longer even locally optimal"), 4, 1);
    m_cutLocus = check("showCutLocus", tr("Cut locus"), tr("Where two optimal paths from A meet in the same time: past it an extremal is no longer the fastest"), 5, 0);
    m_corridor = check("showCorridor", tr("Near-optimal corridor"), tr("The extra time of the best path from A to B through each point, with contours at 1 %, 5 % and 10 % of the optimal time (computed in the background)"), 5, 1);
    m_timesRow = new QGridLayout();
    m_timesRow->setContentsMargins(0, 0, 0, 0);
    m_timesLabel = new QLabel(tr("Wavefront times"), overlayGroup);
    m_times = new QLineEdit(overlayGroup);
    m_times->setObjectName(QStringLiteral("wavefrontTimes"));
    m_times->setPlaceholderText(tr("auto: T/4, T/2, 3T/4, T"));
    m_times->setToolTip(tr("Times in hours, separated by commas; empty for quarters of the optimal time"));
    m_timesLabel->setBuddy(m_times);
    m_timesUnit = new QLabel(tr("h"), overlayGroup);
    placeTimesRow();
    ov->addLayout(m_timesRow, 6, 0, 1, 2);
    m_timesError = new QLabel(overlayGroup);
    m_timesError->setStyleSheet(QStringLiteral("color: #a00000"));
    m_timesError->setVisible(false);
    ov->addWidget(m_timesError, 7, 0, 1, 2);
    return overlayGroup;
}

void ControlPanel::changeEvent(QEvent* event)
{
    QWidget::changeEvent(event);
    if (event->type() == QEvent::FontChange)
        fitBoxes();
}

void ControlPanel::placeTimesRow()
{
    // The label beside the times; in a narrow side bar above them, so that the box has the bar's
    // width for its hint (fitBoxes).
    for (QWidget* w : {static_cast<QWidget*>(m_timesLabel), static_cast<QWidget*>(m_times), static_cast<QWidget*>(m_timesUnit)})
        m_timesRow->removeWidget(w);
    if (m_narrow) {
        m_timesRow->addWidget(m_timesLabel, 0, 0, 1, 2);
        m_timesRow->addWidget(m_times, 1, 0);
        m_timesRow->addWidget(m_timesUnit, 1, 1);
    } else {
        m_timesRow->addWidget(m_timesLabel, 0, 0);
        m_timesRow->addWidget(m_times, 0, 1);
        m_timesRow->addWidget(m_timesUnit, 0, 2);
    }
    m_timesRow->setColumnStretch(0, m_narrow ? 1 : 0);
    m_timesRow->setColumnStretch(1, m_narrow ? 0 : 1);
    m_timesRow->setColumnStretch(2, 0);
}

void ControlPanel::fitBoxes()
{
    if (!m_times) // a font set while the panel is being built
        return;
    // The range's extreme (a million km) would make a box as wide as its text: a side bar on a
    // projector has room for two boxes of everyday coordinates only (longer ones scroll in the box).
    for (QDoubleSpinBox* box : {m_ax, m_ay, m_bx, m_by})
        fitSpinBoxTo(*box, box->textFromValue(-88.888) + box->suffix());
    // The departure likewise: room for a hundred hours either way, not for a million.
    fitSpinBoxTo(*m_depart, m_depart->textFromValue(-100.0) + m_depart->suffix());
    // The wavefront times show their hint whole (what an empty box means).
    m_times->setMinimumWidth(lineEditWidthFor(*m_times, m_times->placeholderText()));
}

void ControlPanel::placeCoordinateBoxes()
{
    // x beside y; in a narrow side bar y under x (two boxes of a projector's font do not fit).
    for (QDoubleSpinBox* box : {m_ax, m_ay, m_bx, m_by})
        m_shipGrid->removeWidget(box);
    const int r = kPointsRow;
    if (m_narrow) {
        m_shipGrid->addWidget(m_ax, r, 1, 1, 3);
        m_shipGrid->addWidget(m_ay, r + 1, 1, 1, 3);
        m_shipGrid->addWidget(m_bx, r + 2, 1, 1, 3);
        m_shipGrid->addWidget(m_by, r + 3, 1, 1, 3);
    } else {
        m_shipGrid->addWidget(m_ax, r, 1);
        m_shipGrid->addWidget(m_ay, r, 2);
        m_shipGrid->addWidget(m_bx, r + 1, 1);
        m_shipGrid->addWidget(m_by, r + 1, 2);
    }
    m_shipGrid->removeWidget(m_targetLabel);
    m_shipGrid->addWidget(m_targetLabel, m_narrow ? r + 2 : r + 1, 0); // in the row of B's x
}

void ControlPanel::setNarrow(bool narrow)
{
    if (narrow == m_narrow)
        return;
    m_narrow = narrow;
    // The check boxes in one column or two; the wavefront times and their error below them.
    const int columns = narrow ? 1 : 2;
    for (QCheckBox* c : m_overlayBoxes)
        m_overlayGrid->removeWidget(c);
    m_overlayGrid->removeItem(m_timesRow);
    m_overlayGrid->removeWidget(m_timesError);
    int k = 0;
    for (QCheckBox* c : m_overlayBoxes) {
        m_overlayGrid->addWidget(c, k / columns, k % columns);
        ++k;
    }
    const int rows = (k + columns - 1) / columns;
    m_overlayGrid->addLayout(m_timesRow, rows, 0, 1, columns);
    m_overlayGrid->addWidget(m_timesError, rows + 1, 0, 1, columns);
    placeTimesRow();
    placeCoordinateBoxes();
}

void ControlPanel::connectControls()
{
    connect(m_fieldCombo, &QComboBox::currentIndexChanged, this, [this](int index) {
        const std::string name = m_fieldCombo->itemData(index).toString().toStdString();
        if (name == model::kWindFileFieldName) // the file's own entry: nothing to switch to
            return;
        if (name != kExpressionFieldName) {
            m_doc->setFieldName(name);
            return;
        }
        // The last valid custom wind; text still being typed is validated as usual.
        if (!m_doc->setExpressions(m_synced.u.toStdString(), m_synced.v.toStdString(), m_synced.parameters))
            syncFromDocument();
        if (m_validateTimer.isActive() || m_uEdit->text() != m_synced.u || m_vEdit->text() != m_synced.v)
            validateCustom();
    });
    connect(m_airspeed, &SliderSpin::valueEdited, m_doc, &model::ScenarioDocument::setAirspeed);
    connect(m_airspeed, &SliderSpin::interactionStarted, m_doc, &model::ScenarioDocument::beginInteraction);
    connect(m_airspeed, &SliderSpin::interactionFinished, m_doc, &model::ScenarioDocument::endInteraction);
    connect(m_depart, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        // A text read back to a value a hair from the one in effect (a focus leaving the box) is no edit.
        if (model::formatClock(v) != model::formatClock(m_doc->state().depart))
            m_doc->setDepart(v);
    });
    connect(m_windSlider, &QSlider::valueChanged, this, [this] { syncWindTime(); });
    connect(m_doc, &model::ScenarioDocument::solutionChanged, this, &ControlPanel::syncWindTime);
    connect(m_ax, &QDoubleSpinBox::valueChanged, this, [this](double v) { m_doc->setStart(Vec2(v, m_doc->state().start.y())); });
    connect(m_ay, &QDoubleSpinBox::valueChanged, this, [this](double v) { m_doc->setStart(Vec2(m_doc->state().start.x(), v)); });
    connect(m_bx, &QDoubleSpinBox::valueChanged, this, [this](double v) { m_doc->setTarget(Vec2(v, m_doc->state().target.y())); });
    connect(m_by, &QDoubleSpinBox::valueChanged, this, [this](double v) { m_doc->setTarget(Vec2(m_doc->state().target.x(), v)); });
    connect(m_times, &QLineEdit::editingFinished, this, [this] {
        const auto times = model::parseTimes(m_times->text());
        m_timesError->setVisible(!times);
        if (!times) {
            m_timesError->setText(tr("Enter positive times in hours, e.g. 0.05, 0.1, 0.2"));
            return;
        }
        m_doc->setWavefrontTimes(*times);
    });
}

SliderSpin* ControlPanel::parameterControl(const std::string& key) const
{
    const auto it = m_params.find(key);
    return it == m_params.end() ? nullptr : it->second;
}

QCheckBox* ControlPanel::overlayBox(const QString& objectName) const { return findChild<QCheckBox*>(objectName); }

void ControlPanel::rebuildParameters()
{
    const model::ScenarioState& st = m_doc->state();
    if (m_paramsFor == st.fieldName)
        return;
    m_paramsFor = st.fieldName;
    while (m_paramLayout->rowCount() > 0)
        m_paramLayout->removeRow(0);
    m_params.clear();
    const FieldPreset* preset = findPreset(st.fieldName);
    if (st.isWindFile()) { // no sliders: a line on the file and its grid
        m_paramsFor.clear(); // the next file's line is written afresh
        m_formula->setText(windFileText());
        const auto* grid = dynamic_cast<const GriddedWindField*>(m_doc->field().get());
        m_formula->setToolTip(grid ? QString::fromStdString(grid->projection()) : QString());
        m_formula->setAccessibleName(tr("Wind data file"));
        m_formula->setAccessibleDescription(m_formula->text());
        return;
    }
    // A long product (πA·cos(πf)·sin(πy/L)·∂f/∂ξ) may break after its dots in a narrow side bar.
    QString formula = preset ? model::presetFormula(*preset) : QString();
    formula.replace(QChar(0x00B7), QStringLiteral("\u00B7\u200B"));
    m_formula->setText(formula);
    m_formula->setToolTip(QString());
    m_formula->setAccessibleName(tr("Formula of the wind"));
    m_formula->setAccessibleDescription(QString());
    if (!preset)
        return;
    for (const ParameterSpec& spec : preset->parameters) {
        SliderSpin* w = parameterWidget(*preset, spec, this);
        w->setObjectName(QStringLiteral("param_%1").arg(QString::fromStdString(spec.key)));
        const std::string key = spec.key;
        connect(w, &SliderSpin::valueEdited, this, [this, key](double v) { m_doc->setParameter(key, v); });
        connect(w, &SliderSpin::interactionStarted, m_doc, &model::ScenarioDocument::beginInteraction);
        connect(w, &SliderSpin::interactionFinished, m_doc, &model::ScenarioDocument::endInteraction);
        auto* label = new QLabel(QString::fromStdString(spec.key), this);
        label->setToolTip(model::parameterDescription(*preset, spec));
        m_paramLayout->addRow(label, w);
        m_params[key] = w;
    }
}

QString ControlPanel::windFileText() const
{
    const model::ScenarioState& st = m_doc->state();
    const auto* grid = dynamic_cast<const GriddedWindField*>(m_doc->field().get());
    const QString name = QFileInfo(st.windFile).fileName();
    if (!grid)
        return name;
    QString text = tr("%1: %2 × %3 nodes").arg(name).arg(grid->nx()).arg(grid->ny());
    if (grid->layers() > 1)
        text += QStringLiteral(", ")
            + tr("layers: %1, from %2 to %3")
                  .arg(grid->layers())
                  .arg(model::formatClock(grid->firstTime()), model::formatClock(grid->lastTime()));
    else
        text += QStringLiteral(", ") + tr("steady");
    if (!grid->projection().empty()) {
        // The centre of the plane the core laid longitude and latitude on; its formula in the tooltip.
        const QString projection = QString::fromStdString(grid->projection());
        const QRegularExpressionMatch centre = QRegularExpression(QStringLiteral("\\([^()]*°[^()]*\\)")).match(projection);
        text += QStringLiteral(". ")
            + (centre.hasMatch() ? tr("Longitude and latitude on a local plane about %1").arg(centre.captured(0))
                                 : tr("Longitude and latitude on a local plane"));
    }
    return text;
}

void ControlPanel::syncFieldEntries()
{
    const model::ScenarioState& st = m_doc->state();
    const QString key = QString::fromLatin1(model::kWindFileFieldName);
    const int at = m_fieldCombo->findData(key);
    const QString text = tr("Wind from file: %1").arg(QFileInfo(st.windFile).fileName());
    if (st.isWindFile() && at < 0)
        m_fieldCombo->addItem(text, key);
    else if (st.isWindFile())
        m_fieldCombo->setItemText(at, text);
    else if (at >= 0)
        m_fieldCombo->removeItem(at);
    if (st.isWindFile())
        m_fieldCombo->setItemData(m_fieldCombo->findData(key), QDir::toNativeSeparators(st.windFile), Qt::ToolTipRole);
}

void ControlPanel::syncFromDocument()
{
    const model::ScenarioState& st = m_doc->state();
    {
        const QSignalBlocker block(m_fieldCombo);
        syncFieldEntries();
        m_fieldCombo->setCurrentIndex(m_fieldCombo->findData(QString::fromStdString(st.fieldName)));
    }
    rebuildParameters();
    syncCustom();
    for (auto& [key, w] : m_params) {
        const auto it = st.parameters.find(key);
        const FieldPreset* preset = findPreset(st.fieldName);
        double v = 0.0;
        if (it != st.parameters.end())
            v = it->second;
        else if (preset)
            for (const ParameterSpec& p : preset->parameters)
                if (p.key == key)
                    v = p.defaultValue;
        if (!w->slider()->isSliderDown())
            w->setValue(v);
    }
    if (!m_airspeed->slider()->isSliderDown())
        m_airspeed->setValue(st.airspeed);
    const auto setBox = [](QDoubleSpinBox* b, double v) {
        if (b->hasFocus() && std::abs(b->value() - v) < 1e-9)
            return;
        const QSignalBlocker block(b);
        b->setValue(v);
    };
    if (!m_depart->hasFocus() || model::formatClock(m_depart->value()) != model::formatClock(st.depart))
        setBox(m_depart, st.depart);
    syncWindTime();
    setBox(m_ax, st.start.x());
    setBox(m_ay, st.start.y());
    setBox(m_bx, st.target.x());
    setBox(m_by, st.target.y());
    const model::Overlays& o = st.overlays;
    const std::pair<QCheckBox*, bool> flags[] = {{m_quiver, o.quiver},         {m_speed, o.windSpeed},
                                                 {m_fast, o.fastRegion},       {m_others, o.otherExtremals},
                                                 {m_backward, o.backwardFamily}, {m_fan, o.forwardFan},
                                                 {m_fronts, o.wavefronts},     {m_map, o.timeToGo},
                                                 {m_baselines, o.baselines},   {m_caustic, o.caustic},
                                                 {m_cutLocus, o.cutLocus},     {m_corridor, o.corridor}};
    for (const auto& [box, on] : flags) {
        const QSignalBlocker block(box);
        box->setChecked(on);
    }
    if (!m_times->hasFocus())
        m_times->setText(model::formatTimes(st.wavefrontTimes));
}

double ControlPanel::windHorizon() const { return m_windHorizon; }

double ControlPanel::computeWindHorizon() const
{
    const Solution& s = m_doc->solution();
    if (s && s.travelTime > 0.0 && std::isfinite(s.travelTime))
        return s.travelTime;
    const Box& view = m_doc->state().view;
    return 2.0 * std::hypot(view.width(), view.height()) / std::max(m_doc->state().airspeed, 1e-9);
}

double ControlPanel::windOffset() const { return m_windOffsetSent; }

void ControlPanel::syncWindTime()
{
    // Shown for a wind that changes with time only; a steady wind is the same at every time.
    const bool varying = m_doc->timeVarying();
    if (!m_doc->solving() || !(m_windHorizon > 0.0)) // while a new path is solved, the last span stays
        m_windHorizon = computeWindHorizon();
    m_windLabel->setVisible(varying);
    m_windSlider->setVisible(varying);
    const double offset = varying ? m_windHorizon * m_windSlider->value() / kWindSliderSteps : 0.0;
    m_windLabel->setText(tr("Wind at %1 h (%2 after the departure)")
                             .arg(model::formatClock(m_doc->state().depart + offset), model::formatClock(offset)));
    if (offset != m_windOffsetSent) {
        m_windOffsetSent = offset;
        emit windOffsetChanged(offset);
    }
}

QString ControlPanel::uErrorText() const { return m_uError->text(); }
QString ControlPanel::vErrorText() const { return m_vError->text(); }
QString ControlPanel::parametersErrorText() const { return m_paramsError->text(); }
QString ControlPanel::expressionWarningText() const { return m_exprWarning->text(); }

void ControlPanel::syncCustom()
{
    const model::ScenarioState& st = m_doc->state();
    m_custom->setVisible(st.isExpression());
    updateExpressionWarning();
    if (!st.isExpression())
        return;
    const CustomWind current{QString::fromStdString(st.uExpression), QString::fromStdString(st.vExpression), st.parameters};
    if (current == m_synced)
        return; // the editors may hold newer text that is not valid yet: keep it
    m_synced = current;
    m_validateTimer.stop();
    m_uEdit->setTextSilently(current.u);
    m_vEdit->setTextSilently(current.v);
    m_paramsEdit->setText(formatParameterText(current.parameters));
    showCustomErrors(-1, {}, -1, {}, -1, {});
}

void ControlPanel::showCustomErrors(int uPos, const QString& uText, int vPos, const QString& vText, int pPos,
                                    const QString& pText)
{
    const QString kept = m_doc->state().isExpression() ? tr("The last valid wind stays in effect.") : QString();
    const auto show = [&kept](QLabel* label, const QString& text) {
        label->setText(text.isEmpty() || kept.isEmpty() ? text : text + QLatin1Char('\n') + kept);
        label->setVisible(!text.isEmpty());
    };
    show(m_uError, uText);
    show(m_vError, vText);
    show(m_paramsError, pText);
    m_uEdit->setErrorPosition(uPos);
    m_vEdit->setErrorPosition(vPos);
    if (pPos >= 0 && !pText.isEmpty()) {
        m_paramsEdit->setStyleSheet(QStringLiteral("QLineEdit { border: 1px solid #c00000; }"));
    } else {
        m_paramsEdit->setStyleSheet(QString());
    }
}

void ControlPanel::validateCustom()
{
    m_validateTimer.stop();
    const QString u = m_uEdit->text(), v = m_vEdit->text();
    const ParameterText params = parseParameterText(m_paramsEdit->text());
    if (!params) {
        showCustomErrors(-1, {}, -1, {}, params.errorPosition,
                         tr("parameters, position %1: %2").arg(params.errorPosition + 1).arg(params.error));
        return;
    }
    const ExpressionFieldResult r = ExpressionField::create(u.toStdString(), v.toStdString(), params.parameters);
    if (!r) {
        const ExpressionError& e = *r.error;
        const QString message = model::diagnosticText(e.diagnostic);
        const QString which = QString::fromStdString(e.which);
        if (e.which == "u" || e.which == "v") {
            const QString text = e.position >= 0 ? tr("%1, position %2: %3").arg(which).arg(e.shownPosition()).arg(message)
                                                 : tr("%1: %2").arg(which, message);
            if (e.which == "u")
                showCustomErrors(e.position, text, -1, {}, -1, {});
            else
                showCustomErrors(-1, {}, e.position, text, -1, {});
        } else {
            showCustomErrors(-1, {}, -1, {}, 0, tr("parameters: %1").arg(message));
        }
        return;
    }
    showCustomErrors(-1, {}, -1, {}, -1, {});
    if (!m_doc->state().isExpression())
        return;
    const CustomWind next{u, v, params.parameters};
    if (next == m_synced)
        return;
    m_synced = next;
    m_doc->setExpressions(u.toStdString(), v.toStdString(), params.parameters);
}

void ControlPanel::updateExpressionWarning()
{
    const QString w = model::diagnosticText(m_doc->fieldWarning());
    const bool show = m_doc->state().isExpression() && !w.isEmpty();
    m_exprWarning->setText(show ? tr("%1; paths through there cannot be flown.").arg(w) : QString());
    m_exprWarning->setVisible(show);
}

void ControlPanel::pushOverlays()
{
    model::Overlays o;
    o.quiver = m_quiver->isChecked();
    o.windSpeed = m_speed->isChecked();
    o.fastRegion = m_fast->isChecked();
    o.otherExtremals = m_others->isChecked();
    o.backwardFamily = m_backward->isChecked();
    o.forwardFan = m_fan->isChecked();
    o.wavefronts = m_fronts->isChecked();
    o.timeToGo = m_map->isChecked();
    o.baselines = m_baselines->isChecked();
    o.caustic = m_caustic->isChecked();
    o.cutLocus = m_cutLocus->isChecked();
    o.corridor = m_corridor->isChecked();
    m_doc->setOverlays(o);
}

} // namespace zermelo::ui
