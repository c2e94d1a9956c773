# zermelo-navigator: the window and the command line in one executable.
# zermelo_cli: the command line without widgets - parsing into one request (cli_options), the
# output (cli_output), --solve and --solve-batch (cli_solve) - over the model alone.
add_library(zermelo_cli STATIC cli_options.cpp cli_options.h cli_output.cpp cli_output.h cli_solve.cpp cli_solve.h)
target_include_directories(zermelo_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(zermelo_cli PUBLIC zermelo::model PRIVATE zermelo_warnings)

# The executable adds the dispatch (cli.cpp), the headless exports (cli_render.cpp) and the window.
add_executable(zermelo-navigator main.cpp cli.cpp cli.h cli_render.cpp cli_render.h)
set_target_properties(zermelo-navigator PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(zermelo-navigator PRIVATE zermelo_cli zermelo::widgets zermelo_warnings)
target_link_options(zermelo-navigator PRIVATE LINKER:-z,now) # with the default relro: a read-only GOT
install(TARGETS zermelo-navigator RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}) # the rest: resources/CMakeLists.txt
