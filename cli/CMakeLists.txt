find_package(CLI11 REQUIRED)
add_executable(raystep main.cpp render_command.cpp trace_command.cpp scene_moves.cpp progress.cpp common_options.cpp)
target_link_libraries(raystep PRIVATE raystep::engine CLI11::CLI11)
