// The custom wind in the window: editors, live validation, the non-finite flag, the document,
// scenario files, and inputs that must neither crash nor hang.
#include "control_panel.h"
#include "expression_edit.h"
#include "main_window.h"
#include "plane_view.h"
#include "test_support.h"

#include <zermelo/fields/expression_field.hpp>

#include <QComboBox>
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QLineEdit>
#include <QTest>

#include <catch2/catch.hpp>

#include <random>

using namespace zermelo;
using namespace zermelo::model;
using namespace zermelo::ui;
using Catch::Matchers::Contains;
using Catch::Matchers::EndsWith;
using Catch::Matchers::StartsWith;

namespace {

struct Window : ui::test::WindowFixture {
    void chooseCustom()
    {
        QComboBox* combo = panel().fieldCombo();
        const int index = combo->findData(QString::fromLatin1(kExpressionFieldName));
        REQUIRE(index >= 0);
        combo->setCurrentIndex(index);
        REQUIRE(doc().state().isExpression());
    }
    /// Replaces the editor's text as a user would (select all, type), then waits for the debounced
    /// validation, bounded.
    void type(QWidget* editor, const QString& text)
    {
        editor->setFocus();
        QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClick(editor, Qt::Key_Delete);
        QTest::keyClicks(editor, text);
        REQUIRE(panel().validationPending());
        QElapsedTimer t;
        t.start();
        QTRY_VERIFY_WITH_TIMEOUT(!panel().validationPending(), 5000);
        CHECK(t.elapsed() >= ControlPanel::kValidationDelayMs / 2); // debounced, not on every key
    }
    bool solveAndWait() { return doc().waitForIdle(60000); }
};

const ExpressionField* expressionField(const ScenarioDocument& doc)
{
    return dynamic_cast<const ExpressionField*>(doc.field().get());
}

} // namespace

TEST_CASE("Expression UI: the custom wind is a field choice with editors", "[ui][expr]")
{
    Window w;
    QWidget* custom = w.panel().findChild<QWidget*>(QStringLiteral("customWind"));
    REQUIRE(custom);
    CHECK_FALSE(custom->isVisible());
    const int steps = w.doc().undoStack()->count();

    w.chooseCustom();
    CHECK(custom->isVisible());
    CHECK(w.doc().undoStack()->count() == steps + 1);
    // The default is the gentle vortex, valid, with its parameters in the editor.
    const ExpressionField* f = expressionField(w.doc());
    REQUIRE(f);
    CHECK(f->uExpression() == DefaultExpressions::u);
    CHECK(f->parameters() == DefaultExpressions::parameters());
    CHECK(w.panel().uEdit()->text() == QString::fromLatin1(DefaultExpressions::u));
    CHECK(parseParameterText(w.panel().parametersEdit()->text()).parameters == DefaultExpressions::parameters());
    CHECK(w.panel().uErrorText().isEmpty());
    CHECK(w.panel().expressionWarningText().isEmpty());
    CHECK(w.window.windowTitle().startsWith(QStringLiteral("Custom wind")));
    // The Jacobian step follows the size of the view.
    const Box& view = w.doc().state().view;
    CHECK_THAT(f->jacobianStep(), Catch::Matchers::WithinRel(defaultJacobianStep(std::max(view.width(), view.height())), 1e-12));
    REQUIRE(w.solveAndWait());
    CHECK(w.doc().solution());

    // Back to a preset hides the editors; undo returns to the custom wind, editors included.
    w.panel().fieldCombo()->setCurrentIndex(w.panel().fieldCombo()->findData(QStringLiteral("jet")));
    CHECK(w.doc().state().fieldName == "jet");
    CHECK_FALSE(custom->isVisible());
    w.doc().undoStack()->undo();
    CHECK(w.doc().state().isExpression());
    CHECK(custom->isVisible());
    CHECK(w.panel().fieldCombo()->currentData().toString() == QString::fromLatin1(kExpressionFieldName));
}

