# Scene parsing and validation (yaml-cpp; muParser for expressions, behind
# core/scene/expression.hpp): its own library so that it builds and tests alone.
file(GLOB FIPSPH_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp)
add_library(fipsph_scene STATIC ${FIPSPH_SCENE_SOURCES})
target_include_directories(fipsph_scene PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(fipsph_scene PUBLIC fmt::fmt yaml-cpp PRIVATE PkgConfig::MUPARSER)
target_compile_options(fipsph_scene PRIVATE ${FIPSPH_WARNINGS})

# Output: VTU/PVD frames, CSV diagnostics, run manifest, staged output directories.
file(GLOB FIPSPH_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(fipsph_io STATIC ${FIPSPH_IO_SOURCES})
target_include_directories(fipsph_io PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(fipsph_io PUBLIC fmt::fmt)
target_compile_options(fipsph_io PRIVATE ${FIPSPH_WARNINGS})
target_compile_definitions(fipsph_io PRIVATE FIPSPH_GIT_REVISION="${FIPSPH_GIT_REVISION}"
                           FIPSPH_VERSION="${PROJECT_VERSION}")

# The ISPH core: particles, kernels, neighbours, operators, effects, the time loop.
file(GLOB FIPSPH_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/effects/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/references/*.cpp)
add_library(fipsph_core STATIC ${FIPSPH_CORE_SOURCES})
target_include_directories(fipsph_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(fipsph_core PUBLIC Eigen3::Eigen fmt::fmt fipsph_scene fipsph_io fipsph_solvers)
target_compile_options(fipsph_core PRIVATE ${FIPSPH_WARNINGS})

# The run driver: the one place that needs both core/ and strategies/ (the treatment registry).
file(GLOB FIPSPH_RUN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/run/*.cpp)
add_library(fipsph_run STATIC ${FIPSPH_RUN_SOURCES})
target_include_directories(fipsph_run PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(fipsph_run PUBLIC fipsph_strategies fipsph_core)
target_compile_options(fipsph_run PRIVATE ${FIPSPH_WARNINGS})
target_compile_definitions(fipsph_run PRIVATE FIPSPH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# The command-line program (core/cli): fipsph run | validate | --help
file(GLOB FIPSPH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(fipsph ${FIPSPH_CLI_SOURCES})
target_link_libraries(fipsph PRIVATE fipsph_run)
target_compile_options(fipsph PRIVATE ${FIPSPH_WARNINGS})
set_target_properties(fipsph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_definitions(fipsph PRIVATE FIPSPH_VERSION="${PROJECT_VERSION}"
                           FIPSPH_GIT_REVISION="${FIPSPH_GIT_REVISION}"
                           FIPSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
