# Benchmarks (bench/README.md): raystep-bench runs them; raystep-pov-export and
# raystep-tachyon-export write a scene as POV-Ray and Tachyon source for the comparisons.
# bench/run.sh drives them; CI does not run them.
find_package(nlohmann_json REQUIRED)
find_package(TBB REQUIRED)

add_library(raystep_bench_common STATIC bench_common.cpp child_process.cpp)
target_link_libraries(raystep_bench_common PUBLIC raystep::engine nlohmann_json::nlohmann_json)
target_compile_definitions(raystep_bench_common PRIVATE RAYSTEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(raystep-bench main.cpp throughput.cpp render_bench.cpp experiments.cpp tree_stats.cpp
               plug_in_overhead.cpp compare.cpp subdivided_bunny.cpp live_latency.cpp)
target_link_libraries(raystep-bench PRIVATE raystep_bench_common TBB::tbb)
# The small program raystep-bench starts other programs through, to measure them alone.
add_executable(raystep-bench-spawn spawn_measured.cpp)
add_dependencies(raystep-bench raystep-bench-spawn)

add_executable(raystep-pov-export pov_export.cpp)
target_link_libraries(raystep-pov-export PRIVATE raystep::engine)
add_executable(raystep-tachyon-export tachyon_export.cpp)
target_link_libraries(raystep-tachyon-export PRIVATE raystep::engine)
