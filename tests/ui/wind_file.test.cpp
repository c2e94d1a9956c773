// A wind from a data file in the window: File → Open wind…'s work (the function behind the
// dialog), the field list's entry for the file, the dashed extent of the data on the plane, a file
// that cannot be read, and the sea breeze of the library.
#include "control_panel.h"
#include "main_window.h"
#include "plane_view.h"
#include "results_panel.h"
#include "result_text.h"
#include "test_support.h"
#include "time_plot.h"
#include "wind_files.h"

#include <zermelo/fields/gridded_field.hpp>

#include <QAction>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <catch2/catch.hpp>

#include <cmath>

using namespace zermelo;
using namespace zermelo::model;
using namespace zermelo::ui;
using Window = zermelo::ui::test::WindowFixture;

namespace {

/// A CSV grid of a shear u = 2 + y, v = 1 km/h on 7 × 5 nodes over [20, 26] × [−4, 4] km.
QByteArray shearCsv()
{
    QByteArray out("x [km],y [km],u [km/h],v [km/h]\n");
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 7; ++i) {
            const double y = -4.0 + 2.0 * j;
            out += QByteArray::number(20.0 + i) + ',' + QByteArray::number(y) + ',' + QByteArray::number(2.0 + y) + ",1\n";
        }
    return out;
}

void write(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    REQUIRE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    REQUIRE(f.write(bytes) == bytes.size());
}

bool listed(const QComboBox* combo, const QString& text)
{
    for (int k = 0; k < combo->count(); ++k)
        if (combo->itemText(k) == text)
            return true;
    return false;
}

} // namespace

TEST_CASE("Wind file window: opening one makes the field the file's, listed and outlined; a preset leaves it", "[ui][windfile]")
{
    clearWindFieldCache();
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    const QString path = dir.filePath("shear.csv");
    write(path, shearCsv());
    Window w;
    QComboBox* combo = w.panel().fieldCombo();
    const int presets = combo->count();
    const QString entry = QStringLiteral("Wind from file: shear.csv");
    CHECK_FALSE(listed(combo, entry));
    CHECK_FALSE(w.view().dataExtentDrawn());
    auto* action = w.window.findChild<QAction*>(QStringLiteral("fileOpenWind"));
    REQUIRE(action);
    CHECK(!action->shortcut().isEmpty());
    CHECK(!action->toolTip().isEmpty());

    REQUIRE(w.window.openWindFile(path));
    CHECK(w.window.messageText().isEmpty());
    CHECK(w.doc().state().isWindFile());
    CHECK(combo->count() == presets + 1);
    CHECK(combo->currentText() == entry);
    // No preset's sliders; a line on the file and its grid.
    CHECK(w.window.findChildren<QWidget*>(QRegularExpression(QStringLiteral("^param_"))).isEmpty());
    const auto* formula = w.panel().findChild<QLabel*>(QStringLiteral("fieldFormula"));
    REQUIRE(formula);
    CHECK(formula->text().contains(QStringLiteral("shear.csv")));
    CHECK(formula->text().contains(QStringLiteral("7 × 5")));

    // The dashed rectangle is the data's extent, and in the legend.
    const auto* grid = dynamic_cast<const GriddedWindField*>(w.doc().field().get());
    REQUIRE(grid);
    const std::optional<Box> drawn = w.view().dataExtentDrawn();
    REQUIRE(drawn);
    CHECK(drawn->xMin == 20.0);
    CHECK(drawn->xMax == 26.0);
    CHECK(drawn->yMin == -4.0);
    CHECK(drawn->yMax == 4.0);
    CHECK(drawn->xMin == grid->extent().xMin);
    CHECK(drawn->yMax == grid->extent().yMax);
    REQUIRE(w.window.waitUntilIdle(60000));
    w.view().replot();
    bool inLegend = false;
    for (int k = 0; k < w.view().legend->itemCount(); ++k)
        if (auto* item = dynamic_cast<QCPPlottableLegendItem*>(w.view().legend->item(k)))
            inLegend = inLegend || item->plottable()->name() == QStringLiteral("Wind data (extent)");
    CHECK(inLegend);
    // No NaN anywhere the results say.
    w.window.resultsPanel()->flush();
    for (const auto& [name, value] : w.window.resultsPanel()->shownRows()) {
        INFO(name.toStdString() << ": " << value.toStdString());
        CHECK_FALSE(value.contains(QStringLiteral("nan"), Qt::CaseInsensitive));
        CHECK_FALSE(value.contains(QStringLiteral("inf"), Qt::CaseInsensitive));
    }
    CHECK(resultSummary(w.doc()).contains(QStringLiteral("Wind from file: shear.csv")));

    // A preset chosen from the list leaves the file's wind, and its entry goes.
    combo->setCurrentIndex(combo->findData(QStringLiteral("uniform")));
    CHECK(w.doc().state().fieldName == "uniform");
    CHECK_FALSE(listed(combo, entry));
    CHECK(combo->count() == presets);
    CHECK_FALSE(w.view().dataExtentDrawn());
    // Undone, the file's wind is back, with its entry.
    w.doc().undoStack()->undo();
    CHECK(w.doc().state().isWindFile());
    CHECK(combo->currentText() == entry);
    // Undone once more, the field before the file.
    w.doc().undoStack()->undo();
    CHECK(w.doc().state().fieldName == "linear-shear");
    CHECK_FALSE(listed(combo, entry));
}

