#include "core_text.h"

#include <QCoreApplication>
#include <QRegularExpression>

#include <vector>

namespace zermelo::ui {

namespace {

constexpr auto kContext = "zermelo::ui::CoreText";

// Texts the core returns verbatim: preset titles, formulas and parameter descriptions
// (core/src/wind_field.cpp), scenario checks (scenario.cpp), solver and baseline messages.
[[maybe_unused]] constexpr const char* kExact[] = {
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "Calm"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "Uniform wind"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "Linear shear (the paper)"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "Solid-body rotation"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "Smooth vortex"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "Sinusoidal jet"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "w = 0"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "u = u0, v = v0"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "u = -(V/h)·y, v = 0"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "w = ω·(-(y - cy), x - cx)"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "w = k·(-(y - cy), x - cx)·exp(-r²/r0²)"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "u = U·sin(π·y/L), v = 0"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "wind towards +x (km/h)"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "wind towards +y (km/h)"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "shear length: |u| = V at |y| = h (km)"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "angular velocity, counter-clockwise > 0 (1/h)"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "centre x (km)"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "centre y (km)"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "strength (1/h)"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "core radius (km)"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "peak wind speed (km/h)"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "half wavelength (km)"),
    // solution.cpp: methodName()
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "closed-form"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "shooting"),
    // scenario.cpp
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "no wind field is set"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "the airspeed V must be a finite number"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "the airspeed V must be positive"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "the airspeed V is absurdly large (more than 1e6 km/h)"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "the start A must have finite coordinates"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "the target B must have finite coordinates"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "coordinates beyond ±1e6 km are not supported"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "the start A is at the target B: there is nothing to fly"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "the wind is not finite at the start or at the target"),
    // shooting.cpp, closed_form.cpp
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "cancelled"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "headingSamples must lie in [8, 100000]"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "the time bound must be positive and finite"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "the time limit must be positive and finite"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "the integration failed for every heading (step limit or non-finite wind)"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "the closed form applies only to the linear shear field"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "the closed form needs the target B on the zero-wind line y = 0"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "the linear shear was built for a different airspeed than the scenario's"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "the straight-line closed form applies only to calm and uniform wind"),
    // baselines.cpp
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "the maximum flight time must be finite and non-negative (0 picks it automatically)"),
    // wind_field.cpp: the argument of "%1 must be a finite number"
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "the airspeed V"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "h must not be zero (the shear u = -(V/h)·y would be infinite)"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "r0 must be positive"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "L must not be zero"),
};

// Messages with numbers and names in them; %n stands for what the core inserts. The first
// pattern that matches the whole message wins, so a longer pattern comes before its prefix.
constexpr const char* kPatterns[] = {
    // shooting.cpp
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText",
                      "no extremal from A reaches B within T_max = %1 h, and a grid solution around A and B finds no "
                      "way to B either: B appears unreachable from A%2"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText",
                      "no extremal from A reaches B within the time bound T_max = %1 h; a grid solution reaches B in "
                      "about %2 h%3"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText",
                      "a grid solution reaches B in about %1 h, but no exact extremal through A and B could be refined "
                      "from it (the paths from A depend too sensitively on the heading)%2"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "no extremal from A reaches B within T_max = %1 h%2"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", " (the search was cut short by its time limit of %1 s)%2"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", " (%1 path(s) through B violate the minimum principle)%2"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "; the integration failed for %1 of %2 headings"),
    // solver.cpp, closed_form.cpp
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText",
                      "there is no closed form for the field '%1' with this target (only calm, uniform, and linear "
                      "shear with B on y = 0)"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "no extremal of the linear shear reaches B within the time bound T_max = %1 h"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText",
                      "unreachable: the wind (%1 km/h) is at least as fast as the airspeed V = %2 km/h and sweeps "
                      "every path from A away from B (A is outside the cone of starts that reach B)"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "the straight flight takes longer than the time bound T_max = %1 h"),
    // baselines.cpp
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "a baseline path needs between 2 and %1 samples"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "blown away: pursuit drifted more than 100·|AB| from B by t = %1 h, at %2"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "pursuit stalls at %1, where the wind cancels the airspeed, and never reaches B"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "pursuit did not reach B within T_max = %1 h (at %2 then, %3 km from B)"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "pursuit integration stopped after %1 steps at %2"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "pursuit integration failed at %1"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "the wind is not finite at %1"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "the cross wind exceeds the airspeed at %1"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "the head wind leaves no ground speed towards B at %1"),
    // wind_field.cpp
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "unknown wind field '%1' (known: %2)"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "unknown parameter '%1' for field '%2' (it takes none)"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "unknown parameter '%1' for field '%2' (known: %3)"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "parameter '%1' of field '%2' must be a finite number"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "parameter '%1' of field '%2' must lie in [%3, %4], got %5"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "parameter '%1' of field '%2' must not be zero"),
    QT_TRANSLATE_NOOP("zermelo::ui::CoreText", "%1 must be a finite number"),
};

