cmake_minimum_required(VERSION 3.20)
project(fipsph VERSION 0.1.0 LANGUAGES CXX C)

# Release by default: the testbed is used for timing studies.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Every dependency comes from a Debian 12 package (docs/dependencies.md says which and why).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only parts: Odeint (app/references)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(Trilinos REQUIRED COMPONENTS Teuchos Tpetra Belos Ifpack2 MueLu Zoltan2)
find_package(Catch2 2 REQUIRED)
# muParser (libmuparser-dev) ships a pkg-config file but no CMake config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)

include(GNUInstallDirs)

# Warnings apply to the project's own code only; Trilinos headers are included as SYSTEM.
set(FIPSPH_WARNINGS -Wall -Wextra)

# AddressSanitizer + UndefinedBehaviorSanitizer for the project's code (Trilinos is not
# rebuilt). The test command builds the scene and I/O tests this way too (quickstart.sh).
option(FIPSPH_SANITIZE "build with -fsanitize=address,undefined" OFF)
if(FIPSPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Git revision for the run manifest.
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE FIPSPH_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT FIPSPH_GIT_REVISION)
  set(FIPSPH_GIT_REVISION "unknown")
endif()

add_subdirectory(solvers)
add_subdirectory(core)
add_subdirectory(strategies)
add_subdirectory(app)
add_subdirectory(experiments)

# cmake --install: the libraries, their headers (under include/fipsph, as in the source tree),
# the fipsph program, a CMake package (find_package(fipsph): fipsph::solvers, fipsph::core,
# fipsph::strategies, fipsph::app and the parts they need) and the Python reader of run folders
# (lib/python3.X/dist-packages/fipsph_output.py). docs/architecture.md, "Using fipsph from another
# project"; tests/install/ builds a program against the installed package.
set(FIPSPH_LIBRARIES fipsph_solvers fipsph_scene fipsph_core fipsph_parallel fipsph_strategies fipsph_io fipsph_app)
foreach(lib ${FIPSPH_LIBRARIES})
  string(REPLACE "fipsph_" "" short ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${short})
endforeach()
install(TARGETS ${FIPSPH_LIBRARIES} EXPORT fipsphTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fipsph)
install(TARGETS fipsph RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY solvers core strategies app DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fipsph
        FILES_MATCHING PATTERN "*.hpp")
set(FIPSPH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/fipsph)
install(EXPORT fipsphTargets NAMESPACE fipsph:: DESTINATION ${FIPSPH_CMAKE_DIR})
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/fipsphConfig.cmake @ONLY CONTENT [=[
# fipsph's CMake package: find_package(fipsph) gives fipsph::solvers, fipsph::core,
# fipsph::strategies, fipsph::app (and fipsph::scene, fipsph::parallel, fipsph::io, which they use).
include(CMakeFindDependencyMacro)
find_dependency(Eigen3 3.3 NO_MODULE)
find_dependency(fmt)
find_dependency(yaml-cpp)
find_dependency(Boost 1.74)
find_dependency(MPI COMPONENTS CXX)
find_dependency(Trilinos COMPONENTS Teuchos Tpetra Belos Ifpack2 MueLu Zoltan2)
find_dependency(PkgConfig)
if(NOT TARGET PkgConfig::MUPARSER)
  pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
endif()
include("${CMAKE_CURRENT_LIST_DIR}/fipsphTargets.cmake")
]=])
include(CMakePackageConfigHelpers)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/fipsphConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fipsphConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/fipsphConfigVersion.cmake
        DESTINATION ${FIPSPH_CMAKE_DIR})
# Debian's python3 reads <prefix>/lib/python3.X/dist-packages for the default prefix /usr/local;
# for another prefix, put this folder on PYTHONPATH.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  set(FIPSPH_PYTHON_DEFAULT "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages")
else()
  set(FIPSPH_PYTHON_DEFAULT "lib/python3/dist-packages")
endif()
set(FIPSPH_PYTHON_INSTALL_DIR ${FIPSPH_PYTHON_DEFAULT} CACHE STRING "where cmake --install puts the Python reader (relative to the prefix)")
install(FILES experiments/python/fipsph_output.py DESTINATION ${FIPSPH_PYTHON_INSTALL_DIR})

enable_testing()
add_subdirectory(tests)
