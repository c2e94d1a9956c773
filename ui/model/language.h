/// The language of the interface: English (the source texts) or Czech (zermelo_cs.qm, embedded
/// under :/i18n), chosen from the system locale or by the user, switchable while running.
#pragma once

#include <QLocale>
#include <QString>

#include <optional>

namespace zermelo::model {

/// What the user chose; System follows QLocale::system().
enum class Language { System, English, Czech };

/// "system", "en", "cs": the form kept in the settings.
QString languageCode(Language language);
/// The inverse of languageCode(); anything else is System.
Language languageFromCode(const QString& code);

/// The language shown for a choice: System is Czech for a Czech or Slovak locale (the paper's
/// readers), English otherwise.
Language resolveLanguage(Language choice, const QLocale& system = QLocale::system());

/// Installs the translators of the resolved language into the application (the program's and,
/// where the system has it, Qt's own qtbase_cs for the standard dialogs) and removes the previous
/// ones; every widget then receives QEvent::LanguageChange. False if the Czech catalogue could not
/// be loaded (the interface then stays English).
bool applyLanguage(Language choice);

/// The language applied last (English before any applyLanguage()).
Language currentLanguage();

/// The locale of the interface language (Czech: "0,2626"; English: "0.2626"), without group
/// separators; applyLanguage() makes it QLocale's default, so spin boxes and plots follow it.
/// Files, CSV and the command line keep the C locale (QString::number).
QLocale interfaceLocale();

/// A number as the interface shows it: in interfaceLocale(), with `precision` digits after the
/// decimal point ('f') or significant digits ('g'). Every number the user reads goes through here.
QString formatNumber(double value, int precision = 3, char format = 'f');

/// A measured number a person reads in a sentence (a diagnostic's argument): kReadableDigits
/// significant digits, trailing zeros dropped ("2.585", "0.05", "-204.4").
QString formatReadable(double value);

/// A time in hours, the one rule for every time the window shows (the results, the global check,
/// the plane's and the animation's labels): four decimals (a third of a second), so that times
/// side by side have as many ("0.1000" beside "0.2000", "0.0158", "2.5849").
QString formatTime(double hours);

/// A time on the wind's clock as hours and minutes, h:mm ("0:10", "1:30", "-0:10", "26:00"); the
/// minutes get two decimals, in interfaceLocale(), where they are not whole ("0:07,38" in Czech).
QString formatClock(double hours);
/// Reads formatClock's "h:mm" (or "h:mm.mm", "-h:mm") or a plain number of hours in
/// interfaceLocale() ("1.5", "1,5" in Czech); std::nullopt for anything else, minutes of 60 or
/// more, or a value that is not finite.
std::optional<double> parseClock(const QString& text);

} // namespace zermelo::model
