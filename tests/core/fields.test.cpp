#include "zermelo/wind_field.hpp"
#include <catch2/catch.hpp>
TEST_CASE("placeholder") { CHECK(zermelo::findPreset("calm") != nullptr); }