TEST_CASE("Expression UI: the linear shear typed in gives the preset's optimal time", "[ui][expr]")
{
    // B on the x axis: the preset is solved in closed form, the custom wind by shooting; off the
    // axis both go through the shooting solver.
    const Vec2 target = GENERATE(Vec2(0.0, 0.0), Vec2(0.3, 0.2));
    Window w;
    w.doc().setTarget(target);
    REQUIRE(w.doc().state().fieldName == "linear-shear");
    REQUIRE(w.solveAndWait());
    const Solution preset = w.doc().solution();
    REQUIRE(preset);

    w.chooseCustom();
    const int steps = w.doc().undoStack()->count();
    w.type(w.panel().uEdit(), QStringLiteral("-(10/1)*y"));
    CHECK(w.doc().state().uExpression == "-(10/1)*y");
    CHECK(w.doc().undoStack()->count() == steps + 1); // one undo step for the whole typing
    w.type(w.panel().vEdit(), QStringLiteral("0"));
    w.type(w.panel().parametersEdit(), QString());
    CHECK(w.doc().undoStack()->count() == steps + 3);
    const ExpressionField* f = expressionField(w.doc());
    REQUIRE(f);
    CHECK(f->uExpression() == "-(10/1)*y");
    CHECK(f->vExpression() == "0");
    CHECK(f->parameters().empty());
    CHECK(w.panel().uErrorText().isEmpty());
    CHECK(w.panel().vErrorText().isEmpty());

    REQUIRE(w.solveAndWait());
    const Solution& custom = w.doc().solution();
    REQUIRE(custom);
    CHECK_THAT(custom.travelTime, Catch::Matchers::WithinRel(preset.travelTime, 1e-6));
    CHECK_THAT(custom.headingAtStart, Catch::Matchers::WithinAbs(preset.headingAtStart, 1e-5));
    // Same as the seed's closed form at V = 10, h = 1: the shear is faster than V for |y| > 1,
    // so the |w| > V region is drawn for the custom field as for the preset.
    CHECK(w.doc().field()->velocity(Vec2(0.0, 1.5), kStationaryTime).norm() > w.doc().state().airspeed);

    // Undo steps back through the edits, and the editors follow.
    w.doc().undoStack()->undo();
    w.doc().undoStack()->undo();
    CHECK(w.panel().vEdit()->text() == QString::fromLatin1(DefaultExpressions::v));
    CHECK(w.doc().state().vExpression == DefaultExpressions::v);
}

