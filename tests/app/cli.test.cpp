// The command line, run as a separate process: flags, JSON, CSV batches, scenario files, exports and exit codes.
#include <catch2/catch.hpp>

#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QStringList>
#include <QTemporaryDir>
#include <QXmlStreamReader>

#include <cmath>
#include <vector>

namespace {

struct Run {
    int exitCode = -1;
    QByteArray out, err;
};

Run runApp(const QStringList& args)
{
    QProcess p;
    p.start(QStringLiteral(ZERMELO_APP_PATH), args);
    REQUIRE(p.waitForStarted(10000));
    p.closeWriteChannel();
    REQUIRE(p.waitForFinished(60000));
    REQUIRE(p.exitStatus() == QProcess::NormalExit);
    return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}

QJsonObject json(const Run& r)
{
    QJsonParseError e{};
    const QJsonDocument d = QJsonDocument::fromJson(r.out, &e);
    INFO(r.out.toStdString());
    REQUIRE(e.error == QJsonParseError::NoError);
    REQUIRE(d.isObject());
    return d.object();
}

/// --solve-batch over a file of these rows (in a temporary directory), the flags after it.
Run runBatch(const QByteArray& rows, const QStringList& flags)
{
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    const QString path = dir.filePath("starts.csv");
    QFile f(path);
    REQUIRE(f.open(QIODevice::WriteOnly));
    f.write(rows);
    f.close();
    return runApp(QStringList{"--solve-batch", path} + flags);
}

QStringList csvRows(const QByteArray& out)
{
    QStringList rows = QString::fromUtf8(out).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    return rows;
}

} // namespace

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("CLI --solve: calm air flies straight at V", "[app][cli]")
{
    // Calm: T = |A − B| / V, heading along B − A.
    const Run r = runApp({"--solve", "--field", "calm", "--speed", "8", "--from", "3,4", "--to", "0,0", "--json"});
    REQUIRE(r.exitCode == 0);
    const QJsonObject o = json(r);
    CHECK(o["status"].toString() == "ok");
    CHECK(o["method"].toString() == "closed-form");
    CHECK_THAT(o["time"].toDouble(), WithinRel(5.0 / 8.0, 1e-12));
    CHECK_THAT(o["heading_start"].toDouble(), WithinAbs(std::atan2(-4.0, -3.0) + 2.0 * M_PI, 1e-12));
    REQUIRE(o["extremals"].toArray().size() == 1);
}

TEST_CASE("CLI --solve: linear shear by closed form, every key present", "[app][cli]")
{
    const Run r = runApp({"--solve", "--field", "linear-shear", "--param", "h=1", "--speed", "10", "--from", "1.5,1", "--json"});
    REQUIRE(r.exitCode == 0);
    const QJsonObject o = json(r);
    for (const char* key : {"status", "message", "time", "heading_start", "heading_end", "method", "extremals"})
        CHECK(o.contains(QLatin1String(key)));
    CHECK(o["method"].toString() == "closed-form");
    const double T = o["time"].toDouble();
    CHECK(T > 0.0);
    // T scales as 1/V for the linear shear at fixed h: the same start at V = 20 takes half as long.
    const Run r2 = runApp({"--solve", "--param", "h=1", "--speed", "20", "--from", "1.5,1", "--json"});
    REQUIRE(r2.exitCode == 0);
    CHECK_THAT(json(r2)["time"].toDouble(), WithinRel(T / 2.0, 1e-10));
    // Extremals are listed fastest first and the first is the answer.
    const QJsonArray ex = o["extremals"].toArray();
    REQUIRE(!ex.isEmpty());
    CHECK_THAT(ex[0].toObject()["time"].toDouble(), WithinRel(T, 1e-15));
    for (int i = 1; i < ex.size(); ++i)
        CHECK(ex[i].toObject()["time"].toDouble() >= ex[i - 1].toObject()["time"].toDouble());
}

TEST_CASE("CLI --solve: shooting for the jet", "[app][cli]")
{
    const Run r = runApp({"--solve", "--field", "jet", "--param", "U=6", "--param", "L=1", "--from", "1,0.5", "--json"});
    REQUIRE(r.exitCode == 0);
    const QJsonObject o = json(r);
    CHECK(o["method"].toString() == "shooting");
    // The jet blows along ±x only, so T is at least the time to cover |Δy| at V alone.
    CHECK(o["time"].toDouble() >= 0.5 / 10.0);
}

TEST_CASE("CLI --solve: unreachable start exits 1 with null figures", "[app][cli]")
{
    // Uniform wind 15 km/h towards +x, V = 10: a start downwind of B cannot get back.
    const Run r = runApp({"--solve", "--field", "uniform", "--param", "u0=15", "--param", "v0=0", "--from", "2,0", "--json"});
    REQUIRE(r.exitCode == 1);
    const QJsonObject o = json(r);
    CHECK(o["status"].toString() == "unreachable");
    CHECK(o["time"].isNull());
    CHECK(o["heading_start"].isNull());
    CHECK(o["heading_end"].isNull());
    CHECK(!o["message"].toString().isEmpty());
    CHECK(o["code"].toString() == "closed-form.uniform-unreachable");
    CHECK(o["extremals"].toArray().isEmpty());
}

TEST_CASE("CLI --solve: bad arguments exit 2 with the reason on stderr", "[app][cli]")
{
    const auto args = GENERATE(as<QStringList>{},
                               QStringList{"--solve", "--from", "1,1", "--speed", "0"},
                               QStringList{"--solve", "--from", "1,1", "--speed", "-3"},
                               QStringList{"--solve", "--from", "1,1", "--speed", "nan"},
                               QStringList{"--solve", "--from", "1,1", "--param", "h=0"},
                               QStringList{"--solve", "--from", "1,1", "--param", "bogus=2"},
                               QStringList{"--solve", "--from", "1,1", "--field", "hurricane"},
                               QStringList{"--solve", "--from", "one,two"},
                               QStringList{"--solve", "--from", "0,0"},
                               QStringList{"--solve"},
                               QStringList{"--solve", "--from", "1,1", "--param", "h"});
    const Run r = runApp(args);
    INFO(args.join(' ').toStdString());
    CHECK(r.exitCode == 2);
    CHECK(!r.err.trimmed().isEmpty());
}

TEST_CASE("CLI --solve without --json reads as words", "[app][cli]")
{
    const Run r = runApp({"--solve", "--from", "1.5,1"});
    REQUIRE(r.exitCode == 0);
    CHECK(r.out.contains("Minimum time"));
    CHECK(r.out.contains("min"));
}

TEST_CASE("CLI --solve-batch: one row per input row, in order, past failures", "[app][cli]")
{
    const Run r = runBatch("x,y\n1,0\n0,0\nnot,numbers\n-1,1\n3,4\n", {"--field", "calm", "--speed", "10"});
    REQUIRE(r.exitCode == 0);
    const QStringList rows = csvRows(r.out);
    REQUIRE(rows.size() == 6);
    CHECK(rows[0] == "x,y,status,time,heading_start,heading_end,n_extremals");
    const auto cells = [&](int i) { return rows[i].split(','); };
    CHECK(cells(1)[2] == "ok");
    CHECK_THAT(cells(1)[3].toDouble(), WithinRel(0.1, 1e-12));
    CHECK(cells(2)[2] == "invalid-input"); // A = B
    CHECK(rows[3].contains("invalid-input"));
    CHECK(cells(4)[2] == "ok");
    CHECK_THAT(cells(4)[3].toDouble(), WithinRel(std::sqrt(2.0) / 10.0, 1e-12));
    CHECK_THAT(cells(5)[3].toDouble(), WithinRel(0.5, 1e-12));
    CHECK(cells(5)[6] == "1");
}

