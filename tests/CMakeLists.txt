# One GoogleTest executable for the whole suite; its folders mirror engine/.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Plug-ins are built on their own (below), not into the suite.
list(FILTER test_sources EXCLUDE REGEX "/lessons/(mistakes/|engine_as_student|written_by_a_student)")
# The POV-Ray comparison needs the bench's exporter, raystep-pov-export: without the bench (the
# sanitizer and fuzz builds) there is nothing for it to run.
if(NOT RAYSTEP_BUILD_BENCH)
  list(FILTER test_sources EXCLUDE REGEX "/cli/looks_like_povray_test\\.cpp$")
endif()
add_executable(raystep_tests ${test_sources})
target_link_libraries(raystep_tests PRIVATE raystep::engine raystep_assimp_import GTest::gtest
                                            GTest::gtest_main)
target_include_directories(raystep_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
# Where the tests find the repository (scenes, lessons), the built binaries, and a scratch folder.
target_compile_definitions(raystep_tests PRIVATE
  RAYSTEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RAYSTEP_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  RAYSTEP_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
add_dependencies(raystep_tests raystep)
if(RAYSTEP_BUILD_BENCH)
  add_dependencies(raystep_tests raystep-pov-export)  # for looks_like_povray_test.cpp
endif()
# Discovered at test time, not build time, so a build never runs the tests.
gtest_discover_tests(raystep_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)

# The plug-ins the student-build tests load: the engine's own functions as a student's, and the
# classic mistakes (tests/lessons/mistakes/).
raystep_add_plug_in(engine-as-student ${CMAKE_CURRENT_SOURCE_DIR}/lessons/engine_as_student.cpp)
raystep_add_plug_in(written-by-a-student ${CMAKE_CURRENT_SOURCE_DIR}/lessons/written_by_a_student.cpp)
file(GLOB mistake_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lessons/mistakes/*.cpp)
raystep_add_plug_in(lesson-mistakes ${mistake_sources})
add_dependencies(raystep_tests raystep-student engine-as-student written-by-a-student lesson-mistakes)
target_compile_definitions(raystep_tests PRIVATE RAYSTEP_PLUG_IN_DIR="${RAYSTEP_PLUG_IN_DIR}")

# The student's own command, one test per lesson: scripts/lesson.sh NN builds that lesson's
# student.cpp, checks it, renders with it and compares. As shipped every function is a stub and
# the test is skipped ("not written yet"); once a student writes code it passes or fails. One at
# a time: each builds in this build folder.
foreach(n 01 02 03 04 05 06 07)
  add_test(NAME lesson_${n}_yours
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/lesson.sh ${n} --build-dir ${CMAKE_BINARY_DIR}
                   --out ${CMAKE_BINARY_DIR}/test-output/lesson-${n}-yours)
  set_tests_properties(lesson_${n}_yours PROPERTIES SKIP_RETURN_CODE 77 RESOURCE_LOCK lesson_build TIMEOUT 300)
endforeach()

# The engine as an installed library (docs/library.md): scripts/test-install.sh installs this build
# into test-output/install-consumer/prefix and builds and runs examples/consumer against it, with
# this build's generator and compiler (and, under the sanitizers, their flags, which the installed
# static library needs at link time).
if(RAYSTEP_INSTALL)
  set(consumer_args -G ${CMAKE_GENERATOR} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
  if(RAYSTEP_SANITIZE)
    list(APPEND consumer_args -DCMAKE_CXX_FLAGS=-fsanitize=address,undefined
         -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
  endif()
  add_test(NAME install_consumer
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/test-install.sh --build-dir ${CMAKE_BINARY_DIR}
                   --out ${CMAKE_BINARY_DIR}/test-output/install-consumer -- ${consumer_args})
  # It compiles (two cores) and installs from this build folder, which scripts/lesson.sh rebuilds.
  set_tests_properties(install_consumer PROPERTIES RESOURCE_LOCK lesson_build TIMEOUT 600)
endif()
