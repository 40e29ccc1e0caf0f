# raystep-student: raystep with a student's lessons plugged in, and the lessons' checks.
find_package(nlohmann_json REQUIRED)
file(GLOB check_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/checks/*.cpp)
add_executable(raystep-student main.cpp plug_in_loader.cpp check.cpp compare_images.cpp compare_trees.cpp
               ${check_sources})
target_link_libraries(raystep-student PRIVATE raystep_cli nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
target_include_directories(raystep-student PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(raystep-student PRIVATE RAYSTEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The plug-ins call engine functions (plugged::refract, Frame::from_ray, ...): they find them in
# this executable, which exports its symbols for them.
set_target_properties(raystep-student PROPERTIES ENABLE_EXPORTS ON)

# A plug-in: a shared module built from one source (and headers only), linked against nothing
# but the executable that loads it (GLM is header-only).
set(RAYSTEP_PLUG_IN_DIR ${CMAKE_BINARY_DIR}/lessons CACHE INTERNAL "")
function(raystep_add_plug_in target)
  add_library(${target} MODULE ${ARGN})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/engine)
  set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${RAYSTEP_PLUG_IN_DIR}
                                             POSITION_INDEPENDENT_CODE ON)
endfunction()

# The student's lessons, one plug-in each, built only when asked for (scripts/lesson.sh NN), so a
# lesson that does not compile breaks nothing else.
file(GLOB lesson_dirs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/lessons/[0-9][0-9]-*)
foreach(dir ${lesson_dirs})
  if(EXISTS ${dir}/student.cpp)
    get_filename_component(name ${dir} NAME)
    string(SUBSTRING ${name} 0 2 number)
    raystep_add_plug_in(student-${number} ${dir}/student.cpp)
    set_target_properties(student-${number} PROPERTIES EXCLUDE_FROM_ALL ON)
  endif()
endforeach()
