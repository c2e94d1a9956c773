/// The plane view of a scenario drawn without a window: a document and a plane view of their own,
/// laid out at the export size, with every background computation waited for. The command line's
/// exports and the start without a display both use it (no hidden main window, no settings).
#pragma once

#include "plane_view.h"
#include "scenario_document.h"

#include <QSize>
#include <QString>

namespace zermelo::ui {

/// Lays the view out at `size` now (an unshown widget would only do so when shown), so that the
/// box it shows, and what the background jobs compute for it, is the one an export at that size
/// shows.
void layOutAt(PlaneView& view, const QSize& size);

/// Makes the view's box the document's now (not after the debounce) and waits until no
/// background job is left, so that a render shows everything; again while what arrives changes
/// the plane's layout (a colour scale joining it), so the overlays are computed for the box shown.
/// False on timeout.
bool settle(PlaneView& view, model::ScenarioDocument& doc, int timeoutMs);

class HeadlessRenderer {
public:
    /// A renderer at `size` pixels, on the default scenario until load().
    explicit HeadlessRenderer(const QSize& size);

    /// Replaces the scenario (one undo step of its own document).
    void load(const model::ScenarioState& state);
    /// settle() on its view and document.
    bool waitUntilIdle(int timeoutMs);
    /// PNG, PDF or SVG by the extension of `path`, at the renderer's size.
    bool exportTo(const QString& path, QString* error);

    model::ScenarioDocument& document() { return m_doc; }
    PlaneView& view() { return m_view; }
    const QSize& size() const { return m_size; }

private:
    QSize m_size;
    model::ScenarioDocument m_doc;
    PlaneView m_view;
};

} // namespace zermelo::ui
