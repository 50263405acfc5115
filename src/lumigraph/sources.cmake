# SPDX-License-Identifier: MIT
# The library's sources (relative to src/lumigraph/), by layer: listed once, for the library (src/CMakeLists.txt) and
# for the fuzz build (fuzz/CMakeLists.txt), which compiles the foundation layers with libFuzzer's instrumentation.
# Foundation: core, lightfield, parallel, io (no SIMD kernels, no GL).
set(LUMIGRAPH_FOUNDATION_SOURCES
  core/atomic_file.cpp
  core/camera.cpp
  core/camera_json.cpp
  core/contact_sheet.cpp
  core/error.cpp
  core/interrupt.cpp
  core/progress_bar.cpp
  core/transform.cpp
  io/container.cpp
  io/crash_isolation.cpp
  io/hdf5_handle.cpp
  io/image_file.cpp
  io/import/camera_grid.cpp
  io/import/grid_import.cpp
  io/import/hci_import.cpp
  io/import/light_field_import.cpp
  io/import/pfm_file.cpp
  io/import/stanford_import.cpp
  io/jpeg_file.cpp
  io/mapped_file.cpp
  io/png_file.cpp
  lightfield/basis.cpp
  lightfield/camera_paths.cpp
  lightfield/light_field.cpp
  lightfield/slab.cpp
  parallel/node_assignment.cpp
  parallel/worker_pool.cpp
)
# Synthesis, rendering (rt, sw, the GL-free half of gl) and measurement.
set(LUMIGRAPH_RENDER_SOURCES
  analysis/frame_benchmark.cpp
  analysis/frame_stats_json.cpp
  analysis/held_out_evaluation.cpp
  analysis/image_metrics.cpp
  analysis/tile_access.cpp
  render/cpu/reference_reconstruction.cpp
  render/cpu/rt_frame.cpp
  render/cpu/rt_kernel.cpp
  render/cpu/rt_renderer.cpp
  render/cpu/sw_frame.cpp
  render/cpu/sw_kernel.cpp
  render/cpu/sw_renderer.cpp
  render/method_options.cpp
  render/renderer.cpp
  render/renderer_registry.cpp
  render/slab_ray_setup.cpp
  render/tiled/gl_options.cpp
  render/tiled/tile_cache.cpp
  render/tiled/tile_layout.cpp
  render/tiled/tile_pieces.cpp
  render/visible_region.cpp
  synth/scene.cpp
  synth/synthesize.cpp
  synth/truth.cpp
)
# The GL half of gl (LUMIGRAPH_WITH_GL).
set(LUMIGRAPH_GL_SOURCES
  render/gl/compositor.cpp
  render/gl/egl_context.cpp
  render/gl/gl_pipe.cpp
  render/gl/gl_renderer.cpp
  render/gl/shaders.cpp
)
