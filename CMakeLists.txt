# del-flutter: a staged C++ toolchain for transonic wing flutter (Direct Eulerian-Lagrangian method).
#   cmake --preset release && cmake --build --preset release && ctest --preset release
#   cmake --install build-release --prefix P     (presets: CMakePresets.json; release, debug, sanitizers)
cmake_minimum_required(VERSION 3.20)
project(del_flutter VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Dependencies: Debian packages only (pipelines/install-deps.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(LAPACK REQUIRED)
find_package(CGAL REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost REQUIRED COMPONENTS unit_test_framework)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

# Version and git revision, baked into every program and every file it writes. The revision is
# read at build time by cmake/GitRevision.cmake (every build runs it through del_version, which
# del_core depends on), so it follows each commit; the header is rewritten only when the
# revision changes, so an unchanged revision rebuilds nothing. Written once at configure time
# too, so the header exists before the first build.
set(DEL_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/libdel/core/version.hpp)
set(DEL_VERSION_ARGS -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DTEMPLATE=${CMAKE_SOURCE_DIR}/libdel/core/version.hpp.in
    -DOUTPUT=${DEL_VERSION_HEADER} -DPROJECT_VERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/GitRevision.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${DEL_VERSION_ARGS} COMMAND_ERROR_IS_FATAL ANY)
add_custom_target(del_version COMMAND ${CMAKE_COMMAND} ${DEL_VERSION_ARGS} BYPRODUCTS ${DEL_VERSION_HEADER} VERBATIM)

# Warnings are errors-in-waiting: keep the build clean.
add_library(del_warnings INTERFACE)
target_compile_options(del_warnings INTERFACE -Wall -Wextra -Wpedantic)

add_subdirectory(libdel)
add_dependencies(del_core del_version)
add_subdirectory(tools)

# `cmake --install build --prefix P`: the programs in P/bin and the plot scripts in
# P/share/del-flutter/pipelines, where delrun looks for them (<exe dir>/../share/del-flutter/pipelines).
install(TARGETS wingmesh advfront partition modes delrun modal-ke classify RUNTIME DESTINATION bin)
file(GLOB del_pipeline_scripts CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/pipelines/*.py)
install(PROGRAMS ${del_pipeline_scripts} DESTINATION share/del-flutter/pipelines)

# (Not include(CTest): a dependency's config forces BUILD_TESTING off.)
option(DEL_TESTS "Build the test suite" ON)
if(DEL_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# `make bench` builds and runs the benchmarks (figures printed, nothing asserted).
add_custom_target(bench
  COMMAND ${CMAKE_SOURCE_DIR}/pipelines/bench.sh ${CMAKE_BINARY_DIR}
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  USES_TERMINAL)
