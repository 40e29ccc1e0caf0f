# A program built against an installed raystep (docs/library.md):
#   cmake -S examples/consumer -B /tmp/consumer -DCMAKE_PREFIX_PATH=<raystep's install prefix>
cmake_minimum_required(VERSION 3.25)
project(raystep_consumer LANGUAGES CXX)

find_package(raystep 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE raystep::engine)
target_compile_definitions(consumer PRIVATE RAYSTEP_FOUND_VERSION="${raystep_VERSION}")

# scripts/test-install.sh also passes a file that includes every installed header, to check that
# each one compiles with nothing but what the package provides.
if(RAYSTEP_HEADER_CHECK)
  add_library(header_check OBJECT ${RAYSTEP_HEADER_CHECK})
  target_link_libraries(header_check PRIVATE raystep::engine)
endif()
