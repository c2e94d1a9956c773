/// The scenario controls: field preset and parameters, airspeed, A and B, overlays.
#pragma once

#include "scenario_document.h"

#include <QTimer>
#include <QWidget>

#include <map>
#include <string>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QGridLayout;
class QHBoxLayout;
class QLabel;
class QLineEdit;
class QSlider;

namespace zermelo::ui {

class ExpressionEdit;
class SliderSpin;

class ControlPanel : public QWidget {
    Q_OBJECT

public:
    explicit ControlPanel(model::ScenarioDocument* document, QWidget* parent = nullptr);

    // For tests and shortcuts.
    QComboBox* fieldCombo() const { return m_fieldCombo; }
    SliderSpin* airspeedControl() const { return m_airspeed; }
    /// The control of a field parameter ("h", "u0", …), or nullptr.
    SliderSpin* parameterControl(const std::string& key) const;
    /// The departure time (h on the wind's clock), shown as h:mm; its steps are ten minutes.
    QDoubleSpinBox* departControl() const { return m_depart; }
    /// The wind time slider (shown for a wind that changes with time): from the departure to the
    /// arrival (or, without a path, the time to cross the view twice at V), kWindSliderSteps steps.
    static constexpr int kWindSliderSteps = 1000;
    /// The grid row of A (V, the departure and the wind time above it).
    static constexpr int kPointsRow = 4;
    QSlider* windTimeSlider() const { return m_windSlider; }
    QLabel* windTimeLabel() const { return m_windLabel; }
    /// The wind slider's time after the departure (h).
    double windOffset() const;
    /// The time the wind slider spans after the departure (h).
    double windHorizon() const;
    QDoubleSpinBox* startX() const { return m_ax; }
    QDoubleSpinBox* startY() const { return m_ay; }
    QDoubleSpinBox* targetX() const { return m_bx; }
    QDoubleSpinBox* targetY() const { return m_by; }
    QCheckBox* overlayBox(const QString& objectName) const;
    /// One column of overlay check boxes instead of two, for a narrow side bar.
    void setNarrow(bool narrow);
    bool narrow() const { return m_narrow; }

    /// The custom wind's editors (shown for the field "expr"). Edits are validated
    /// kValidationDelayMs after the last keystroke; a valid result is committed to the document.
    static constexpr int kValidationDelayMs = 200;
    ExpressionEdit* uEdit() const { return m_uEdit; }
    ExpressionEdit* vEdit() const { return m_vEdit; }
    QLineEdit* parametersEdit() const { return m_paramsEdit; }
    /// The error under the u editor, the v editor and the parameters (empty when none).
    QString uErrorText() const;
    QString vErrorText() const;
    QString parametersErrorText() const;
    /// The non-finite-in-view flag of the custom wind (empty when none).
    QString expressionWarningText() const;
    /// A keystroke is waiting for validation.
    bool validationPending() const { return m_validateTimer.isActive(); }
    /// Validates the editors now instead of after the delay (tests, Enter).
    void validateNow() { validateCustom(); }

signals:
    /// The wind slider moved, or its span changed: the wind is drawn `hours` after the departure.
    void windOffsetChanged(double hours);

protected:
    /// FontChange (presentation mode): the boxes' widths follow the font.
    void changeEvent(QEvent* event) override;

private:
    /// The coordinate, departure and wavefront times boxes as wide as their texts need in their font.
    void fitBoxes();
    void placeCoordinateBoxes();
    void placeTimesRow();
    struct CustomWind {
        QString u, v;
        ParameterMap parameters;
        bool operator==(const CustomWind&) const = default;
    };
    void validateCustom();
    void syncCustom();
    void updateExpressionWarning();
    void showCustomErrors(int uPos, const QString& uText, int vPos, const QString& vText, int pPos, const QString& pText);

    // The constructor's parts.
    QWidget* buildFieldGroup();
    QWidget* buildCustomWind(QWidget* parentGroup);
    QWidget* buildShipGroup();
    QWidget* buildOverlayGroup();
    void connectCustomWind();
    void connectControls();

    void syncFromDocument();
    /// The wind slider's visibility, span and label after an edit or a new solution.
    void syncWindTime();
    /// The slider's span for the document as it is: the flight's time, or twice the view's crossing.
    double computeWindHorizon() const;
    void rebuildParameters();
    /// The field list's entry "Wind from file: NAME" while the wind is a file's, and none otherwise.
    void syncFieldEntries();
    /// The file's line under the list: its name, its grid, its layers and time span, its projection.
    QString windFileText() const;
    void pushOverlays();

    model::ScenarioDocument* m_doc;
    QComboBox* m_fieldCombo;
    QLabel* m_formula;
    QFormLayout* m_paramLayout;
    std::string m_paramsFor;
    std::map<std::string, SliderSpin*> m_params;
    SliderSpin* m_airspeed;
    QDoubleSpinBox* m_depart = nullptr;
    QLabel* m_windLabel = nullptr;
    QSlider* m_windSlider = nullptr;
    double m_windOffsetSent = 0.0;
    double m_windHorizon = 0.0;
    QDoubleSpinBox *m_ax, *m_ay, *m_bx, *m_by;
    QCheckBox *m_quiver, *m_speed, *m_fast, *m_others, *m_backward, *m_fan, *m_fronts, *m_map, *m_baselines, *m_caustic, *m_cutLocus, *m_corridor;
    QLineEdit* m_times = nullptr;
    QLabel* m_timesError;
    QGridLayout* m_overlayGrid = nullptr;
    QGridLayout* m_shipGrid = nullptr;
    QLabel* m_targetLabel = nullptr;
    QGridLayout* m_timesRow = nullptr;
    QLabel* m_timesLabel = nullptr;
    QLabel* m_timesUnit = nullptr;
    std::vector<QCheckBox*> m_overlayBoxes; ///< in the order they are laid out
    bool m_narrow = false;

    QWidget* m_custom;
    ExpressionEdit *m_uEdit, *m_vEdit;
    QLineEdit* m_paramsEdit;
    QLabel *m_uError, *m_vError, *m_paramsError, *m_exprWarning;
    QTimer m_validateTimer;
    /// The custom wind the editors last agreed with the document on (the last valid one).
    CustomWind m_synced;
};

} // namespace zermelo::ui