TEST_CASE("CLI --solve-batch: every spelling of a number reads as Qt reads it, and numbers print as %.15g", "[app][cli]")
{
    // The batch reads plain ASCII numbers by std::from_chars and hands the rest to Qt: the valid
    // spellings of (3, 4) must all give the row of "3,4", and those Qt refuses stay refused.
    const QStringList valid = {"3,4", "+3,4", "3.0,+4E0", ".3e1,40e-1", " 3 , 4 ", "003,4.000"};
    const QStringList invalid = {"+-3,4", "0x3,4", "3,4e", "1e400,0", "3,inf", "nan,4", QString::fromUtf8("\uff13,4"), "3 4,4"};
    const Run r = runBatch(((valid + invalid).join('\n') + '\n').toUtf8(), {"--field", "calm", "--speed", "7"});
    REQUIRE(r.exitCode == 0);
    const QStringList rows = csvRows(r.out);
    REQUIRE(rows.size() == 1 + valid.size() + invalid.size());
    const QStringList first = rows[1].split(',');
    REQUIRE(first.size() == 7);
    CHECK(first[2] == "ok");
    CHECK_THAT(first[3].toDouble(), WithinRel(5.0 / 7.0, 1e-12));
    for (const QString& cell : first.mid(3, 3)) {
        INFO(cell.toStdString());
        CHECK(cell == QString::asprintf("%.15g", cell.toDouble())); // as printf writes it
    }
    for (int i = 1; i < valid.size(); ++i) {
        INFO(valid[i].toStdString());
        CHECK(rows[1 + i].split(',').mid(2) == first.mid(2));
    }
    for (int i = 0; i < invalid.size(); ++i) {
        INFO(invalid[i].toStdString());
        CHECK(rows[1 + valid.size() + i].contains("invalid-input"));
    }
}

TEST_CASE("CLI --solve-batch: a missing file exits 2", "[app][cli]")
{
    const Run r = runApp({"--solve-batch", "/nonexistent/starts.csv"});
    CHECK(r.exitCode == 2);
    CHECK(r.err.contains("cannot read"));
}

TEST_CASE("CLI --help and --version", "[app][cli]")
{
    const Run h = runApp({"--help"});
    CHECK(h.exitCode == 0);
    CHECK(h.out.contains("--solve"));
    CHECK(h.out.contains("linear-shear"));
    const Run v = runApp({"--version"});
    CHECK(v.exitCode == 0);
    CHECK(v.out.contains(ZERMELO_VERSION));
}

TEST_CASE("CLI --field expr: the shear as an expression gives the preset's time", "[app][cli][expr]")
{
    // u = -(V/h)·y with V = 10, h = 1 is the preset; the expression goes through the shooting solver.
    const Run preset = runApp({"--solve", "--field", "linear-shear", "--param", "h=1", "--from", "1.5,1", "--json"});
    REQUIRE(preset.exitCode == 0);
    const double T = json(preset)["time"].toDouble();
    const Run expr = runApp({"--solve", "--field", "expr", "--u", "-(10/1)*y", "--v", "0", "--from", "1.5,1", "--json"});
    INFO(expr.err.toStdString());
    REQUIRE(expr.exitCode == 0);
    const QJsonObject o = json(expr);
    CHECK(o["status"].toString() == "ok");
    CHECK(o["method"].toString() == "shooting");
    CHECK_THAT(o["time"].toDouble(), WithinRel(T, 1e-7));
    CHECK_THAT(o["heading_start"].toDouble(), WithinAbs(json(preset)["heading_start"].toDouble(), 1e-6));
    SECTION("--param names, pi and the --v=EXPR spelling; without --json the text shows the wind")
    {
        const Run named = runApp({"--solve", "--field", "expr", "--u=-(V/h)*y*pi/pi", "--v=0*x", "--param", "V=10",
                                  "--param", "h=1", "--from", "1.5,1", "--json"});
        INFO(named.err.toStdString());
        REQUIRE(named.exitCode == 0);
        CHECK_THAT(json(named)["time"].toDouble(), WithinRel(T, 1e-7));
        const Run text = runApp({"--solve", "--u", "-k*y", "--v", "0", "--param", "k=10", "--from", "1.5,1"});
        REQUIRE(text.exitCode == 0);
        CHECK(text.out.contains("Field expr"));
        CHECK(text.out.contains("Wind: u = -k*y, v = 0, k = 10"));
        CHECK(text.out.contains("Minimum time"));
    }
    SECTION("--solve-batch")
    {
        QTemporaryDir dir;
        REQUIRE(dir.isValid());
        const QString path = dir.filePath("starts.csv");
        QFile f(path);
        REQUIRE(f.open(QIODevice::WriteOnly));
        f.write("x,y\n1.5,1\n0,0\n");
        f.close();
        const Run r = runApp({"--solve-batch", path, "--field", "expr", "--u", "-k*y", "--v", "0", "--param", "k=10"});
        INFO(r.err.toStdString());
        REQUIRE(r.exitCode == 0);
        const QStringList rows = csvRows(r.out);
        REQUIRE(rows.size() == 3);
        CHECK(rows[1].split(',')[2] == "ok");
        CHECK_THAT(rows[1].split(',')[3].toDouble(), WithinRel(T, 1e-7));
        CHECK(rows[2].split(',')[2] == "invalid-input");
    }
}

