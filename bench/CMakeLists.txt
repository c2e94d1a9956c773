# Benchmarks print figures; they are not tests. Run: ./build/<preset>/bench/zermelo_bench
find_package(benchmark REQUIRED)
file(GLOB ZERMELO_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.bench.cpp)
add_executable(zermelo_bench main.cpp ${ZERMELO_BENCH_SOURCES})
target_link_libraries(zermelo_bench PRIVATE zermelo::core benchmark::benchmark PkgConfig::NETCDF zermelo_warnings)
