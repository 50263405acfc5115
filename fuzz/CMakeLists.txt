# SPDX-License-Identifier: MIT
# libFuzzer targets (clang, ASan + UBSan), built standalone from the library's I/O sources only: see fuzz/README.md.
cmake_minimum_required(VERSION 3.25)
project(lumigraph_fuzz LANGUAGES C CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "fuzz/ needs clang (libFuzzer): cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(Threads REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)

set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
set(lumigraph_src ${CMAKE_CURRENT_SOURCE_DIR}/../src)

add_library(lumigraph_fuzz_warnings INTERFACE)
target_compile_options(lumigraph_fuzz_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                         -Wno-sign-conversion)

# The parsers under test, instrumented for coverage (fuzzer-no-link) and sanitized. Only what the targets reach.
add_library(lumigraph_io STATIC
  ${lumigraph_src}/lumigraph/core/atomic_file.cpp
  ${lumigraph_src}/lumigraph/core/camera.cpp
  ${lumigraph_src}/lumigraph/core/camera_json.cpp
  ${lumigraph_src}/lumigraph/core/error.cpp
  ${lumigraph_src}/lumigraph/core/interrupt.cpp
  ${lumigraph_src}/lumigraph/core/json_file.cpp
  ${lumigraph_src}/lumigraph/core/transform.cpp
  ${lumigraph_src}/lumigraph/io/container.cpp
  ${lumigraph_src}/lumigraph/io/crash_isolation.cpp
  ${lumigraph_src}/lumigraph/io/hdf5_handle.cpp
  ${lumigraph_src}/lumigraph/io/image_file.cpp
  ${lumigraph_src}/lumigraph/io/import/camera_grid.cpp
  ${lumigraph_src}/lumigraph/io/import/grid_import.cpp
  ${lumigraph_src}/lumigraph/io/import/hci_import.cpp
  ${lumigraph_src}/lumigraph/io/import/stanford_import.cpp
  ${lumigraph_src}/lumigraph/io/jpeg_file.cpp
  ${lumigraph_src}/lumigraph/io/mapped_file.cpp
  ${lumigraph_src}/lumigraph/io/png_file.cpp
  ${lumigraph_src}/lumigraph/lightfield/light_field.cpp
  ${lumigraph_src}/lumigraph/lightfield/slab.cpp
  ${lumigraph_src}/lumigraph/parallel/worker_pool.cpp
)
target_include_directories(lumigraph_io PUBLIC ${lumigraph_src})
target_compile_options(lumigraph_io PRIVATE -fsanitize=fuzzer-no-link ${sanitizers})
target_link_libraries(lumigraph_io
  PUBLIC fmt::fmt nlohmann_json::nlohmann_json Threads::Threads PNG::PNG JPEG::JPEG hdf5::hdf5 ${CMAKE_DL_LIBS}
  PRIVATE lumigraph_fuzz_warnings)

# lumigraph_fuzzer(NAME): fuzz/NAME.cpp linked with libFuzzer's main.
function(lumigraph_fuzzer name)
  add_executable(${name} ${name}.cpp fuzz_file.cpp)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${sanitizers})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${sanitizers})
  target_link_libraries(${name} PRIVATE lumigraph_io lumigraph_fuzz_warnings)
endfunction()

lumigraph_fuzzer(container_fuzzer)
lumigraph_fuzzer(camera_json_fuzzer)
lumigraph_fuzzer(image_fuzzer)
lumigraph_fuzzer(stanford_name_fuzzer)
lumigraph_fuzzer(hci_parameters_fuzzer)
lumigraph_fuzzer(grid_json_fuzzer)

# Writes the generated seeds (run by hand: build-fuzz/bin/write_seeds fuzz/corpus); not built by `make fuzz`.
add_executable(write_seeds EXCLUDE_FROM_ALL write_seeds.cpp)
target_compile_options(write_seeds PRIVATE ${sanitizers})
target_link_options(write_seeds PRIVATE ${sanitizers})
target_link_libraries(write_seeds PRIVATE lumigraph_io lumigraph_fuzz_warnings)
