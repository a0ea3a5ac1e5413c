# Tests: Catch2 v2 (Debian's catch2), run through CTest with labels
#   unit        fast checks of one operator, data structure, parser or solver
#   validation  a physical case against its named reference
#   stability   hard cases that must stay finite and bounded
include(Catch)

add_library(fipsph_test_main STATIC test_main.cpp)
target_link_libraries(fipsph_test_main PUBLIC Catch2::Catch2)

# fipsph_add_tests(<exe> <label> <glob> <libs...>): one executable per group, one CTest entry
# per Catch2 test case.
function(fipsph_add_tests exe label pattern)
  file(GLOB srcs CONFIGURE_DEPENDS ${pattern})
  if(NOT srcs)
    return()
  endif()
  add_executable(${exe} ${srcs})
  target_link_libraries(${exe} PRIVATE fipsph_test_main ${ARGN})
  target_compile_options(${exe} PRIVATE ${FIPSPH_WARNINGS})
  target_compile_definitions(${exe} PRIVATE FIPSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             FIPSPH_BINARY_DIR="${CMAKE_BINARY_DIR}")
  catch_discover_tests(${exe} PROPERTIES LABELS ${label})
endfunction()

# The SPH PPE test matrix: used by the solver tests and by experiments/benchmark's solver bench.
add_library(fipsph_sph_ppe_fixture STATIC support/sph_ppe_fixture.cpp)
target_link_libraries(fipsph_sph_ppe_fixture PUBLIC fipsph_solvers)
target_compile_options(fipsph_sph_ppe_fixture PRIVATE ${FIPSPH_WARNINGS})

fipsph_add_tests(solver_tests unit ${CMAKE_CURRENT_SOURCE_DIR}/unit/solvers/*.cpp fipsph_sph_ppe_fixture)
fipsph_add_tests(scene_tests unit ${CMAKE_CURRENT_SOURCE_DIR}/unit/scene/*.cpp fipsph_scene)
fipsph_add_tests(io_tests unit ${CMAKE_CURRENT_SOURCE_DIR}/unit/io/*.cpp fipsph_io yaml-cpp)
fipsph_add_tests(unit_tests unit ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp fipsph_app)
fipsph_add_tests(validation_tests validation ${CMAKE_CURRENT_SOURCE_DIR}/validation/*.cpp fipsph_app)
fipsph_add_tests(stability_tests stability ${CMAKE_CURRENT_SOURCE_DIR}/stability/*.cpp fipsph_app)

# The fipsph command line on good and bad input (exit codes, messages, untouched output).
add_subdirectory(cli)
