# The program: what turns the library (core/, strategies/, solvers/) into runs a researcher
# reads. Dependencies point one way: solvers <- core <- strategies <- app.

# Output: VTU/PVD frames, CSV diagnostics, run manifest, staged output directories.
file(GLOB FIPSPH_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(fipsph_io STATIC ${FIPSPH_IO_SOURCES})
target_include_directories(fipsph_io PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/fipsph>)
target_link_libraries(fipsph_io PUBLIC fmt::fmt)
target_compile_options(fipsph_io PRIVATE ${FIPSPH_WARNINGS})
target_compile_definitions(fipsph_io PRIVATE FIPSPH_GIT_REVISION="${FIPSPH_GIT_REVISION}"
                           FIPSPH_VERSION="${PROJECT_VERSION}")

# The run driver (run, ablate, growth, the run guard), the references a run is measured
# against, the diagnostics and the pressure probes: the one place that picks a concrete
# treatment (strategies/registry.hpp).
file(GLOB FIPSPH_APP_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/run/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/references/*.cpp)
add_library(fipsph_app STATIC ${FIPSPH_APP_SOURCES})
target_include_directories(fipsph_app PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/fipsph>)
target_link_libraries(fipsph_app PUBLIC fipsph_strategies fipsph_parallel fipsph_core fipsph_io PRIVATE Boost::headers)
target_compile_options(fipsph_app PRIVATE ${FIPSPH_WARNINGS})
target_compile_definitions(fipsph_app PRIVATE FIPSPH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# The command-line program (app/cli): fipsph run | validate | ablate | growth | --help
file(GLOB FIPSPH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(fipsph ${FIPSPH_CLI_SOURCES})
target_link_libraries(fipsph PRIVATE fipsph_app)
target_compile_options(fipsph PRIVATE ${FIPSPH_WARNINGS})
set_target_properties(fipsph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_definitions(fipsph PRIVATE FIPSPH_VERSION="${PROJECT_VERSION}"
                           FIPSPH_GIT_REVISION="${FIPSPH_GIT_REVISION}"
                           FIPSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
