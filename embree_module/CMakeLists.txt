# raystep's Embree module (engine/accel/embree_module.hpp): Embree is linked here and not into
# the engine, which loads this module with dlopen when a run asks for --accel embree.
find_package(glm REQUIRED)
find_package(embree 3 REQUIRED)
add_library(raystep_embree MODULE embree_accelerator.cpp embree_module.cpp)
# It shares the engine's headers (the Accelerator it returns is all inline or virtual), never
# its code.
target_include_directories(raystep_embree PRIVATE ${PROJECT_SOURCE_DIR}/engine
                                                  ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raystep_embree PRIVATE embree glm::glm)
target_compile_features(raystep_embree PRIVATE cxx_std_20)
# Only raystep_embree_module is exported: the module's symbols cannot stand in for a program's.
set_target_properties(raystep_embree PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  # build/lib, which the engine finds as ../lib from build/bin.
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
# Every program that links the engine may need it: built whenever the engine is.
add_dependencies(raystep_engine raystep_embree)
