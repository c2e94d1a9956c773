/// The scenario controls: field preset and parameters, airspeed, A and B, overlays.
#pragma once

#include "scenario_document.h"

#include <QWidget>

#include <map>
#include <string>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;

namespace zermelo::ui {

class SliderSpin;

class ControlPanel : public QWidget {
    Q_OBJECT

public:
    explicit ControlPanel(ScenarioDocument* document, QWidget* parent = nullptr);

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

private:
    void syncFromDocument();
    void rebuildParameters();
    void pushOverlays();

    ScenarioDocument* m_doc;
    QComboBox* m_fieldCombo;
    QLabel* m_formula;
    QFormLayout* m_paramLayout;
    std::string m_paramsFor;
    std::map<std::string, SliderSpin*> m_params;
    SliderSpin* m_airspeed;
    QDoubleSpinBox *m_ax, *m_ay, *m_bx, *m_by;
    QCheckBox *m_quiver, *m_speed, *m_fast, *m_others, *m_backward, *m_fan, *m_fronts, *m_map, *m_baselines;
    QLineEdit* m_times;
    QLabel* m_timesError;
};

} // namespace zermelo::ui
