cmake_minimum_required(VERSION 3.25)
project(mannequin VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # Release: no debug info, which halves the compile time of the Ceres autodiff files.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MANNEQUIN_BUILD_TESTS "Build the unit tests" ON)
option(MANNEQUIN_BUILD_BENCH "Build the benchmarks (bench/)" ON)
option(MANNEQUIN_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)

set(MANNEQUIN_WARNINGS -Wall -Wextra)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 at -O3 warns falsely on `"text" + std::string` (-Wrestrict, GCC bug 105329).
  list(APPEND MANNEQUIN_WARNINGS -Wno-restrict)
endif()
# Code whose own speed does not matter (the CLI's flag wiring, test bodies) is compiled at -O1:
# its compile time is mostly CLI11's and GoogleTest's inline code optimised at -O3 in every
# translation unit, and -O1 takes a quarter to a third of it off (measured per file: app/fk.cc
# 11.5 -> 8.0 s, tests/app/ik_test.cc 8.8 -> 6.9 s of CPU). The libraries they call, and bench/,
# stay at the build type's level.
set(MANNEQUIN_WIRING_OPTIMIZATION $<$<CONFIG:Release>:-O1>)
# Precompiled headers for the third-party headers every translation unit parses again (GoogleTest,
# Eigen, nlohmann/json, the standard library): one header per group of targets compiled with the
# same flags, reused by all of them (cmake/MannequinTargets.cmake). Off by default when a
# compiler launcher is set: ccache caches no compile that includes a precompiled header unless
# its sloppiness allows pch_defines,time_macros, so a ccache build keeps its hits without them.
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(mannequin_pch_default OFF)
else()
  set(mannequin_pch_default ON)
endif()
option(MANNEQUIN_PRECOMPILED_HEADERS "Precompile the third-party headers (default: no launcher)"
       ${mannequin_pch_default})
# Unity build of the product libraries (cmake/MannequinTargets.cmake): a library's files compiled
# in batches of 8, so that Eigen's and the standard library's headers and templates are parsed
# and instantiated once per batch (body/: 73 -> 35 s of CPU). Same default as the precompiled
# headers: a developer's incremental build recompiles one file, not its batch.
option(MANNEQUIN_UNITY_BUILD "Compile the product libraries as unity batches (default: no launcher)"
       ${mannequin_pch_default})
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(MannequinTargets)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(TBB REQUIRED)
find_package(MannequinOpenCV REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)
find_package(assimp 5 REQUIRED)  # only the FBX/Collada plugin links it (io/mesh/assimp_plugin.h)

# Floors, lowest first: core <- body, kinematics <- calib, retarget, batch <- io <- workflows
# <- app.
add_subdirectory(core)
add_subdirectory(body)
add_subdirectory(kinematics)
add_subdirectory(calib)
add_subdirectory(retarget)
add_subdirectory(batch)
add_subdirectory(io)
add_subdirectory(workflows)
add_subdirectory(app)

# Installable package: `cmake --install` puts the CLI, the libraries, their headers and a
# CMake package config in the prefix, so another project can find_package(mannequin).
include(CMakePackageConfigHelpers)
# The shipped joint and rig maps, which `--map NAME` finds beside the installed CLI.
install(DIRECTORY data/maps/ DESTINATION share/mannequin/maps FILES_MATCHING PATTERN "*.yaml")
# The full-body DH template `retarget` calibrates both bodies from by default.
install(FILES fixtures/dh/full_body.yaml DESTINATION share/mannequin/dh)
install(EXPORT mannequinTargets NAMESPACE mannequin:: DESTINATION lib/cmake/mannequin)
configure_package_config_file(cmake/mannequinConfig.cmake.in
  "${PROJECT_BINARY_DIR}/mannequinConfig.cmake" INSTALL_DESTINATION lib/cmake/mannequin)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/mannequinConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/mannequinConfig.cmake"
  "${PROJECT_BINARY_DIR}/mannequinConfigVersion.cmake" cmake/FindMannequinOpenCV.cmake
  DESTINATION lib/cmake/mannequin)

if(MANNEQUIN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(MANNEQUIN_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(MANNEQUIN_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
