/// The texts of the Qt-free core (preset titles and formulas, parameter descriptions, solver,
/// baseline and field-construction messages) in the language of the interface.
#pragma once

#include <QString>
#include <QStringList>

#include <string>

namespace zermelo::ui {

/// The English core text in the current language (QCoreApplication::translate, context
/// "zermelo::ui::CoreText"). A text that is not in the table is matched against the message
/// patterns, whose numbers and names are carried over (each itself mapped, so a pattern's tail
/// can be another pattern); an unknown text comes back unchanged.
QString coreText(const QString& english);
QString coreText(const std::string& english);

/// The English message patterns, with %1… where the core puts numbers and names (tests).
QStringList coreTextPatterns();

} // namespace zermelo::ui
