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

protected:
    /// FontChange (presentation mode): the coordinate boxes' widths follow the font.
    void changeEvent(QEvent* event) override;

private:
    void fitCoordinateBoxes();
    void placeCoordinateBoxes();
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
    void rebuildParameters();
    void pushOverlays();

    model::ScenarioDocument* m_doc;
    QComboBox* m_fieldCombo;
    QLabel* m_formula;
    QFormLayout* m_paramLayout;
    std::string m_paramsFor;
    std::map<std::string, SliderSpin*> m_params;
    SliderSpin* m_airspeed;
    QDoubleSpinBox *m_ax, *m_ay, *m_bx, *m_by;
    QCheckBox *m_quiver, *m_speed, *m_fast, *m_others, *m_backward, *m_fan, *m_fronts, *m_map, *m_baselines, *m_caustic, *m_cutLocus, *m_corridor;
    QLineEdit* m_times;
    QLabel* m_timesError;
    QGridLayout* m_overlayGrid = nullptr;
    QGridLayout* m_shipGrid = nullptr;
    QLabel* m_targetLabel = nullptr;
    QHBoxLayout* m_timesRow = nullptr;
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
