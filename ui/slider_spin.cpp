#include "slider_spin.h"

#include "text_fit.h"

#include <QDoubleSpinBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QSlider>

#include <algorithm>
#include <cmath>

namespace zermelo::ui {

namespace {
constexpr int kSteps = 1000;
}

SliderSpin::SliderSpin(double softMin, double softMax, bool logarithmic, double hardMin, double hardMax, int decimals,
                       const QString& suffix, QWidget* parent)
    : QWidget(parent)
    , m_slider(new QSlider(Qt::Horizontal, this))
    , m_spin(new QDoubleSpinBox(this))
    , m_softMin(softMin)
    , m_softMax(softMax)
    , m_log(logarithmic && softMin > 0.0)
{
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_slider->setRange(0, kSteps);
    // Short enough that the spin box, as wide as its values in a projector's font (fitSpinBox),
    // and the slider share a side bar of 27 % of 1024 px; still 64 steps under the mouse.
    m_slider->setMinimumWidth(64);
    m_spin->setRange(hardMin, hardMax);
    m_spin->setDecimals(decimals);
    m_spin->setSuffix(suffix);
    m_spin->setKeyboardTracking(false);
    m_spin->setAccelerated(true);
    m_spin->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
    fitSpinBox();
    layout->addWidget(m_slider, 1);
    layout->addWidget(m_spin);

    connect(m_slider, &QSlider::valueChanged, this, [this](int pos) {
        if (m_updating)
            return;
        const double v = fromSlider(pos);
        {
            const QSignalBlocker block(m_spin);
            m_spin->setValue(v);
        }
        emit valueEdited(m_spin->value());
    });
    connect(m_spin, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (m_updating)
            return;
        {
            const QSignalBlocker block(m_slider);
            m_slider->setValue(toSlider(v));
        }
        emit valueEdited(v);
    });
    connect(m_slider, &QSlider::sliderPressed, this, &SliderSpin::interactionStarted);
    connect(m_slider, &QSlider::sliderReleased, this, &SliderSpin::interactionFinished);
}

void SliderSpin::changeEvent(QEvent* event)
{
    QWidget::changeEvent(event);
    if (event->type() == QEvent::FontChange || event->type() == QEvent::StyleChange)
        fitSpinBox();
}

void SliderSpin::fitSpinBox()
{
    // The sweep's ends, as the box writes them (the locale's decimal separator, the decimals, the
    // suffix): a value typed beyond them may scroll in the box, every value the slider gives fits.
    QString widest;
    for (const double v : {m_softMin, m_softMax}) {
        const QString t = m_spin->textFromValue(v) + m_spin->suffix();
        if (m_spin->fontMetrics().horizontalAdvance(t) > m_spin->fontMetrics().horizontalAdvance(widest))
            widest = t;
    }
    fitSpinBoxTo(*m_spin, widest);
}

double SliderSpin::value() const { return m_spin->value(); }

void SliderSpin::setValue(double v)
{
    m_updating = true;
    m_spin->setValue(v);
    m_slider->setValue(toSlider(v));
    m_updating = false;
}

int SliderSpin::toSlider(double v) const
{
    double f = 0.0;
    if (m_log)
        f = v > 0.0 ? (std::log(v) - std::log(m_softMin)) / (std::log(m_softMax) - std::log(m_softMin)) : 0.0;
    else
        f = (v - m_softMin) / (m_softMax - m_softMin);
    return static_cast<int>(std::lround(std::clamp(f, 0.0, 1.0) * kSteps));
}

double SliderSpin::fromSlider(int pos) const
{
    const double f = static_cast<double>(pos) / kSteps;
    const double v = m_log ? std::exp(std::log(m_softMin) + f * (std::log(m_softMax) - std::log(m_softMin)))
                           : m_softMin + f * (m_softMax - m_softMin);
    // Round to three significant digits so that sweeps land on readable values.
    if (v == 0.0)
        return 0.0;
    const double mag = std::pow(10.0, std::floor(std::log10(std::abs(v))) - 2);
    return std::round(v / mag) * mag;
}

} // namespace zermelo::ui
