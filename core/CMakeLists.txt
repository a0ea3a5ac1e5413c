# Scene parsing and validation (yaml-cpp; muParser for expressions, behind
# core/scene/expression.hpp): its own library so that it builds and tests alone.
file(GLOB FIPSPH_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp)
# the default scene of `fipsph ablate`: experiments/oscillating_drop/scene.yaml compiled in
set(FIPSPH_ABLATION_SCENE ${CMAKE_SOURCE_DIR}/experiments/oscillating_drop/scene.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FIPSPH_ABLATION_SCENE})
file(READ ${FIPSPH_ABLATION_SCENE} FIPSPH_DROP_SCENE)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/scene/builtin_ablation_scene.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/builtin_ablation_scene.cpp @ONLY)
add_library(fipsph_scene STATIC ${FIPSPH_SCENE_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/builtin_ablation_scene.cpp)
target_include_directories(fipsph_scene PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/fipsph>)
target_link_libraries(fipsph_scene PUBLIC fmt::fmt yaml-cpp PRIVATE PkgConfig::MUPARSER)
target_compile_options(fipsph_scene PRIVATE ${FIPSPH_WARNINGS})

# The ISPH core: particles, kernels, neighbours, operators, effects, the time loop and the
# InterfaceModel seam it calls (treatments live in strategies/, the program in app/).
file(GLOB FIPSPH_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/effects/*.cpp)
add_library(fipsph_core STATIC ${FIPSPH_CORE_SOURCES})
target_include_directories(fipsph_core PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/fipsph>)
target_link_libraries(fipsph_core PUBLIC Eigen3::Eigen fmt::fmt fipsph_scene fipsph_solvers)
target_compile_options(fipsph_core PRIVATE ${FIPSPH_WARNINGS})

# The MPI decomposition of the particles (Zoltan2 partition, Tpetra Distributor exchanges):
# its own library, the one part of core/ that includes Trilinos (core/parallel/*.cpp).
file(GLOB FIPSPH_PARALLEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/parallel/*.cpp)
add_library(fipsph_parallel STATIC ${FIPSPH_PARALLEL_SOURCES})
target_include_directories(fipsph_parallel PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/fipsph>)
target_include_directories(fipsph_parallel SYSTEM PRIVATE ${Trilinos_INCLUDE_DIRS} ${Trilinos_TPL_INCLUDE_DIRS})
target_link_libraries(fipsph_parallel PUBLIC fipsph_core PRIVATE ${Trilinos_LIBRARIES} ${Trilinos_TPL_LIBRARIES} MPI::MPI_CXX)
target_compile_options(fipsph_parallel PRIVATE ${FIPSPH_WARNINGS})
# Zoltan2 includes Teuchos' parameter validators, which GCC 12 rejects as C++20 (as MueLu's)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/parallel/trilinos_exchange.cpp
                            PROPERTIES COMPILE_OPTIONS "-std=c++17")