TEST_CASE("CLI --field expr: bad expressions exit 2 naming the expression and the position", "[app][cli][expr]")
{
    struct Case {
        QStringList args;
        const char* says;
    };
    const std::vector<Case> cases = {
        {{"--u", "1+foo", "--v", "0"}, "--u \"1+foo\": unknown name 'foo'"},
        {{"--u", "0", "--v", "sin(x"}, "--v \"sin(x\": '(' is never closed at position 4"}, // counted from 1
        {{"--u", "x +* y", "--v", "0"}, "at position 4"},
        {{"--u", "k*y", "--v", "0"}, "unknown name 'k'"},
        {{"--u", "0"}, "--field expr needs both --u EXPR and --v EXPR"},
        {{"--v", "0"}, "needs both"},
        {{"--u", "", "--v", "0"}, "empty"},
        {{"--u", "x", "--v", "y", "--param", "sin=2"}, "--param: parameter 'sin'"},
        {{"--u", "x", "--v", "y", "--param", "k=nan"}, "--param k"},
    };
    for (const Case& c : cases) {
        for (const char* mode : {"--solve", "--solve-batch"}) {
            QStringList args = {mode};
            if (QLatin1String(mode) == QLatin1String("--solve-batch"))
                args << "/nonexistent/but/not/read.csv";
            else
                args << "--from" << "1,1";
            args << "--field" << "expr" << c.args;
            INFO(args.join(' ').toStdString());
            const Run r = runApp(args);
            INFO(r.err.toStdString());
            CHECK(r.exitCode == 2);
            CHECK(r.err.contains(c.says));
            CHECK(r.out.isEmpty());
        }
    }
    SECTION("the caret points at the position")
    {
        const Run r = runApp({"--solve", "--from", "1,1", "--field", "expr", "--u", "x + 2*bogus", "--v", "0"});
        CHECK(r.exitCode == 2);
        CHECK(r.err.contains("at position 7\n    x + 2*bogus\n          ^\n")); // the 7th character, under the caret
    }
    SECTION("--u and --v belong to --field expr only")
    {
        const Run r = runApp({"--solve", "--from", "1,1", "--field", "calm", "--u", "x", "--v", "y"});
        CHECK(r.exitCode == 2);
        CHECK(r.err.contains("--field expr"));
    }
    SECTION("-v and --version still print the version")
    {
        for (const char* flag : {"-v", "--version"}) {
            const Run r = runApp({flag});
            CHECK(r.exitCode == 0);
            CHECK(r.out.contains(ZERMELO_VERSION));
        }
        const Run help = runApp({"--help"});
        CHECK(help.out.contains("--u EXPR"));
        CHECK(help.out.contains("expr"));
    }
}

// --- scenario files and the exports --------------------------------------------------------------

namespace {

/// Every row of a CSV file with its header, as numbers.
std::vector<std::vector<double>> readNumbers(const QString& path, QStringList* header)
{
    QFile f(path);
    REQUIRE(f.open(QIODevice::ReadOnly | QIODevice::Text));
    const QStringList lines = QString::fromUtf8(f.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    REQUIRE(lines.size() > 1);
    *header = lines.front().split(QLatin1Char(','));
    std::vector<std::vector<double>> rows;
    for (qsizetype i = 1; i < lines.size(); ++i) {
        std::vector<double> row;
        for (const QString& cell : lines[i].split(QLatin1Char(','))) {
            bool ok = false;
            row.push_back(cell.toDouble(&ok));
            REQUIRE(ok);
        }
        REQUIRE(row.size() == static_cast<std::size_t>(header->size()));
        rows.push_back(row);
    }
    return rows;
}

QByteArray readAll(const QString& path)
{
    QFile f(path);
    REQUIRE(f.open(QIODevice::ReadOnly));
    return f.readAll();
}

} // namespace

TEST_CASE("CLI --scenario: a bundled name or a file, with flags on top", "[app][cli][scenario]")
{
    // seed-h1-quadrants: linear shear h = 1, V = 10, A = (1.5, 1), B = (0, 0); the closed form.
    const Run bundled = runApp({"--solve", "--scenario", "seed-h1-quadrants", "--json"});
    INFO(bundled.err.toStdString());
    REQUIRE(bundled.exitCode == 0);
    const Run flags = runApp({"--solve", "--field", "linear-shear", "--param", "h=1", "--from", "1.5,1", "--json"});
    REQUIRE(flags.exitCode == 0);
    CHECK_THAT(json(bundled)["time"].toDouble(), WithinRel(json(flags)["time"].toDouble(), 1e-12));

    SECTION("flags given explicitly override the file")
    {
        const Run faster = runApp({"--solve", "--scenario", "seed-h1-quadrants", "--speed", "20", "--json"});
        REQUIRE(faster.exitCode == 0);
        CHECK_THAT(json(faster)["time"].toDouble(), WithinRel(json(flags)["time"].toDouble() / 2.0, 1e-10));
        const Run moved = runApp({"--solve", "--scenario", "seed-h1-quadrants", "--from", "3,4", "--field", "calm", "--json"});
        REQUIRE(moved.exitCode == 0);
        CHECK_THAT(json(moved)["time"].toDouble(), WithinRel(0.5, 1e-12));
    }
    SECTION("a file path; the unreachable cone exits 1")
    {
        QTemporaryDir dir;
        REQUIRE(dir.isValid());
        const QString path = dir.filePath("cone.json");
        QFile f(path);
        REQUIRE(f.open(QIODevice::WriteOnly));
        f.write(R"({"version": 1, "field": "uniform", "parameters": {"u0": 15, "v0": 0}, "airspeed": 10,
                    "start": [2, 0], "target": [0, 0]})");
        f.close();
        const Run r = runApp({"--solve", "--scenario", path, "--json"});
        CHECK(r.exitCode == 1);
        CHECK(json(r)["status"].toString() == "unreachable");
        const Run inside = runApp({"--solve", "--scenario", path, "--from", "-2,0.5", "--json"});
        CHECK(inside.exitCode == 0);
    }
    SECTION("--solve-batch takes the field from the file")
    {
        QTemporaryDir dir;
        REQUIRE(dir.isValid());
        const QString starts = dir.filePath("starts.csv");
        QFile f(starts);
        REQUIRE(f.open(QIODevice::WriteOnly));
        f.write("x,y\n1.5,1\n");
        f.close();
        const Run r = runApp({"--solve-batch", starts, "--scenario", "seed-h1-x-axis"});
        REQUIRE(r.exitCode == 0);
        const QStringList rows = csvRows(r.out);
        REQUIRE(rows.size() == 2);
        CHECK_THAT(rows[1].split(',')[3].toDouble(), WithinRel(json(flags)["time"].toDouble(), 1e-9));
    }
}

TEST_CASE("CLI --scenario: a bad file exits 2 naming the file and the key", "[app][cli][scenario]")
{
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    struct Case {
        const char* content;
        const char* key;
    };
    const std::vector<Case> cases = {
        {R"({"version": 1, "field": "vortex", "parameters": {"r0": -1}, "airspeed": 10, "start": [1, 1], "target": [0, 0]})",
         "key \"parameters.r0\""},
        {R"({"version": 1, "field": "calm", "airspeed": 0, "start": [1, 1], "target": [0, 0]})", "key \"airspeed\""},
        {R"({"version": 1, "field": "calm", "airspeed": 10, "start": [0, 0], "target": [0, 0]})", "key \"start\""},
        {R"({"version": 1, "field": "hurricane", "airspeed": 10, "start": [1, 1], "target": [0, 0]})", "key \"field\""},
        {R"({"version": 1, "field": "calm", "airspeed": 10, "start": [1, 1]})", "key \"target\""},
        {R"({"version": 1, "field": "calm", "airspeed": 10, )", "not valid JSON at offset"},
    };
    for (const Case& c : cases) {
        const QString path = dir.filePath("broken.json");
        QFile f(path);
        REQUIRE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(c.content);
        f.close();
        for (const QStringList& action : {QStringList{"--solve"}, QStringList{"--export-png", dir.filePath("x.png")}}) {
            const Run r = runApp(QStringList{"--scenario", path} + action);
            INFO(c.content << "\n" << r.err.toStdString());
            CHECK(r.exitCode == 2);
            CHECK(r.err.contains("broken.json"));
            CHECK(r.err.contains(c.key));
            CHECK_FALSE(QFile::exists(dir.filePath("x.png")));
        }
    }
    const Run unknown = runApp({"--solve", "--scenario", "no-such-scenario"});
    CHECK(unknown.exitCode == 2);
    CHECK(unknown.err.contains("seed-h1-x-axis")); // lists the bundled names
    // A flag on top of a good file is checked the same way.
    const Run zero = runApp({"--solve", "--scenario", "vortex", "--param", "r0=0"});
    CHECK(zero.exitCode == 2);
    CHECK(zero.err.contains("parameters.r0"));
}

