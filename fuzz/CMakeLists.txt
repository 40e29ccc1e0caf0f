# libFuzzer targets (clang only): ./scripts/fuzz.sh builds and runs them.
add_executable(fuzz-scene-loader scene_loader_fuzzer.cpp)
add_executable(fuzz-mesh-import mesh_import_fuzzer.cpp)
foreach(target fuzz-scene-loader fuzz-mesh-import)
  target_link_libraries(${target} PRIVATE raystep::engine)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
