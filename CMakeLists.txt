cmake_minimum_required(VERSION 3.25)
project(msk_toolkit VERSION 0.1.0 DESCRIPTION "Musculoskeletal and pHRI analysis toolkit" LANGUAGES CXX)

# C++17, not 20: Simbody 3.7's headers do not compile as C++20 with GCC 12 (docs/build_notes.md, pitfall 2).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(MSK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MSK_BUILD_TESTS "Build the Catch2 test suite" ON)
option(MSK_BUILD_APPS "Build the command-line tools" ON)
option(MSK_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(MSK_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang; implies ASan + UBSan)" OFF)
# The Python package (python/: msk and phri over pybind11), when pybind11 is there; `pip install .`
# builds it alone through scikit-build-core (pyproject.toml).
option(MSK_BUILD_PYTHON "Build the Python bindings (python/)" ON)
# The standard library's and Eigen's headers precompiled once per library: every translation unit
# parses them, 1-3 s of a 3-10 s compile (path/moment_arm.cpp 3.8 -> 2.8 s, model/kinematics.cpp
# 4.4 -> 2.3 s, model/model_edits.cpp 8.1 -> 5.0 s), and the code generated is the same.
option(MSK_PRECOMPILED_HEADERS "Precompile the standard and Eigen headers of each library" ON)
# Each library and tool compiled as batches of 8 of its files in one translation unit: the
# templates they share (Eigen's) are instantiated once a batch instead of once a file. The demo's
# tools and libraries: 350 -> 252 s on 2 cores, outputs byte-identical, kernels as fast. The
# tests keep one file per unit.
option(MSK_UNITY_BUILD "Compile the libraries and tools in batches of files (CMake unity builds)" ON)
set(MSK_PRECOMPILED <Eigen/Core> <Eigen/Geometry> <algorithm> <array> <cmath> <limits> <map> <memory> <optional> <sstream> <stdexcept>
    <string> <vector>)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
# Installed tools find the installed libraries.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.3 CONFIG REQUIRED)
find_package(tinyxml2 CONFIG REQUIRED)
find_package(urdfdom CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(ZLIB REQUIRED)  # the zlib-compressed data of VTK .vtp meshes (msk/io/vtp_file)
find_package(assimp CONFIG REQUIRED)  # robot meshes (DAE, STL) for the glTF export (libview)

# Warnings for our own targets only (not propagated to consumers).
add_library(msk_warnings INTERFACE)
target_compile_options(msk_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(MSK_FUZZ)
  set(MSK_SANITIZE ON)  # the harnesses run under ASan + UBSan; the same build can run the tests
endif()
if(MSK_SANITIZE)
  # Every undefined-behaviour report is fatal (a test or a fuzz input fails on it).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()
if(MSK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MSK_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Release builds define NDEBUG; Eigen's own asserts go with it. The tests' Simbody reference gets
# -UNDEBUG (docs/build_notes.md, pitfall 1), so keep Eigen's asserts off explicitly.
add_compile_definitions($<$<NOT:$<CONFIG:Debug>>:EIGEN_NO_DEBUG>)

add_subdirectory(libbase)
add_subdirectory(libmsk)
add_subdirectory(libphri)
add_subdirectory(libtrial)
add_subdirectory(libview)
if(MSK_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(MSK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# Not under the sanitizers: an instrumented extension module cannot load into an uninstrumented
# Python interpreter.
if(MSK_BUILD_PYTHON AND NOT MSK_SANITIZE)
  add_subdirectory(python)
endif()
if(MSK_FUZZ)
  add_subdirectory(fuzz)
endif()
if(MSK_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG QUIET)
  if(benchmark_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
    add_subdirectory(benchmarks)
  endif()
endif()