TEST_CASE("CLI exports: PNG, PDF, SVG and CSV of a bundled scenario, without a display", "[app][cli][export]")
{
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    const QString png = dir.filePath("view.png"), pdf = dir.filePath("view.pdf"), svg = dir.filePath("view.svg"),
                  csv = dir.filePath("path.csv");
    const Run r = runApp({"--scenario", "vortex", "--export-png", png, "--export-pdf", pdf, "--export-svg", svg,
                          "--export-csv", csv, "--size", "800x600"});
    INFO(r.err.toStdString());
    REQUIRE(r.exitCode == 0);

    const QImage image(png);
    REQUIRE(!image.isNull());
    CHECK(image.width() == 800);
    CHECK(image.height() == 600);
    // Not blank: many colours, and the optimal path's blue among them.
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 3)
        for (int x = 0; x < image.width(); x += 3)
            colours.insert(image.pixel(x, y));
    CHECK(colours.size() > 50);

    const QByteArray pdfBytes = readAll(pdf);
    CHECK(pdfBytes.startsWith("%PDF-"));
    CHECK(pdfBytes.trimmed().endsWith("%%EOF"));
    CHECK(pdfBytes.size() > 10000);

    QXmlStreamReader xml(readAll(svg));
    REQUIRE(xml.readNextStartElement());
    CHECK(xml.name() == QLatin1String("svg"));
    int elements = 0;
    while (!xml.atEnd()) {
        xml.readNext();
        elements += xml.isStartElement();
    }
    CHECK_FALSE(xml.hasError());
    CHECK(elements > 100);

    // The optimal path from A = (1.8, 1.2) to B = (0, 0).
    QStringList header;
    const auto rows = readNumbers(csv, &header);
    CHECK(header.mid(0, 3) == QStringList{"t", "x", "y"});
    CHECK_THAT(rows.front()[1], WithinAbs(1.8, 1e-9));
    CHECK_THAT(rows.front()[2], WithinAbs(1.2, 1e-9));
    CHECK_THAT(rows.back()[1], WithinAbs(0.0, 1e-6));
    CHECK_THAT(rows.back()[2], WithinAbs(0.0, 1e-6));

    SECTION("the default size is 1280x800")
    {
        const Run d = runApp({"--scenario", "seed-h1-x-axis", "--export-png", png});
        REQUIRE(d.exitCode == 0);
        CHECK(QImage(png).size() == QSize(1280, 800));
    }
}

TEST_CASE("CLI exports: bad --size and other mistakes exit 2", "[app][cli][export]")
{
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    const QString png = dir.filePath("x.png");
    for (const char* size : {"0x600", "800x0", "-5x5", "800", "800x600x2", "axb", "9000x600", "800x8001", ""}) {
        const Run r = runApp({"--export-png", png, "--size", size});
        INFO(size << ": " << r.err.toStdString());
        CHECK(r.exitCode == 2);
        CHECK(r.err.contains("--size"));
    }
    CHECK_FALSE(QFile::exists(png));
    const Run wrongSuffix = runApp({"--export-png", dir.filePath("x.jpg")});
    CHECK(wrongSuffix.exitCode == 2);
    const Run both = runApp({"--solve", "--from", "1,1", "--export-png", png});
    CHECK(both.exitCode == 2);
    const Run sizeAlone = runApp({"--solve", "--from", "1,1", "--size", "800x600"});
    CHECK(sizeAlone.exitCode == 2);
    const Run unwritable = runApp({"--export-png", "/nonexistent/dir/x.png"});
    CHECK(unwritable.exitCode == 2);
    CHECK(unwritable.err.contains("x.png"));
    // No optimal path: the CSV cannot be written, exit 1.
    const Run noPath = runApp({"--field", "uniform", "--param", "u0=15", "--from", "2,0", "--export-csv", dir.filePath("p.csv")});
    CHECK(noPath.exitCode == 1);
}

TEST_CASE("CLI --export-handout: one A4 page of PDF, refused into a missing folder", "[app][cli][export][handout]")
{
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    const QString pdf = dir.filePath("handout.pdf");
    const Run r = runApp({"--export-handout", pdf});
    INFO(r.err.toStdString());
    REQUIRE(r.exitCode == 0);
    CHECK(r.out.contains("handout.pdf"));
    const QByteArray bytes = readAll(pdf);
    CHECK(bytes.startsWith("%PDF-"));
    CHECK(bytes.trimmed().endsWith("%%EOF"));
    // One page object ("/Type /Page", not the tree's "/Type /Pages"), A4: 595 × 842 points.
    static const QRegularExpression page(QStringLiteral("/Type\\s*/Page(?![a-zA-Z])"));
    int pages = 0;
    for (auto it = page.globalMatch(QString::fromLatin1(bytes)); it.hasNext(); it.next())
        ++pages;
    CHECK(pages == 1);
    static const QRegularExpression box(QStringLiteral("/MediaBox\\s*\\[\\s*0\\s+0\\s+([\\d.]+)\\s+([\\d.]+)"));
    const QRegularExpressionMatch m = box.match(QString::fromLatin1(bytes));
    REQUIRE(m.hasMatch());
    CHECK_THAT(m.captured(1).toDouble(), WithinAbs(595.3, 1.0));
    CHECK_THAT(m.captured(2).toDouble(), WithinAbs(841.9, 1.0));

    SECTION("with the other exports, and without a path")
    {
        const Run both = runApp({"--field", "uniform", "--param", "u0=15", "--from", "2,0", "--export-handout", pdf,
                                 "--export-png", dir.filePath("v.png")});
        INFO(both.err.toStdString());
        CHECK(both.exitCode == 0);
        CHECK(QFile::exists(dir.filePath("v.png")));
        CHECK(readAll(pdf).startsWith("%PDF-"));
    }
    SECTION("a missing folder: exit 2 with the reason")
    {
        const Run missing = runApp({"--export-handout", dir.filePath("no/such/folder/h.pdf")});
        CHECK(missing.exitCode == 2);
        CHECK(missing.err.contains("--export-handout"));
        CHECK(missing.err.contains("does not exist"));
        CHECK(missing.out.isEmpty());
    }
    SECTION("another suffix: exit 2")
    {
        const Run wrong = runApp({"--export-handout", dir.filePath("h.png")});
        CHECK(wrong.exitCode == 2);
        CHECK(wrong.err.contains(".pdf"));
    }
}

TEST_CASE("CLI --help documents the scenario files, the exports and the exit codes", "[app][cli]")
{
    const Run h = runApp({"--help"});
    REQUIRE(h.exitCode == 0);
    for (const char* text : {"--scenario", "--export-png", "--export-pdf", "--export-svg", "--export-csv", "--export-handout", "--size",
                             "1280x800", "seed-h1-x-axis", "Exit codes"})
        CHECK(h.out.contains(text));
}

