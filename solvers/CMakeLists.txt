# PPE solvers. The Trilinos translation units are the only place Trilinos headers are included
# (each takes ~7 s to compile); everything else sees solvers/pressure_solver.hpp.
file(GLOB FIPSPH_SOLVER_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/trilinos/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/direct/*.cpp)
add_library(fipsph_solvers STATIC ${FIPSPH_SOLVER_SOURCES})
target_include_directories(fipsph_solvers PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/fipsph>)
target_include_directories(fipsph_solvers SYSTEM PRIVATE ${Trilinos_INCLUDE_DIRS} ${Trilinos_TPL_INCLUDE_DIRS})
target_link_libraries(fipsph_solvers PUBLIC fmt::fmt PRIVATE Eigen3::Eigen ${Trilinos_LIBRARIES} ${Trilinos_TPL_LIBRARIES} MPI::MPI_CXX)
target_compile_options(fipsph_solvers PRIVATE ${FIPSPH_WARNINGS})

# MueLu's headers (via Teuchos_StandardParameterEntryValidators.hpp) do not compile as C++20 with
# GCC 12; the one translation unit that includes them is compiled as C++17 (the later -std wins).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/trilinos/muelu_setup.cpp
                            PROPERTIES COMPILE_OPTIONS "-std=c++17")
