cmake_minimum_required(VERSION 3.25)
# VTK's config needs the C language enabled as well as C++.
project(raystep VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Everything the project builds lands in build/bin so scripts and tests find it in one place.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Tests and benchmarks are for raystep's own developers: a project that adds raystep as a
# subdirectory (or through FetchContent) does not build them unless it asks.
option(RAYSTEP_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(RAYSTEP_BUILD_INSPECTOR "Build raystep-inspect (needs VTK 9)" ON)
option(RAYSTEP_WITH_EMBREE "Build the Embree accelerator when Embree 3 is found" ON)
option(RAYSTEP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RAYSTEP_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
# raystep-mpi (distributed/, docs/distributed.md), when CMake finds MPI.
option(RAYSTEP_BUILD_MPI "Build raystep-mpi when MPI is found" ON)
option(RAYSTEP_BUILD_BENCH "Build the benchmarks (bench/)" ${PROJECT_IS_TOP_LEVEL})
# install() rules and find_package(raystep) support (docs/library.md).
option(RAYSTEP_INSTALL "Generate the install rules" ${PROJECT_IS_TOP_LEVEL})

# CMAKE_INSTALL_BINDIR, _LIBDIR, _INCLUDEDIR: the engine's install include directory needs them.
include(GNUInstallDirs)

if(RAYSTEP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# -Wno-restrict: GCC 12 reports a false -Wrestrict inside std::string operator+ (GCC bug 105329).
add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()

add_subdirectory(engine)
# OpenImageIO behind a module the engine loads on demand (engine/core/image_module.hpp).
add_subdirectory(oiio_module)
# assimp, in the program raystep-mesh-import that the engine runs as a child
# (engine/scene/mesh_import.hpp).
add_subdirectory(mesh_importer)
# Embree, likewise, behind a module loaded for --accel embree (engine/accel/embree_module.hpp).
if(RAYSTEP_ENGINE_HAS_EMBREE)
  add_subdirectory(embree_module)
endif()
add_subdirectory(cli)
add_subdirectory(student)
add_subdirectory(distributed)
if(RAYSTEP_BUILD_INSPECTOR)
  add_subdirectory(inspector)
endif()
if(RAYSTEP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RAYSTEP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(RAYSTEP_FUZZ)
  add_subdirectory(fuzz)
endif()
# Every program that may import a mesh needs raystep-mesh-import built beside it.
foreach(program raystep raystep-student raystep-inspect raystep-mpi raystep-bench raystep_tests
        raystep_inspect_tests fuzz-scene-loader)
  if(TARGET ${program})
    add_dependencies(${program} raystep-mesh-import)
  endif()
endforeach()
if(RAYSTEP_INSTALL)
  include(cmake/install.cmake)
endif()
