find_package(CLI11 REQUIRED)
# The commands, shared by raystep and raystep-student (student/).
add_library(raystep_cli STATIC app.cpp render_command.cpp trace_command.cpp scene_moves.cpp progress.cpp
            common_options.cpp command_line_errors.cpp frame_sequence.cpp)
target_link_libraries(raystep_cli PUBLIC raystep::engine CLI11::CLI11)
target_include_directories(raystep_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(raystep main.cpp)
target_link_libraries(raystep PRIVATE raystep_cli)

# The suite unit-tests the command line's pure parts (the progress line, the error messages).
# tests/ is added after this folder, so raystep_tests gets them once the whole project is read.
function(raystep_cli_test_link)
  if(TARGET raystep_tests)
    target_link_libraries(raystep_tests PRIVATE raystep_cli)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL raystep_cli_test_link)
