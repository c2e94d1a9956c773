// The panels on their own: the results, the heading plot, the slider with its spin box, and the
// control panel's overlay switches, each over a document of its own.
#include "control_panel.h"
#include "result_text.h"
#include "results_panel.h"
#include "slider_spin.h"
#include "time_plot.h"

#include "../model/test_support.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSignalSpy>
#include <QSlider>

#include <catch2/catch.hpp>

using namespace zermelo;
using namespace zermelo::model;
using namespace zermelo::ui;

TEST_CASE("Panels: the results panel shows the document's rows, T and the status in bold", "[ui][panels]")
{
    model::test::IsolatedSettings settings;
    ScenarioDocument doc;
    REQUIRE(doc.waitForIdle(60000));
    ResultsPanel panel(&doc);
    panel.flush();
    const auto rows = resultRows(doc);
    const auto shown = panel.shownRows();
    REQUIRE(shown.size() == static_cast<qsizetype>(rows.size()));
    for (std::size_t k = 0; k < rows.size(); ++k) {
        CHECK(shown[static_cast<qsizetype>(k)] == rows[k]);
        CHECK(panel.rowBold(static_cast<int>(k)) == isKeyRow(rows[k].first)); // T and the status
    }
    CHECK(isKeyRow(QStringLiteral("T")));
    CHECK(isKeyRow(QStringLiteral("Status")));
    CHECK_FALSE(isKeyRow(QStringLiteral("V")));
    CHECK(panel.text() == resultSummary(doc));
    const auto* value = panel.findChild<QLabel*>(QStringLiteral("resultValue_0"));
    REQUIRE(value);
    CHECK(value->font().pointSizeF() == 10.0);
    panel.setPresentationMode(true);
    CHECK(value->font().pointSizeF() == 16.0);
    // A new solution reaches the panel through the event loop.
    doc.setStart(Vec2(1.5, 1.0));
    QCoreApplication::processEvents();
    CHECK(panel.text().contains(QStringLiteral("(1.500, 1.000) km")));
}

TEST_CASE("Panels: the heading plot follows the optimal path", "[ui][panels]")
{
    model::test::IsolatedSettings settings;
    ScenarioDocument doc;
    TimePlot plot(&doc);
    REQUIRE(doc.solution());
    CHECK(plot.headingPoints() == static_cast<int>(doc.solution().best()->path.size()));
    CHECK(plot.xAxis->range().upper == Approx(doc.solution().travelTime));
    plot.setCursorTime(0.5 * doc.solution().travelTime);
    // The frames of a drag are drawn without antialiasing, the one after it in full.
    REQUIRE(plot.graphCount() == 2);
    CHECK(plot.graph(0)->antialiased());
    doc.beginInteraction();
    CHECK_FALSE(plot.graph(0)->antialiased());
    CHECK_FALSE(plot.graph(1)->antialiased());
    doc.endInteraction();
    CHECK(plot.graph(0)->antialiased());
    CHECK(plot.graph(1)->antialiased());
    // No path, no curve.
    doc.setStart(doc.state().target);
    CHECK(plot.headingPoints() == 0);
}

TEST_CASE("Panels: a slider and its spin box stay in step", "[ui][panels]")
{
    SliderSpin linear(0.0, 10.0, false, -100.0, 100.0, 2, QStringLiteral(" km"));
    QSignalSpy edited(&linear, &SliderSpin::valueEdited);
    linear.setValue(5.0);
    CHECK(edited.isEmpty()); // programmatic: no edit
    CHECK(linear.slider()->value() == 500);
    linear.slider()->setValue(250); // the user drags
    REQUIRE(edited.size() == 1);
    CHECK(edited.front().front().toDouble() == Approx(2.5));
    CHECK(linear.spinBox()->value() == Approx(2.5));
    linear.spinBox()->setValue(50.0); // beyond the slider's sweep, inside the spin box's range
    CHECK(linear.slider()->value() == 1000);
    CHECK(linear.value() == 50.0);
    CHECK(edited.size() == 2);

    SliderSpin log(0.1, 10.0, true, 0.001, 1000.0, 3, QString());
    log.setValue(1.0);
    CHECK(log.slider()->value() == 500); // the geometric middle
    log.slider()->setValue(1000);
    CHECK(log.value() == Approx(10.0));
    log.slider()->setValue(750);
    CHECK(log.value() == Approx(3.16).epsilon(1e-3)); // three significant digits
    QSignalSpy started(&log, &SliderSpin::interactionStarted), finished(&log, &SliderSpin::interactionFinished);
    emit log.slider()->sliderPressed();
    emit log.slider()->sliderReleased();
    CHECK(started.size() == 1);
    CHECK(finished.size() == 1);
}

