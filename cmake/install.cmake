# Install rules (docs/library.md): the programs, the engine as a static library with its headers,
# and a CMake package so that another project can write find_package(raystep 0.1) and link
# raystep::engine. Included from the top-level CMakeLists.txt after every target is defined.
include(CMakePackageConfigHelpers)

set(RAYSTEP_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/raystep
    CACHE STRING "Where raystepConfig.cmake is installed, relative to the prefix")

# The programs people run. raystep-bench is not installed: it measures the engine from a source
# tree and writes its results into bench/results there (bench/README.md).
# raystep-mesh-import is not run by people but by raystep, as a child, for the mesh formats
# raystep does not read itself (scene/mesh_import.hpp): it is installed beside the others.
set(programs raystep raystep-student raystep-mesh-import)
foreach(program raystep-inspect raystep-pov-export)
  if(TARGET ${program})
    list(APPEND programs ${program})
  endif()
endforeach()
install(TARGETS ${programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Runtime)
# OpenImageIO's module (oiio_module/), which the programs load from ../lib (CMAKE_INSTALL_LIBDIR
# relative to the bin folder) the first time a file needs a format raystep does not read itself.
install(TARGETS raystep_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Runtime)
# Embree's module (embree_module/), loaded from the same place for --accel embree.
if(RAYSTEP_ENGINE_HAS_EMBREE)
  install(TARGETS raystep_embree LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Runtime)
endif()

# The engine. Its INSTALL_INTERFACE include directory is include/raystep (engine/CMakeLists.txt),
# so the headers keep including each other as "core/color.hpp".
install(TARGETS raystep_engine EXPORT raystepTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development)

# Every engine header but these:
# - the headers that include a privately linked library's header, which are the engine's own
#   helpers, not part of its interface; leaving them out keeps the installed headers free of
#   everything but glm (scripts/test-install.sh checks it; the library still links the others
#   and the config finds them):
#   scene/json_reader.hpp (nlohmann/json), the scene reader's and the ray-tree reader's helper;
# - accel/bvh_boxes.hpp and accel/bvh_leaves.hpp, the BVH traversal's box and triangle tests,
#   written in AVX2 intrinsics (<immintrin.h>): the inside of the BVH, which no program built on
#   the library calls;
# - accel/embree_module.hpp, the interface between the engine and its Embree module.
set(internal_headers scene/json_reader.hpp accel/bvh_boxes.hpp accel/bvh_leaves.hpp
    accel/embree_module.hpp)
set(header_excludes)
foreach(header ${internal_headers})
  string(REPLACE "." "\\." pattern "/${header}$")
  list(APPEND header_excludes REGEX "${pattern}" EXCLUDE)
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/raystep
        COMPONENT Development FILES_MATCHING PATTERN "*.hpp" ${header_excludes})

install(EXPORT raystepTargets NAMESPACE raystep:: DESTINATION ${RAYSTEP_INSTALL_CMAKEDIR}
        COMPONENT Development)

# raystepConfig.cmake finds the libraries a static raystep_engine needs at link time; the @...@
# values record how this build was made.
set(RAYSTEP_CONFIG_HAS_EMBREE ${RAYSTEP_ENGINE_HAS_EMBREE})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/raystepConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cmake/raystepConfig.cmake
                              INSTALL_DESTINATION ${RAYSTEP_INSTALL_CMAKEDIR})
# 0.x: a minor release may change the interface (as in semantic versioning before 1.0), so
# find_package(raystep 0.1) accepts 0.1.0, 0.1.1, ... and refuses 0.2. From 1.0 on this becomes
# SameMajorVersion.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/raystepConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/raystepConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/raystepConfigVersion.cmake
        DESTINATION ${RAYSTEP_INSTALL_CMAKEDIR} COMPONENT Development)
