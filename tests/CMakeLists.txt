find_package(Catch2 2.13 REQUIRED)
include(Catch)

# Catch2's own std::regex use inlines into the main and trips a GCC 12 -Wmaybe-uninitialized
# false positive in <functional>; nothing of ours is in that translation unit.
set_source_files_properties(core_main.cpp model_main.cpp ui_main.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)

# Core tests link only the core: no Qt.
# tests/core mirrors core/: tests/core/<part>/<unit>.test.cpp tests core/{include/zermelo,src}/<part>/<unit>.
file(GLOB_RECURSE ZERMELO_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.test.cpp)
add_executable(core_tests core_main.cpp ${ZERMELO_CORE_TESTS})
# The wind file tests write NetCDF and GRIB files with the formats' own libraries.
target_link_libraries(core_tests PRIVATE zermelo::core Catch2::Catch2 PkgConfig::NETCDF ${ECCODES_LIBRARY} zermelo_warnings)
target_compile_definitions(core_tests PRIVATE ZERMELO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Tests of the core's internals (core/src/<part>/*.hpp, not installed) include them by part
# ("search/front_cells.hpp"); the shared helpers are tests/core/test_support.hpp.
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src ${CMAKE_CURRENT_SOURCE_DIR}/core)
catch_discover_tests(core_tests TEST_PREFIX "core: " PROPERTIES LABELS core)

if(ZERMELO_BUILD_UI)
  # Model tests link the model alone (no Widgets) and run under a QCoreApplication.
  file(GLOB ZERMELO_MODEL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/model/*.test.cpp)
  add_executable(model_tests model_main.cpp ${ZERMELO_MODEL_TESTS})
  target_link_libraries(model_tests PRIVATE zermelo::model Catch2::Catch2 zermelo_warnings)
  target_compile_definitions(model_tests PRIVATE ZERMELO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catch_discover_tests(model_tests TEST_PREFIX "model: " PROPERTIES LABELS model)

  file(GLOB ZERMELO_UI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui/*.test.cpp)
  add_executable(ui_tests ui_main.cpp ${ZERMELO_UI_TESTS})
  find_package(Qt6 REQUIRED COMPONENTS Test)
  target_link_libraries(ui_tests PRIVATE zermelo::widgets Qt6::Test Catch2::Catch2 zermelo_warnings)
  target_compile_definitions(ui_tests PRIVATE ZERMELO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catch_discover_tests(ui_tests TEST_PREFIX "ui: " PROPERTIES LABELS ui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

  # Responsiveness of dragging A (prints median and p95 per mouse move); not a ctest test.
  add_executable(ui_drag_bench ui/drag_benchmark.cpp)
  target_link_libraries(ui_drag_bench PRIVATE zermelo::widgets Qt6::Test zermelo_warnings)

  # The soak test (resident memory, threads, file handles over 20,000 drag moves and 100,000 batch
  # rows); run by .ci/run, not a ctest test.
  add_executable(ui_soak ui/soak.cpp)
  target_link_libraries(ui_soak PRIVATE zermelo::widgets zermelo_cli Qt6::Test zermelo_warnings)

  # The command line, run as a process: the executable's behaviour as a user meets it.
  add_executable(app_tests core_main.cpp app/cli.test.cpp app/faults.test.cpp)
  target_link_libraries(app_tests PRIVATE zermelo::core Qt6::Core Qt6::Gui Catch2::Catch2 zermelo_warnings)
  target_compile_definitions(app_tests PRIVATE
    ZERMELO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ZERMELO_APP_PATH="$<TARGET_FILE:zermelo-navigator>")
  add_dependencies(app_tests zermelo-navigator)
  catch_discover_tests(app_tests TEST_PREFIX "app: " PROPERTIES LABELS app ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

  # The command line's parts as units (tests/app/<unit>.test.cpp tests app/<unit>), linking
  # zermelo_cli, under a QCoreApplication.
  add_executable(cli_tests model_main.cpp app/cli_options.test.cpp)
  target_link_libraries(cli_tests PRIVATE zermelo_cli Catch2::Catch2 zermelo_warnings)
  catch_discover_tests(cli_tests TEST_PREFIX "cli: " PROPERTIES LABELS app)
endif()

# The fuzzers' entry points (tests/fuzz/fuzz_entry.h): the libFuzzer targets of the fuzz preset,
# and in every build the regression test that feeds them the seed corpus and the kept crashes.
if(ZERMELO_BUILD_UI)
  add_library(zermelo_fuzz_entry STATIC fuzz/fuzz_entry.cpp fuzz/fuzz_entry.h)
  target_include_directories(zermelo_fuzz_entry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
  target_link_libraries(zermelo_fuzz_entry PUBLIC zermelo_cli PRIVATE zermelo_warnings)
  if(ZERMELO_FUZZ)
    foreach(target expression scenario batch cli windcsv)
      add_executable(fuzz_${target} fuzz/fuzz_${target}.cpp fuzz/fuzz_main.h)
      target_link_libraries(fuzz_${target} PRIVATE zermelo_fuzz_entry zermelo_warnings)
      target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    endforeach()
  else()
    add_executable(fuzz_regression_tests model_main.cpp fuzz/regression.test.cpp)
    target_link_libraries(fuzz_regression_tests PRIVATE zermelo_fuzz_entry Catch2::Catch2 zermelo_warnings)
    target_compile_definitions(fuzz_regression_tests PRIVATE ZERMELO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    catch_discover_tests(fuzz_regression_tests TEST_PREFIX "fuzz: " PROPERTIES LABELS fuzz)
  endif()
endif()

# The repository stands alone: every document a file names (a Markdown link, a name ending in .md)
# is in it, every section of core/MATH.md cited exists as a heading there, and nothing points
# outside it. A CMake script (no compiler), so it runs in every build.
add_test(NAME "docs: every cited document and section is in the repository"
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_citations.cmake)
set_tests_properties("docs: every cited document and section is in the repository" PROPERTIES LABELS docs)

# The installed files: cmake --install into a temporary DESTDIR, checked where the desktop and
# man look for them, with the validators when they are installed (exit 77: skipped).
if(ZERMELO_BUILD_UI)
  add_test(NAME "install: files in their FHS places, validated"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
            ${ZERMELO_APP_ID} ${ZERMELO_SCENARIO_MIME_TYPE} ${PROJECT_VERSION})
  set_tests_properties("install: files in their FHS places, validated" PROPERTIES
    LABELS install SKIP_RETURN_CODE 77 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endif()
