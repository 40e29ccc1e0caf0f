# One GoogleTest executable for the whole suite; its folders mirror engine/.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The lessons' exercises are compiled into the suite, so `ctest -R lesson_NN` checks them.
file(GLOB exercise_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/lessons/*/exercise.cpp)
add_executable(raystep_tests ${test_sources} ${exercise_sources})
target_link_libraries(raystep_tests PRIVATE raystep::engine GTest::gtest GTest::gtest_main)
target_include_directories(raystep_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
# Where the tests find the repository (scenes, lessons), the built binaries, and a scratch folder.
target_compile_definitions(raystep_tests PRIVATE
  RAYSTEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RAYSTEP_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  RAYSTEP_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
add_dependencies(raystep_tests raystep)
# Discovered at test time, not build time, so a build never runs the tests.
gtest_discover_tests(raystep_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
