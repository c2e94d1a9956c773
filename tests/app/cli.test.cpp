// The command line, run as a separate process: flags, JSON, CSV batches and exit codes.
#include <catch2/catch.hpp>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStringList>
#include <QTemporaryDir>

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
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    const QString path = dir.filePath("starts.csv");
    QFile f(path);
    REQUIRE(f.open(QIODevice::WriteOnly));
    f.write("x,y\n1,0\n0,0\nnot,numbers\n-1,1\n3,4\n");
    f.close();
    const Run r = runApp({"--solve-batch", path, "--field", "calm", "--speed", "10"});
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
        {{"--u", "0", "--v", "sin(x"}, "--v \"sin(x\": '(' is never closed at position 3"},
        {{"--u", "x +* y", "--v", "0"}, "at position 3"},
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
        CHECK(r.err.contains("at position 6\n    x + 2*bogus\n          ^\n"));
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
