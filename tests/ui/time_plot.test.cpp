// The heading plot (ui/time_plot.h) against the results: the curve continuous, and in the range
// in which the results print β_A and β_B, so that the plot and the results agree.
#include "time_plot.h"

#include "result_text.h"
#include "language.h"
#include "scenario_document.h"
#include "../model/test_support.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace zermelo;
using namespace zermelo::model;
using namespace zermelo::ui;

namespace {

/// The results' β_B in degrees, read back from its text ("-129.76°").
double resultsHeadingAtTarget(const ScenarioDocument& doc)
{
    for (const auto& [name, value] : resultRows(doc))
        if (name == QStringLiteral("β_B")) {
            QString v = value;
            v.remove(QChar(0x00B0));
            bool ok = false;
            const double d = interfaceLocale().toDouble(v, &ok);
            REQUIRE(ok);
            return d;
        }
    FAIL("no β_B row");
    return 0.0;
}

} // namespace

TEST_CASE("Time plot: the heading curve agrees with the results' β_B", "[ui][time-plot]")
{
    test::IsolatedSettings settings;
    applyLanguage(Language::English);
    ScenarioDocument doc; // the linear shear
    TimePlot plot(&doc);
    // From the east of B, north of the calm line: the heading turns from west-north-west through
    // 180° to south-west, flying most of the time beyond 180°.
    doc.setStart(Vec2(2.0, 0.5));
    REQUIRE(doc.waitForIdle());
    REQUIRE(doc.solution());
    const auto& path = doc.solution().best()->path;
    const double betaA = wrapAngleSigned(path.front().beta) * 180.0 / kPi;
    const double betaB = wrapAngleSigned(doc.solution().headingAtTarget) * 180.0 / kPi;
    REQUIRE(betaA > 90.0);   // the curve crosses 180°: the case where plot and results could disagree
    REQUIRE(betaB < -90.0);

    const QSharedPointer<QCPGraphDataContainer> data = plot.graph(0)->data();
    REQUIRE(data->size() == static_cast<int>(path.size()));
    double previous = data->begin()->value;
    for (auto it = data->begin(); it != data->end(); ++it) {
        CHECK(std::abs(it->value - previous) < 10.0); // one continuous curve
        previous = it->value;
    }
    const double last = (data->end() - 1)->value;
    CHECK(last == Approx(betaB).margin(1e-6));
    CHECK(last == Approx(resultsHeadingAtTarget(doc)).margin(0.006)); // as printed, to 2 decimals
    // The axis shows the curve where the results put it.
    CHECK(plot.yAxis->range().contains(resultsHeadingAtTarget(doc)));
    CHECK(plot.yAxis->range().upper < 180.0 + 1.0);
}
