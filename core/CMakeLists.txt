# zermelo_core: the Qt-free numerical library (Eigen, Boost.Odeint, muParser).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(muparser REQUIRED)

file(GLOB ZERMELO_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB ZERMELO_CORE_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/zermelo/*.hpp)

add_library(zermelo_core STATIC ${ZERMELO_CORE_SOURCES} ${ZERMELO_CORE_HEADERS})
add_library(zermelo::core ALIAS zermelo_core)
target_include_directories(zermelo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(zermelo_core
  PUBLIC Eigen3::Eigen Boost::headers
  PRIVATE muparser::muparser zermelo_warnings)
target_compile_definitions(zermelo_core PUBLIC ZERMELO_VERSION="${PROJECT_VERSION}")
