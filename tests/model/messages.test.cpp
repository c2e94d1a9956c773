// The messages a student reads: each leads with a plain sentence, numbers are rounded as in the
// rest of the window, positions count from 1, and a typed wind singular in view is flagged.
#include "core_text.h"
#include "experiments.h"
#include "language.h"
#include "result_text.h"
#include "scenario_document.h"
#include "scenario_state.h"

#include "test_support.h"

#include <zermelo/flights/baselines.hpp>

#include <catch2/catch.hpp>

#include <QRegularExpression>

#include <cmath>

using namespace zermelo;
using namespace zermelo::model;

namespace {

/// The value of the results' row `name` ("" when there is none).
QString row(const ScenarioDocument& doc, const QString& name)
{
    for (const auto& [n, v] : resultRows(doc))
        if (n == name)
            return v;
    return {};
}

/// Every "<number> h" in `text`.
QStringList hoursIn(const QString& text)
{
    QStringList out;
    static const QRegularExpression number(QStringLiteral("(-?[0-9]+(?:\\.[0-9]+)?) h\\b"));
    for (auto it = number.globalMatch(text); it.hasNext();)
        out << it.next().captured(1);
    return out;
}

/// The significant digits of a number as written ("0.1000" → 4, "1.424" → 4, "15" → 2).
int significantDigits(QString n)
{
    n.remove(QLatin1Char('-')).remove(QLatin1Char('.'));
    while (n.startsWith(QLatin1Char('0')) && n.size() > 1)
        n.remove(0, 1);
    return static_cast<int>(n.size());
}

} // namespace

TEST_CASE("Messages: the window's reasons lead with a plain sentence, numbers rounded", "[model][messages]")
{
    test::IsolatedSettings settings;
    applyLanguage(Language::English);
    ScenarioDocument doc;
    SearchBudget small;
    small.rays = 400;
    small.steps = 400000;
    doc.setSearchBudget(small);

    SECTION("a typed wind blowing away from B faster than V")
    {
        REQUIRE(doc.setExpressions("-20", "0", {}));
        doc.setAirspeed(10.0);
        doc.setStart(Vec2(-2.0, 0.8));
        doc.setTarget(Vec2(0.0, 0.0));
        REQUIRE(doc.waitForIdle(60000));
        REQUIRE_FALSE(doc.solution());
        const QString why = row(doc, QStringLiteral("Why"));
        INFO(why.toStdString());
        CHECK(why.startsWith(QLatin1String("the wind blows away from B faster than the airship flies (")));
        for (const QString& h : hoursIn(why))
            CHECK(significantDigits(h) <= kReadableDigits);
        // The pursuit, swept downwind, says so in words, with its numbers rounded.
        const QString pursuit = row(doc, QStringLiteral("Pursuit"));
        INFO(pursuit.toStdString());
        CHECK(pursuit.startsWith(QLatin1String("never arrives: it does not reach B in time (still ")));
        for (const QString& h : hoursIn(pursuit))
            CHECK(significantDigits(h) <= kReadableDigits);
        // Czech leads with the same sentence in Czech.
        REQUIRE(applyLanguage(Language::Czech));
        CHECK(diagnosticText(doc.solution().diagnostic).startsWith(QStringLiteral("vítr fouká od B rychleji, než vzducholoď letí (")));
        applyLanguage(Language::English);
    }
    SECTION("a pole in view is flagged under the editor; a smooth wind is not")
    {
        REQUIRE(doc.setExpressions("5/(x+1)", "0", {}));
        const QString warning = diagnosticText(doc.fieldWarning());
        INFO(warning.toStdString());
        CHECK(warning.startsWith(QLatin1String("u = 5/(x+1) is not finite ")));
        CHECK(warning.contains(QLatin1String("x = -1 km")));
        REQUIRE(doc.setExpressions("-10*y", "0", {}));
        CHECK_FALSE(doc.fieldWarning());
        REQUIRE(doc.setExpressions("x/0", "0", {}));
        CHECK(diagnosticText(doc.fieldWarning()).startsWith(QLatin1String("u = x/0 is not finite")));
        CHECK(diagnosticText(doc.fieldWarning()).contains(QLatin1String("(division by zero?)")));
    }
    SECTION("a refused expression counts its position from 1, as a person does")
    {
        ScenarioState s = doc.state();
        s.fieldName = kExpressionFieldName;
        s.uExpression = std::string("1+foo"); // std::string: GCC 12 warns falsely (-Wrestrict) on a literal
        s.vExpression = std::string("0");
        const auto problem = validateState(s);
        REQUIRE(problem);
        CHECK(problem->reason.startsWith(QLatin1String("position 3: unknown name 'foo'")));
    }
}

