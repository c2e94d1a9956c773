cmake_minimum_required(VERSION 3.25)
project(ZermeloNavigator VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Time-optimal navigation in a wind field (Zermelo's problem)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
include(GNUInstallDirs)

# The program on the desktop and in its package: resources/CMakeLists.txt installs it under these
# names, and the window reports the id as its desktop file name. The homepage is the project's
# would-be address (the metainfo's screenshot URL points into it).
set(ZERMELO_APP_ID "io.github.zermelonavigator.ZermeloNavigator")
set(ZERMELO_SCENARIO_MIME_TYPE "application/x-zermelo-scenario") # *.zermelo.json
set(ZERMELO_HOMEPAGE "https://github.com/zermelonavigator/zermelo-navigator")
set(ZERMELO_MAINTAINER "Zermelo Navigator maintainers <maintainers@users.noreply.zermelonavigator.example>")

option(ZERMELO_BUILD_UI "Build the Qt model, the user interface and the application" ON)
option(ZERMELO_BUILD_TESTS "Build the Catch2 test suite" ON)
option(ZERMELO_BUILD_BENCHMARKS "Build the benchmark executables" ON)
option(ZERMELO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ZERMELO_FUZZ "Build the libFuzzer targets of tests/fuzz with ASan + UBSan (clang)" OFF)
option(ZERMELO_WERROR "Treat the project's warnings as errors (CI)" OFF)

add_library(zermelo_warnings INTERFACE)
target_compile_options(zermelo_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(ZERMELO_WERROR)
  target_compile_options(zermelo_warnings INTERFACE -Werror)
endif()

if(ZERMELO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # GCC's flow analysis is unreliable under the sanitizers' instrumentation (its manual says so
  # for -Wmaybe-uninitialized): libstdc++'s <regex> trips it in every sanitized build. The
  # release build keeps the warning.
  target_compile_options(zermelo_warnings INTERFACE -Wno-maybe-uninitialized)
endif()

if(ZERMELO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ZERMELO_FUZZ needs clang (libFuzzer): cmake --preset fuzz")
  endif()
  # Everything instrumented for coverage and checked; only the fuzz targets link libFuzzer's main
  # (tests/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(core)
if(ZERMELO_BUILD_UI)
  add_subdirectory(ui/model) # the fixed layout keeps the Qt side under ui/: the model, then the widgets
  add_subdirectory(ui)
  add_subdirectory(app)
  add_subdirectory(resources) # installation and the .deb
endif()
if(ZERMELO_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(ZERMELO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
