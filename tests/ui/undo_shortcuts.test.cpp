// Ctrl+Z in a box (ui/undo_shortcuts.h): the box's own typing while it has some the scenario has
// not taken, the scenario's undo step otherwise; the box and the scenario never disagree.
#include "test_support.h"

#include "expression_edit.h"
#include "language.h"
#include "scenario_document.h"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QTest>
#include <QUndoStack>

using namespace zermelo;
using namespace zermelo::ui;

namespace {

void undoKey(QWidget* w) { QTest::keyClick(w, Qt::Key_Z, Qt::ControlModifier); }
void redoKey(QWidget* w) { QTest::keyClick(w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier); }

/// Selects the box's text and types `text` without committing it (no Enter, focus kept).
void typeInto(QDoubleSpinBox* box, const QString& text)
{
    box->setFocus();
    QTRY_VERIFY(box->hasFocus());
    box->selectAll();
    QTest::keyClicks(box, text);
}

/// Types x = 1.25 into A's box and commits it with Enter: one undo step of the scenario; then
/// lets the boxes show the scenario's texts.
void commitStartX(test::WindowFixture& w, QDoubleSpinBox* ax)
{
    typeInto(ax, QStringLiteral("1.25"));
    QTest::keyClick(ax, Qt::Key_Return);
    REQUIRE(w.doc().state().start.x() == Approx(1.25));
    QCoreApplication::processEvents();
}

} // namespace

TEST_CASE("Undo keys: a box with nothing uncommitted undoes the scenario", "[ui][undo]")
{
    test::WindowFixture w;
    QApplication::setActiveWindow(&w.window);
    QDoubleSpinBox* ax = w.panel().startX();
    const double x0 = w.doc().state().start.x();

    // Typed and committed with Enter: one undo step of the scenario.
    commitStartX(w, ax);
    const int steps = w.doc().undoStack()->index();

    SECTION("Ctrl+Z undoes the scenario, and the box shows it, keeping the focus")
    {
        undoKey(ax);
        CHECK(w.doc().undoStack()->index() == steps - 1);
        CHECK(w.doc().state().start.x() == Approx(x0));
        CHECK(ax->value() == Approx(x0));
        CHECK(ax->hasFocus());
        // And the redo keys redo it, the box again in step.
        QCoreApplication::processEvents();
        redoKey(ax);
        CHECK(w.doc().state().start.x() == Approx(1.25));
        CHECK(ax->value() == Approx(1.25));
    }
    SECTION("typing not yet committed is undone in the box alone; then the scenario")
    {
        typeInto(ax, QStringLiteral("3"));
        REQUIRE(ax->text() != QStringLiteral("1.250"));
        undoKey(ax);
        CHECK(w.doc().undoStack()->index() == steps); // the scenario untouched
        CHECK(w.doc().state().start.x() == Approx(1.25));
        CHECK(ax->value() == Approx(1.25));
        // The box back at the scenario's text: the next Ctrl+Z is the scenario's.
        QTRY_COMPARE(ax->text(), ax->textFromValue(1.25));
        undoKey(ax);
        CHECK(w.doc().state().start.x() == Approx(x0));
        CHECK(ax->value() == Approx(x0));
    }
    SECTION("the wavefront times' box, which keeps its text while focused, shows the undone times")
    {
        auto* times = w.panel().findChild<QLineEdit*>(QStringLiteral("wavefrontTimes"));
        REQUIRE(times);
        const QString before = times->text();
        times->setFocus();
        QTRY_VERIFY(times->hasFocus());
        times->selectAll();
        QTest::keyClicks(times, QStringLiteral("0.1, 0.2"));
        QTest::keyClick(times, Qt::Key_Return);
        REQUIRE(w.doc().state().wavefrontTimes.size() == 2);
        QCoreApplication::processEvents();
        REQUIRE(times->hasFocus());
        undoKey(times);
        CHECK(w.doc().state().wavefrontTimes.empty());
        CHECK(times->text() == before);
        CHECK(times->hasFocus());
        CHECK(w.doc().state().start.x() == Approx(1.25)); // one step, not two
    }
}

TEST_CASE("Undo keys: after a switch of language the boxes' new texts are nothing typed", "[ui][undo][language]")
{
    // Czech writes 1,250 where English writes 1.250: the boxes' texts change with no typing, and
    // Ctrl+Z must still undo the scenario, not a box's typing that never was.
    test::WindowFixture w;
    QApplication::setActiveWindow(&w.window);
    QDoubleSpinBox* ax = w.panel().startX();
    const double x0 = w.doc().state().start.x();
    commitStartX(w, ax);
    const QString english = ax->text();
    REQUIRE(model::applyLanguage(model::Language::Czech));
    QCoreApplication::processEvents();
    QCoreApplication::processEvents();
    ax = w.panel().startX(); // the window built its controls anew
    INFO("English " << english.toStdString() << ", Czech " << ax->text().toStdString());
    CHECK(ax->text() != english); // else the case tests nothing
    ax->setFocus();
    QTRY_VERIFY(ax->hasFocus());
    undoKey(ax);
    CHECK(w.doc().state().start.x() == Approx(x0));
    CHECK(ax->value() == Approx(x0));
    model::applyLanguage(model::Language::English);
}