TEST_CASE("Expression UI: a parse error shows its position and keeps the last good field", "[ui][expr]")
{
    Window w;
    w.chooseCustom();
    w.type(w.panel().uEdit(), QStringLiteral("-10*y"));
    w.type(w.panel().vEdit(), QStringLiteral("0.5*x"));
    REQUIRE(w.solveAndWait());
    REQUIRE(w.doc().solution());
    const WindFieldPtr good = w.doc().field();
    const double time = w.doc().solution().travelTime;
    const int steps = w.doc().undoStack()->count();

    SECTION("unknown name in u")
    {
        w.type(w.panel().uEdit(), QStringLiteral("-10*y + foo"));
        CHECK_THAT(w.panel().uErrorText().toStdString(), Contains("u, position 9") && Contains("foo")); // counted from 1
        CHECK(w.panel().uEdit()->errorPosition() == 8);                                     // the index
        CHECK(w.panel().uEdit()->extraSelections().size() == 1);
        CHECK(w.panel().uEdit()->extraSelections().front().cursor.selectedText() == QStringLiteral("f"));
        CHECK(w.panel().vErrorText().isEmpty());
    }
    SECTION("operator error in v")
    {
        w.type(w.panel().vEdit(), QStringLiteral("x +* y"));
        CHECK_THAT(w.panel().vErrorText().toStdString(), Contains("v, position 4"));
        CHECK(w.panel().vEdit()->errorPosition() == 3);
        CHECK(w.panel().uErrorText().isEmpty());
    }
    SECTION("bad parameter list")
    {
        w.type(w.panel().parametersEdit(), QStringLiteral("k = 1, r0 = two"));
        CHECK_THAT(w.panel().parametersErrorText().toStdString(), Contains("position 13") && Contains("r0"));
    }
    SECTION("reserved parameter name")
    {
        w.type(w.panel().parametersEdit(), QStringLiteral("sin = 1"));
        CHECK_THAT(w.panel().parametersErrorText().toStdString(), Contains("sin"));
    }
    // Nothing was committed: the field, the solution and the undo stack are as before.
    CHECK(w.doc().field() == good);
    CHECK(w.doc().undoStack()->count() == steps);
    CHECK(w.doc().state().uExpression == "-10*y");
    CHECK_FALSE(w.doc().solving());
    CHECK(w.doc().solution().travelTime == time);

    // Fixing the text clears the error and commits.
    w.type(w.panel().uEdit(), QStringLiteral("-9*y"));
    w.type(w.panel().vEdit(), QStringLiteral("0.5*x"));
    w.type(w.panel().parametersEdit(), QStringLiteral("k = 1"));
    CHECK(w.panel().uErrorText().isEmpty());
    CHECK(w.panel().vErrorText().isEmpty());
    CHECK(w.panel().parametersErrorText().isEmpty());
    CHECK(w.panel().uEdit()->extraSelections().isEmpty());
    CHECK(w.doc().state().uExpression == "-9*y");
    CHECK(w.doc().field() != good);
}

TEST_CASE("Expression UI: a wind that is not finite in view is flagged", "[ui][expr]")
{
    Window w;
    w.chooseCustom();
    CHECK(w.panel().expressionWarningText().isEmpty());
    w.type(w.panel().uEdit(), QStringLiteral("sqrt(x)")); // NaN for x < 0, which the view shows
    CHECK(w.panel().uErrorText().isEmpty());
    CHECK(w.doc().state().uExpression == "sqrt(x)");
    // The expression, where, and the consequence: x and y in km, counted as the view shows them.
    CHECK_THAT(w.panel().expressionWarningText().toStdString(),
               StartsWith("u = sqrt(x) is not finite at x = ") && Contains(" km, y = ") && EndsWith("paths through there cannot be flown."));
    CHECK_FALSE(describe(w.doc().fieldWarning()).empty());
    // The solver copes (whatever it reports) in bounded time.
    REQUIRE(w.solveAndWait());

    // Moved out of the bad half-plane, the flag goes.
    w.doc().setView(Box{1.0, 3.0, -1.0, 1.0});
    CHECK(w.panel().expressionWarningText().isEmpty());
    w.doc().setView(Box{-3.0, 3.0, -2.0, 2.0});
    CHECK_FALSE(w.panel().expressionWarningText().isEmpty());
    // A finite wind clears it.
    w.type(w.panel().uEdit(), QStringLiteral("sqrt(x^2 + 1)"));
    CHECK(w.panel().expressionWarningText().isEmpty());
    REQUIRE(w.solveAndWait());
}

