find_package(CLI11 REQUIRED)
# The commands, shared by raystep and raystep-student (student/).
add_library(raystep_cli STATIC app.cpp render_command.cpp trace_command.cpp scene_moves.cpp progress.cpp
            common_options.cpp)
target_link_libraries(raystep_cli PUBLIC raystep::engine CLI11::CLI11)
target_include_directories(raystep_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(raystep main.cpp)
target_link_libraries(raystep PRIVATE raystep_cli)
