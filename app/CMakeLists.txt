# zermelo-navigator: the window and the command line in one executable.
add_library(zermelo_cli STATIC cli.cpp cli.h)
target_include_directories(zermelo_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(zermelo_cli PUBLIC zermelo::core zermelo::ui Qt6::Core PRIVATE zermelo_warnings)

add_executable(zermelo-navigator main.cpp ${PROJECT_SOURCE_DIR}/resources/resources.qrc)
set_target_properties(zermelo-navigator PROPERTIES AUTORCC ON RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(zermelo-navigator PRIVATE zermelo_cli zermelo::ui zermelo_warnings)
target_link_options(zermelo-navigator PRIVATE LINKER:-z,now) # with the default relro: a read-only GOT
install(TARGETS zermelo-navigator RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}) # the rest: resources/CMakeLists.txt
