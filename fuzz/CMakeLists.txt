# libFuzzer targets (clang only): ./scripts/fuzz.sh builds and runs them (docs: README.md, Testing).
add_executable(fuzz-scene-loader scene_loader_fuzzer.cpp)
add_executable(fuzz-mesh-import mesh_import_fuzzer.cpp)
add_executable(fuzz-mesh-readers mesh_readers_fuzzer.cpp)
add_executable(fuzz-texture-load texture_load_fuzzer.cpp)
add_executable(fuzz-bvh-build bvh_build_fuzzer.cpp)

# The ray-tree reader (engine/trace/tree_reader.hpp, JSON and CBOR) is in the engine.
add_executable(fuzz-ray-tree-reader ray_tree_reader_fuzzer.cpp)

foreach(target fuzz-scene-loader fuzz-mesh-import fuzz-mesh-readers fuzz-texture-load fuzz-bvh-build fuzz-ray-tree-reader)
  target_link_libraries(${target} PRIVATE raystep::engine)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# It calls assimp in its own process (mesh_importer/assimp_import.hpp).
target_link_libraries(fuzz-mesh-import PRIVATE raystep_assimp_import)