TEST_CASE("Wind file window: a file that cannot be read shows the reader's message and changes nothing", "[ui][windfile]")
{
    clearWindFieldCache();
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    const QString path = dir.filePath("ragged.csv");
    write(path, "x,y,u,v\n0,0,1,2\n1,0,1\n");
    Window w;
    const ScenarioState before = w.doc().state();
    const int steps = w.doc().undoStack()->count();
    const int entries = w.panel().fieldCombo()->count();
    CHECK_FALSE(w.window.openWindFile(path));
    CHECK(w.window.messageText().contains(QStringLiteral("ragged.csv")));
    CHECK(w.window.messageText().contains(QStringLiteral("line 3")));
    CHECK(w.doc().state() == before);
    CHECK(w.doc().undoStack()->count() == steps);
    CHECK(w.panel().fieldCombo()->count() == entries);
}

TEST_CASE("Wind file window: a scenario whose wind file is missing is refused naming it, the open one kept", "[ui][windfile]")
{
    clearWindFieldCache();
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    const QString scenario = dir.filePath("lesson.json");
    QByteArray json;
    {
        QFile library(QStringLiteral(":/scenarios/sea-breeze.json"));
        REQUIRE(library.open(QIODevice::ReadOnly));
        json = library.readAll();
    }
    json.replace("../winds/sea-breeze.csv", "gone.csv");
    write(scenario, json);
    Window w;
    const ScenarioState before = w.doc().state();
    CHECK_FALSE(w.window.openScenarioFile(scenario));
    CHECK(w.window.messageText().contains(QStringLiteral("wind_file")));
    CHECK(w.window.messageText().contains(QStringLiteral("gone.csv")));
    CHECK(w.doc().state() == before);
}

TEST_CASE("Wind file window: the sea breeze of the library opens framed on its data and solves inside it", "[ui][windfile][library]")
{
    Window w;
    auto* action = w.window.findChild<QAction*>(QStringLiteral("experiment_sea-breeze"));
    REQUIRE(action);
    action->trigger();
    REQUIRE(w.window.waitUntilIdle(120000));
    const auto* grid = dynamic_cast<const GriddedWindField*>(w.doc().field().get());
    REQUIRE(grid);
    REQUIRE(w.view().dataExtentDrawn());
    const Box extent = grid->extent();
    const Box view = w.view().visibleBox();
    CHECK((view.xMin <= extent.xMin && view.xMax >= extent.xMax && view.yMin <= extent.yMin && view.yMax >= extent.yMax));
    REQUIRE(w.doc().solution());
    for (const PathSample& p : w.doc().solution().best()->path)
        CHECK(extent.contains(p.position()));
    const QLabel* formula = w.panel().findChild<QLabel*>(QStringLiteral("fieldFormula"));
    REQUIRE(formula);
    CHECK(formula->text().contains(QStringLiteral("25 × 17")));
    CHECK(formula->text().contains(QStringLiteral("54.2")));

    // The heading plot's ground speed is the one of the wind at the clock time depart + t:
    // |V·(cos β, sin β) + w(x, y, depart + t)|, against the onshore breeze slower than V.
    TimePlot* plot = w.window.timePlot();
    QCPGraph* speed = nullptr;
    for (int k = 0; k < plot->graphCount(); ++k)
        if (plot->graph(k)->valueAxis() == plot->yAxis2)
            speed = plot->graph(k);
    REQUIRE(speed);
    const std::vector<PathSample>& path = w.doc().solution().best()->path;
    REQUIRE(speed->data()->size() == static_cast<int>(path.size()));
    const double V = w.doc().state().airspeed, depart = w.doc().state().depart;
    for (std::size_t k = 0; k < path.size(); k += path.size() / 8 + 1) {
        const PathSample& p = path[k];
        const Vec2 wind = grid->velocity(p.position(), depart + p.t);
        const double expected = std::hypot(V * std::cos(p.beta) + wind.x(), V * std::sin(p.beta) + wind.y());
        CHECK(speed->data()->at(static_cast<int>(k))->value == Approx(expected).epsilon(1e-9));
        CHECK(speed->data()->at(static_cast<int>(k))->value < V);
    }
}
