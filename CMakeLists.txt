# SPDX-License-Identifier: MIT
# lumigraph: parallel Lumigraph reconstruction (library, CLI, tests, benchmarks).
cmake_minimum_required(VERSION 3.25)
project(lumigraph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(LUMIGRAPH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LUMIGRAPH_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)
option(LUMIGRAPH_WITH_GL "Build the OpenGL method `gl` (headless EGL through libepoxy)" ON)
option(LUMIGRAPH_WITH_MPI "Build distributed rendering over MPI (render --distributed, bench mpi) where MPI is found" ON)
option(LUMIGRAPH_BUILD_PYTHON "Build the Python module `lumigraph` (pybind11) where pybind11 and numpy are found" ON)
set(LUMIGRAPH_SANITIZE "" CACHE STRING "Sanitizer build: '' or 'address' (ASan + UBSan) or 'thread'")

add_library(lumigraph_warnings INTERFACE)
target_compile_options(lumigraph_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

if(LUMIGRAPH_SANITIZE)
  # Sanitizer builds compile the SIMD kernels for the targets this machine and CI dispatch to (AVX2, AVX-512) and the
  # portable fallback, not the SSE ones: half the compile time of the Highway kernels.
  add_compile_definitions("HWY_DISABLED_TARGETS=(HWY_SSSE3|HWY_SSE4|HWY_AVX3_DL)")
endif()
if(LUMIGRAPH_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
elseif(LUMIGRAPH_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  # UBSan's runtime too: the SIMD kernels are compiled with it here (src/CMakeLists.txt).
  add_link_options(-fsanitize=thread,undefined)
endif()

find_package(Threads REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(hwy REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's libsquish.pc names an include folder of "/include" (empty prefix): find the library directly.
find_path(SQUISH_INCLUDE_DIR squish.h REQUIRED)
find_library(SQUISH_LIBRARY squish REQUIRED)
add_library(squish::squish UNKNOWN IMPORTED)
set_target_properties(squish::squish PROPERTIES IMPORTED_LOCATION ${SQUISH_LIBRARY}
                      INTERFACE_INCLUDE_DIRECTORIES ${SQUISH_INCLUDE_DIR})
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
if(LUMIGRAPH_WITH_GL)
  pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
endif()
if(LUMIGRAPH_WITH_MPI)
  find_package(MPI COMPONENTS C)
  if(NOT MPI_C_FOUND)
    message(STATUS "distributed rendering is not built: no MPI found (Debian: libopenmpi-dev openmpi-bin)")
    set(LUMIGRAPH_WITH_MPI OFF CACHE BOOL "Build distributed rendering over MPI" FORCE)
  endif()
endif()

add_subdirectory(src)
add_subdirectory(apps)
if(LUMIGRAPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LUMIGRAPH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(LUMIGRAPH_BUILD_PYTHON) # after enable_testing(): it registers the pytest suite
  add_subdirectory(python)
endif()
