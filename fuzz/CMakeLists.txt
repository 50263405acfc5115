# SPDX-License-Identifier: MIT
# libFuzzer targets (clang, ASan + UBSan), built standalone from the library's foundation layers (their source list is
# src/lumigraph/sources.cmake): see fuzz/README.md.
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

set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
set(lumigraph_src ${CMAKE_CURRENT_SOURCE_DIR}/../src)

add_library(lumigraph_fuzz_warnings INTERFACE)
target_compile_options(lumigraph_fuzz_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                         -Wno-sign-conversion)

# The parsers under test and the layers below them, instrumented for coverage (fuzzer-no-link) and sanitized.
include(${lumigraph_src}/lumigraph/sources.cmake)
list(TRANSFORM LUMIGRAPH_FOUNDATION_SOURCES PREPEND ${lumigraph_src}/lumigraph/)
add_library(lumigraph_io STATIC ${LUMIGRAPH_FOUNDATION_SOURCES})
target_include_directories(lumigraph_io PUBLIC ${lumigraph_src})
target_compile_options(lumigraph_io PRIVATE -fsanitize=fuzzer-no-link ${sanitizers})
# The SIMD decoders (compress/s3tc_block_rows.cpp) for the targets the main sanitizer builds keep: AVX2, AVX-512 and
# the portable fallback.
target_compile_definitions(lumigraph_io PRIVATE "HWY_DISABLED_TARGETS=(HWY_SSSE3|HWY_SSE4|HWY_AVX3_DL)")
target_link_libraries(lumigraph_io
  PUBLIC fmt::fmt nlohmann_json::nlohmann_json Threads::Threads PNG::PNG JPEG::JPEG hdf5::hdf5 squish::squish hwy::hwy
         PkgConfig::ZSTD PkgConfig::DEFLATE ${CMAKE_DL_LIBS}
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

# The fixed list of mutated inputs fuzz/smoke.sh replays (plain C++: its output must not depend on the build).
add_executable(make_inputs make_inputs.cpp)
target_link_libraries(make_inputs PRIVATE lumigraph_fuzz_warnings)

# Writes the generated seeds (run by hand: build-fuzz/bin/write_seeds fuzz/corpus); not built by `make fuzz`.
add_executable(write_seeds EXCLUDE_FROM_ALL write_seeds.cpp)
target_compile_options(write_seeds PRIVATE ${sanitizers})
target_link_options(write_seeds PRIVATE ${sanitizers})
target_link_libraries(write_seeds PRIVATE lumigraph_io lumigraph_fuzz_warnings)

# Times the forked container check against its limit (fuzz/README.md, "The check's time limit"); run by hand.
add_executable(check_time EXCLUDE_FROM_ALL check_time.cpp)
target_compile_options(check_time PRIVATE ${sanitizers})
target_link_options(check_time PRIVATE ${sanitizers})
target_link_libraries(check_time PRIVATE lumigraph_io lumigraph_fuzz_warnings)