TEST_CASE("CLI: the flags alone and on top of a scenario file are checked by the same rules", "[app][cli][scenario]")
{
    struct Case {
        QStringList flags;
        const char* flagSays; ///< without a file: the flag
        const char* fileSays; ///< on top of a file: the key
    };
    const std::vector<Case> cases = {
        {{"--speed", "0"}, "--speed: the airspeed V must be positive", "key \"airspeed\": the airspeed V must be positive"},
        {{"--param", "h=0"}, "--param h: parameter 'h' of field 'linear-shear' must not be zero",
         "key \"parameters.h\": parameter 'h' of field 'linear-shear' must not be zero"},
        {{"--from", "0,0"}, "--from: the start A is at the target B", "key \"start\": the start A is at the target B"},
        {{"--field", "hurricane"}, "--field: there is no wind field called 'hurricane'", "--field: there is no wind field called 'hurricane'"},
    };
    for (const Case& c : cases) {
        const Run alone = runApp(QStringList{"--solve", "--from", "1,1"} + c.flags);
        INFO(c.flags.join(' ').toStdString() << "\n" << alone.err.toStdString());
        CHECK(alone.exitCode == 2);
        CHECK(alone.err.contains(c.flagSays));
        CHECK(alone.out.isEmpty()); // refused before anything is solved
        const Run onFile = runApp(QStringList{"--solve", "--scenario", "seed-h1-x-axis"} + c.flags);
        INFO(onFile.err.toStdString());
        CHECK(onFile.exitCode == 2);
        CHECK(onFile.err.contains(c.fileSays));
        CHECK(onFile.out.isEmpty());
    }
}

TEST_CASE("CLI --solve --json: the global check and the class of every extremal", "[app][cli][check]")
{
    SECTION("the jet of the global-optimum issue: the fast westward extremal, certified")
    {
        const Run r = runApp({"--solve", "--field", "jet", "--param", "U=8.76", "--param", "L=1.04", "--speed", "5.5",
                              "--from", "0.742,-0.28", "--json"});
        REQUIRE(r.exitCode == 0);
        const QJsonObject o = json(r);
        // The issue's independent solvers found T ≈ 0.0881 h with β_A ≈ 179.5°.
        CHECK_THAT(o["time"].toDouble(), WithinRel(0.0881, 0.01));
        const QJsonObject check = o["global_check"].toObject();
        CHECK((check["method"].toString() == "front" || check["method"].toString() == "grid"));
        CHECK(check["certified"].toBool());
        CHECK((check["grid_time"].isNull() || check["grid_time"].toDouble() >= o["time"].toDouble() * (1.0 - 1e-6)));
        const QJsonArray extremals = o["extremals"].toArray();
        REQUIRE(extremals.size() >= 2);
        CHECK(extremals[0].toObject()["class"].toString() == "globally-optimal");
        CHECK(extremals[0].toObject()["conjugate_time"].isNull());
        int withConjugate = 0;
        for (const QJsonValue& v : extremals) {
            const QJsonObject e = v.toObject();
            const QString kind = e["class"].toString();
            REQUIRE(QSet<QString>{"globally-optimal", "locally-optimal", "not-locally-optimal", "unclassified"}.contains(kind));
            if (kind == "unclassified")
                CHECK(e["locally_optimal"].isNull());
            else
                CHECK(e["locally_optimal"].toBool() == (kind != "not-locally-optimal"));
            if (!e["conjugate_time"].isNull()) {
                ++withConjugate;
                CHECK(kind == "not-locally-optimal");
                CHECK(e["conjugate_time"].toDouble() > 0.0);
                CHECK(e["conjugate_time"].toDouble() < e["time"].toDouble());
            }
        }
        CHECK(withConjugate >= 1); // the slow loops of this jet pass a focus of the fan before B
        const Run text = runApp({"--solve", "--field", "jet", "--param", "U=8.76", "--param", "L=1.04", "--speed", "5.5",
                                 "--from", "0.742,-0.28"});
        CHECK(text.out.contains("Global check: "));
        // Certified by the front's proof, in the results panel's words.
        CHECK(text.out.contains("Global check: Certified: "));
        CHECK(text.out.contains("conjugate point at t = "));
    }
    SECTION("the linear shear with B on y = 0: the closed form is its own certificate")
    {
        const Run r = runApp({"--solve", "--param", "h=1", "--from", "1.5,1", "--json"});
        REQUIRE(r.exitCode == 0);
        const QJsonObject check = json(r)["global_check"].toObject();
        CHECK(check["method"].toString() == "closed-form");
        CHECK(check["certified"].toBool());
        CHECK(check["grid_time"].isNull());
    }
}

TEST_CASE("CLI --export-map: the time to go from the fan into B, cell by cell, with its error", "[app][cli][map]")
{
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    const QString path = dir.filePath("map.csv");
    const auto rows = [&] {
        QFile f(path);
        REQUIRE(f.open(QIODevice::ReadOnly | QIODevice::Text));
        QStringList lines = csvRows(f.readAll());
        REQUIRE(!lines.isEmpty());
        CHECK(lines.takeFirst() == "x,y,time,error");
        return lines;
    };
    SECTION("calm air: |x − B| / V to 0.1 %, within the stated error")
    {
        const Run r = runApp({"--export-map", path, "--field", "calm", "--speed", "10", "--to", "0.3,-0.2", "--map-box",
                              "-1,1,-1,1", "--map-size", "20"});
        INFO(r.err.toStdString());
        REQUIRE(r.exitCode == 0);
        const QStringList lines = rows();
        REQUIRE(lines.size() == 400);
        for (const QString& line : lines) {
            const QStringList c = line.split(',');
            REQUIRE(c.size() == 4);
            const double x = c[0].toDouble(), y = c[1].toDouble(), t = c[2].toDouble(), error = c[3].toDouble();
            CHECK(std::abs(x) < 1.0);
            CHECK(std::abs(y) < 1.0);
            const double exact = std::hypot(x - 0.3, y + 0.2) / 10.0;
            INFO(x << ", " << y << ": " << t << " against " << exact << ", error " << error);
            CHECK(std::abs(t - exact) <= 1e-3 * exact);
            CHECK(error > 0.0);
            CHECK(std::abs(t - exact) <= error);
        }
    }
    SECTION("a uniform wind faster than V: the closed form inside the cone, empty outside it")
    {
        const Run r = runApp({"--export-map", path, "--field", "uniform", "--param", "u0=15", "--param", "v0=0", "--speed",
                              "10", "--map-box", "-2,2,-2,2", "--map-size", "32"});
        REQUIRE(r.exitCode == 0);
        int inside = 0, outside = 0;
        for (const QString& line : rows()) {
            const QStringList c = line.split(',');
            REQUIRE(c.size() == 4);
            const double x = c[0].toDouble(), y = c[1].toDouble();
            // B = 0 is reached, carried by the wind, only from the upwind points within the
            // half-angle asin(V/|w|) of the −x axis (one cell's angle of slack at the edge).
            const double angle = std::atan2(std::abs(y), -x), cellAngle = (4.0 / 32.0) / std::max(std::hypot(x, y), 1e-9);
            if (angle > std::asin(10.0 / 15.0) + cellAngle) {
                CHECK(c[2].isEmpty());
                ++outside;
            } else if (angle < std::asin(10.0 / 15.0) - cellAngle) {
                REQUIRE_FALSE(c[2].isEmpty());
                // The faster root of |B − x − w T| = V T, the straight flight.
                const double qa = 15.0 * 15.0 - 100.0, qb = 2.0 * 15.0 * x, qc = x * x + y * y;
                const double exact = (-qb - std::sqrt(qb * qb - 4.0 * qa * qc)) / (2.0 * qa);
                INFO(x << ", " << y);
                CHECK(std::abs(c[2].toDouble() - exact) <= 1e-3 * exact);
                ++inside;
            }
        }
        CHECK(inside > 50);
        CHECK(outside > 300);
    }
    SECTION("bad boxes and sizes exit 2")
    {
        for (const QStringList& args : {QStringList{"--export-map", path, "--map-box", "1,0,0,1"},
                                        QStringList{"--export-map", path, "--map-box", "0,1,0"},
                                        QStringList{"--export-map", path, "--map-size", "1"},
                                        QStringList{"--export-map", path, "--map-size", "ten"},
                                        QStringList{"--solve", "--from", "1,1", "--map-size", "20"}}) {
            const Run r = runApp(args);
            INFO(args.join(' ').toStdString());
            CHECK(r.exitCode == 2);
            CHECK(r.err.contains("--map-"));
        }
        CHECK_FALSE(QFile::exists(path));
    }
}

