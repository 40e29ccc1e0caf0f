# assimp, in a program of its own (engine/scene/mesh_import.hpp): raystep runs
# raystep-mesh-import as a child process for the mesh files its own readers do not read, so
# that no other program links assimp and pays for its libraries. The static library holds the
# in-process import that the program, the tests and the fuzzers share.
find_package(assimp REQUIRED)

add_library(raystep_assimp_import STATIC assimp_import.cpp)
target_include_directories(raystep_assimp_import PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raystep_assimp_import PUBLIC raystep::engine PRIVATE assimp::assimp)

add_executable(raystep-mesh-import main.cpp)
target_link_libraries(raystep-mesh-import PRIVATE raystep_assimp_import)
