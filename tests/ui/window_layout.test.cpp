// The window's layout at the sizes classrooms use (1024 × 768 projectors, 1280 × 800, 1920 × 1080),
// normal and in presentation mode, English and Czech: the plane's share of the width, no panel
// that scrolls sideways, the legend's share of the plane, text a room can read, tick labels that
// keep apart.
#include "main_window.h"

#include "language.h"
#include "plane_view.h"
#include "results_panel.h"
#include "slider_spin.h"
#include "test_support.h"
#include "time_plot.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QDockWidget>
#include <QFontInfo>
#include <QFontMetrics>
#include <QLineEdit>
#include <QScrollArea>
#include <QScrollBar>
#include <QTest>

#include <catch2/catch.hpp>

#include <algorithm>

using namespace zermelo;
using namespace zermelo::model;
using namespace zermelo::ui;

namespace {

/// The window at `size`, laid out (the layout follows a resize through the event loop).
void showAt(MainWindow& w, const QSize& size)
{
    w.resize(size);
    w.show();
    for (int k = 0; k < 5; ++k) {
        QCoreApplication::processEvents();
        QTest::qWait(10);
    }
    w.waitUntilIdle(120000);
    w.planeView()->replot();
}

/// The descendants of `root` whose minimum width does not fit `width`, for the failure message.
QString widest(const QWidget* root, int width)
{
    QStringList out;
    for (const QWidget* c : root->findChildren<QWidget*>())
        if (c->isVisibleTo(root) && std::max(c->minimumSizeHint().width(), c->minimumWidth()) > width)
            out << QStringLiteral("%1 %2 \"%3\": %4 px")
                       .arg(QString::fromLatin1(c->metaObject()->className()), c->objectName(), c->property("title").toString())
                       .arg(std::max(c->minimumSizeHint().width(), c->minimumWidth()));
    return out.join(QStringLiteral("; "));
}

/// The room a line edit gives its text (pixels): its contents less its text margins and the
/// margin QLineEdit keeps on either side (2 px, qlineedit_p.h), less a pixel for the cursor.
int textRoom(const QLineEdit& edit)
{
    const QMargins m = edit.textMargins();
    return edit.contentsRect().width() - m.left() - m.right() - 2 * 2 - 1;
}

/// The spin boxes shown under `root` whose text (value and suffix, in their font) is wider than
/// the room of their edit field, and the line edits whose text, or placeholder while empty, is.
QStringList clippedBoxes(const QWidget* root)
{
    QStringList out;
    const auto check = [&out](const QWidget* w, const QLineEdit& edit, const QString& text) {
        const int need = QFontMetrics(edit.font()).horizontalAdvance(text);
        if (need > textRoom(edit))
            out << QStringLiteral("%1 %2 \"%3\": %4 px in %5 px")
                       .arg(QString::fromLatin1(w->metaObject()->className()),
                            w->objectName().isEmpty() && w->parentWidget() ? w->parentWidget()->objectName() : w->objectName(), text)
                       .arg(need)
                       .arg(textRoom(edit));
    };
    for (const QAbstractSpinBox* box : root->findChildren<QAbstractSpinBox*>()) {
        const auto* edit = box->findChild<QLineEdit*>();
        if (box->isVisible() && edit)
            check(box, *edit, box->text());
    }
    for (const QLineEdit* edit : root->findChildren<QLineEdit*>()) {
        if (!edit->isVisible() || qobject_cast<const QAbstractSpinBox*>(edit->parentWidget()))
            continue;
        check(edit, *edit, edit->text().isEmpty() ? edit->placeholderText() : edit->text());
    }
    return out;
}

/// The pixel extents of an axis' tick labels, in the order along the axis.
std::vector<std::pair<double, double>> tickLabelSpans(const QCPAxis* axis)
{
    std::vector<std::pair<double, double>> out;
    const QFontMetricsF fm(axis->tickLabelFont());
    const QVector<double> ticks = axis->tickVector();
    const QVector<QString> labels = axis->tickVectorLabels();
    const bool horizontal = axis->orientation() == Qt::Horizontal;
    for (qsizetype k = 0; k < ticks.size() && k < labels.size(); ++k) {
        if (!axis->range().contains(ticks[k]))
            continue;
        const double c = axis->coordToPixel(ticks[k]);
        const double half = 0.5 * (horizontal ? fm.horizontalAdvance(labels[k]) : fm.height());
        out.emplace_back(c - half, c + half);
    }
    std::sort(out.begin(), out.end());
    return out;
}

void checkTicksApart(const QCPAxis* axis, const std::string& what)
{
    const auto spans = tickLabelSpans(axis);
    for (std::size_t k = 1; k < spans.size(); ++k) {
        INFO(what << ": tick label " << k << " starts at " << spans[k].first << " px, the previous ends at " << spans[k - 1].second);
        CHECK(spans[k].first - spans[k - 1].second >= 4.0);
    }
}

} // namespace

