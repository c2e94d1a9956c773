#include "cli_render.h"

#include "export_limits.h"
#include "cli.h"

#include "csv_export.h"
#include "handout.h"
#include "headless_renderer.h"
#include "result_text.h"

#include <QApplication>
#include <QDir>

namespace zermelo::cli {

namespace {

/// The images and the path's CSV, from one headless view at the export size.
int runViewExports(const Request& r, std::FILE* out, std::FILE* err)
{
    ui::HeadlessRenderer renderer(r.exports.size);
    renderer.load(r.state);
    if (!renderer.waitUntilIdle(kIdleTimeoutMs))
        std::fprintf(err, "zermelo-navigator: the background computations did not finish within %d s; the drawing may "
                          "lack some overlays\n",
                     kIdleTimeoutMs / 1000);
    int code = ExitOk;
    const std::pair<const char*, const QString*> images[] = {
        {"export-png", &r.exports.png}, {"export-pdf", &r.exports.pdf}, {"export-svg", &r.exports.svg}};
    for (const auto& [option, path] : images) {
        if (path->isEmpty())
            continue;
        QString error;
        if (!renderer.exportTo(*path, &error)) {
            std::fprintf(err, "zermelo-navigator: --%s: %s\n", option, qPrintable(error));
            code = ExitBadInput;
        } else {
            std::fprintf(out, "Wrote %s (%d x %d)\n", qPrintable(QDir::toNativeSeparators(*path)), r.exports.size.width(),
                         r.exports.size.height());
        }
    }
    if (!r.exports.csv.isEmpty()) {
        QString error;
        if (!model::writePathCsv(renderer.document(), r.exports.csv, &error)) {
            std::fprintf(err, "zermelo-navigator: --export-csv: %s\n", qPrintable(error));
            if (code == ExitOk)
                code = renderer.document().solution() ? ExitBadInput : ExitNoPath;
        } else {
            std::fprintf(out, "Wrote %s\n", qPrintable(QDir::toNativeSeparators(r.exports.csv)));
        }
    }
    return code;
}

/// The handout, from a headless view of its own at the page's figure size.
int runHandoutExport(const Request& r, std::FILE* out, std::FILE* err)
{
    const ui::HandoutResult written = ui::writeHandout(r.state, r.exports.handout);
    if (!written.settled)
        std::fprintf(err, "zermelo-navigator: the background computations did not finish within %d s; the handout may "
                          "lack some overlays\n",
                     kIdleTimeoutMs / 1000);
    if (!written) {
        std::fprintf(err, "zermelo-navigator: --export-handout: %s\n", qPrintable(written.error));
        return ExitBadInput;
    }
    std::fprintf(out, "Wrote %s (A4, %d %s)\n", qPrintable(QDir::toNativeSeparators(r.exports.handout)), written.pages,
                 written.pages == 1 ? "page" : "pages");
    return ExitOk;
}

} // namespace

int runExports(const Request& r, std::FILE* out, std::FILE* err)
{
    if (!qobject_cast<QApplication*>(QCoreApplication::instance())) {
        std::fputs("zermelo-navigator: the exports need a QApplication (see cli::modeFor)\n", err);
        return ExitBadInput;
    }
    const int view = r.exports.images() || !r.exports.csv.isEmpty() ? runViewExports(r, out, err) : ExitOk;
    const int handout = r.exports.handout.isEmpty() ? ExitOk : runHandoutExport(r, out, err);
    return view != ExitOk ? view : handout;
}

int renderDefaultView(std::FILE* out, std::FILE* err)
{
    const QSize size = model::kDefaultExportSize;
    ui::HeadlessRenderer renderer(size);
    if (!renderer.waitUntilIdle(kIdleTimeoutMs))
        std::fprintf(err, "zermelo-navigator: the background computations did not finish within %d s; the view may "
                          "lack some overlays\n",
                     kIdleTimeoutMs / 1000);
    const QString path = QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral("default-view.png"));
    std::fputs("zermelo-navigator: no display found (DISPLAY and WAYLAND_DISPLAY are unset), so the window "
               "cannot open; rendering the default view to a PNG instead.\n",
               out);
    QString error;
    if (!renderer.exportTo(path, &error)) {
        std::fprintf(err, "zermelo-navigator: could not write %s: %s\n", qPrintable(path), qPrintable(error));
        return 1;
    }
    std::fprintf(out, "View written to %s\n\n%s\n", qPrintable(QDir::toNativeSeparators(path)),
                 qPrintable(model::resultSummary(renderer.document())));
    return 0;
}

} // namespace zermelo::cli
