# raystep's image module (engine/core/image_module.hpp): OpenImageIO, which pulls in some 260
# shared libraries, is linked here and not into the engine, which loads this module with
# dlopen the first time a file needs a format it does not read itself (not PNG, PPM or PFM).
find_package(OpenImageIO REQUIRED)

add_library(raystep_oiio MODULE oiio_image_module.cpp)
# It shares the engine's interface header only, never its code.
target_include_directories(raystep_oiio PRIVATE ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(raystep_oiio PRIVATE OpenImageIO::OpenImageIO)
# Only raystep_image_module is exported: the module's symbols cannot stand in for a program's.
set_target_properties(raystep_oiio PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  # build/lib, which the engine finds as ../lib from build/bin.
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
# Every program that links the engine may need it: built whenever the engine is.
add_dependencies(raystep_engine raystep_oiio)