TEST_CASE("Window layout: the plane keeps its share at classroom sizes, nothing scrolls sideways", "[ui][window][layout]")
{
    ui::test::IsolatedSettings settings;
    const Language language = GENERATE(Language::English, Language::Czech);
    REQUIRE(applyLanguage(language));
    const QSize size = GENERATE(QSize(1024, 768), QSize(1280, 800), QSize(1920, 1080));
    const bool presentation = GENERATE(false, true);
    INFO(languageCode(language).toStdString() << " " << size.width() << "x" << size.height() << (presentation ? " presentation" : " normal"));
    {
        MainWindow w;
        w.setPresentationMode(presentation);
        for (const char* experiment : {"", "experiment_vortex-caustic", "experiment_uniform-unreachable", "experiment_double-gyre-later",
                                        "experiment_sea-breeze"}) {
            INFO("experiment " << (*experiment ? experiment : "default"));
            if (*experiment) {
                auto* a = w.findChild<QAction*>(QLatin1String(experiment));
                REQUIRE(a);
                a->trigger();
            } else {
                w.resetToDefaultScenario();
            }
            showAt(w, size);
            REQUIRE(w.size() == size);

            // Below 1400 px the panels are one side bar and the plane has at least 70 % of the width.
            CHECK(w.compactLayout() == (size.width() < MainWindow::kCompactBelowWidth));
            if (w.compactLayout())
                CHECK(w.planeView()->width() >= 0.7 * w.width());
            else
                CHECK(w.planeView()->width() >= 0.5 * w.width());

            // No panel scrolls sideways: each one's content is as narrow as its dock.
            for (const auto& [dockName, name] : {std::pair{"scenarioDock", "scenarioScroll"}, std::pair{"resultsDock", "resultsScroll"}}) {
                w.findChild<QDockWidget*>(QLatin1String(dockName))->raise(); // a tab of the side bar
                QCoreApplication::processEvents();
                auto* scroll = w.findChild<QScrollArea*>(QLatin1String(name));
                REQUIRE(scroll);
                INFO(name << " viewport " << scroll->viewport()->width() << " px; too wide: "
                          << widest(scroll->widget(), scroll->viewport()->width()).toStdString());
                CHECK_FALSE(scroll->horizontalScrollBar()->isVisible());
                CHECK(scroll->widget()->width() <= scroll->viewport()->width());
            }

            // The legend covers at most a fifth of the plane.
            PlaneView& view = *w.planeView();
            const QRect plane = view.axisRect()->rect();
            if (view.legend->visible()) {
                const QRect legend = view.legend->outerRect();
                INFO("legend " << legend.width() << "x" << legend.height() << " on " << plane.width() << "x" << plane.height()
                               << ": " << view.legendNames().join(QStringLiteral(" | ")).toStdString());
                CHECK(double(legend.width()) * legend.height() <= 0.2 * plane.width() * plane.height() * 1.02);
                CHECK(plane.contains(legend));
                // …in readable type: 16 px on a projector, 10 px otherwise.
                for (int k = 0; k < view.legend->itemCount(); ++k)
                    CHECK(QFontInfo(view.legend->item(k)->font()).pixelSize() >= (presentation ? 16 : 10));
            }
            if (presentation) {
                // Text a room reads: the controls, the results, the plane's ticks.
                CHECK(QFontInfo(w.controlPanel()->font()).pixelSize() >= 16);
                CHECK(QFontInfo(view.xAxis->tickLabelFont()).pixelSize() >= 16);
                for (const auto* label : w.resultsPanel()->findChildren<QLabel*>())
                    if (label->isVisibleTo(w.resultsPanel()))
                        CHECK(QFontInfo(label->font()).pixelSize() >= 16);
            }
            // The heading plot's tick labels never run together (fewer ticks before smaller text).
            w.findChild<QDockWidget*>(QStringLiteral("timePlotDock"))->raise();
            QCoreApplication::processEvents();
            TimePlot& plot = *w.timePlot();
            QTest::qWait(20); // the plot replots by itself once shown at its size
            if (plot.isVisible() && plot.axisRect()->width() > 0) {
                // As many labels as the axes have room for: at least three on a tall axis.
                if (plot.axisRect()->height() > 200) {
                    CHECK(tickLabelSpans(plot.yAxis).size() >= 3);
                    CHECK(tickLabelSpans(plot.yAxis2).size() >= 3);
                }
                checkTicksApart(plot.xAxis, "time axis");
                checkTicksApart(plot.yAxis, "heading axis");
                checkTicksApart(plot.yAxis2, "ground speed axis");
            }
            checkTicksApart(view.xAxis, "plane x axis");
            checkTicksApart(view.yAxis, "plane y axis");
            w.findChild<QDockWidget*>(QStringLiteral("scenarioDock"))->raise();
        }
    }
    applyLanguage(Language::English);
}

