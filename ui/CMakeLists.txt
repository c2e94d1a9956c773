# zermelo_ui: Qt6 Widgets + QCustomPlot views and the document model over the core.
# GLOBAL: app/ and tests/ link these imported targets too.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Widgets PrintSupport Concurrent Svg GLOBAL)
find_package(QCustomPlotQt6 CONFIG REQUIRED GLOBAL)

file(GLOB ZERMELO_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)

add_library(zermelo_ui STATIC ${ZERMELO_UI_SOURCES})
add_library(zermelo::ui ALIAS zermelo_ui)
set_target_properties(zermelo_ui PROPERTIES AUTOMOC ON)
target_include_directories(zermelo_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(zermelo_ui
  PUBLIC zermelo::core Qt6::Widgets Qt6::PrintSupport Qt6::Concurrent Qt6::Svg QCustomPlotQt6::QCustomPlotQt6
  PRIVATE zermelo_warnings)