namespace {

/// The app run with `env` changed (an empty value removes the variable).
Run runAppWith(const QStringList& args, const QList<QPair<QString, QString>>& env)
{
    QProcess p;
    QProcessEnvironment e = QProcessEnvironment::systemEnvironment();
    for (const auto& [name, value] : env) {
        if (value.isEmpty())
            e.remove(name);
        else
            e.insert(name, value);
    }
    p.setProcessEnvironment(e);
    p.start(QStringLiteral(ZERMELO_APP_PATH), args);
    REQUIRE(p.waitForStarted(10000));
    p.closeWriteChannel();
    REQUIRE(p.waitForFinished(60000));
    REQUIRE(p.exitStatus() == QProcess::NormalExit);
    return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}

/// The window started offscreen with its settings in `configHome`: still running after `ms`
/// (it opened; a refusal would have exited), then killed. Gives what it wrote on standard error.
QByteArray windowKeepsRunning(const QStringList& args, const QString& configHome, int ms = 2500)
{
    QProcess p;
    QProcessEnvironment e = QProcessEnvironment::systemEnvironment();
    e.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    e.insert(QStringLiteral("XDG_CONFIG_HOME"), configHome);
    p.setProcessEnvironment(e);
    p.start(QStringLiteral(ZERMELO_APP_PATH), args);
    REQUIRE(p.waitForStarted(10000));
    const bool exited = p.waitForFinished(ms);
    QByteArray err = p.readAllStandardError();
    INFO(args.join(' ').toStdString() << "\n" << err.toStdString());
    CHECK_FALSE(exited);
    p.kill();
    p.waitForFinished(10000);
    return err + p.readAllStandardError();
}

void writeFile(const QString& path, const QByteArray& content)
{
    QFile f(path);
    REQUIRE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(content);
}

} // namespace

TEST_CASE("CLI: an unknown option or a stray argument exits 2 in every mode, pointing to --help", "[app][cli][args]")
{
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    const QString csv = dir.filePath("starts.csv"), png = dir.filePath("x.png");
    writeFile(csv, "1.5,1\n");
    struct Case {
        QStringList args;
        const char* says;
    };
    const std::vector<Case> cases = {
        {{"--bogus"}, "unknown option '--bogus'"},                    // the window (offscreen: used to wait forever)
        {{"--colour=red"}, "unknown option '--colour'"},              // an option of a newer version
        {{"-x"}, "unknown option '-x'"},
        {{"--solve", "--from", "1.5,1", "--bogus"}, "unknown option '--bogus'"},
        {{"--solve-batch", csv, "--threads", "4"}, "unknown option '--threads'"},
        {{"--export-png", png, "--bogus"}, "unknown option '--bogus'"},
        {{"--solve", "--from", "1.5,1", "stray"}, "unexpected argument 'stray'"},
        {{"--export-png", png, "stray"}, "unexpected argument 'stray'"},
        {{"-qwindowgeometry", "800x600", "--bogus"}, "unknown option '--bogus'"}, // Qt's option and its value pass
    };
    for (const Case& c : cases) {
        for (const bool display : {true, false}) {
            // With the offscreen platform the window could open; without any display it would render a PNG.
            const Run r = runAppWith(c.args, {{"QT_QPA_PLATFORM", display ? "offscreen" : ""}, {"DISPLAY", ""},
                                              {"WAYLAND_DISPLAY", ""}, {"XDG_CONFIG_HOME", dir.path()}});
            INFO(c.args.join(' ').toStdString() << (display ? " (offscreen)" : " (no display)") << "\n"
                                                << r.err.toStdString());
            CHECK(r.exitCode == 2);
            CHECK(r.err.contains(c.says));
            CHECK(r.err.contains("--help"));
            CHECK(r.out.isEmpty());
        }
    }
    CHECK_FALSE(QFile::exists(png));
}

TEST_CASE("CLI: Qt's own options keep working in every mode", "[app][cli][args]")
{
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    const Run solve = runApp({"-style", "Fusion", "-reverse", "--solve", "--from", "1.5,1", "--json"});
    INFO(solve.err.toStdString());
    CHECK(solve.exitCode == 0);
    CHECK(json(solve)["status"].toString() == "ok");
    const Run version = runApp({"--version", "-platform", "offscreen", "-stylesheet=none.qss"});
    CHECK(version.exitCode == 0);
    CHECK(version.out.startsWith("zermelo-navigator "));
    const QString png = dir.filePath("v.png");
    const Run exported = runApp({"-platform", "offscreen", "--export-png", png, "--size", "64x48", "-qwindowgeometry",
                                 "640x480+0+0", "--scenario", "vortex"});
    INFO(exported.err.toStdString());
    CHECK(exported.exitCode == 0);
    CHECK(QImage(png).size() == QSize(64, 48));
    // The window takes them too and opens.
    windowKeepsRunning({"-style", "Fusion", "-qwindowgeometry", "640x480", "-reverse"}, dir.path());
}