TEST_CASE("Panels: the control panel's switches are the document's overlays", "[ui][panels]")
{
    model::test::IsolatedSettings settings;
    ScenarioDocument doc;
    ControlPanel panel(&doc);
    const std::pair<const char*, bool Overlays::*> switches[] = {
        {"showQuiver", &Overlays::quiver},           {"showWindSpeed", &Overlays::windSpeed},
        {"showFastRegion", &Overlays::fastRegion},   {"showOtherExtremals", &Overlays::otherExtremals},
        {"showBackwardFamily", &Overlays::backwardFamily}, {"showForwardFan", &Overlays::forwardFan},
        {"showWavefronts", &Overlays::wavefronts},   {"showTimeToGo", &Overlays::timeToGo},
        {"showBaselines", &Overlays::baselines}};
    for (const auto& [name, on] : switches) {
        QCheckBox* box = panel.overlayBox(QLatin1String(name));
        REQUIRE(box);
        INFO(name);
        CHECK(box->isChecked() == doc.state().overlays.*on);
        box->toggle(); // the user
        CHECK(doc.state().overlays.*on == box->isChecked());
        Overlays o = doc.state().overlays; // the document (an undo, a file)
        o.*on = !(o.*on);
        doc.setOverlays(o);
        CHECK(box->isChecked() == o.*on);
    }
    CHECK(doc.undoStack()->count() == 18);
    // The parameters follow the field.
    doc.setFieldName("vortex");
    CHECK(panel.parameterControl("r0"));
    CHECK_FALSE(panel.parameterControl("h"));
    panel.parameterControl("k")->spinBox()->setValue(5.0);
    CHECK(doc.state().parameters.at("k") == 5.0);
    panel.startX()->setValue(0.25);
    CHECK(doc.state().start.x() == 0.25);
    REQUIRE(doc.waitForIdle(60000));
}

TEST_CASE("Panels: the heading plot's \"No optimal path\" and legend stay readable on a projector", "[ui][panels][presentation]")
{
    model::test::IsolatedSettings settings;
    ScenarioDocument doc;
    TimePlot plot(&doc);
    const int width = GENERATE(220, 330, 700);
    const bool presentation = GENERATE(false, true);
    INFO(width << " px, presentation " << presentation);
    plot.resize(width, 260);
    plot.show();
    plot.setPresentationMode(presentation);
    plot.replot();
    // The legend in its corner covers no tick: the ticks point out of the axis rect. Where the
    // plot is too narrow for it beside the curves, it goes (the coloured axis labels name them).
    CHECK(plot.legend->visible() == (width >= (presentation ? 640 : 360)));
    for (const QCPAxis* a : {plot.xAxis, plot.yAxis, plot.yAxis2}) {
        CHECK(a->tickLengthIn() == 0);
        CHECK(a->subTickLengthIn() == 0);
        CHECK(a->tickLengthOut() > 0);
    }
    // The axis labels fit along their axes: the ground speed's is not cut at the top.
    for (const QCPAxis* a : {plot.yAxis, plot.yAxis2})
        CHECK(QFontMetricsF(a->labelFont()).horizontalAdvance(a->label()) <= plot.axisRect()->height());
    // No path: the words, whole and inside the plot, in as many lines as it takes.
    doc.setStart(doc.state().target);
    REQUIRE(doc.waitForIdle(60000));
    plot.replot();
    const QCPItemText* empty = nullptr;
    for (int k = 0; k < plot.itemCount(); ++k)
        if (auto* t = qobject_cast<QCPItemText*>(plot.item(k)); t && t->visible())
            empty = t;
    REQUIRE(empty);
    CHECK(QString(empty->text()).replace(QLatin1Char('\n'), QLatin1Char(' ')) == QStringLiteral("No optimal path"));
    const QRectF box(empty->topLeft->pixelPosition(), empty->bottomRight->pixelPosition());
    INFO("text box " << box.left() << ".." << box.right() << " x " << box.top() << ".." << box.bottom());
    CHECK(QRectF(plot.rect()).contains(box));
}
