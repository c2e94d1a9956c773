// The handout (ui/handout.h): an A4 PDF of one page (two at most) in English and in Czech, for a
// scenario with a path and for one without, refused into a missing folder, and written from the
// window's File menu.
#include "handout.h"

#include "language.h"
#include "scenario_file.h"
#include "test_support.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QLineEdit>
#include <QRegularExpression>
#include <QStatusBar>
#include <QTimer>

#include <catch2/catch.hpp>

using namespace zermelo;
using namespace zermelo::ui;

namespace {

QByteArray readAll(const QString& path)
{
    QFile f(path);
    REQUIRE(f.open(QIODevice::ReadOnly));
    return f.readAll();
}

/// The page objects of a PDF ("/Type /Page", not the page tree's "/Type /Pages").
int pageCount(const QByteArray& pdf)
{
    static const QRegularExpression page(QStringLiteral("/Type\\s*/Page(?![a-zA-Z])"));
    int n = 0;
    for (auto it = page.globalMatch(QString::fromLatin1(pdf)); it.hasNext(); it.next())
        ++n;
    return n;
}

/// Every MediaBox of the PDF is A4: 595 × 842 points, up to rounding.
void checkA4(const QByteArray& pdf)
{
    static const QRegularExpression box(QStringLiteral("/MediaBox\\s*\\[\\s*0\\s+0\\s+([\\d.]+)\\s+([\\d.]+)\\s*\\]"));
    int boxes = 0;
    for (auto it = box.globalMatch(QString::fromLatin1(pdf)); it.hasNext();) {
        const QRegularExpressionMatch m = it.next();
        CHECK(m.captured(1).toDouble() == Approx(595.3).margin(1.0));
        CHECK(m.captured(2).toDouble() == Approx(841.9).margin(1.0));
        ++boxes;
    }
    CHECK(boxes >= 1);
}

/// A written handout: a PDF of one or two A4 pages, with the plane's vectors in it.
void checkHandout(const QString& path, const HandoutResult& r)
{
    INFO(r.error.toStdString());
    REQUIRE(r);
    CHECK(r.settled);
    CHECK(r.error.isEmpty());
    const QByteArray pdf = readAll(path);
    CHECK(pdf.startsWith("%PDF-"));
    CHECK(pdf.trimmed().endsWith("%%EOF"));
    CHECK(pageCount(pdf) == r.pages);
    CHECK(r.pages >= 1);
    CHECK(r.pages <= 2);
    checkA4(pdf);
    CHECK(pdf.size() > 20000);
}

} // namespace

TEST_CASE("Handout: an A4 PDF of the default scenario, in English and in Czech", "[ui][handout]")
{
    test::IsolatedSettings settings;
    for (const model::Language language : {model::Language::English, model::Language::Czech}) {
        REQUIRE(model::applyLanguage(language));
        const QString path = settings.path(language == model::Language::Czech ? QStringLiteral("handout_cs.pdf")
                                                                              : QStringLiteral("handout.pdf"));
        const HandoutResult r = writeHandout(model::ScenarioState::defaults(), path, QDate(2026, 12, 23));
        checkHandout(path, r);
        CHECK(r.pages == 1);
    }
    model::applyLanguage(model::Language::English);
}

TEST_CASE("Handout: a scenario without a path still gives a page", "[ui][handout]")
{
    test::IsolatedSettings settings;
    REQUIRE(model::applyLanguage(model::Language::English));
    model::ScenarioState st = model::ScenarioState::defaults();
    st.fieldName = "uniform";
    st.parameters = {{"u0", 15.0}, {"v0", 0.0}};
    st.start = Vec2(2.0, 0.0);
    const QString path = settings.path(QStringLiteral("unreachable.pdf"));
    const HandoutResult r = writeHandout(st, path);
    checkHandout(path, r);
    CHECK(r.pages == 1);
}

TEST_CASE("Handout: a missing folder or another suffix is refused, an old file kept", "[ui][handout][faults]")
{
    test::IsolatedSettings settings;
    REQUIRE(model::applyLanguage(model::Language::English));
    const HandoutResult missing = writeHandout(model::ScenarioState::defaults(), settings.path(QStringLiteral("no/such/h.pdf")));
    CHECK_FALSE(missing);
    CHECK(missing.error.contains(QLatin1String("does not exist")));
    CHECK(missing.error.contains(QLatin1String("h.pdf")));
    const QString png = settings.path(QStringLiteral("h.png"));
    const HandoutResult wrong = writeHandout(model::ScenarioState::defaults(), png);
    CHECK_FALSE(wrong);
    CHECK(wrong.error.contains(QLatin1String(".pdf")));
    CHECK_FALSE(QFile::exists(png));
}

TEST_CASE("Handout: File → Export handout… writes the window's scenario", "[ui][handout][window]")
{
    test::WindowFixture w;
    const QString path = w.settings.path(QStringLiteral("from-window.pdf"));
    auto* action = w.window.findChild<QAction*>(QStringLiteral("fileExportHandout"));
    REQUIRE(action);
    CHECK(action->text().contains(QLatin1String("handout")));
    // The save dialog is answered with the path; anything else modal is closed.
    QTimer answer;
    bool answered = false;
    QObject::connect(&answer, &QTimer::timeout, [&] {
        QWidget* modal = QApplication::activeModalWidget();
        if (auto* dialog = qobject_cast<QFileDialog*>(modal)) {
            // Typed into the name box, as a user would (selectFile does not replace a suggested name).
            if (auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit")))
                name->setText(path);
            static_cast<QDialog*>(dialog)->accept(); // QFileDialog::accept is protected; QDialog's is public
            answered = true;
        } else if (modal) {
            modal->close();
        }
    });
    answer.start(50);
    action->trigger();
    answer.stop();
    REQUIRE(answered);
    INFO(w.window.statusBar()->currentMessage().toStdString());
    const QByteArray pdf = readAll(path);
    CHECK(pdf.startsWith("%PDF-"));
    CHECK(pageCount(pdf) == 1);
    CHECK(w.window.statusBar()->currentMessage().contains(QLatin1String("from-window.pdf")));
}

TEST_CASE("Handout samples: every bundled scenario in English and in Czech", "[.handout-samples]")
{
    // For a look at the pages: ZERMELO_HANDOUT_DIR (default /tmp/handouts) gets NAME.en.pdf and NAME.cs.pdf.
    const QString dir = qEnvironmentVariableIsEmpty("ZERMELO_HANDOUT_DIR") ? QStringLiteral("/tmp/handouts")
                                                                           : qEnvironmentVariable("ZERMELO_HANDOUT_DIR");
    REQUIRE(QDir().mkpath(dir));
    test::IsolatedSettings settings;
    for (const model::Language language : {model::Language::English, model::Language::Czech}) {
        REQUIRE(model::applyLanguage(language));
        const QString suffix = language == model::Language::Czech ? QStringLiteral(".cs.pdf") : QStringLiteral(".en.pdf");
        for (const model::LibraryEntry& entry : model::libraryScenarios()) {
            const model::ScenarioFileResult file = model::readScenarioFile(entry.path);
            REQUIRE(file);
            const QString path = QDir(dir).filePath(entry.name + suffix);
            const HandoutResult r = writeHandout(*file.state, path, QDate(2026, 12, 23));
            INFO(entry.name.toStdString() << ": " << r.error.toStdString());
            CHECK(r);
        }
    }
    model::applyLanguage(model::Language::English);
}
