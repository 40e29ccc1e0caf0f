# raystep-mpi: render and trace spread over an MPI job (docs/distributed.md). The pure parts
# (tiles and the messages that carry them) are a library of their own, which the suite tests
# without MPI; the program is built only when CMake finds MPI.
add_library(raystep_distributed STATIC tiles.cpp ray_tree_message.cpp)
target_link_libraries(raystep_distributed PUBLIC raystep::engine)
target_include_directories(raystep_distributed PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# Not in the sanitizer builds: Open MPI itself is not built with the sanitizers, and those
# builds are for the engine; the suite's MPI tests say they are skipped there.
if(RAYSTEP_BUILD_MPI AND NOT RAYSTEP_SANITIZE)
  find_package(MPI COMPONENTS CXX)
endif()
if(RAYSTEP_BUILD_MPI AND NOT RAYSTEP_SANITIZE AND MPI_CXX_FOUND)
  add_executable(raystep-mpi main.cpp mpi_world.cpp work_sharing.cpp tile_sharing.cpp pixel_sharing.cpp start_agreement.cpp
                             helper_output.cpp)
  target_link_libraries(raystep-mpi PRIVATE raystep_distributed raystep_cli MPI::MPI_CXX)
elseif(RAYSTEP_BUILD_MPI AND NOT RAYSTEP_SANITIZE)
  message(STATUS "MPI not found: raystep-mpi is not built (apt-get install libopenmpi-dev)")
endif()

# The suite tests the pure parts, and runs raystep-mpi when it is built.
function(raystep_distributed_test_link)
  if(TARGET raystep_tests)
    target_link_libraries(raystep_tests PRIVATE raystep_distributed)
    if(TARGET raystep-mpi)
      add_dependencies(raystep_tests raystep-mpi)
    endif()
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL raystep_distributed_test_link)
