// Test main for the model: a QCoreApplication, no display, no widgets.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <QCoreApplication>

int main(int argc, char* argv[])
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("ZermeloNavigatorTests"));
    QCoreApplication::setApplicationName(QStringLiteral("zermelo-navigator-model-tests"));
    return Catch::Session().run(argc, argv);
}
