cmake_minimum_required(VERSION 3.18)
project(DEMFoam VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DEM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DEM_WERROR "Treat warnings in project code as errors" OFF)
option(DEM_BUILD_TESTS "Build the GoogleTest suite" ON)
# the ctest labels whose tests are built (a list; empty: all). The sanitizer build runs the unit
# tests alone, so it compiles those alone.
set(DEM_TEST_LABELS "" CACHE STRING "ctest labels of the tests to build (empty: all)")
option(DEM_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)
# libFuzzer harnesses of the readers (tests/fuzz/, tools/fuzz/run.sh): clang only, demCore
# instrumented for coverage with AddressSanitizer and UndefinedBehaviorSanitizer
option(DEM_FUZZ "Build the libFuzzer harnesses (needs clang)" OFF)
# sqrt() need not set errno (nothing reads it): without this the compiler would not vectorise
# loops with square roots, as the batched contact kernels have (contact/ContactBatch.hpp). No
# fused multiply-adds either (they round once where a multiply and an add round twice): then the
# kernels compiled for SSE2, AVX2 and AVX-512 (sim/BatchedSphereSweep.hpp), and a DEM_NATIVE
# build, all give the same numbers to the last bit. Not -fno-trapping-math: demFoam runs under
# OpenFOAM's trapping of floating-point exceptions (FOAM_SIGFPE), and that flag lets the
# compiler take a guarded division before its guard.
add_compile_options(-fno-math-errno -ffp-contract=off)
# Off by default so that a build runs on any x86-64; on: code for this machine's CPU only
# (AVX2/FMA/AVX-512 where present).
option(DEM_NATIVE "Compile for the build machine's CPU (-march=native)" OFF)
if(DEM_NATIVE)
  add_compile_options(-march=native)
endif()

set(DEM_WARNINGS -Wall -Wextra -Wpedantic)
if(DEM_WERROR)
  list(APPEND DEM_WARNINGS -Werror)
endif()
if(DEM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DEM_FUZZ needs clang (CXX=clang++ CC=clang); tools/fuzz/run.sh sets it")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(DEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 QUIET CONFIG)
find_package(OpenMP REQUIRED COMPONENTS CXX)

# OpenFOAM v1912 for the coupled solver (tools/openfoam/README.md): Debian's libraries, headers
# from Debian's source package, prepared by tools/openfoam/prepare-headers.sh (Alltest and
# Allrun do it). Without them the dry code builds and the coupled tests fail saying why (they
# skip under DEM_ALLOW_MISSING=1).
option(DEM_WITH_OPENFOAM "Build the coupled solver demFoam when OpenFOAM is there" ON)
set(DEM_OPENFOAM_FOUND OFF)
set(DEM_OPENFOAM_REASON "disabled (-DDEM_WITH_OPENFOAM=OFF)")
if(DEM_WITH_OPENFOAM)
  include(tools/openfoam/OpenFOAM.cmake)
endif()

enable_testing()
add_subdirectory(demCore)
add_subdirectory(coupling)
if(DEM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(DEM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(DEM_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
