# The engine: one static library, raystep::engine, one folder per idea (docs/architecture.md).
find_package(glm REQUIRED)
# OpenImageIO is not linked: the engine loads it, through raystep's module (oiio_module/), the
# first time a file needs it (core/image_module.hpp). Only its version is read here, for
# --version. PNG is read and written through libpng (core/png_file.cpp).
find_package(OpenImageIO REQUIRED)
find_package(PNG REQUIRED)
find_package(nlohmann_json REQUIRED)
# assimp is not linked either: it runs in the program raystep-mesh-import (mesh_importer/), a
# child process (scene/mesh_import.hpp). Only its version is read here, for --version.
find_package(assimp REQUIRED)
find_package(TBB REQUIRED)

set(folders core scene geometry optics shading shadows accel render trace plugins live)
set(sources)
foreach(folder ${folders})
  file(GLOB folder_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  list(APPEND sources ${folder_sources})
endforeach()
# `--version` prints the project VERSION (core/version.cpp); only that file is given it.
set_source_files_properties(core/version.cpp PROPERTIES
  COMPILE_DEFINITIONS "RAYSTEP_VERSION=\"${PROJECT_VERSION}\";RAYSTEP_OIIO_VERSION=\"${OpenImageIO_VERSION}\";RAYSTEP_ASSIMP_VERSION=\"${assimp_VERSION}\"")
# Where raystep-mesh-import is looked for besides the program's own folder (scene/mesh_import.cpp).
set_source_files_properties(scene/mesh_import.cpp PROPERTIES
  COMPILE_DEFINITIONS "RAYSTEP_INSTALL_BINDIR=\"${CMAKE_INSTALL_FULL_BINDIR}\"")
# Where the modules (OpenImageIO's, Embree's) are looked for besides the program's own folder and
# ../lib: the library folder of the installation, relative to its bin folder and absolute
# (core/loadable_module.cpp).
file(RELATIVE_PATH module_from_bindir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set_source_files_properties(core/loadable_module.cpp PROPERTIES COMPILE_DEFINITIONS
  "RAYSTEP_MODULE_FROM_BINDIR=\"${module_from_bindir}\";RAYSTEP_MODULE_INSTALL_DIR=\"${CMAKE_INSTALL_FULL_LIBDIR}\"")

set(embree_found OFF)
if(RAYSTEP_WITH_EMBREE)
  find_package(embree 3 QUIET)
  if(embree_FOUND)
    set(embree_found ON)
  endif()
endif()
if(NOT embree_found)
  list(FILTER sources EXCLUDE REGEX "accel/embree_module\\.cpp$")
endif()

add_library(raystep_engine STATIC ${sources})
add_library(raystep::engine ALIAS raystep_engine)
# Built, the headers are in engine/; installed, under include/raystep/ (docs/library.md): either
# way they are included as "core/color.hpp", "scene/scene.hpp", ...
target_include_directories(raystep_engine PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/raystep>)
# The headers are C++20: a program built against the installed library needs it too.
target_compile_features(raystep_engine PUBLIC cxx_std_20)
set_target_properties(raystep_engine PROPERTIES EXPORT_NAME engine)
target_link_libraries(raystep_engine
  PUBLIC glm::glm
  PRIVATE PNG::PNG ${CMAKE_DL_LIBS} nlohmann_json::nlohmann_json TBB::tbb)
if(embree_found)
  # Embree itself is linked into the module the engine loads for --accel embree
  # (accel/embree_module.hpp, embree_module/); the engine reads only its version header.
  target_include_directories(raystep_engine PRIVATE $<TARGET_PROPERTY:embree,INTERFACE_INCLUDE_DIRECTORIES>)
  target_compile_definitions(raystep_engine PRIVATE RAYSTEP_HAVE_EMBREE=1)
endif()
message(STATUS "raystep: Embree accelerator ${embree_found}")
# The top level builds and installs the Embree module only then.
set(RAYSTEP_ENGINE_HAS_EMBREE ${embree_found} PARENT_SCOPE)
