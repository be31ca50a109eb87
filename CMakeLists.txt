cmake_minimum_required(VERSION 3.25)
project(diffloc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DIFFLOC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DIFFLOC_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
option(DIFFLOC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DIFFLOC_FUZZ "Build the libFuzzer targets in fuzz/, under ASan + UBSan (clang only)" OFF)
option(DIFFLOC_BUILD_PYTHON "Build the Python module (python/, pybind11)" OFF)
if(DIFFLOC_BUILD_PYTHON)
  # The module links the static libraries into a shared object. Nothing interposes their symbols,
  # so GCC may still inline across them as it does in the executables.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-fno-semantic-interposition)
  endif()
endif()

# Every dependency comes from Debian's packages (scripts/install-deps.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(embree 3 REQUIRED)
find_package(assimp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET GLOBAL sndfile)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET GLOBAL fftw3)

# Warnings for our own code only; third-party headers are included as SYSTEM by their targets.
add_library(diffloc_warnings INTERFACE)
target_compile_options(diffloc_warnings INTERFACE -Wall -Wextra -Wpedantic)
add_library(diffloc::warnings ALIAS diffloc_warnings)

# The sanitizer build: ASan + UBSan, with the internal contract checks (core/check.h) on. The
# fuzz build is a sanitizer build whose code is also instrumented for libFuzzer's coverage
# (clang only); its tests link without libFuzzer and run as in any sanitizer build, so one build
# serves both (scripts/diffloc.sh test).
if(DIFFLOC_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "DIFFLOC_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()
if(DIFFLOC_SANITIZE OR DIFFLOC_FUZZ)
  add_compile_definitions(DIFFLOC_CHECKS)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(DIFFLOC_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(scenarios)
add_subdirectory(render)
add_subdirectory(bench)
if(DIFFLOC_FUZZ)
  add_subdirectory(fuzz)
endif()

if(DIFFLOC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(DIFFLOC_BUILD_PYTHON)
  add_subdirectory(python)
endif()
