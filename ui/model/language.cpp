#include "language.h"

#include <zermelo/base/diagnostic.hpp>

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QTranslator>

#include <algorithm>
#include <cmath>
#include <memory>

namespace zermelo::model {

namespace {

struct Installed {
    std::unique_ptr<QTranslator> app;
    std::unique_ptr<QTranslator> qt;
    Language language = Language::English;
};

Installed& installed()
{
    static Installed state;
    return state;
}

void remove(std::unique_ptr<QTranslator>& translator)
{
    if (translator) {
        QCoreApplication::removeTranslator(translator.get());
        translator.reset();
    }
}

} // namespace

QString languageCode(Language language)
{
    switch (language) {
    case Language::English: return QStringLiteral("en");
    case Language::Czech: return QStringLiteral("cs");
    case Language::System: break;
    }
    return QStringLiteral("system");
}

Language languageFromCode(const QString& code)
{
    if (code == QLatin1String("en"))
        return Language::English;
    if (code == QLatin1String("cs"))
        return Language::Czech;
    return Language::System;
}

Language resolveLanguage(Language choice, const QLocale& system)
{
    if (choice != Language::System)
        return choice;
    const QLocale::Language l = system.language();
    return l == QLocale::Czech || l == QLocale::Slovak ? Language::Czech : Language::English;
}

bool applyLanguage(Language choice)
{
    Installed& s = installed();
    const Language target = resolveLanguage(choice);
    remove(s.app);
    remove(s.qt);
    s.language = Language::English;
    QLocale::setDefault(interfaceLocale());
    if (target != Language::Czech)
        return true;
    auto app = std::make_unique<QTranslator>();
    if (!app->load(QStringLiteral(":/i18n/zermelo_cs.qm")))
        return false;
    auto qt = std::make_unique<QTranslator>();
    if (qt->load(QStringLiteral("qtbase_cs"), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(qt.get());
    else
        qt.reset();
    QCoreApplication::installTranslator(app.get());
    s.app = std::move(app);
    s.qt = std::move(qt);
    s.language = Language::Czech;
    QLocale::setDefault(interfaceLocale());
    return true;
}

Language currentLanguage() { return installed().language; }

QLocale interfaceLocale()
{
    QLocale locale = currentLanguage() == Language::Czech ? QLocale(QLocale::Czech, QLocale::CzechRepublic)
                                                          : QLocale(QLocale::English, QLocale::UnitedStates);
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    return locale;
}

QString formatNumber(double value, int precision, char format)
{
    return interfaceLocale().toString(value, format, precision);
}

QString formatReadable(double value) { return formatNumber(value, kReadableDigits, 'g'); }

QString formatTime(double hours) { return formatNumber(hours, 4); }

QString formatClock(double hours)
{
    if (!std::isfinite(hours))
        return QString();
    // Rounded to a hundredth of a minute first, so that 59.999 min is 1:00, not 0:60.
    const double centiminutes = std::round(std::abs(hours) * 6000.0);
    const double whole = std::floor(centiminutes / 6000.0);
    const double minutes = (centiminutes - whole * 6000.0) / 100.0;
    const bool exact = minutes == std::floor(minutes);
    QString mm = formatNumber(minutes, exact ? 0 : 2);
    if (minutes < 10.0)
        mm.prepend(QLatin1Char('0'));
    const QString sign = hours < 0.0 && centiminutes > 0.0 ? QStringLiteral("-") : QString();
    return QStringLiteral("%1%2:%3").arg(sign, QString::number(static_cast<qint64>(whole)), mm);
}

std::optional<double> parseClock(const QString& text)
{
    QString t = text.trimmed();
    t.replace(QChar(0x2212), QLatin1Char('-')); // the minus sign
    const QLocale locale = interfaceLocale();
    bool ok = false;
    if (!t.contains(QLatin1Char(':'))) {
        const double h = locale.toDouble(t, &ok);
        return ok && std::isfinite(h) ? std::optional<double>(h) : std::nullopt;
    }
    const bool negative = t.startsWith(QLatin1Char('-'));
    if (negative)
        t.remove(0, 1);
    const QString hoursPart = t.section(QLatin1Char(':'), 0, 0), minutesPart = t.section(QLatin1Char(':'), 1);
    if (hoursPart.isEmpty() || minutesPart.isEmpty() || minutesPart.contains(QLatin1Char(':')) || hoursPart.startsWith(QLatin1Char('-')))
        return std::nullopt;
    const qint64 h = hoursPart.toLongLong(&ok);
    if (!ok || h < 0)
        return std::nullopt;
    const double m = locale.toDouble(minutesPart, &ok);
    if (!ok || !(m >= 0.0) || !(m < 60.0) || minutesPart.startsWith(QLatin1Char('-')))
        return std::nullopt;
    const double value = static_cast<double>(h) + m / 60.0;
    if (!std::isfinite(value))
        return std::nullopt;
    return negative ? -value : value;
}

} // namespace zermelo::model
