/// What ties the running program to its installed desktop entry: the window icon and the
/// desktop file name (Wayland's app id, X11's startup notification).
#pragma once

#include <QIcon>
#include <QString>

namespace zermelo::ui {

/// The reverse-DNS application id: the name of the installed .desktop entry (without
/// ".desktop"), of the icon and of the AppStream metainfo.
QString applicationId();

/// The application icon: the SVG drawn for the project, embedded in the executable.
QIcon applicationIcon();

/// Sets the icon of every window and the desktop file name. Call after the QApplication exists.
void applyDesktopIdentity();

} // namespace zermelo::ui
