/// The width a spin box or a line edit needs to show a text whole, measured in its own font and
/// style, so that it follows the font (presentation mode) instead of a width in pixels.
#pragma once

#include <QString>

class QAbstractSpinBox;
class QLineEdit;

namespace zermelo::ui {

/// The least width of `box` whose edit field shows `text` (the suffix included) unclipped: the
/// text's advance in the box's font, the line edit's margins and cursor, and the style's frame
/// and arrow buttons around the edit field. Follows the font (call it again on a FontChange).
int spinBoxWidthFor(const QAbstractSpinBox& box, const QString& text);

/// Sets the minimum width of `box` to spinBoxWidthFor(box, text).
void fitSpinBoxTo(QAbstractSpinBox& box, const QString& text);

/// The least width of `edit` that shows `text` unclipped: its advance in the edit's font, the
/// line edit's margins and cursor, and the style's frame.
int lineEditWidthFor(const QLineEdit& edit, const QString& text);

} // namespace zermelo::ui
