// The handout's texts (ui/model/handout_text.h): the scenario and the results of a document in
// the results panel's words and numbers, in English and in Czech, and plain words where there is
// no path.
#include "handout_text.h"

#include "core_text.h"
#include "language.h"
#include "result_text.h"
#include "test_support.h"

#include <catch2/catch.hpp>

#include <QRegularExpression>

using namespace zermelo;
using namespace zermelo::model;

namespace {

const QDate kDay(2026, 12, 23);

/// Every text of the handout as plain text.
QString plainText(const HandoutTexts& h)
{
    return h.title + QLatin1Char('\n') + h.date + QLatin1Char('\n')
        + htmlToPlain(h.scenarioHtml + h.resultsHtml + h.figureHtml) + QLatin1Char('\n') + h.plotHeading;
}

/// The default scenario (the linear shear, V = 10, h = 1, A = (−2, 0.8)) with everything computed.
void settle(ScenarioDocument& doc)
{
    doc.loadState(ScenarioState::defaults(), QStringLiteral("defaults"));
    REQUIRE(doc.waitForIdle(60000));
}

/// The plain text has no "nan" and no "inf" (as a word: "information" would be fine).
void checkFinite(const QString& text)
{
    static const QRegularExpression bad(QStringLiteral("\\b(nan|inf)\\b"), QRegularExpression::CaseInsensitiveOption);
    INFO(text.toStdString());
    CHECK_FALSE(text.contains(bad));
}

} // namespace

TEST_CASE("Handout text: the scenario and the results of the document, in the panel's words", "[model][handout]")
{
    test::IsolatedSettings settings;
    REQUIRE(applyLanguage(Language::English));
    ScenarioDocument doc;
    settle(doc);
    const Solution& s = doc.solution();
    REQUIRE(s);
    const HandoutTexts h = handoutText(doc, kDay);
    const QString text = plainText(h);
    INFO(text.toStdString());

    CHECK(h.hasPath);
    CHECK(h.title == presetTitle(*findPreset("linear-shear")));
    CHECK(h.date.contains(QLatin1String("2026")));
    CHECK(h.date.contains(QLatin1String("December")));
    SECTION("the scenario: the field's formula and parameter, V, A, B")
    {
        CHECK(text.contains(presetFormula(*findPreset("linear-shear"))));
        CHECK(text.contains(QStringLiteral("h = %1").arg(formatNumber(1.0, 6, 'g'))));
        CHECK(text.contains(QStringLiteral("%1 km/h").arg(formatNumber(doc.state().airspeed, 3))));
        CHECK(text.contains(QStringLiteral("(%1, %2) km").arg(formatNumber(-2.0), formatNumber(0.8))));
        CHECK(text.contains(QStringLiteral("(%1, %2) km").arg(formatNumber(0.0), formatNumber(0.0))));
    }
    SECTION("the results: T in h and min, the headings, the check, every extremal with its class")
    {
        CHECK(text.contains(QStringLiteral("%1 h = %2 min").arg(formatNumber(s.travelTime, 4), formatNumber(s.travelTime * 60.0, 2))));
        CHECK(text.contains(QStringLiteral("%1°").arg(formatNumber(wrapAngleSigned(s.headingAtStart) * 180.0 / kPi, 2))));
        CHECK(text.contains(QStringLiteral("%1°").arg(formatNumber(wrapAngleSigned(s.headingAtTarget) * 180.0 / kPi, 2))));
        CHECK(text.contains(globalCheckText(s)));
        REQUIRE_FALSE(s.candidates.empty());
        for (const Extremal& e : s.candidates) {
            CHECK(text.contains(formatNumber(e.time, 4)));
            CHECK(text.contains(extremalClassText(e)));
        }
        CHECK(text.contains(QLatin1String("globally optimal")));
    }
    SECTION("the baselines with their times and the savings")
    {
        REQUIRE(doc.flights().pursuit);
        REQUIRE(doc.flights().straightTrack);
        CHECK(text.contains(QLatin1String("Pursuit")));
        CHECK(text.contains(QLatin1String("Straight track")));
        for (const auto& baseline : {doc.flights().pursuit, doc.flights().straightTrack})
            if (baseline->arrived)
                CHECK(text.contains(formatNumber(baseline->time, 4)));
        CHECK(text.contains(QLatin1String("the optimum saves")));
    }
    SECTION("the rows are the results panel's")
    {
        for (const auto& [name, value] : resultRows(doc))
            CHECK(text.contains(value));
    }
    SECTION("what the figure shows: the path, the other extremals, the baselines, the wind")
    {
        const QStringList notes = figureNotes(doc);
        CHECK(notes.size() >= 4);
        CHECK(text.contains(QLatin1String("optimal path")));
        CHECK(text.contains(QLatin1String("wind")));
        CHECK(text.contains(QLatin1String("pursuit")));
        for (const QString& note : notes)
            CHECK(text.contains(note));
    }
    checkFinite(text);
}

