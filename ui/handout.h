/// The handout for the class: one A4 page of PDF (two where the text needs them) with the title
/// and the date, the plane view as the command line's export draws it (as vectors), the scenario,
/// the results, the heading plot and a few lines on what the figure shows, in the interface's
/// language. File → Export handout… and --export-handout write it.
#pragma once

#include "export_limits.h"
#include "scenario_state.h"

#include <QDate>
#include <QSize>
#include <QString>

class QPdfWriter;

namespace zermelo::ui {

class HeadlessRenderer;

/// The resolution (dots per inch) the handout's PDF is laid out in: the screen's logical one,
/// which the plots' fonts are measured in, so that a plot drawn 1:1 keeps its fonts' sizes.
int handoutResolution();

/// The plane view's size on the page, in the pixels of handoutResolution(): the headless view is
/// laid out at this size and drawn 1:1, so its fonts print at their point sizes.
QSize handoutFigureSize();

/// What writeHandout() did.
struct HandoutResult {
    bool written = false;
    bool settled = true; ///< every background computation finished within the wait
    QString error;       ///< why nothing was written (empty when written)
    int pages = 0;       ///< 1, or 2 where the text did not fit on one
    explicit operator bool() const { return written; }
};

/// Writes the handout of `state` to `path` (ending in .pdf; replaced atomically, so a failed
/// write leaves the old file whole), dated `date`: its own document, plane view and heading plot,
/// headless (the window's plane is left as it is), every background computation waited for at
/// most `timeoutMs` (a handout after a timeout may lack an overlay, and says settled = false).
HandoutResult writeHandout(const model::ScenarioState& state, const QString& path,
                           const QDate& date = QDate::currentDate(), int timeoutMs = model::kIdleTimeoutMs);

/// The handout of what `renderer` shows (laid out at handoutFigureSize(), settled) drawn into
/// `writer` (A4, at handoutResolution()); the number of pages drawn, 0 when the painter could not
/// begin.
int drawHandout(HeadlessRenderer& renderer, QPdfWriter& writer, const QDate& date);

} // namespace zermelo::ui
