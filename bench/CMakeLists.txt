# Benchmarks (bench/README.md): raystep-bench runs them, raystep-pov-export writes a scene as
# POV-Ray source for the render comparison. bench/run.sh drives both; CI does not run them.
find_package(nlohmann_json REQUIRED)
find_package(TBB REQUIRED)

add_library(raystep_bench_common STATIC bench_common.cpp)
target_link_libraries(raystep_bench_common PUBLIC raystep::engine nlohmann_json::nlohmann_json)
target_compile_definitions(raystep_bench_common PRIVATE RAYSTEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(raystep-bench main.cpp throughput.cpp render_bench.cpp experiments.cpp tree_stats.cpp
               plug_in_overhead.cpp)
target_link_libraries(raystep-bench PRIVATE raystep_bench_common TBB::tbb)

add_executable(raystep-pov-export pov_export.cpp)
target_link_libraries(raystep-pov-export PRIVATE raystep::engine)
