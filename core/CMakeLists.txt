# Scene parsing and validation (yaml-cpp; muParser for expressions, behind
# core/scene/expression.hpp): its own library so that it builds and tests alone.
file(GLOB FIPSPH_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp)
add_library(fipsph_scene STATIC ${FIPSPH_SCENE_SOURCES})
target_include_directories(fipsph_scene PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(fipsph_scene PUBLIC fmt::fmt yaml-cpp PRIVATE PkgConfig::MUPARSER)
target_compile_options(fipsph_scene PRIVATE ${FIPSPH_WARNINGS})

# The ISPH core: particles, kernels, neighbours, operators, effects, the time loop and the
# InterfaceModel seam it calls (treatments live in strategies/, the program in app/).
file(GLOB FIPSPH_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/effects/*.cpp)
add_library(fipsph_core STATIC ${FIPSPH_CORE_SOURCES})
target_include_directories(fipsph_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(fipsph_core PUBLIC Eigen3::Eigen fmt::fmt fipsph_scene fipsph_solvers)
target_compile_options(fipsph_core PRIVATE ${FIPSPH_WARNINGS})