struct Pattern {
    QString source;
    QRegularExpression regex;
    std::vector<int> argOrder; ///< the placeholder number of each capture group, left to right
};

/// "%1 h (%2 …" → ^(.*?) h \((.*?) …$
Pattern compile(const char* source)
{
    Pattern p{QString::fromUtf8(source), {}, {}};
    static const QRegularExpression placeholder(QStringLiteral("%([1-9])"));
    QString rx = QStringLiteral("^");
    qsizetype last = 0;
    for (auto it = placeholder.globalMatch(p.source); it.hasNext();) {
        const QRegularExpressionMatch m = it.next();
        rx += QRegularExpression::escape(p.source.mid(last, m.capturedStart() - last));
        rx += QStringLiteral("(.*?)");
        p.argOrder.push_back(m.captured(1).toInt());
        last = m.capturedEnd();
    }
    rx += QRegularExpression::escape(p.source.mid(last)) + QStringLiteral("$");
    p.regex = QRegularExpression(rx, QRegularExpression::DotMatchesEverythingOption);
    return p;
}

const std::vector<Pattern>& patterns()
{
    static const std::vector<Pattern> all = [] {
        std::vector<Pattern> out;
        for (const char* s : kPatterns)
            out.push_back(compile(s));
        return out;
    }();
    return all;
}

/// %1…%9 of `form` replaced by args in one pass (an argument may itself contain "%1").
QString substitute(const QString& form, const std::vector<QString>& args)
{
    QString out;
    out.reserve(form.size() + 64);
    for (qsizetype i = 0; i < form.size(); ++i) {
        const QChar c = form.at(i);
        if (c == QLatin1Char('%') && i + 1 < form.size() && form.at(i + 1) >= QLatin1Char('1')
            && form.at(i + 1) <= QLatin1Char('9')) {
            const auto n = static_cast<std::size_t>(form.at(i + 1).unicode() - '1');
            if (n < args.size()) {
                out += args[n];
                ++i;
                continue;
            }
        }
        out += c;
    }
    return out;
}

QString map(const QString& english, int depth)
{
    if (english.isEmpty() || depth > 4)
        return english;
    const QByteArray utf8 = english.toUtf8();
    const QString exact = QCoreApplication::translate(kContext, utf8.constData());
    if (exact != english)
        return exact;
    for (const Pattern& p : patterns()) {
        const QRegularExpressionMatch m = p.regex.match(english);
        if (!m.hasMatch())
            continue;
        std::vector<QString> args(9);
        for (std::size_t k = 0; k < p.argOrder.size(); ++k)
            args[static_cast<std::size_t>(p.argOrder[k] - 1)] = map(m.captured(static_cast<int>(k + 1)), depth + 1);
        const QByteArray source = p.source.toUtf8();
        return substitute(QCoreApplication::translate(kContext, source.constData()), args);
    }
    return english;
}

} // namespace

QString coreText(const QString& english) { return map(english, 0); }

QString coreText(const std::string& english) { return map(QString::fromStdString(english), 0); }

QStringList coreTextPatterns()
{
    QStringList out;
    for (const Pattern& p : patterns())
        out << p.source;
    return out;
}

} // namespace zermelo::ui
