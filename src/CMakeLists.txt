# SPDX-License-Identifier: MIT
# The lumigraph library. Everything below render/ knows nothing of the CLI.
add_library(lumigraph
  lumigraph/analysis/frame_benchmark.cpp
  lumigraph/analysis/held_out_evaluation.cpp
  lumigraph/analysis/image_metrics.cpp
  lumigraph/analysis/tile_cache.cpp
  lumigraph/analysis/tile_set.cpp
  lumigraph/core/atomic_file.cpp
  lumigraph/core/camera.cpp
  lumigraph/core/camera_json.cpp
  lumigraph/core/contact_sheet.cpp
  lumigraph/core/error.cpp
  lumigraph/core/interrupt.cpp
  lumigraph/core/json_file.cpp
  lumigraph/core/progress_bar.cpp
  lumigraph/core/transform.cpp
  lumigraph/io/image_file.cpp
  lumigraph/io/jpeg_file.cpp
  lumigraph/io/png_file.cpp
  lumigraph/io/container.cpp
  lumigraph/io/crash_isolation.cpp
  lumigraph/io/import/camera_grid.cpp
  lumigraph/io/import/grid_import.cpp
  lumigraph/io/import/hci_import.cpp
  lumigraph/io/import/light_field_import.cpp
  lumigraph/io/import/pfm_file.cpp
  lumigraph/io/import/stanford_import.cpp
  lumigraph/io/hdf5_handle.cpp
  lumigraph/io/mapped_file.cpp
  lumigraph/lightfield/basis.cpp
  lumigraph/lightfield/camera_paths.cpp
  lumigraph/lightfield/light_field.cpp
  lumigraph/lightfield/slab.cpp
  lumigraph/parallel/worker_pool.cpp
  lumigraph/render/cpu/reference_reconstruction.cpp
  lumigraph/render/cpu/rt_frame.cpp
  lumigraph/render/cpu/rt_kernel.cpp
  lumigraph/render/cpu/rt_renderer.cpp
  lumigraph/render/cpu/sw_frame.cpp
  lumigraph/render/cpu/sw_kernel.cpp
  lumigraph/render/cpu/sw_renderer.cpp
  lumigraph/render/renderer_registry.cpp
  lumigraph/synth/scene.cpp
  lumigraph/synth/synthesize.cpp
  lumigraph/synth/truth.cpp
)
add_library(lumigraph::lumigraph ALIAS lumigraph)
target_include_directories(lumigraph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lumigraph
  PUBLIC fmt::fmt nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE lumigraph_warnings PNG::PNG JPEG::JPEG hdf5::hdf5 hwy::hwy)
if(LUMIGRAPH_WITH_GL)
  target_sources(lumigraph PRIVATE
    lumigraph/render/gl/compositor.cpp
    lumigraph/render/gl/egl_context.cpp
    lumigraph/render/gl/gl_pipe.cpp
    lumigraph/render/gl/gl_renderer.cpp
    lumigraph/render/gl/shaders.cpp)
  target_link_libraries(lumigraph PRIVATE PkgConfig::EPOXY)
  target_compile_definitions(lumigraph PUBLIC LUMIGRAPH_WITH_GL=1)
endif()
