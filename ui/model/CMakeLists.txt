# zermelo_model: what the window shows, without widgets: the editable scenario, its files and the
# bundled library, the experiments, the undoable document with its background computations, the
# settings, the language and the core's words in it, the CSV exports, the results as text, and
# what the plane view draws (its curves, markers and labels, and where the labels go).
# Qt Core and Concurrent, and Qt Gui for QUndoStack (it moved there from Widgets in Qt 6), the
# curves' colours and the labels' font metrics: it needs no display and no QGuiApplication (only
# labelSize measures text, for the widgets); --solve, --solve-batch and the model tests link
# nothing more.
# GLOBAL: ui/, app/ and tests/ link these imported targets too.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Concurrent LinguistTools GLOBAL)

file(GLOB ZERMELO_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)

add_library(zermelo_model STATIC ${ZERMELO_MODEL_SOURCES})
add_library(zermelo::model ALIAS zermelo_model)
set_target_properties(zermelo_model PROPERTIES AUTOMOC ON)
target_include_directories(zermelo_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(zermelo_model
  PUBLIC zermelo::core Qt6::Core Qt6::Gui Qt6::Concurrent
  PRIVATE zermelo_warnings)

# The bundled scenarios, compiled in under :/scenarios, and their wind files. Attached to this library as an object
# library that every user links, so they are there whichever executable uses the model (no .qrc
# per executable, no Q_INIT_RESOURCE).
file(GLOB ZERMELO_SCENARIO_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/scenarios/*.json)
# The wind files they refer to, under :/winds.
file(GLOB ZERMELO_WIND_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/winds/*.csv)
qt_add_resources(zermelo_model zermelo_scenarios
  PREFIX /
  BASE ${PROJECT_SOURCE_DIR}/resources
  FILES ${ZERMELO_SCENARIO_FILES} ${ZERMELO_WIND_FILES})

# The Czech interface: lrelease turns the catalogue resources/translations/zermelo_cs.ts into
# zermelo_cs.qm at build time, embedded under :/i18n and attached here like the scenarios
# (language.cpp loads it). The catalogue holds the texts of every target registered in
# ZERMELO_TRANSLATED_TARGETS, this one among them; it is refreshed from their own sources only on
# request: build `lupdate` (resources/translations/CMakeLists.txt).
set_property(GLOBAL APPEND PROPERTY ZERMELO_TRANSLATED_TARGETS zermelo_model)
qt_add_lrelease(zermelo_model
  TS_FILES ${PROJECT_SOURCE_DIR}/resources/translations/zermelo_cs.ts
  QM_FILES_OUTPUT_VARIABLE ZERMELO_QM_FILES
  OPTIONS -silent)
qt_add_resources(zermelo_model zermelo_translations
  PREFIX /i18n
  BASE ${CMAKE_CURRENT_BINARY_DIR}
  FILES ${ZERMELO_QM_FILES})
