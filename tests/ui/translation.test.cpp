// The Czech interface: nothing the user sees is left in English, the catalogue is complete, the
// texts of the core map to Czech, and the language follows the locale and switches at runtime.
#include "control_panel.h"
#include "csv_export.h"
#include "language.h"
#include "main_window.h"
#include "plane_geometry.h"
#include "plane_view.h"
#include "result_text.h"
#include "results_panel.h"
#include "test_support.h"
#include "time_plot.h"

#include <zermelo/flights/baselines.hpp>
#include <zermelo/base/scenario.hpp>
#include <zermelo/search/solver.hpp>
#include <zermelo/fields/wind_field.hpp>

#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QRegularExpression>
#include <QSet>
#include <QSpinBox>
#include <QTabBar>
#include <QTest>
#include <QTextDocument>
#include <QXmlStreamReader>

#include <catch2/catch.hpp>

#include <stdexcept>
#include <utility>
#include <vector>

using namespace zermelo;
using namespace zermelo::model;
using namespace zermelo::ui;

namespace {

/// Words that are the same in Czech: proper names, file formats, units and function names.
const QSet<QString> kSameInCzech{QStringLiteral("Zermelo"), QStringLiteral("Navigator"), QStringLiteral("English"),
                                 QStringLiteral("Čeština"),  QStringLiteral("CSV"),       QStringLiteral("PNG"),
                                 QStringLiteral("PDF"),      QStringLiteral("SVG"),       QStringLiteral("JSON"),
                                 QStringLiteral("km"),       QStringLiteral("min"),       QStringLiteral("max"),
                                 QStringLiteral("exp"),      QStringLiteral("sin"),       QStringLiteral("cos"),
                                 QStringLiteral("log"),      QStringLiteral("sqrt"),      QStringLiteral("abs"),
                                 QStringLiteral("atan2"),    QStringLiteral("hypot"),     QStringLiteral("Ctrl"),
                                 QStringLiteral("Shift")};

QString plain(const QString& text)
{
    QString t = text;
    if (t.contains(QLatin1Char('<'))) {
        QTextDocument doc;
        doc.setHtml(t);
        t = doc.toPlainText();
    }
    return t.remove(QLatin1Char('&'));
}

/// Has a word of three letters or more that would be translated (not numbers, symbols, units).
bool needsTranslation(const QString& text)
{
    static const QRegularExpression word(QStringLiteral("\\p{L}[\\p{L}\\d]{2,}"));
    for (auto it = word.globalMatch(plain(text)); it.hasNext();)
        if (!kSameInCzech.contains(it.next().captured()))
            return true;
    return false;
}

/// Every text of the window the user can see or hover, in a fixed order: widgets (hidden ones
/// too), actions, menus, the plots' labels and legend names, and the rows of the results.
std::vector<std::pair<QString, QString>> visibleTexts(MainWindow& w)
{
    std::vector<std::pair<QString, QString>> out;
    const auto add = [&out](const QObject* o, const char* what, const QString& text) {
        out.emplace_back(QStringLiteral("%1 %2 %3").arg(QString::fromLatin1(o->metaObject()->className()),
                                                         o->objectName(), QString::fromLatin1(what)),
                         text);
    };
    // Qt's own parts (scroll bars, dock buttons, spin box editors): the nearest named object is Qt's.
    const auto internal = [](const QObject* o) {
        for (; o; o = o->parent())
            if (!o->objectName().isEmpty())
                return o->objectName().startsWith(QLatin1String("qt_"));
        return false;
    };
    add(&w, "windowTitle", w.windowTitle());
    for (QWidget* c : w.findChildren<QWidget*>()) {
        if (internal(c))
            continue;
        add(c, "toolTip", c->toolTip());
        add(c, "statusTip", c->statusTip());
        add(c, "whatsThis", c->whatsThis());
        if (qobject_cast<QDockWidget*>(c))
            add(c, "windowTitle", c->windowTitle());
        if (auto* m = qobject_cast<QMenu*>(c))
            add(c, "title", m->title());
        if (auto* l = qobject_cast<QLabel*>(c))
            add(c, "text", l->text());
        if (auto* b = qobject_cast<QAbstractButton*>(c))
            add(c, "text", b->text());
        if (auto* g = qobject_cast<QGroupBox*>(c))
            add(c, "title", g->title());
        if (auto* e = qobject_cast<QLineEdit*>(c))
            add(c, "placeholder", e->placeholderText());
        if (auto* e = qobject_cast<QPlainTextEdit*>(c))
            add(c, "placeholder", e->placeholderText());
        if (auto* s = qobject_cast<QSpinBox*>(c))
            add(c, "suffix", s->suffix());
        if (auto* cb = qobject_cast<QComboBox*>(c))
            for (int i = 0; i < cb->count(); ++i)
                add(c, "item", cb->itemText(i));
        if (auto* t = qobject_cast<QTabBar*>(c))
            for (int i = 0; i < t->count(); ++i)
                add(c, "tab", t->tabText(i));
        if (auto* h = qobject_cast<QHeaderView*>(c); h && h->model())
            for (int i = 0; i < h->count(); ++i)
                add(c, "header", h->model()->headerData(i, h->orientation()).toString());
    }
    for (QAction* a : w.findChildren<QAction*>()) {
        if (internal(a) || a->isSeparator())
            continue;
        add(a, "text", a->text());
        add(a, "toolTip", a->toolTip());
        add(a, "statusTip", a->statusTip());
    }
    for (QCustomPlot* plot : std::initializer_list<QCustomPlot*>{w.planeView(), w.timePlot()}) {
        for (QCPAxis* axis : plot->axisRect()->axes())
            add(plot, "axis", axis->label());
        for (int i = 0; i < plot->plottableCount(); ++i)
            add(plot, "plottable", plot->plottable(i)->name());
        for (int i = 0; i < plot->itemCount(); ++i)
            if (auto* t = qobject_cast<QCPItemText*>(plot->item(i)))
                add(plot, "item", t->text());
    }
    for (const auto& [name, value] : resultRows(*w.document())) {
        add(w.resultsPanel(), "row", name);
        add(w.resultsPanel(), "value", value);
    }
    return out;
}

std::vector<std::pair<QString, QString>> textsIn(Language language)
{
    REQUIRE(applyLanguage(language));
    MainWindow w;
    w.resize(1280, 800);
    w.resetToDefaultScenario();
    w.document()->waitForIdle(30000);
    w.resultsPanel()->flush();
    return visibleTexts(w);
}

QString tsPath() { return QStringLiteral(ZERMELO_SOURCE_DIR "/resources/translations/zermelo_cs.ts"); }

/// The C string literals of tr("…") and QT_TRANSLATE_NOOP("ctx", "…") calls, adjacent literals joined.
QStringList trLiterals(const QString& source)
{
    static const QRegularExpression call(
        QStringLiteral(R"re((?<![\w.])(?:tr\(|QT_TRANSLATE_NOOP\(\s*"[^"]*"\s*,)\s*((?:"(?:[^"\\]|\\.)*"\s*)+)[,)])re"));
    static const QRegularExpression literal(QStringLiteral(R"re("((?:[^"\\]|\\.)*)")re"));
    QStringList out;
    for (auto it = call.globalMatch(source); it.hasNext();) {
        QString text;
        for (auto lit = literal.globalMatch(it.next().captured(1)); lit.hasNext();)
            text += lit.next().captured(1);
        text.replace(QLatin1String("\\n"), QLatin1String("\n"))
            .replace(QLatin1String("\\\""), QLatin1String("\""))
            .replace(QLatin1String("\\\\"), QLatin1String("\\"));
        out << text;
    }
    return out;
}

struct Catalogue {
    QSet<QString> contexts;
    QSet<QString> sources;
    QStringList unfinished;
};

Catalogue readCatalogue()
{
    QFile f(tsPath());
    REQUIRE(f.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&f);
    Catalogue c;
    QString source;
    bool inTranslation = false, empty = true, unfinished = false;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement() && xml.name() == QLatin1String("name")) {
            c.contexts.insert(xml.readElementText());
        } else if (xml.isStartElement() && xml.name() == QLatin1String("source")) {
            source = xml.readElementText();
            c.sources.insert(source);
        } else if (xml.isStartElement() && xml.name() == QLatin1String("translation")) {
            const QString type = xml.attributes().value(QLatin1String("type")).toString();
            unfinished = !type.isEmpty(); // "unfinished", "obsolete" or "vanished"
            inTranslation = true;
            empty = true;
        } else if (inTranslation && xml.isCharacters() && !xml.isWhitespace()) {
            empty = false;
        } else if (xml.isEndElement() && xml.name() == QLatin1String("translation")) {
            inTranslation = false;
            if (unfinished || empty)
                c.unfinished << source;
        }
    }
    REQUIRE_FALSE(xml.hasError());
    return c;
}

} // namespace

TEST_CASE("Translation: every string of the Czech window is translated", "[ui][translation]")
{
    ui::test::IsolatedSettings settings;
    const auto english = textsIn(Language::English);
    const auto czech = textsIn(Language::Czech);
    applyLanguage(Language::English);
    REQUIRE(english.size() == czech.size());
    QStringList untranslated;
    int checked = 0;
    for (std::size_t i = 0; i < english.size(); ++i) {
        REQUIRE(english[i].first == czech[i].first);
        if (!needsTranslation(english[i].second))
            continue;
        ++checked;
        if (czech[i].second.trimmed().isEmpty() || plain(czech[i].second) == plain(english[i].second))
            untranslated << QStringLiteral("%1: \"%2\"").arg(english[i].first, english[i].second);
    }
    INFO(untranslated.join(QLatin1Char('\n')).toStdString());
    CHECK(untranslated.isEmpty());
    CHECK(checked > 150);
}

TEST_CASE("Translation: the catalogue is complete and up to date", "[ui][translation]")
{
    const Catalogue c = readCatalogue();
    REQUIRE(c.sources.size() > 200);
    INFO("unfinished or empty: " << c.unfinished.join(QStringLiteral(" | ")).toStdString());
    CHECK(c.unfinished.isEmpty());

    // A tr() in a free function lands in the namespace's context, which no lookup at runtime uses:
    // call Class::tr or a Q_DECLARE_TR_FUNCTIONS struct's tr instead.
    CHECK_FALSE(c.contexts.contains(QStringLiteral("zermelo::ui")));
    CHECK_FALSE(c.contexts.contains(QStringLiteral("zermelo::model")));

    // A tr() added after the last lupdate run is missing from the catalogue: run the lupdate target.
    QStringList missing;
    int files = 0;
    for (const char* folder : {"/ui/model", "/ui"}) {
        const QDir dir(QStringLiteral(ZERMELO_SOURCE_DIR) + QLatin1String(folder));
        REQUIRE(dir.exists());
        for (const QString& name : dir.entryList({QStringLiteral("*.cpp"), QStringLiteral("*.h")}, QDir::Files)) {
            QFile f(dir.filePath(name));
            REQUIRE(f.open(QIODevice::ReadOnly));
            ++files;
            for (const QString& text : trLiterals(QString::fromUtf8(f.readAll())))
                if (!c.sources.contains(text))
                    missing << QStringLiteral("%1/%2: \"%3\"").arg(QLatin1String(folder), name, text);
        }
    }
    CHECK(files > 30); // both folders were read
    INFO("not in zermelo_cs.ts (build the lupdate target): " << missing.join(QLatin1Char('\n')).toStdString());
    CHECK(missing.isEmpty());
}

TEST_CASE("Translation: the locale picks the language, the menu switches it at runtime", "[ui][translation]")
{
    CHECK(resolveLanguage(Language::System, QLocale(QLocale::Czech, QLocale::CzechRepublic)) == Language::Czech);
    CHECK(resolveLanguage(Language::System, QLocale(QLocale::Slovak, QLocale::Slovakia)) == Language::Czech);
    CHECK(resolveLanguage(Language::System, QLocale(QLocale::German, QLocale::Germany)) == Language::English);
    CHECK(resolveLanguage(Language::English, QLocale(QLocale::Czech, QLocale::CzechRepublic)) == Language::English);
    CHECK(languageFromCode(languageCode(Language::Czech)) == Language::Czech);
    CHECK(languageFromCode(QStringLiteral("klingon")) == Language::System);

    ui::test::IsolatedSettings settings;
    REQUIRE(applyLanguage(Language::English));
    MainWindow w;
    w.show();
    const auto firstMenu = [&w] { return w.menuBar()->actions().constFirst()->text(); };
    const auto trigger = [&w](const char* name) {
        auto* a = w.findChild<QAction*>(QLatin1String(name));
        REQUIRE(a);
        a->trigger();
        QCoreApplication::processEvents(); // QEvent::LanguageChange is posted
        QCoreApplication::processEvents();
    };
    CHECK(firstMenu() == QStringLiteral("&File"));

    trigger("language_cs");
    CHECK(currentLanguage() == Language::Czech);
    CHECK(Settings().language() == Language::Czech);
    CHECK(firstMenu() == QStringLiteral("&Soubor"));
    CHECK(w.findChild<QDockWidget*>(QStringLiteral("resultsDock"))->windowTitle() == QStringLiteral("Výsledky"));
    CHECK(w.controlPanel()->fieldCombo()->itemText(0) == QStringLiteral("Bezvětří"));
    CHECK(w.planeView()->xAxis->label() == QStringLiteral("x (km)"));
    CHECK(w.resultsPanel()->text().contains(QStringLiteral("Stav")));
    CHECK(w.findChild<QAction*>(QStringLiteral("language_cs"))->isChecked());

    trigger("language_en");
    CHECK(currentLanguage() == Language::English);
    CHECK(firstMenu() == QStringLiteral("&File"));
    CHECK(w.controlPanel()->fieldCombo()->itemText(0) == QStringLiteral("Calm"));
    CHECK(w.resultsPanel()->text().contains(QStringLiteral("Status")));
    CHECK(Settings().language() == Language::English);
}

// Not a test: the Czech window for a person to look at (clipped or overlapping labels). Run
// explicitly: ui_tests "[.screenshot]"; writes /tmp/cs.png, /tmp/cs-unreachable.png, /tmp/cs-custom.png.
TEST_CASE("Screenshot of the Czech window", "[.screenshot]")
{
    ui::test::IsolatedSettings settings;
    REQUIRE(applyLanguage(Language::Czech));
    {
        MainWindow w;
        w.resize(1500, 940);
        w.show();
        w.resetToDefaultScenario();
        const auto save = [&w](const char* path) {
            w.document()->waitForIdle(60000);
            QCoreApplication::processEvents();
            REQUIRE(w.grab().save(QString::fromLatin1(path)));
        };
        save("/tmp/cs.png");
        if (QAction* a = w.findChild<QAction*>(QStringLiteral("experiment_uniform-unreachable")))
            a->trigger();
        save("/tmp/cs-unreachable.png");
        w.controlPanel()->fieldCombo()->setCurrentIndex(w.controlPanel()->fieldCombo()->count() - 1);
        save("/tmp/cs-custom.png");
    }
    applyLanguage(Language::English);
}

TEST_CASE("Translation: numbers follow the interface's language; files stay in the C locale", "[ui][translation][numbers]")
{
    ui::test::IsolatedSettings settings;
    // A digit, a decimal point of the wrong kind for the language, a digit.
    static const QRegularExpression point(QStringLiteral("\\d\\.\\d")), comma(QStringLiteral("\\d,\\d"));
    const auto check = [](MainWindow& w, const QRegularExpression& wrong, const QRegularExpression& right) {
        w.document()->waitForIdle(60000);
        QCoreApplication::processEvents();
        w.planeView()->replot();
        w.timePlot()->replot();
        const QString results = w.resultsPanel()->text();
        INFO(results.toStdString());
        CHECK(results.contains(right));
        CHECK_FALSE(results.contains(wrong));
        const model::SolutionLines lines = model::solutionLines(*w.document());
        REQUIRE_FALSE(lines.optimal.isEmpty());
        INFO(lines.optimal.front().label.toStdString());
        CHECK(lines.optimal.front().label.contains(right));
        auto* readout = w.findChild<QLabel*>(QStringLiteral("timeReadout"));
        REQUIRE(readout);
        INFO(readout->text().toStdString());
        CHECK(readout->text().contains(right));
        for (QCPAxis* axis : {w.planeView()->xAxis, w.timePlot()->xAxis}) {
            const QString ticks = axis->tickVectorLabels().join(QLatin1Char(' '));
            INFO(ticks.toStdString());
            CHECK_FALSE(ticks.contains(wrong));
        }
        CHECK(model::hoursText(0.2626).contains(right));
    };
    REQUIRE(applyLanguage(Language::Czech));
    {
        MainWindow w;
        w.resize(1280, 800);
        w.show();
        w.resetToDefaultScenario();
        check(w, point, comma);
        CHECK(formatNumber(0.2626, 4) == QStringLiteral("0,2626"));
        CHECK(formatNumber(1234.5, 1) == QStringLiteral("1234,5")); // no group separator
        // The time plot's ticks of t in h are fractions: in Czech with a decimal comma.
        CHECK(w.timePlot()->xAxis->tickVectorLabels().join(QLatin1Char(' ')).contains(comma));
        // The files and the CSV stay in the C locale.
        const QString csv = settings.path(QStringLiteral("path.csv"));
        REQUIRE(model::writePathCsv(*w.document(), csv, nullptr));
        QFile f(csv);
        REQUIRE(f.open(QIODevice::ReadOnly));
        const QStringList rows = QString::fromUtf8(f.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        REQUIRE(rows.size() > 2);
        CHECK(rows[1].split(QLatin1Char(',')).size() == rows[0].split(QLatin1Char(',')).size());
        CHECK(rows[1].contains(point));
    }
    REQUIRE(applyLanguage(Language::English));
    {
        MainWindow w;
        w.resize(1280, 800);
        w.show();
        w.resetToDefaultScenario();
        check(w, comma, point);
        CHECK(formatNumber(0.2626, 4) == QStringLiteral("0.2626"));
    }
}

TEST_CASE("Translation: after a switch at runtime the boxes format and parse numbers in the new language",
          "[ui][translation][numbers]")
{
    ui::test::IsolatedSettings settings;
    REQUIRE(applyLanguage(Language::English));
    MainWindow w;
    w.resize(1024, 768);
    w.show();
    w.resetToDefaultScenario();
    auto* vortex = w.findChild<QAction*>(QStringLiteral("experiment_vortex"));
    REQUIRE(vortex);
    vortex->trigger();
    const QString englishTitle = w.windowTitle();
    const auto trigger = [&w](const char* name) {
        auto* a = w.findChild<QAction*>(QLatin1String(name));
        REQUIRE(a);
        a->trigger();
        QCoreApplication::processEvents(); // the LanguageChange event
        QCoreApplication::processEvents();
    };
    // Types `text` into a coordinate box as a person does (select all, type, Enter).
    const auto type = [&w](QDoubleSpinBox* (ControlPanel::*box)() const, const QString& text) {
        QDoubleSpinBox* b = (w.controlPanel()->*box)();
        REQUIRE(b);
        b->setFocus();
        b->selectAll();
        QTest::keyClicks(b, text);
        QTest::keyClick(b, Qt::Key_Return);
        QCoreApplication::processEvents();
        return b;
    };
    trigger("language_cs");
    REQUIRE(currentLanguage() == Language::Czech);
    // The boxes show the Czech decimal comma, and a Czech number typed is read as one.
    QDoubleSpinBox* ax = type(&ControlPanel::startX, QStringLiteral("-1,5"));
    CHECK(w.document()->state().start.x() == Approx(-1.5));
    CHECK(ax->text().contains(QStringLiteral("1,500")));
    QDoubleSpinBox* ay = w.controlPanel()->startY();
    CHECK(ay->text().contains(QLatin1Char(',')));
    CHECK_FALSE(ay->text().contains(QLatin1Char('.')));
    // The window's title is the experiment's, in Czech now.
    CHECK(w.windowTitle() != englishTitle);

    trigger("language_en");
    REQUIRE(currentLanguage() == Language::English);
    ax = w.controlPanel()->startX();
    CHECK(ax->text().contains(QStringLiteral("-1.500")));
    CHECK_FALSE(ax->text().contains(QLatin1Char(',')));
    type(&ControlPanel::startY, QStringLiteral("1.25"));
    CHECK(w.document()->state().start.y() == Approx(1.25));
    // A large number has no group separator ("1,800" would read as 1.8 in Czech, 1800 here).
    type(&ControlPanel::targetX, QStringLiteral("1800"));
    CHECK(w.document()->state().target.x() == Approx(1800.0));
    CHECK_FALSE(w.controlPanel()->targetX()->text().contains(QLatin1Char(',')));
    CHECK(w.windowTitle() == englishTitle);
}
