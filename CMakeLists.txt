cmake_minimum_required(VERSION 3.25)
project(PetioLab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Several build folders of one checkout share compiled objects through ccache
# when it is installed (optional; the build does not need it).
find_program(PETIOLAB_CCACHE ccache)
if(PETIOLAB_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${PETIOLAB_CCACHE})
endif()

option(PETIOLAB_BUILD_TESTS "Build the test suite" ON)
option(PETIOLAB_BUILD_GUI "Build the Qt desktop application" ON)
option(PETIOLAB_BUILD_BENCH "Build the benchmarks" ON)
option(PETIOLAB_FUZZ "Build the libFuzzer targets in fuzz/ (clang; instruments the libraries for coverage)" OFF)
# Sanitizers for the whole build, e.g. -DPETIOLAB_SANITIZE=address,undefined
# (.ci/run builds the suite so after the normal one). Every finding stops the
# test that made it: no recovery from undefined behaviour.
set(PETIOLAB_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list for every target (empty: none)")
# Checks taken back out of that list, e.g. alignment,null,object-size
# (scripts/test-sanitize.sh says why it does).
set(PETIOLAB_SANITIZE_OFF "" CACHE STRING "Comma-separated -fno-sanitize= list (empty: none)")
if(PETIOLAB_SANITIZE)
  add_compile_options(-fsanitize=${PETIOLAB_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${PETIOLAB_SANITIZE})
  if(PETIOLAB_SANITIZE_OFF)
    add_compile_options(-fno-sanitize=${PETIOLAB_SANITIZE_OFF})
  endif()
endif()
if(PETIOLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PETIOLAB_FUZZ needs clang (CXX=clang++): libFuzzer is part of it")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Warnings apply to our own targets only (not to third-party headers, which
# are included as SYSTEM through their imported targets).
add_library(petiolab_warnings INTERFACE)
target_compile_options(petiolab_warnings INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 reports -Wrestrict inside libstdc++'s own std::string code at -O2
# (GCC bug 105329), not in ours; silence only that false positive.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(petiolab_warnings INTERFACE -Wno-restrict)
endif()
# Under the sanitizers' instrumentation clang cannot vectorise the solver's
# `omp simd` loops and says so for each one (-Wpass-failed); the normal build
# vectorises them. Only that notice is silenced, only for clang.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  target_compile_options(petiolab_warnings INTERFACE -Wno-pass-failed)
endif()

find_package(Threads REQUIRED)
find_package(OpenMP)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(TIFF REQUIRED)

add_subdirectory(core)
add_subdirectory(fitting)
add_subdirectory(imaging)
add_subdirectory(sim)
add_subdirectory(app)

if(PETIOLAB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

add_subdirectory(fuzz)

if(PETIOLAB_BUILD_BENCH)
  find_package(benchmark QUIET)
  add_subdirectory(bench)
endif()
