# zermelo-navigator: the window and the command line in one executable.
add_library(zermelo_cli STATIC cli.cpp cli.h)
target_include_directories(zermelo_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(zermelo_cli PUBLIC zermelo::core zermelo::widgets Qt6::Core PRIVATE zermelo_warnings)

add_executable(zermelo-navigator main.cpp)
set_target_properties(zermelo-navigator PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(zermelo-navigator PRIVATE zermelo_cli zermelo::widgets zermelo_warnings)