TEST_CASE("Expression UI: scenario files carry the custom wind", "[ui][expr][state]")
{
    ScenarioState s = ScenarioState::defaults();
    s.fieldName = kExpressionFieldName;
    s.uExpression = "-k*y + a*sin(pi*x/L)";
    s.vExpression = "k*x*exp(-(x^2+y^2))";
    s.parameters = {{"k", 2.5}, {"a", 0.25}, {"L", 3.0}};
    s.airspeed = 6.0;

    SECTION("round trip")
    {
        const QJsonObject json = s.toJson();
        CHECK(json.value("expressions").toObject().value("u").toString().toStdString() == s.uExpression);
        CHECK(json.value("parameters").toObject().value("L").toDouble() == 3.0);
        QString error;
        const auto back = ScenarioState::fromJson(QJsonDocument::fromJson(QJsonDocument(json).toJson()).object(), &error);
        REQUIRE(back);
        CHECK(error.isEmpty());
        CHECK(*back == s);
        CHECK(back->vExpression == s.vExpression);
        const WindFieldPtr f = buildField(*back);
        CHECK_THAT(f->velocity(Vec2(1.5, 0.0), kStationaryTime).x(), Catch::Matchers::WithinRel(0.25, 1e-12));
    }
    SECTION("a preset saves no expressions")
    {
        CHECK_FALSE(ScenarioState::defaults().toJson().contains("expressions"));
    }
    SECTION("loaded into the window, the editors show it")
    {
        Window w;
        w.doc().loadState(*ScenarioState::fromJson(s.toJson(), nullptr), QStringLiteral("load"));
        CHECK(w.panel().uEdit()->text().toStdString() == s.uExpression);
        CHECK(w.panel().vEdit()->text().toStdString() == s.vExpression);
        CHECK(parseParameterText(w.panel().parametersEdit()->text()).parameters == s.parameters);
        CHECK(expressionField(w.doc()));
        REQUIRE(w.solveAndWait());
    }
    SECTION("a bad expression is refused naming the key and the position")
    {
        QJsonObject j = s.toJson();
        QJsonObject e = j["expressions"].toObject();
        e["u"] = "1+foo";
        j["expressions"] = e;
        QString error;
        CHECK_FALSE(ScenarioState::fromJson(j, &error));
        CHECK_THAT(error.toStdString(), Contains("\"expressions.u\"") && Contains("position 3") && Contains("foo"));

        e["u"] = "x";
        e["v"] = "sin(x";
        j["expressions"] = e;
        CHECK_FALSE(ScenarioState::fromJson(j, &error));
        CHECK_THAT(error.toStdString(), Contains("\"expressions.v\"") && Contains("position 4"));

        e["v"] = 3;
        j["expressions"] = e;
        CHECK_FALSE(ScenarioState::fromJson(j, &error));
        CHECK_THAT(error.toStdString(), Contains("\"expressions.v\"") && Contains("string"));

        j.remove("expressions");
        CHECK_FALSE(ScenarioState::fromJson(j, &error));
        CHECK_THAT(error.toStdString(), Contains("\"expressions\""));
    }
    SECTION("an expression using an undefined parameter is refused")
    {
        QJsonObject j = s.toJson();
        QJsonObject p = j["parameters"].toObject();
        p.remove("L");
        j["parameters"] = p;
        QString error;
        CHECK_FALSE(ScenarioState::fromJson(j, &error));
        CHECK_THAT(error.toStdString(), Contains("\"expressions.u\"") && Contains("'L'"));
    }
}