TEST_CASE("Window layout: F9 gives the plane the whole window and brings the panels back", "[ui][window][layout]")
{
    ui::test::WindowFixture w(QSize(1024, 768));
    showAt(w.window, QSize(1024, 768));
    auto* f9 = w.window.findChild<QAction*>(QStringLiteral("togglePanels"));
    REQUIRE(f9);
    CHECK(f9->shortcut() == QKeySequence(Qt::Key_F9));
    const int before = w.view().width();
    f9->trigger();
    showAt(w.window, QSize(1024, 768));
    for (QDockWidget* d : w.window.findChildren<QDockWidget*>())
        CHECK_FALSE(d->isVisible());
    CHECK(w.view().width() >= 0.95 * w.window.width());
    f9->trigger();
    showAt(w.window, QSize(1024, 768));
    CHECK(w.window.findChild<QDockWidget*>(QStringLiteral("scenarioDock"))->isVisible());
    CHECK(w.view().width() == Approx(before).margin(4));
}

TEST_CASE("Window layout: crossing 1400 px rearranges the panels both ways", "[ui][window][layout]")
{
    ui::test::WindowFixture w(QSize(1600, 1000));
    showAt(w.window, QSize(1600, 1000));
    CHECK_FALSE(w.window.compactLayout());
    auto* scenario = w.window.findChild<QDockWidget*>(QStringLiteral("scenarioDock"));
    auto* results = w.window.findChild<QDockWidget*>(QStringLiteral("resultsDock"));
    REQUIRE(scenario);
    REQUIRE(results);
    CHECK(w.window.dockWidgetArea(scenario) == Qt::LeftDockWidgetArea);
    CHECK(w.window.tabifiedDockWidgets(scenario).isEmpty());
    showAt(w.window, QSize(1024, 768));
    CHECK(w.window.compactLayout());
    CHECK(w.window.tabifiedDockWidgets(scenario).size() == 2);
    CHECK(w.panel().narrow());
    showAt(w.window, QSize(1600, 1000));
    CHECK_FALSE(w.window.compactLayout());
    CHECK(w.window.dockWidgetArea(scenario) == Qt::LeftDockWidgetArea);
    CHECK(w.window.dockWidgetArea(results) == Qt::RightDockWidgetArea);
    CHECK_FALSE(w.panel().narrow());
}

TEST_CASE("Window layout: every spin box and line edit of the panels shows its text whole, plain and on a projector",
          "[ui][window][layout]")
{
    ui::test::IsolatedSettings settings;
    const Language language = GENERATE(Language::English, Language::Czech);
    REQUIRE(applyLanguage(language));
    const QSize size = GENERATE(QSize(1024, 768), QSize(1280, 800), QSize(1920, 1080));
    const bool presentation = GENERATE(false, true);
    INFO(languageCode(language).toStdString() << " " << size.width() << "x" << size.height() << (presentation ? " presentation" : " normal"));
    {
        MainWindow w;
        w.setPresentationMode(presentation);
        for (const char* experiment : {"", "experiment_vortex-caustic", "experiment_double-gyre-later", "experiment_sea-breeze"}) {
            INFO("experiment " << (*experiment ? experiment : "default"));
            if (*experiment) {
                auto* a = w.findChild<QAction*>(QLatin1String(experiment));
                REQUIRE(a);
                a->trigger();
            } else {
                w.resetToDefaultScenario();
            }
            w.findChild<QDockWidget*>(QStringLiteral("scenarioDock"))->raise(); // a tab of the side bar
            showAt(w, size);
            // The airspeed's box is the one a projector clipped ("10,00 km/h"): it is shown, and fits.
            REQUIRE(w.controlPanel()->airspeedControl()->spinBox()->isVisible());
            const QStringList clipped = clippedBoxes(w.controlPanel());
            INFO("clipped: " << clipped.join(QStringLiteral("; ")).toStdString());
            CHECK(clipped.isEmpty());
        }
    }
    applyLanguage(Language::English);
}
