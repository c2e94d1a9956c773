#include "animation_controller.h"

#include "language.h"
#include "plane_view.h"
#include "time_plot.h"

#include <QAction>
#include <QLabel>
#include <QMainWindow>
#include <QSlider>
#include <QStyle>
#include <QToolBar>

#include <algorithm>
#include <cmath>

namespace zermelo::ui {

AnimationController::AnimationController(model::ScenarioDocument* document, PlaneView* plane, TimePlot* timePlot,
                                         QMainWindow* window)
    : QObject(window)
    , m_doc(document)
    , m_plane(plane)
    , m_timePlot(timePlot)
    , m_bar(new QToolBar(window))
{
    m_bar->setObjectName(QStringLiteral("animationBar"));
    m_play = m_bar->addAction(m_bar->style()->standardIcon(QStyle::SP_MediaPlay), QString());
    m_play->setShortcut(QKeySequence(Qt::Key_Space));
    m_play->setShortcutContext(Qt::WindowShortcut);
    connect(m_play, &QAction::triggered, this, &AnimationController::togglePlay);
    m_stop = m_bar->addAction(m_bar->style()->standardIcon(QStyle::SP_MediaStop), QString());
    connect(m_stop, &QAction::triggered, this, &AnimationController::stop);
    m_slider = new QSlider(Qt::Horizontal, m_bar);
    m_slider->setObjectName(QStringLiteral("animationSlider"));
    m_slider->setRange(0, 1000);
    m_slider->setMinimumWidth(300);
    m_bar->addWidget(m_slider);
    m_label = new QLabel(m_bar);
    m_label->setObjectName(QStringLiteral("timeReadout"));
    m_label->setMinimumWidth(220);
    m_bar->addWidget(m_label);
    connect(m_slider, &QSlider::sliderMoved, this, [this](int pos) {
        const Solution& s = m_doc->solution();
        if (!s)
            return;
        m_timer.stop();
        showPlayIcon(false);
        setTime(s.travelTime * pos / 1000.0);
    });
    connect(&m_timer, &QTimer::timeout, this, &AnimationController::tick);
    m_timer.setInterval(30);
    connect(m_doc, &model::ScenarioDocument::solutionChanged, this, &AnimationController::onSolutionChanged);
    retranslateUi();
}

void AnimationController::retranslateUi()
{
    m_bar->setWindowTitle(tr("Animation"));
    m_play->setText(tr("Fly"));
    m_play->setToolTip(tr("Fly the airship along the optimal path (Space)"));
    m_stop->setText(tr("Stop"));
    m_stop->setToolTip(tr("Stop and hide the airship"));
    m_slider->setToolTip(tr("Scrub along the optimal flight"));
    setTime(m_time);
}

void AnimationController::showPlayIcon(bool playing)
{
    if (m_playing == playing)
        return; // the style's icons are loaded anew on every call: only when it changes
    m_playing = playing;
    m_play->setIcon(m_bar->style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

void AnimationController::setTime(std::optional<double> t)
{
    const Solution& s = m_doc->solution();
    if (!s)
        t.reset();
    m_time = t;
    m_plane->setAnimationTime(t);
    m_timePlot->setCursorTime(t);
    const QSignalBlocker block(m_slider);
    if (t) {
        m_slider->setValue(static_cast<int>(std::lround(1000.0 * *t / std::max(s.travelTime, 1e-300))));
        m_label->setText(tr("t = %1 h of %2 h").arg(model::formatTime(*t), model::formatTime(s.travelTime)));
    } else {
        m_slider->setValue(0);
        m_label->setText(s ? tr("T = %1 h").arg(model::formatTime(s.travelTime)) : QString());
    }
    if (!m_timer.isActive())
        showPlayIcon(false);
}

void AnimationController::stop()
{
    m_timer.stop();
    setTime(std::nullopt);
}

void AnimationController::togglePlay()
{
    const Solution& s = m_doc->solution();
    if (m_timer.isActive()) {
        m_timer.stop();
        showPlayIcon(false);
        return;
    }
    if (!s) {
        emit status(tr("There is no optimal path to fly."), true);
        return;
    }
    if (!m_time || *m_time >= s.travelTime)
        setTime(0.0);
    m_clock.start();
    m_timer.start();
    showPlayIcon(true);
}

void AnimationController::tick()
{
    const Solution& s = m_doc->solution();
    if (!s || !m_time) {
        stop();
        return;
    }
    const double dt = m_clock.restart() / 1000.0;
    const double t = *m_time + s.travelTime * dt / m_seconds;
    if (t >= s.travelTime) {
        m_timer.stop();
        setTime(s.travelTime);
        return;
    }
    setTime(t);
}

void AnimationController::onSolutionChanged()
{
    const Solution& s = m_doc->solution();
    if (!s) {
        stop();
        return;
    }
    setTime(m_time ? std::optional<double>(std::min(*m_time, s.travelTime)) : std::nullopt);
}

} // namespace zermelo::ui
