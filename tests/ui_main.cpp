// Test main for the GUI tests: the offscreen platform unless told otherwise, then a QApplication.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <QApplication>

#include <cstdlib>

int main(int argc, char* argv[])
{
    if (!std::getenv("QT_QPA_PLATFORM"))
        setenv("QT_QPA_PLATFORM", "offscreen", 1);
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("ZermeloNavigatorTests"));
    QApplication::setApplicationName(QStringLiteral("zermelo-navigator-tests"));
    return Catch::Session().run(argc, argv);
}