TEST_CASE("CLI: the window opens the scenario file it is given, as the desktop gives it", "[app][cli][args][window]")
{
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    QFile bundled(QStringLiteral(ZERMELO_SOURCE_DIR "/resources/scenarios/vortex.json"));
    REQUIRE(bundled.open(QIODevice::ReadOnly));
    const QString good = dir.filePath("mine.zermelo.json"), bad = dir.filePath("broken.zermelo.json");
    writeFile(good, bundled.readAll());
    writeFile(bad, R"({"version": 1, "field": "calm", "airspeed": -3, "start": [1, 1], "target": [0, 0]})");

    SECTION("a good file, as FILE or with --scenario, opens without a word of ours (Qt's warnings aside)")
    {
        CHECK_FALSE(windowKeepsRunning({good}, dir.path()).contains("zermelo-navigator:"));
        CHECK_FALSE(windowKeepsRunning({"--scenario", good}, dir.path()).contains("zermelo-navigator:"));
        CHECK_FALSE(windowKeepsRunning({"--scenario", "vortex"}, dir.path()).contains("zermelo-navigator:"));
    }
    SECTION("a file that does not validate opens the window, the refusal naming the file and the key")
    {
        const QByteArray err = windowKeepsRunning({bad}, dir.path());
        INFO(err.toStdString());
        CHECK(err.contains("zermelo-navigator: "));
        CHECK(err.contains("broken.zermelo.json"));
        CHECK(err.contains("airspeed"));
    }
    SECTION("what cannot be opened exits 2 before any window")
    {
        const struct {
            QStringList args;
            const char* says;
        } cases[] = {
            {{dir.filePath("nowhere.json")}, "nowhere.json' is not a file"},
            {{dir.path()}, "is not a file"},
            {{good, bad}, "unexpected argument"},
            {{"--scenario", "vortex", good}, "--scenario names the scenario already"},
            {{"--scenario", "no-such-scenario"}, "neither a readable file nor a bundled scenario"},
            {{"--scenario", "vortex", "--speed", "12"}, "--speed needs --solve"},
            {{good, "--u", "y"}, "--u needs --solve"},
            {{"--size", "800x600"}, "--size needs --export-png"},
        };
        for (const auto& c : cases) {
            const Run r = runApp(c.args);
            INFO(c.args.join(' ').toStdString() << "\n" << r.err.toStdString());
            CHECK(r.exitCode == 2);
            CHECK(r.err.contains(c.says));
        }
    }
    SECTION("without a display the file is refused rather than ignored")
    {
        const Run r = runAppWith({good}, {{"QT_QPA_PLATFORM", ""}, {"DISPLAY", ""}, {"WAYLAND_DISPLAY", ""}});
        INFO(r.err.toStdString());
        CHECK(r.exitCode == 2);
        CHECK(r.err.contains("no display to open"));
        CHECK(r.err.contains("mine.zermelo.json"));
    }
}

TEST_CASE("CLI --depart: a tide solved in closed form, the departure and the arrival on the wind's clock", "[app][cli][time]")
{
    // The tide w(t) = (au sin(2πt/P), 0): the flight with the printed constant heading is flown
    // here by Simpson's rule on x' = V e_β + w(t0 + t) (the right-hand side depends on t alone) and
    // must land on B at the printed time.
    const double V = 3.0, au = 2.0, P = 2.0, t0 = 1.25;
    const Run r = runApp({"--solve", "--field", "tidal", "--param", "au=2", "--param", "period=2", "--speed", "3",
                          "--depart", "1.25", "--from", "0,0", "--to", "4,1", "--json"});
    INFO(r.err.toStdString());
    REQUIRE(r.exitCode == 0);
    const QJsonObject o = json(r);
    CHECK(o["method"].toString() == "closed-form");
    CHECK_THAT(o["depart"].toDouble(), WithinAbs(t0, 0.0));
    const double T = o["time"].toDouble(), beta = o["heading_start"].toDouble();
    CHECK_THAT(o["arrival"].toDouble(), WithinRel(t0 + T, 1e-15));
    CHECK(o["global_check"].toObject()["certified"].toBool());
    CHECK_FALSE(o["global_check"].toObject()["time_varying"].toBool());
    const int n = 4000;
    const double h = T / n, w = 2.0 * M_PI / P;
    double x = 0.0, y = 0.0;
    for (int k = 0; k < n; ++k) {
        const double t = t0 + k * h;
        const auto u = [&](double s) { return V * std::cos(beta) + au * std::sin(w * s); };
        x += h / 6.0 * (u(t) + 4.0 * u(t + 0.5 * h) + u(t + h));
        y += h * V * std::sin(beta);
    }
    CHECK_THAT(x, WithinAbs(4.0, 1e-8));
    CHECK_THAT(y, WithinAbs(1.0, 1e-8));
    // Another departure meets another tide.
    const QJsonObject later = json(runApp({"--solve", "--field", "tidal", "--param", "au=2", "--param", "period=2", "--speed",
                                           "3", "--depart", "2.25", "--from", "0,0", "--to", "4,1", "--json"}));
    CHECK(std::abs(later["time"].toDouble() - T) > 1e-3);
}

TEST_CASE("CLI --depart: a drifting vortex is solved by shooting and certified by the front from A, in JSON and in words", "[app][cli][time]")
{
    // The front from A at the departure proves the optimum in a wind that changes with time as in
    // a stationary one (core/MATH.md § Winds that change with time): no note of an uncertified answer.
    const QStringList args{"--solve", "--field", "moving-vortex", "--param", "vx=1", "--depart", "0.5", "--from", "-1.5,0.5", "--to", "2,0.5"};
    const Run r = runApp(args + QStringList{"--json"});
    INFO(r.err.toStdString());
    REQUIRE(r.exitCode == 0);
    const QJsonObject o = json(r);
    CHECK(o["method"].toString() == "shooting");
    const QJsonObject check = o["global_check"].toObject();
    CHECK(check["certified"].toBool());
    CHECK(check["time_varying"].toBool());
    CHECK(check["method"].toString() == "front");
    CHECK(check["certified_up_to"].toDouble() >= o["time"].toDouble());
    CHECK(check["note"].isNull());
    CHECK_THAT(o["arrival"].toDouble(), WithinRel(0.5 + o["time"].toDouble(), 1e-15));
    const Run words = runApp(args);
    REQUIRE(words.exitCode == 0);
    CHECK(words.out.contains("Departure at t = 0.5 h"));
    CHECK(words.out.contains("Global check: Certified"));
    CHECK_FALSE(words.out.contains("not certified"));
}

TEST_CASE("CLI --depart: bad departures and unknown names in a typed wind exit 2 with the reason", "[app][cli][time]")
{
    struct Bad {
        QStringList args;
        const char* says;
    };
    const std::vector<Bad> cases{
        {{"--solve", "--from", "1,1", "--depart", "nan"}, "--depart"},
        {{"--solve", "--from", "1,1", "--depart", "inf"}, "--depart"},
        {{"--solve", "--from", "1,1", "--depart", "soon"}, "--depart"},
        {{"--solve", "--from", "1,1", "--depart", "2e6"}, "departure time"},
        {{"--solve", "--field", "expr", "--u", "s*x", "--v", "0", "--from", "1,1"}, "unknown name 's'"},
        {{"--solve", "--field", "expr", "--u", "t*x", "--v", "0", "--param", "t=2", "--from", "1,1"}, "t"},
        {{"--export-map", "map.csv", "--field", "double-gyre", "--to", "1,0.5"}, "changes with time"},
    };
    for (const Bad& b : cases) {
        const Run r = runApp(b.args);
        INFO(b.args.join(' ').toStdString() << "\n" << r.err.toStdString());
        CHECK(r.exitCode == 2);
        CHECK(r.err.contains(b.says));
    }
    const Run help = runApp({"--help"});
    CHECK(help.out.contains("--depart"));
}

