#include "handout.h"

#include "handout_text.h"
#include "headless_renderer.h"
#include "plane_export.h"
#include "plane_view.h"
#include "time_plot.h"

#include <QAbstractTextDocumentLayout>
#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QPageLayout>
#include <QPdfWriter>
#include <QSaveFile>
#include <QScreen>
#include <QTextDocument>

#include <algorithm>
#include <cmath>
#include <memory>

namespace zermelo::ui {

namespace {

/// The translation context of the handout's drawing.
struct Handout {
    Q_DECLARE_TR_FUNCTIONS(zermelo::ui::Handout)
};

// The page, in millimetres: A4 with even margins; the plane the width of the text, at 0.62 of it
// (close to the window's plane); under it two columns, the scenario and the results at the left,
// the heading plot and the notes on the figure at the right.
constexpr double kMarginMm = 12.0;
constexpr double kFigureAspect = 0.62;    ///< height / width of the plane
constexpr double kGapMm = 3.5;            ///< between the parts, and between the columns
constexpr double kLeftShare = 0.54;       ///< of the text's width, the left column
constexpr double kPlotAspect = 0.5;       ///< height / width of the heading plot
constexpr double kTextPt = 9.0;           ///< the text's font
constexpr double kTitlePt = 15.0;
constexpr double kOnePageScale = 0.85;    ///< the text shrinks at most to this to fit one page
constexpr double kSmallestScale = 0.7;    ///< and at most to this to fit two

const QPageSize kA4(QPageSize::A4);

/// Millimetres in the pixels of `dpi`.
double px(double mm, int dpi) { return mm * dpi / 25.4; }

QSizeF textArea(int dpi)
{
    const QSizeF page = kA4.size(QPageSize::Millimeter);
    return {px(page.width() - 2 * kMarginMm, dpi), px(page.height() - 2 * kMarginMm, dpi)};
}

QSize plotSize(int dpi)
{
    const double width = (textArea(dpi).width() - px(kGapMm, dpi)) * (1.0 - kLeftShare);
    return {static_cast<int>(width), static_cast<int>(width * kPlotAspect)};
}

QString styleSheet(double scale)
{
    return QStringLiteral("h3 { font-size: %1pt; font-weight: bold; margin-top: %2px; margin-bottom: 2px; }"
                          "p { margin-top: 0px; margin-bottom: 3px; }"
                          "td { padding-bottom: 1px; }"
                          "td.name { font-weight: bold; padding-right: 8px; white-space: nowrap; }")
        .arg(10.5 * scale)
        .arg(qRound(7 * scale));
}

/// `doc` set up for the handout's text: its font at `scale`, its style sheet, no margin, `html`.
void setUpText(QTextDocument& doc, const QString& html, double scale, QPaintDevice* device)
{
    doc.documentLayout()->setPaintDevice(device);
    QFont font = QApplication::font();
    font.setPointSizeF(kTextPt * scale);
    doc.setDefaultFont(font);
    doc.setDefaultStyleSheet(styleSheet(scale));
    doc.setDocumentMargin(0);
    doc.setHtml(html);
}

/// A column of text: the document laid out at `width`, in pages of `firstRoom` (the room under
/// what stands above it on the first page), so that no line is cut between the pages.
class Column {
public:
    Column(const QString& html, double width, double firstRoom, double scale, QPaintDevice* device)
        : m_room(std::max(1.0, firstRoom))
    {
        setUpText(m_doc, html, scale, device);
        m_doc.setPageSize(QSizeF(width, m_room));
    }
    /// The document's height past the first page (0 when it fits there).
    double overflow() const { return m_doc.pageCount() > 1 ? m_doc.pageCount() * m_room - m_room : 0.0; }
    /// The room a second page of height `full` gives the rest: whole pages of the document.
    double secondRoom(double full) const { return std::floor(full / m_room) * m_room; }
    /// The first page at `topLeft`, or the rest at `topLeft` (page 2, `full` high).
    void draw(QPainter& painter, const QPointF& topLeft, bool rest, double full)
    {
        const double from = rest ? m_room : 0.0, height = rest ? secondRoom(full) : m_room;
        painter.save();
        painter.translate(topLeft.x(), topLeft.y() - from);
        m_doc.drawContents(&painter, QRectF(0, from, m_doc.pageSize().width(), height));
        painter.restore();
    }
    bool fitsTwoPages(double full) const { return overflow() <= secondRoom(full) + 0.5; }

private:
    QTextDocument m_doc;
    double m_room;
};

/// The height of `html` laid out at `width`, in one piece.
double textHeight(const QString& html, double width, double scale, QPaintDevice* device)
{
    QTextDocument doc;
    setUpText(doc, html, scale, device);
    doc.setTextWidth(width);
    return doc.size().height();
}

/// The plot drawn 1:1 into the rectangle at `topLeft`, at its own (laid out) size.
void drawPlot(QCustomPlot& plot, QCPPainter& painter, const QPointF& topLeft)
{
    painter.save();
    painter.translate(topLeft);
    painter.setClipRect(QRect(QPoint(0, 0), plot.size()));
    plot.toPainter(&painter, plot.width(), plot.height());
    painter.restore();
}

/// The title at the left (wrapped) and the date at the right; returns the height used.
double drawHeader(QPainter& painter, const model::HandoutTexts& text, double width)
{
    QFont dateFont = QApplication::font();
    dateFont.setPointSizeF(kTextPt);
    QFont titleFont = QApplication::font();
    titleFont.setPointSizeF(kTitlePt);
    titleFont.setBold(true);
    painter.setPen(Qt::black);
    painter.setFont(dateFont);
    const double dateWidth = QFontMetricsF(dateFont, painter.device()).horizontalAdvance(text.date) + 2.0;
    const QRectF titleRoom(0, 0, width - dateWidth - 12.0, 1000.0);
    painter.setFont(titleFont);
    const QRectF title = painter.boundingRect(titleRoom, Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignTop, text.title);
    painter.drawText(titleRoom, Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignTop, text.title);
    painter.setFont(dateFont);
    const double baseline = QFontMetricsF(titleFont, painter.device()).ascent();
    painter.drawText(QPointF(width - dateWidth + 2.0, baseline), text.date);
    const double bottom = title.height() + 4.0;
    painter.setPen(QPen(QColor(120, 120, 120), 0.8));
    painter.drawLine(QPointF(0, bottom), QPointF(width, bottom));
    return bottom + 1.0;
}

} // namespace

int handoutResolution()
{
    const QScreen* screen = QGuiApplication::primaryScreen();
    const int dpi = screen ? qRound(screen->logicalDotsPerInchY()) : 96;
    return dpi > 0 ? dpi : 96;
}

QSize handoutFigureSize()
{
    const double width = textArea(handoutResolution()).width();
    return {static_cast<int>(width), static_cast<int>(width * kFigureAspect)};
}

int drawHandout(HeadlessRenderer& renderer, QPdfWriter& writer, const QDate& date)
{
    const int dpi = writer.resolution();
    const model::HandoutTexts text = model::handoutText(renderer.document(), date);
    const QSizeF area = textArea(dpi);
    const double gap = px(kGapMm, dpi), width = area.width();
    const double leftWidth = (width - gap) * kLeftShare, rightWidth = width - gap - leftWidth;

    TimePlot plot(&renderer.document());
    plot.resize(plotSize(dpi));
    plot.setPresentationMode(false); // fits the legend and the labels to the size just set

    QCPPainter painter;
    if (!painter.begin(&writer))
        return 0;
    painter.setMode(QCPPainter::pmVectorized);
    painter.setMode(QCPPainter::pmNoCaching);
    painter.setMode(QCPPainter::pmNonCosmetic);
    const double top = drawHeader(painter, text, width) + gap * 0.5;
    PlaneView& view = renderer.view();
    const PlaneView::ExportScope scope(view);
    view.replot(); // laid out at its size: the view puts its legend where it hides least
    drawPlot(view, painter, QPointF(0, top));
    const double columns = top + view.height() + gap;

    // The right column: the plot's heading, the plot, then the notes on the figure.
    const QString plotHeading = text.hasPath ? QStringLiteral("<h3>%1</h3>").arg(text.plotHeading.toHtmlEscaped()) : QString();
    // One page at the full size, else one page with the text up to kOnePageScale smaller, else
    // two pages, the text smaller only where even two would not hold it.
    std::unique_ptr<Column> left, right;
    double notesTop = columns;
    const auto layOut = [&](double scale) {
        left = std::make_unique<Column>(text.scenarioHtml + text.resultsHtml, leftWidth, area.height() - columns, scale,
                                        &writer);
        notesTop = text.hasPath ? columns + textHeight(plotHeading, rightWidth, scale, &writer) + plot.height() + gap
                                : columns;
        right = std::make_unique<Column>(text.figureHtml, rightWidth, area.height() - notesTop, scale, &writer);
    };
    double scale = 1.0;
    for (; scale >= kOnePageScale - 1e-9; scale -= 0.05) {
        layOut(scale);
        if (left->overflow() == 0.0 && right->overflow() == 0.0)
            break;
    }
    if (scale < kOnePageScale - 1e-9)
        for (scale = 1.0;; scale -= 0.05) {
            layOut(scale);
            if ((left->fitsTwoPages(area.height()) && right->fitsTwoPages(area.height())) || scale <= kSmallestScale + 1e-9)
                break;
        }
    if (text.hasPath) {
        const double headingHeight = textHeight(plotHeading, rightWidth, scale, &writer);
        Column heading(plotHeading, rightWidth, headingHeight + 1.0, scale, &writer);
        heading.draw(painter, QPointF(leftWidth + gap, columns), false, 0.0);
        drawPlot(plot, painter, QPointF(leftWidth + gap, columns + headingHeight));
    }
    left->draw(painter, QPointF(0, columns), false, 0.0);
    right->draw(painter, QPointF(leftWidth + gap, notesTop), false, 0.0);
    int pages = 1;
    if (left->overflow() > 0.0 || right->overflow() > 0.0) {
        writer.newPage();
        ++pages;
        left->draw(painter, QPointF(0, 0), true, area.height());
        right->draw(painter, QPointF(leftWidth + gap, 0), true, area.height());
    }
    painter.end();
    return pages;
}

HandoutResult writeHandout(const model::ScenarioState& state, const QString& path, const QDate& date, int timeoutMs)
{
    HandoutResult result;
    const QString shown = QDir::toNativeSeparators(path);
    if (QFileInfo(path).suffix().toLower() != QLatin1String("pdf")) {
        result.error = Handout::tr("Could not write %1: a handout is a PDF document, its name ends in .pdf.").arg(shown);
        return result;
    }
    const QFileInfo folder(QFileInfo(path).absolutePath());
    if (!folder.isDir()) {
        result.error = PlaneView::tr("Could not write %1: the folder %2 does not exist.")
                           .arg(shown, QDir::toNativeSeparators(folder.filePath()));
        return result;
    }
    HeadlessRenderer renderer(handoutFigureSize());
    renderer.load(state);
    result.settled = renderer.waitUntilIdle(timeoutMs);

    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        result.error = PlaneView::tr("Could not write %1: %2.").arg(shown, file.errorString());
        return result;
    }
    {
        QPdfWriter writer(&file);
        writer.setResolution(handoutResolution());
        writer.setPageLayout(QPageLayout(kA4, QPageLayout::Portrait, QMarginsF(kMarginMm, kMarginMm, kMarginMm, kMarginMm),
                                         QPageLayout::Millimeter));
        writer.setTitle(model::handoutTitle(renderer.document().state()));
        writer.setCreator(Handout::tr("Zermelo Navigator"));
        result.pages = drawHandout(renderer, writer, date);
    }
    if (result.pages == 0 || !file.commit()) {
        const QString why = file.error() != QFileDevice::NoError ? file.errorString() : PlaneView::tr("the disk is full");
        file.cancelWriting();
        result.error = PlaneView::tr("Could not write %1: %2.").arg(shown, why);
        return result;
    }
    result.written = true;
    return result;
}

} // namespace zermelo::ui
