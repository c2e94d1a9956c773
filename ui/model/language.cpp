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

} // namespace zermelo::model