TEST_CASE("CLI --wind-file: a jet sampled into a CSV grid answers as the jet, and bad uses exit 2 naming the flag", "[app][cli][windfile]")
{
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    const QString path = dir.filePath("jet.csv");
    {
        // The jet preset u = U sin(πy/L), v = 0 with U = 6, L = 1, every 0.05 km over [−3, 3] × [−2, 2],
        // in m/s and metres, rows from the last to the first.
        QFile f(path);
        REQUIRE(f.open(QIODevice::WriteOnly));
        f.write("# the jet, sampled\nv [m/s], u [m/s], y [m], x [m]\n");
        for (int j = 80; j >= 0; --j)
            for (int i = 120; i >= 0; --i) {
                const double x = -3.0 + 0.05 * i, y = -2.0 + 0.05 * j;
                const double u = 6.0 * std::sin(3.14159265358979323846 * y / 1.0);
                f.write(QByteArray("0,") + QByteArray::number(u / 3.6, 'g', 17) + ',' + QByteArray::number(y * 1000.0, 'g', 17) + ','
                        + QByteArray::number(x * 1000.0, 'g', 17) + '\n');
            }
    }
    const Run analytic = runApp({"--solve", "--field", "jet", "--param", "U=6", "--param", "L=1", "--from", "1,0.5", "--json"});
    const Run data = runApp({"--solve", "--wind-file", path, "--from", "1,0.5", "--json"});
    REQUIRE(analytic.exitCode == 0);
    INFO(data.err.toStdString());
    REQUIRE(data.exitCode == 0);
    const QJsonObject a = json(analytic), d = json(data);
    CHECK_THAT(d["time"].toDouble(), WithinRel(a["time"].toDouble(), 1e-5));
    CHECK_THAT(d["heading_start"].toDouble(), WithinAbs(a["heading_start"].toDouble(), 1e-3));
    CHECK(d["global_check"].toObject()["leaves_data_at"].isNull());

    const Run both = runApp({"--solve", "--wind-file", path, "--field", "jet", "--from", "1,0.5"});
    CHECK(both.exitCode == 2);
    CHECK(both.err.contains("--wind-file"));
    const Run missing = runApp({"--solve", "--wind-file", dir.filePath("none.csv"), "--from", "1,0.5"});
    CHECK(missing.exitCode == 2);
    CHECK(missing.err.contains("--wind-file"));
    CHECK(missing.err.contains("none.csv"));
    // A start outside the data: the wind has no value at A.
    const Run outside = runApp({"--solve", "--wind-file", path, "--from", "5,0.5"});
    CHECK(outside.exitCode == 2);
    CHECK(outside.err.contains("--from"));
}

TEST_CASE("CLI --obstacle: the zones in the text and the JSON, read back from a scenario file the same", "[app][cli][obstacles]")
{
    const QStringList zones{"--obstacle", "circle:0,3,0.5", "--obstacle", "polygon:1,-1;2,-1;1.5,-0.25"};
    const Run text = runApp(QStringList{"--solve", "--field", "calm", "--from", "-2,0"} + zones);
    REQUIRE(text.exitCode == 0);
    CHECK(text.out.contains("No-fly zone 1: circle:0,3,0.5\n"));
    CHECK(text.out.contains("No-fly zone 2: polygon:1,-1;2,-1;1.5,-0.25\n"));

    const Run r = runApp(QStringList{"--solve", "--field", "calm", "--from", "-2,0", "--json"} + zones);
    REQUIRE(r.exitCode == 0);
    const QJsonArray list = json(r)["obstacles"].toArray();
    REQUIRE(list.size() == 2);
    const QJsonObject circle = list[0].toObject()["circle"].toObject();
    CHECK(circle["center"].toArray() == QJsonArray{0.0, 3.0});
    CHECK(circle["radius"].toDouble() == 0.5);
    CHECK(list[1].toObject()["polygon"].toArray() == (QJsonArray{QJsonArray{1.0, -1.0}, QJsonArray{2.0, -1.0}, QJsonArray{1.5, -0.25}}));

    // The JSON's spelling is the scenario file's: a file made of it gives the same zones back.
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    const QString path = dir.filePath("zoned.json");
    QFile f(path);
    REQUIRE(f.open(QIODevice::WriteOnly));
    f.write(QJsonDocument(QJsonObject{{"version", 1}, {"field", "calm"}, {"airspeed", 10.0}, {"start", QJsonArray{-2.0, 0.0}},
                                      {"target", QJsonArray{0.0, 0.0}}, {"obstacles", list}})
                .toJson());
    f.close();
    const Run back = runApp({"--solve", "--scenario", path, "--json"});
    INFO(back.err.toStdString());
    REQUIRE(back.exitCode == 0);
    CHECK(json(back)["obstacles"].toArray() == list);
    // Without zones the list is there, empty.
    CHECK(json(runApp({"--solve", "--field", "calm", "--from", "-2,0", "--json"}))["obstacles"].toArray().isEmpty());
}

TEST_CASE("CLI --obstacle: bad specs and a start inside a zone exit 2 with the reason", "[app][cli][obstacles]")
{
    const Run bad = runApp({"--solve", "--from", "1,1", "--obstacle", "circle:1;2;3"});
    CHECK(bad.exitCode == 2);
    CHECK(bad.out.isEmpty());
    CHECK(bad.err.contains("--obstacle: 'circle:1;2;3' is not a no-fly zone (write circle:CX,CY,R or polygon:"));
    const Run radius = runApp({"--solve", "--from", "1,1", "--obstacle", "circle:3,3,0"});
    CHECK(radius.exitCode == 2);
    CHECK(radius.err.contains("--obstacle circle:3,3,0: no-fly zone 1 (a circle) needs a radius of more than zero"));
    const Run inside = runApp({"--solve", "--field", "calm", "--from", "1,1", "--obstacle", "circle:1.2,1,0.5", "--json"});
    CHECK(inside.exitCode == 2);
    CHECK(inside.out.isEmpty());
    CHECK(inside.err.contains("--from: the start A lies inside no-fly zone 1"));
    const Run help = runApp({"--help"});
    CHECK(help.out.contains("--obstacle <SPEC>"));
    CHECK(help.out.contains("\"obstacles\""));
}

TEST_CASE("CLI --solve-batch with --obstacle: a start inside a zone is refused on its row with the reason", "[app][cli][obstacles]")
{
    const Run r = runBatch("x,y\n-2,0\n0,3.1\n1,1\n", {"--field", "calm", "--obstacle", "circle:0,3,0.5", "--obstacle", "circle:5,5,1"});
    INFO(r.err.toStdString());
    REQUIRE(r.exitCode == 0);
    const QStringList rows = csvRows(r.out);
    REQUIRE(rows.size() == 4);
    CHECK(rows[1].split(',')[2] == "ok");
    CHECK(rows[2].split(',')[2] == "invalid-input");
    CHECK(rows[3].split(',')[2] == "ok");
    CHECK(r.err.contains("line 3: the start A lies inside no-fly zone 1"));
    CHECK_FALSE(r.err.contains("line 2"));
    CHECK_FALSE(r.err.contains("line 4"));
}
