#include "plane_export.h"

#include "plane_view.h"

#include <QDir>
#include <QFileInfo>
#include <QSvgGenerator>

namespace zermelo::ui {

namespace {

bool writeSvg(PlaneView& view, const QString& path, const QSize& size)
{
    QSvgGenerator gen;
    gen.setFileName(path);
    gen.setSize(size);
    gen.setViewBox(QRect(QPoint(0, 0), size));
    gen.setTitle(PlaneView::tr("Zermelo navigation: plane view"));
    gen.setDescription(PlaneView::tr("Exported by Zermelo Navigator"));
    QCPPainter painter;
    if (!painter.begin(&gen))
        return false;
    view.toPainter(&painter, size.width(), size.height());
    painter.end();
    return QFileInfo(path).size() > 0;
}

} // namespace

QImage renderPlane(PlaneView& view, const QSize& size)
{
    const QSize s = size.isValid() ? size : view.size();
    const PlaneView::ExportScope scope(view);
    return view.toPixmap(s.width(), s.height()).toImage().convertToFormat(QImage::Format_RGB32);
}

bool exportPlane(PlaneView& view, const QString& path, const QSize& size, QString* error)
{
    const auto fail = [error](const QString& m) {
        if (error)
            *error = m;
        return false;
    };
    if (size.width() < 16 || size.height() < 16 || size.width() > 20000 || size.height() > 20000)
        return fail(PlaneView::tr("The size %1 × %2 is out of range (16 to 20000 pixels).").arg(size.width()).arg(size.height()));
    const QString ext = QFileInfo(path).suffix().toLower();
    if (ext != QLatin1String("png") && ext != QLatin1String("pdf") && ext != QLatin1String("svg"))
        return fail(PlaneView::tr("Unknown export format \"%1\": use .png, .pdf or .svg.").arg(ext));
    bool ok = false;
    {
        const PlaneView::ExportScope scope(view);
        if (ext == QLatin1String("png"))
            ok = renderPlane(view, size).save(path, "PNG");
        else if (ext == QLatin1String("pdf"))
            ok = view.savePdf(path, size.width(), size.height(), QCP::epNoCosmetic, PlaneView::tr("Zermelo Navigator"),
                              PlaneView::tr("Zermelo navigation: plane view"));
        else
            ok = writeSvg(view, path, size);
    }
    if (!ok)
        return fail(PlaneView::tr("Could not write %1.").arg(QDir::toNativeSeparators(path)));
    return true;
}

} // namespace zermelo::ui
