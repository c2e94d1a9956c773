// The fuzzers' inputs in the normal suite: every seed of tests/fuzz/corpus/<target>/ and every kept
// finding of tests/fuzz/regressions/<target>/ through the same entry point as the fuzzer.
#include "fuzz_entry.h"

#include <catch2/catch.hpp>

#include <zermelo/fields/expression_field.hpp>

#include <QDir>
#include <QFile>

#include <string>

namespace {

using Entry = std::string (*)(const std::uint8_t*, std::size_t);

QByteArray readAll(const QString& path)
{
    QFile f(path);
    REQUIRE(f.open(QIODevice::ReadOnly));
    return f.readAll();
}

std::string run(Entry entry, const QByteArray& bytes)
{
    return entry(reinterpret_cast<const std::uint8_t*>(bytes.constData()), static_cast<std::size_t>(bytes.size()));
}

const QString kRoot = QStringLiteral(ZERMELO_SOURCE_DIR "/tests/fuzz/");

/// Feeds every file of the folder through its fuzzer's invariants (the fuzzers' own time limit of
/// 1 s a input is libFuzzer's, in .ci/run's fuzzing step); returns how many there were.
int feedFolder(Entry entry, const QString& folder)
{
    int n = 0;
    const QDir dir(folder);
    for (const QString& name : dir.entryList(QDir::Files, QDir::Name)) {
        INFO(folder.toStdString() << "/" << name.toStdString());
        CHECK(run(entry, readAll(dir.filePath(name))).empty());
        ++n;
    }
    return n;
}

} // namespace

TEST_CASE("Fuzz: the seed corpus and the kept findings hold every fuzzer's invariants", "[fuzz]")
{
    const auto [target, entry] = GENERATE(table<const char*, Entry>({
        {"expression", &zermelo::fuzz::expression},
        {"scenario", &zermelo::fuzz::scenarioFile},
        {"batch", &zermelo::fuzz::batchCsv},
        {"cli", &zermelo::fuzz::commandLine},
        {"windcsv", &zermelo::fuzz::windCsv},
    }));
    INFO(target);
    CHECK(feedFolder(entry, kRoot + QStringLiteral("corpus/") + target) > 0);
    feedFolder(entry, kRoot + QStringLiteral("regressions/") + target);
}

TEST_CASE("Fuzz findings: 4001-byte operator chains (2 s to parse under ASan) are refused by length", "[fuzz][expr]")
{
    const QDir dir(kRoot + QStringLiteral("regressions/expression"));
    const QStringList kept = dir.entryList({QStringLiteral("timeout-*")}, QDir::Files);
    REQUIRE(kept.size() == 2);
    for (const QString& name : kept) {
        INFO(name.toStdString());
        const std::string u = readAll(dir.filePath(name)).split('\n').front().toStdString();
        REQUIRE(u.size() == 4001);
        const zermelo::ExpressionFieldResult r = zermelo::ExpressionField::create(u, "0");
        REQUIRE_FALSE(r);
        CHECK(r.error->which == "u");
        CHECK(r.error->position == 1024);
        CHECK(r.error->message == "the expression is too long (more than 1024 characters)");
    }
}