TEST_CASE("Expression UI: extreme input neither crashes nor hangs", "[ui][expr]")
{
    Window w;
    w.chooseCustom();
    w.type(w.panel().uEdit(), QStringLiteral("-y"));
    const WindFieldPtr good = w.doc().field();
    ExpressionEdit* u = w.panel().uEdit();

    // Bounded by work, not timed: the parser refuses text past its length limit (1024) before it
    // reads it, which the error's position shows; a hang would be the test's timeout.
    const auto validate = [&](const QString& text) {
        u->setPlainText(text); // as a paste would
        w.panel().validateNow();
    };

    SECTION("10,000 characters")
    {
        QString longText;
        while (longText.size() < 10000)
            longText += QStringLiteral("x+");
        validate(longText);
        CHECK_THAT(w.panel().uErrorText().toStdString(), Contains("1024"));
        CHECK(u->errorPosition() == 1024);
        CHECK(w.doc().field() == good);
    }
    SECTION("deep parentheses")
    {
        for (int depth : {100, 511, 1000, 5000}) {
            const QString text = QString(depth, u'(') + u'x' + QString(depth, u')');
            validate(text);
            // Within the length limit the nesting is fine (the wind u = x); beyond it, refused.
            if (text.size() <= 1024)
                CHECK(w.doc().state().uExpression == text.toStdString());
            else
                CHECK_FALSE(w.panel().uErrorText().isEmpty());
        }
        const QString unclosed = QString(3000, u'(') + u'x';
        validate(unclosed);
        CHECK_FALSE(w.panel().uErrorText().isEmpty());
        REQUIRE(w.solveAndWait());
    }
    SECTION("random garbage")
    {
        w.type(w.panel().uEdit(), QStringLiteral("-y"));
        const std::string alphabet = "xy0123456789.+-*/^()?:<>=!&|,;#$@[]{}\"' \t\\ eEpisncoqrtlgab_";
        std::mt19937 rng(20240505);
        for (int k = 0; k < 300; ++k) {
            const int n = std::uniform_int_distribution<int>(0, 80)(rng);
            QString text;
            for (int i = 0; i < n; ++i) {
                const int pick = std::uniform_int_distribution<int>(0, 19)(rng);
                if (pick == 0)
                    text += QChar(std::uniform_int_distribution<int>(1, 0x2FFF)(rng)); // control and non-ASCII
                else
                    text += QChar::fromLatin1(alphabet[std::uniform_int_distribution<std::size_t>(0, alphabet.size() - 1)(rng)]);
            }
            INFO(text.toStdString());
            validate(text);
            // Either refused with a message and a mark inside the text, or committed as the field.
            if (!w.panel().uErrorText().isEmpty())
                CHECK(u->errorPosition() <= static_cast<int>(text.size()));
            else
                CHECK(w.doc().state().uExpression == text.toStdString());
        }
        // A surrogate pair (outside the BMP) is one character for the position.
        validate(QStringLiteral("x + \U0001D465"));
        CHECK_THAT(w.panel().uErrorText().toStdString(), Contains("u, position 5"));
        CHECK(u->extraSelections().front().cursor.selectedText() == QStringLiteral("\U0001D465"));
        // The window stays responsive: background work on whatever was committed finishes.
        REQUIRE(w.solveAndWait());
    }
    SECTION("through the debounce, a long paste")
    {
        QString text;
        while (text.size() < 10000)
            text += QStringLiteral("sin(x)*");
        u->setPlainText(text);
        QTRY_VERIFY_WITH_TIMEOUT(!w.panel().validationPending(), 5000);
        CHECK_FALSE(w.panel().uErrorText().isEmpty());
        CHECK(w.doc().field() == good);
    }
}

// Not a test: the window with a custom wind, a parse error and a non-finite flag, for a person to
// look at. Run explicitly: ui_tests "[.screenshot]"; files go to $ZERMELO_SCREENSHOT_DIR or /tmp.
TEST_CASE("Screenshots of the custom wind", "[.screenshot]")
{
    const QByteArray env = qgetenv("ZERMELO_SCREENSHOT_DIR");
    const QString dir = env.isEmpty() ? QStringLiteral("/tmp") : QString::fromLocal8Bit(env);
    Window w;
    w.window.resize(1600, 1000);
    w.chooseCustom();
    const auto save = [&](const char* name) {
        w.doc().waitForIdle(120000);
        QTest::qWait(50);
        const QString path = dir + QLatin1Char('/') + QString::fromLatin1(name);
        REQUIRE(w.window.grab().save(path));
        WARN("wrote " << path.toStdString());
    };
    save("zermelo-custom.png");
    w.type(w.panel().uEdit(), QStringLiteral("-k*y*exp(-(x^2 + y^2)/r0^2) + 2*foo(x)"));
    save("zermelo-custom-error.png");
    w.type(w.panel().uEdit(), QStringLiteral("-k*y*exp(-(x^2 + y^2)/r0^2) + 2"));
    w.type(w.panel().vEdit(), QStringLiteral("k*x*exp(-(x^2 + y^2)/r0^2) + log(x + 2)"));
    save("zermelo-custom-nan.png");
}
