// A full disk, as the command line meets it: the exports under a file size limit (RLIMIT_FSIZE,
// with SIGXFSZ ignored so that the write fails with EFBIG instead of killing the process).
#include <catch2/catch.hpp>

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>

namespace {

struct Run {
    int exitCode = -1;
    QByteArray out, err;
};

/// The program under `ulimit -f blocks` (512-byte blocks in POSIX sh) with SIGXFSZ ignored.
Run runLimited(int blocks, const QStringList& args)
{
    QStringList quoted;
    for (const QString& a : args)
        quoted << QLatin1Char('\'') + a + QLatin1Char('\'');
    QProcess p;
    p.start(QStringLiteral("/bin/sh"), {QStringLiteral("-c"), QStringLiteral("trap '' XFSZ; ulimit -f %1; exec '%2' %3")
                                                                  .arg(blocks)
                                                                  .arg(QStringLiteral(ZERMELO_APP_PATH), quoted.join(u' '))});
    REQUIRE(p.waitForStarted(10000));
    REQUIRE(p.waitForFinished(120000));
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(), p.readAllStandardError()};
}

QByteArray readFile(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

TEST_CASE("Faults: a full disk fails an export with the reason, and the old file stays whole", "[app][faults]")
{
    QTemporaryDir dir;
    REQUIRE(dir.isValid());
    for (const char* option : {"--export-csv", "--export-png", "--export-svg", "--export-pdf"}) {
        INFO(option);
        const QString ext = QString::fromLatin1(option).section(u'-', -1);
        const QString path = dir.filePath(QStringLiteral("out.") + ext);
        QFile old(path);
        REQUIRE(old.open(QIODevice::WriteOnly));
        old.write("the old file\n");
        old.close();
        const Run r = runLimited(2, {QStringLiteral("--scenario"), QStringLiteral("vortex"), QString::fromLatin1(option), path});
        CHECK(r.exitCode == 2);
        CHECK(r.err.contains(option));
        CHECK(r.err.contains(QFileInfo(path).fileName().toUtf8()));
        CHECK(readFile(path) == "the old file\n");
        // No temporary file left beside it.
        CHECK(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot).size() == 1);
        QFile::remove(path);
        // The same export without the limit writes the whole file.
        const Run ok = runLimited(1 << 20, {QStringLiteral("--scenario"), QStringLiteral("vortex"), QString::fromLatin1(option), path});
        CHECK(ok.exitCode == 0);
        CHECK(QFileInfo(path).size() > 1024);
        QFile::remove(path);
    }
}
