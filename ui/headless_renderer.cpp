#include "headless_renderer.h"

#include "plane_export.h"

#include <QElapsedTimer>

#include <algorithm>
#include <cmath>

namespace zermelo::ui {

void layOutAt(PlaneView& view, const QSize& size)
{
    view.resize(size);
    view.setViewport(QRect(QPoint(0, 0), size));
    view.replot(); // the layout at the new size refits the requested box (PlaneView::enforceAspect)
}

bool settle(PlaneView& view, model::ScenarioDocument& doc, int timeoutMs)
{
    // What arrives can change the layout (the time-to-go map's colour scale takes the width its
    // tick labels need), and with it the visible box the overlays must be computed for: again,
    // until the box stays.
    QElapsedTimer clock;
    clock.start();
    for (int round = 0; round < 4; ++round) {
        view.replot();
        const Box asked = view.visibleBox();
        doc.setView(asked);
        if (!doc.waitForIdle(std::max(0, timeoutMs - static_cast<int>(clock.elapsed()))))
            return false;
        view.replot();
        const Box shown = view.visibleBox();
        const double tol = 1e-9 * std::max(asked.width(), asked.height());
        if (std::abs(shown.xMin - asked.xMin) <= tol && std::abs(shown.xMax - asked.xMax) <= tol
            && std::abs(shown.yMin - asked.yMin) <= tol && std::abs(shown.yMax - asked.yMax) <= tol)
            return true;
    }
    return true;
}

HeadlessRenderer::HeadlessRenderer(const QSize& size)
    : m_size(size)
    , m_view(&m_doc)
{
    layOutAt(m_view, m_size);
}

void HeadlessRenderer::load(const model::ScenarioState& state)
{
    m_doc.loadState(state, QStringLiteral("load"));
}

bool HeadlessRenderer::waitUntilIdle(int timeoutMs) { return settle(m_view, m_doc, timeoutMs); }

bool HeadlessRenderer::exportTo(const QString& path, QString* error) { return exportPlane(m_view, path, m_size, error); }

} // namespace zermelo::ui
