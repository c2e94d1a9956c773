# zermelo_ui: Qt6 Widgets + QCustomPlot views and the document model over the core.
# GLOBAL: app/ and tests/ link these imported targets too.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Widgets PrintSupport Concurrent Svg LinguistTools GLOBAL)
find_package(QCustomPlotQt6 CONFIG REQUIRED GLOBAL)

file(GLOB ZERMELO_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)

add_library(zermelo_ui STATIC ${ZERMELO_UI_SOURCES})
add_library(zermelo::ui ALIAS zermelo_ui)
set_target_properties(zermelo_ui PROPERTIES AUTOMOC ON)
target_include_directories(zermelo_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(zermelo_ui
  PUBLIC zermelo::core Qt6::Widgets Qt6::PrintSupport Qt6::Concurrent Qt6::Svg QCustomPlotQt6::QCustomPlotQt6
  PRIVATE zermelo_warnings)
target_compile_definitions(zermelo_ui PRIVATE ZERMELO_APP_ID="${ZERMELO_APP_ID}") # desktop_integration.cpp

# The Czech interface: lrelease turns resources/translations/*.ts into .qm files at build time and
# embeds them under :/i18n (an object library linked into every user of zermelo_ui, so no
# Q_INIT_RESOURCE). The ts files are refreshed from the sources only on request: build `lupdate`.
set(ZERMELO_TS_FILES ${PROJECT_SOURCE_DIR}/resources/translations/zermelo_cs.ts)
qt_add_translations(zermelo_ui
  TS_FILES ${ZERMELO_TS_FILES}
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -locations none -no-obsolete -no-ui-lines
  LRELEASE_OPTIONS -silent)
add_custom_target(lupdate)
add_dependencies(lupdate zermelo_ui_lupdate)
