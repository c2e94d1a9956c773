/// Help → About: the version, the licence, the paper the program grew from and the libraries it
/// stands on, in the interface's language.
#pragma once

#include <QString>

class QMessageBox;
class QWidget;

namespace zermelo::ui {

/// The About text (rich text): the version, what the program does, the paper (Navigace
/// vzducholodi), the libraries with their versions (Qt at run time, the others as built) and the
/// MIT licence.
QString aboutText();

/// The About box over `parent`, not yet shown; it deletes itself when closed.
QMessageBox* createAboutBox(QWidget* parent);

/// Opens the About box over `parent` (window-modal; returns at once).
void showAboutBox(QWidget* parent);

} // namespace zermelo::ui