TEST_CASE("Messages: times in the results follow one rule", "[model][messages][times]")
{
    applyLanguage(Language::English);
    CHECK(formatTime(0.1) == QLatin1String("0.1000"));
    CHECK(formatTime(0.09999999) == QLatin1String("0.1000"));
    CHECK(formatTime(0.2) == QLatin1String("0.2000"));
    CHECK(formatTime(0.26262) == QLatin1String("0.2626"));
    CHECK(formatTime(2.58488) == QLatin1String("2.5849"));
    CHECK(formatTime(0.0158) == QLatin1String("0.0158"));

    test::IsolatedSettings settings;
    ScenarioDocument doc;
    doc.setStart(Vec2(-1.9, 1.3));
    REQUIRE(doc.waitForIdle());
    REQUIRE(doc.solution());
    QStringList all;
    for (const auto& [n, v] : resultRows(doc))
        all << hoursIn(v);
    REQUIRE(all.size() >= 2);
    for (const QString& h : all) {
        INFO(h.toStdString());
        CHECK(h.section(QLatin1Char('.'), 1).size() == 4); // four decimals, every one
    }
}

TEST_CASE("Messages: a custom wind's title names only the parameters it uses", "[model][messages]")
{
    test::IsolatedSettings settings;
    applyLanguage(Language::English);
    ScenarioDocument doc;
    REQUIRE(doc.setExpressions("-10*y", "0", {{"k", 30.0}}));
    CHECK(row(doc, QStringLiteral("Field")) == QLatin1String("Custom wind"));
    REQUIRE(doc.setExpressions("-k*y", "0.5*e", {{"k", 30.0}, {"e2", 1.0}, {"kk", 2.0}}));
    CHECK(row(doc, QStringLiteral("Field")) == QLatin1String("Custom wind (k = 30)"));
    REQUIRE(doc.setExpressions("-k*y*1e2", "kk", {{"k", 30.0}, {"e2", 1.0}, {"kk", 2.0}}));
    CHECK(row(doc, QStringLiteral("Field")) == QLatin1String("Custom wind (k = 30, kk = 2)"));
}

TEST_CASE("Messages: the help on several extremals speaks of the open scenario", "[model][messages][theory]")
{
    test::IsolatedSettings settings;
    applyLanguage(Language::English);
    ScenarioDocument doc; // the linear shear
    REQUIRE(doc.waitForIdle());
    const QString shear = theoryExplanation(doc);
    CHECK_FALSE(shear.contains(QLatin1String("vortex")));
    CHECK(shear.contains(QLatin1String("never focuses")));
    CHECK(shear.contains(QLatin1String("one extremal joins A to B")));
    for (const Experiment& e : experiments())
        if (e.id == QLatin1String("vortex")) {
            doc.loadState(e.state, QStringLiteral("vortex"));
            break;
        }
    REQUIRE(doc.waitForIdle(120000));
    REQUIRE(doc.solution());
    const QString vortex = theoryExplanation(doc);
    CHECK_FALSE(vortex.contains(QLatin1String("never focuses")));
    CHECK(vortex.contains(QStringLiteral("%1 extremals join A to B").arg(doc.solution().candidates.size())));
}

TEST_CASE("Messages: extremals whose headings print alike get the digits that tell them apart", "[model][messages][extremals]")
{
    test::IsolatedSettings settings;
    applyLanguage(Language::English);
    ScenarioDocument doc;
    for (const Experiment& e : experiments())
        if (e.id == QLatin1String("vortex")) {
            doc.loadState(e.state, QStringLiteral("vortex"));
            break;
        }
    // From here two extremals loop round the core with headings at A 0.001° apart: two extremals,
    // not one found twice (they arrive at different times, from different directions).
    doc.setStart(Vec2(-2.0, 1.2));
    REQUIRE(doc.waitForIdle(120000));
    const Solution& s = doc.solution();
    REQUIRE(s);
    QStringList headings;
    int closePairs = 0;
    for (std::size_t i = 0; i < s.candidates.size(); ++i) {
        const QString text = row(doc, QStringLiteral("  %1.").arg(i + 1));
        static const QRegularExpression beta(QStringLiteral("β_A = (-?[0-9.]+)°"));
        const QRegularExpressionMatch m = beta.match(text);
        REQUIRE(m.hasMatch());
        headings << m.captured(1);
        // What is printed is the extremal's heading, to the digits printed.
        const QString digits = m.captured(1).section(QLatin1Char('.'), 1);
        CHECK(std::abs(m.captured(1).toDouble() - wrapAngleSigned(s.candidates[i].headingStart) * 180.0 / kPi)
              <= 0.5 * std::pow(10.0, -digits.size()) + 1e-12);
        for (std::size_t j = 0; j < i; ++j)
            if (std::abs(wrapAngleSigned(s.candidates[i].headingStart - s.candidates[j].headingStart)) < 0.005 * kPi / 180.0) {
                ++closePairs;
                CHECK(std::abs(s.candidates[i].time - s.candidates[j].time) > 1e-3); // distinct extremals
            }
    }
    CHECK(closePairs >= 1);
    INFO(headings.join(QStringLiteral(", ")).toStdString());
    const int listed = static_cast<int>(headings.size());
    headings.removeDuplicates();
    CHECK(headings.size() == listed);
}