TEST_CASE("Handout text: in Czech, with Czech words and decimal commas", "[model][handout][translation]")
{
    test::IsolatedSettings settings;
    REQUIRE(applyLanguage(Language::Czech));
    ScenarioDocument doc;
    settle(doc);
    const HandoutTexts h = handoutText(doc, kDay);
    const QString text = plainText(h);
    applyLanguage(Language::English);
    INFO(text.toStdString());
    for (const char* word : {"Scénář", "Výsledky", "optimální", "Co ukazuje obrázek", "prosince"})
        CHECK(text.contains(QString::fromUtf8(word)));
    static const QRegularExpression comma(QStringLiteral("\\d,\\d")), point(QStringLiteral("\\d\\.\\d"));
    CHECK(text.contains(comma));
    CHECK_FALSE(text.contains(point));
    CHECK_FALSE(text.contains(QLatin1String("Results")));
    checkFinite(text);
}

TEST_CASE("Handout text: no path is said in plain words, with no NaN", "[model][handout]")
{
    test::IsolatedSettings settings;
    REQUIRE(applyLanguage(Language::English));
    ScenarioDocument doc;
    SECTION("an unreachable start: a uniform wind faster than the airship, blowing away from B")
    {
        ScenarioState st = ScenarioState::defaults();
        st.fieldName = "uniform";
        st.parameters = {{"u0", 15.0}, {"v0", 0.0}};
        st.start = Vec2(2.0, 0.0);
        doc.loadState(st, QStringLiteral("unreachable"));
        REQUIRE(doc.waitForIdle(60000));
        REQUIRE_FALSE(doc.solution());
        const HandoutTexts h = handoutText(doc, kDay);
        const QString text = plainText(h);
        INFO(text.toStdString());
        CHECK_FALSE(h.hasPath);
        CHECK(noPathText(doc).startsWith(QLatin1String("B cannot be reached from A: ")));
        CHECK(text.contains(noPathText(doc)));
        CHECK(text.contains(QLatin1String("No optimal path is drawn")));
        checkFinite(text);
    }
    SECTION("the start at the target")
    {
        doc.setStart(doc.state().target);
        REQUIRE(doc.waitForIdle(60000));
        REQUIRE_FALSE(doc.solution());
        const HandoutTexts h = handoutText(doc, kDay);
        const QString text = plainText(h);
        INFO(text.toStdString());
        CHECK_FALSE(h.hasPath);
        CHECK(text.contains(QLatin1String("The start A is at the target B")));
        checkFinite(text);
    }
}

TEST_CASE("Handout text: a custom wind shows its two expressions, a titled scenario its title", "[model][handout]")
{
    REQUIRE(applyLanguage(Language::English));
    ScenarioState st = ScenarioState::defaults();
    st.fieldName = kExpressionFieldName;
    st.parameters = DefaultExpressions::parameters();
    st.title = QStringLiteral("A gentle vortex");
    CHECK(fieldFormula(st) == QStringLiteral("u(x, y) = %1, v(x, y) = %2 (km/h)").arg(QLatin1String(DefaultExpressions::u),
                                                                                      QLatin1String(DefaultExpressions::v)));
    CHECK(handoutTitle(st) == QLatin1String("A gentle vortex"));
    st.title.clear();
    CHECK(handoutTitle(st) == QLatin1String("Custom wind"));
    CHECK(htmlToPlain(QStringLiteral("<p>a &lt; b &amp; c</p>")) == QLatin1String("a < b & c\n"));
}
