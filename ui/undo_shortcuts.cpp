#include "undo_shortcuts.h"

#include "scenario_document.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTimer>
#include <QUndoStack>

namespace zermelo::ui {

namespace {

/// The box a key event to `o` edits: a spin box (also for its inner line edit), a line edit or a
/// plain-text editor; null for anything else.
QWidget* boxOf(QObject* o)
{
    auto* w = qobject_cast<QWidget*>(o);
    if (!w)
        return nullptr;
    if (auto* spin = qobject_cast<QAbstractSpinBox*>(w->parentWidget()); spin && qobject_cast<QLineEdit*>(w))
        return spin;
    if (qobject_cast<QAbstractSpinBox*>(w) || qobject_cast<QLineEdit*>(w) || qobject_cast<QPlainTextEdit*>(w))
        return w;
    if (auto* edit = qobject_cast<QPlainTextEdit*>(w->parentWidget()); edit && edit->viewport() == w)
        return edit;
    return nullptr;
}

QString textOf(const QWidget* box)
{
    if (const auto* spin = qobject_cast<const QAbstractSpinBox*>(box))
        return spin->text();
    if (const auto* line = qobject_cast<const QLineEdit*>(box))
        return line->text();
    if (const auto* edit = qobject_cast<const QPlainTextEdit*>(box))
        return edit->toPlainText();
    return {};
}

bool localRedo(const QWidget* box)
{
    if (const auto* spin = qobject_cast<const QAbstractSpinBox*>(box)) {
        const auto* line = spin->findChild<const QLineEdit*>();
        return line && line->isRedoAvailable();
    }
    if (const auto* line = qobject_cast<const QLineEdit*>(box))
        return line->isRedoAvailable();
    if (const auto* edit = qobject_cast<const QPlainTextEdit*>(box))
        return edit->document()->isRedoAvailable();
    return false;
}

bool isRedo(const QKeyEvent* e)
{
    const QKeyCombination k = e->keyCombination();
    return e->matches(QKeySequence::Redo) || k == QKeyCombination(Qt::ControlModifier | Qt::ShiftModifier, Qt::Key_Z)
        || k == QKeyCombination(Qt::ControlModifier, Qt::Key_Y);
}

} // namespace

UndoShortcuts::UndoShortcuts(model::ScenarioDocument* document, QWidget* window)
    : QObject(window), m_doc(document), m_window(window)
{
    // After the scenario changed the panels have shown it (queued: after their own slots).
    connect(document, &model::ScenarioDocument::scenarioChanged, this, &UndoShortcuts::rememberTexts, Qt::QueuedConnection);
    qApp->installEventFilter(this);
    QTimer::singleShot(0, this, &UndoShortcuts::rememberTexts);
}

void UndoShortcuts::rememberTexts()
{
    m_committed.clear();
    for (QWidget* w : m_window->findChildren<QWidget*>())
        if (boxOf(w) == w)
            m_committed.insert(w, textOf(w));
}

bool UndoShortcuts::boxTakes(QWidget* box, Key key) const
{
    if (key == Key::Redo)
        return localRedo(box); // the box's own redo exists only after its own undo of typing
    const auto it = m_committed.constFind(box);
    return it != m_committed.constEnd() && *it != textOf(box);
}

void UndoShortcuts::runOnScenario(QWidget* box, Key key)
{
    // Out of the box for the moment, so that it shows the scenario's value, then back.
    const QPointer<QWidget> focus(box);
    box->clearFocus();
    if (key == Key::Undo)
        m_doc->undoStack()->undo();
    else
        m_doc->undoStack()->redo();
    if (focus)
        focus->setFocus(Qt::ShortcutFocusReason);
}

bool UndoShortcuts::eventFilter(QObject* watched, QEvent* event)
{
    const QEvent::Type type = event->type();
    if (type == QEvent::LanguageChange && watched == m_window) {
        // The window builds its controls anew in the new language (other boxes, other texts: 1,250
        // for 1.250): what they show then is the scenario's, nothing typed.
        QTimer::singleShot(0, this, &UndoShortcuts::rememberTexts);
        return false;
    }
    if (type != QEvent::ShortcutOverride && type != QEvent::KeyPress)
        return false;
    auto* key = static_cast<QKeyEvent*>(event);
    const Key which = key->matches(QKeySequence::Undo) ? Key::Undo : isRedo(key) ? Key::Redo : Key::None;
    QWidget* box = which == Key::None ? nullptr : boxOf(watched);
    if (!box || !m_window->isAncestorOf(box))
        return false;
    if (type == QEvent::ShortcutOverride) {
        if (boxTakes(box, which))
            return false; // the box overrides the shortcut and undoes its own typing
        // The key press comes to the box (no menu action fires) and runs on the scenario.
        key->accept();
        m_pendingBox = box;
        m_pendingKey = which;
        return true;
    }
    if (m_pendingBox != box || m_pendingKey != which)
        return false;
    m_pendingBox = nullptr;
    m_pendingKey = Key::None;
    runOnScenario(box, which);
    return true;
}

} // namespace zermelo::ui
