# SPDX-License-Identifier: MIT
# The lumigraph library. Everything below render/ knows nothing of the CLI.
include(${CMAKE_CURRENT_SOURCE_DIR}/lumigraph/sources.cmake)
list(TRANSFORM LUMIGRAPH_FOUNDATION_SOURCES PREPEND lumigraph/)
list(TRANSFORM LUMIGRAPH_RENDER_SOURCES PREPEND lumigraph/)
list(TRANSFORM LUMIGRAPH_GL_SOURCES PREPEND lumigraph/)
list(TRANSFORM LUMIGRAPH_MPI_SOURCES PREPEND lumigraph/)
add_library(lumigraph ${LUMIGRAPH_FOUNDATION_SOURCES} ${LUMIGRAPH_RENDER_SOURCES})
add_library(lumigraph::lumigraph ALIAS lumigraph)
target_include_directories(lumigraph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lumigraph
  PUBLIC fmt::fmt nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE lumigraph_warnings PNG::PNG JPEG::JPEG hdf5::hdf5 hwy::hwy squish::squish PkgConfig::ZSTD PkgConfig::DEFLATE)
# The depth path's SIMD lanes reproduce its per-ray code bit for bit: no fused multiply-adds in either.
set_property(SOURCE lumigraph/render/cpu/depth_corrected_reconstruction.cpp lumigraph/render/cpu/depth_lanes.cpp
  APPEND PROPERTY COMPILE_OPTIONS -ffp-contract=off)
# GCC compiles the Highway kernels under AddressSanitizer and UBSan together many times slower than under either alone
# (rt_kernel.cpp, three targets: 1207 s against 216 s with ASan alone and 70 s with TSan + UBSan), which was most of
# CI's time. So the asan build checks their memory (every fast test) and the tsan build their undefined behaviour
# (the renderers' tests and the per-target kernel tests, SimdTargets, DepthLanes, S3tcBlockRows and DecodedTileCache).
set(LUMIGRAPH_SIMD_KERNEL_SOURCES lumigraph/render/cpu/rt_kernel.cpp lumigraph/render/cpu/sw_kernel.cpp
  lumigraph/render/cpu/depth_lanes.cpp lumigraph/compress/s3tc_block_rows.cpp)
if(LUMIGRAPH_SANITIZE STREQUAL "address")
  set_property(SOURCE ${LUMIGRAPH_SIMD_KERNEL_SOURCES} APPEND PROPERTY COMPILE_OPTIONS -fno-sanitize=undefined)
elseif(LUMIGRAPH_SANITIZE STREQUAL "thread")
  set_property(SOURCE ${LUMIGRAPH_SIMD_KERNEL_SOURCES} APPEND PROPERTY COMPILE_OPTIONS -fsanitize=undefined
    -fno-sanitize-recover=all)
endif()
if(LUMIGRAPH_WITH_GL)
  target_sources(lumigraph PRIVATE ${LUMIGRAPH_GL_SOURCES})
  target_link_libraries(lumigraph PRIVATE PkgConfig::EPOXY)
  target_compile_definitions(lumigraph PUBLIC LUMIGRAPH_WITH_GL=1)
endif()
if(LUMIGRAPH_WITH_MPI)
  target_sources(lumigraph PRIVATE ${LUMIGRAPH_MPI_SOURCES})
  target_link_libraries(lumigraph PRIVATE MPI::MPI_C)
  # The C API only: OpenMPI's header would otherwise pull in its deprecated C++ bindings.
  set_source_files_properties(${LUMIGRAPH_MPI_SOURCES} PROPERTIES COMPILE_DEFINITIONS "OMPI_SKIP_MPICXX=1;MPICH_SKIP_MPICXX=1")
  target_compile_definitions(lumigraph PUBLIC LUMIGRAPH_WITH_MPI=1)
endif()
