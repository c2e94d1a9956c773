/// A slider for quick sweeps coupled to a spin box for exact values.
#pragma once

#include <QWidget>

class QSlider;
class QDoubleSpinBox;

namespace zermelo::ui {

class SliderSpin : public QWidget {
    Q_OBJECT

public:
    /// The slider covers [softMin, softMax] (logarithmically when `logarithmic`, which needs
    /// softMin > 0); the spin box accepts anything in [hardMin, hardMax].
    SliderSpin(double softMin, double softMax, bool logarithmic, double hardMin, double hardMax, int decimals,
               const QString& suffix, QWidget* parent = nullptr);

    double value() const;
    /// Sets the value without emitting valueEdited.
    void setValue(double v);
    QSlider* slider() const { return m_slider; }
    QDoubleSpinBox* spinBox() const { return m_spin; }

protected:
    /// FontChange (presentation mode): the spin box's width follows the font.
    void changeEvent(QEvent* event) override;

signals:
    void valueEdited(double value);   ///< by the user, through either widget
    void interactionStarted();        ///< the slider was grabbed
    void interactionFinished();       ///< the slider was released

private:
    /// The spin box as wide as the widest value of the slider's sweep with its suffix needs.
    void fitSpinBox();
    int toSlider(double v) const;
    double fromSlider(int pos) const;

    QSlider* m_slider;
    QDoubleSpinBox* m_spin;
    double m_softMin, m_softMax;
    bool m_log;
    bool m_updating = false;
};

} // namespace zermelo::ui
