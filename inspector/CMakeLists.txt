# raystep-inspect: the VTK inspector (docs/inspector.md). VTK is found and linked here only;
# the engine never sees it.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(X11 REQUIRED)
find_package(VTK 9 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel
  FiltersCore FiltersSources FiltersGeneral
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
  InteractionStyle IOImage IOXML)

# The inspector without its main(): the test executable below links it too. Every source of
# this folder but the program's own two, so a new file of the inspector needs no line here.
file(GLOB inspect_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM inspect_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/display.cpp)
add_library(raystep_inspect_lib STATIC ${inspect_sources})
target_include_directories(raystep_inspect_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raystep_inspect_lib PUBLIC raystep::engine ${VTK_LIBRARIES} PRIVATE nlohmann_json::nlohmann_json)
vtk_module_autoinit(TARGETS raystep_inspect_lib MODULES ${VTK_LIBRARIES})

# The live window (--live, docs/live.md): its own folder, in the program only, since it starts
# the program again to show a pixel's tree.
file(GLOB live_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/live/*.cpp)
add_executable(raystep-inspect main.cpp display.cpp ${live_sources})
# The live mode's scene menu finds the lessons here when run from another folder.
target_compile_definitions(raystep-inspect PRIVATE RAYSTEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# raystep_cli for its parse-error messages (cli/command_line_errors.hpp): the linker takes only
# the objects used from the static library.
target_link_libraries(raystep-inspect PRIVATE raystep_inspect_lib raystep_cli CLI11::CLI11 X11::X11)
vtk_module_autoinit(TARGETS raystep-inspect MODULES ${VTK_LIBRARIES})

if(RAYSTEP_BUILD_TESTS)
  # The inspector's own tests link VTK, so they live apart from raystep_tests (which globs
  # tests/**/*.cpp and must stay VTK-free): reading the .vtp files back, the picking code.
  # The end-to-end tests of the binary are in tests/inspector/ and run it as a program.
  # The root calls enable_testing() after adding this folder; without it here ctest would not see
  # the tests registered below.
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB inspect_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  add_executable(raystep_inspect_tests ${inspect_test_sources} ${PROJECT_SOURCE_DIR}/tests/support/run.cpp)
  # X11 for live_loop_test.cpp, which sends a person's keys and clicks to the live window.
  target_link_libraries(raystep_inspect_tests PRIVATE raystep_inspect_lib nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main X11::X11)
  target_compile_definitions(raystep_inspect_tests PRIVATE
    RAYSTEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RAYSTEP_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    RAYSTEP_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
  target_include_directories(raystep_inspect_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  vtk_module_autoinit(TARGETS raystep_inspect_tests MODULES ${VTK_LIBRARIES})
  add_dependencies(raystep_inspect_tests raystep raystep-inspect)
  gtest_discover_tests(raystep_inspect_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)

  # tests/inspector/ (in raystep_tests) runs the binary: build it before them. raystep_tests is
  # defined after this folder, so the dependency is added once the whole project is read.
  function(raystep_inspect_test_dependency)
    if(TARGET raystep_tests)
      add_dependencies(raystep_tests raystep-inspect)
    endif()
  endfunction()
  cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL raystep_inspect_test_dependency)
endif()
