/// Ctrl+Z in a text box: the box's own undo while it holds typing the scenario has not taken,
/// the scenario's undo (Edit → Undo) otherwise.
#pragma once

#include <QHash>
#include <QObject>
#include <QPointer>
#include <QString>

class QWidget;

namespace zermelo::model {
class ScenarioDocument;
}

namespace zermelo::ui {

/// The undo and redo keys in the line edits, spin boxes and expression editors of a window.
///
/// A box has an uncommitted edit while its text differs from the text it showed when the scenario
/// last changed (typing before Enter in a spin box, an expression the core refuses, a parameter
/// list before its pause): then Ctrl+Z undoes that typing in the box, as in any editor, and the
/// redo keys redo it. Otherwise the box's text is the scenario's, and the keys undo and redo the
/// scenario (its QUndoStack) as Edit → Undo does; the box, left for the moment, then shows the
/// scenario's value (a box does not take the document's values while it has the focus) and gets
/// the focus back. So Ctrl+Z never leaves a box and the scenario disagreeing.
class UndoShortcuts : public QObject {
    Q_OBJECT

public:
    /// Watches the boxes inside `window` (an application-wide event filter, removed with this
    /// object, a child of `window`) that edit `document`.
    UndoShortcuts(model::ScenarioDocument* document, QWidget* window);

    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    enum class Key { None, Undo, Redo };
    /// Whether Ctrl+Z (or a redo key) goes to the box itself.
    bool boxTakes(QWidget* box, Key key) const;
    void rememberTexts();
    void runOnScenario(QWidget* box, Key key);

    model::ScenarioDocument* m_doc;
    QWidget* m_window;
    QHash<const QWidget*, QString> m_committed; ///< each box's text when the scenario last changed
    QPointer<QWidget> m_pendingBox;             ///< the box whose key press runs on the scenario
    Key m_pendingKey = Key::None;
};

} // namespace zermelo::ui
