cmake_minimum_required(VERSION 3.25)
project(fracture VERSION 0.1.0 LANGUAGES CXX)

# One build for the whole pipeline: sim (physics), collide (contact), render
# (pictures), app (the `fracture` executable). See docs/design.md.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FRACTURE_WITH_EMBREE "Build the Embree ray-tracing backend" ON)
option(FRACTURE_WITH_OSMESA "Build the OSMesa rasterizer backend" ON)
option(FRACTURE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FRACTURE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(FRACTURE_NATIVE "Tune for the build machine (-march=native); off by default so binaries stay portable" OFF)
# A portable baseline (x86-64-v3 = AVX2: Intel since 2013, AMD since 2015), not the
# build machine's own processor; vectorization comes from the shape of the code
# (sim/blocked_force_kernel.cpp runs ~1.4x faster at v3 than at v2, measured). Use
# -DFRACTURE_ARCH=x86-64-v2 for older processors.
set(FRACTURE_ARCH "x86-64-v3" CACHE STRING "x86-64 micro-architecture level (-march=...) when FRACTURE_NATIVE is off")

if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  if(FRACTURE_NATIVE)
    add_compile_options(-march=native)
  else()
    add_compile_options(-march=${FRACTURE_ARCH})
  endif()
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# Bit-identical results need IEEE semantics: no -ffast-math, and no contraction of
# a*b+c into FMA that would differ between code paths.
add_compile_options(-ffp-contract=off)

# Sanitizer build (CI runs one; the `asan` preset in CMakePresets.json sets it):
# -DFRACTURE_SANITIZE=address,undefined. No recovery, so a finding fails the test that
# hit it; -g1 gives the reports file:line at little build cost.
set(FRACTURE_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined (empty: none)")
if(FRACTURE_SANITIZE)
  add_compile_options(-fsanitize=${FRACTURE_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all -g1)
  add_link_options(-fsanitize=${FRACTURE_SANITIZE})
  add_compile_definitions(FRACTURE_DCHECKS)  # sim/check.hpp: FRACTURE_DCHECK on
endif()
# libFuzzer targets for the loaders (tests/fuzz, run by tests/fuzz/run_fuzzers.sh):
# clang only; everything is built with coverage, AddressSanitizer and UBSan.
option(FRACTURE_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
if(FRACTURE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FRACTURE_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++); libFuzzer ships with it")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all -g1)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(FRACTURE_DCHECKS)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(fcl 0.7 REQUIRED)
include(cmake/gmsh.cmake)
if(FRACTURE_WITH_EMBREE)
  find_package(embree 3 REQUIRED)
endif()
if(FRACTURE_WITH_OSMESA)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
endif()

add_subdirectory(sim)
add_subdirectory(collide)
add_subdirectory(render)
add_subdirectory(app)

# `cmake --install build [--prefix DIR]`: the executable and the project's documents.
include(GNUInstallDirs)
install(TARGETS fracture RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

if(FRACTURE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(FRACTURE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(FRACTURE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
