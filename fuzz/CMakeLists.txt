# libFuzzer targets (clang only): ./scripts/fuzz.sh builds and runs them (docs: README.md, Testing).
add_executable(fuzz-scene-loader scene_loader_fuzzer.cpp)
add_executable(fuzz-mesh-import mesh_import_fuzzer.cpp)
add_executable(fuzz-texture-load texture_load_fuzzer.cpp)
add_executable(fuzz-bvh-build bvh_build_fuzzer.cpp)

# The ray-tree reader is the inspector's, but the inspector's library links VTK, which this
# build leaves out (RAYSTEP_BUILD_INSPECTOR is OFF in the fuzz preset, so inspector/ is not
# even read). The reader itself needs only the engine and nlohmann/json: its one source file is
# compiled into the target here, instrumented like the rest.
find_package(nlohmann_json REQUIRED)
add_executable(fuzz-ray-tree-reader ray_tree_reader_fuzzer.cpp ${PROJECT_SOURCE_DIR}/inspector/tree_reader.cpp)
target_include_directories(fuzz-ray-tree-reader PRIVATE ${PROJECT_SOURCE_DIR}/inspector)
target_link_libraries(fuzz-ray-tree-reader PRIVATE nlohmann_json::nlohmann_json)

foreach(target fuzz-scene-loader fuzz-mesh-import fuzz-texture-load fuzz-bvh-build fuzz-ray-tree-reader)
  target_link_libraries(${target} PRIVATE raystep::engine)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
