# SPDX-License-Identifier: MIT
# GoogleTest suite: one test file per source file, CTest labels fast / slow / gl.
find_package(GTest REQUIRED)
include(GoogleTest)

# tests/support: light-field makers, standard views, image comparison, temporary folders, the GL skip, the CLI runner,
# every SIMD target in turn.
add_library(lumigraph_test_support STATIC
  support/frames.cpp
  support/gl.cpp
  support/image_compare.cpp
  support/light_fields.cpp
  support/simd_targets.cpp
  support/temp_folder.cpp
  support/views.cpp)
target_include_directories(lumigraph_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lumigraph_test_support PUBLIC lumigraph::lumigraph GTest::gtest PRIVATE lumigraph_warnings hwy::hwy)

# lumigraph_test(NAME LABEL [RUNS_CLI]): one executable per test file, its cases discovered by CTest. RUNS_CLI: the test
# runs the CLI (tests/support/cli_run.h), which it then depends on; the others do not wait for the CLI to build, so the
# sanitizer passes that build only some tests (TSan) compile no CLI.
function(lumigraph_test name label)
  cmake_parse_arguments(PARSE_ARGV 2 arg "RUNS_CLI" "" "")
  if(LUMIGRAPH_SANITIZE AND NOT label STREQUAL "fast")
    return() # the sanitizer passes run the fast label only: build nothing they never run
  endif()
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE lumigraph::lumigraph lumigraph_test_support lumigraph_warnings
                        GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE LUMIGRAPH_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
  if(arg_RUNS_CLI)
    add_dependencies(${name} lumigraph_cli)
    target_compile_definitions(${name} PRIVATE LUMIGRAPH_CLI="$<TARGET_FILE:lumigraph_cli>")
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 30)
endfunction()

lumigraph_test(basis_test fast)
lumigraph_test(camera_test fast)
lumigraph_test(available_memory_test fast)
lumigraph_test(worker_pool_test fast)
lumigraph_test(rt_renderer_test fast)
lumigraph_test(camera_paths_test fast)
lumigraph_test(image_metrics_test fast)
lumigraph_test(jpeg_file_test fast)
target_link_libraries(jpeg_file_test PRIVATE JPEG::JPEG)
lumigraph_test(png_file_test fast)
lumigraph_test(png_write_queue_test fast)
target_link_libraries(png_file_test PRIVATE PNG::PNG)
lumigraph_test(scene_test fast)
lumigraph_test(synthesize_test fast)
lumigraph_test(truth_test fast)
lumigraph_test(progress_bar_test fast)
lumigraph_test(synth_command_test fast RUNS_CLI)
lumigraph_test(truth_command_test fast RUNS_CLI)
lumigraph_test(compare_command_test fast RUNS_CLI)
lumigraph_test(container_test fast RUNS_CLI)
lumigraph_test(depth_map_test fast RUNS_CLI)
target_link_libraries(depth_map_test PRIVATE hdf5::hdf5)
target_link_libraries(container_test PRIVATE hdf5::hdf5)
lumigraph_test(reconstruction_quality_test fast)
lumigraph_test(render_command_test fast RUNS_CLI)
lumigraph_test(sw_renderer_test fast)
lumigraph_test(sw_exactness_test fast)
lumigraph_test(eye_anywhere_test fast)
lumigraph_test(bench_command_test fast RUNS_CLI)
lumigraph_test(simd_targets_test fast)
lumigraph_test(depth_lanes_test fast)
lumigraph_test(interrupt_test fast RUNS_CLI)
lumigraph_test(bad_input_test fast RUNS_CLI)
lumigraph_test(gl_tile_set_test fast)
lumigraph_test(node_share_test fast)
# Under mpirun (label mpi, in the release pass); skips with the reason where the build has no MPI.
lumigraph_test(distributed_render_test mpi RUNS_CLI)
if(LUMIGRAPH_WITH_MPI)
  target_compile_definitions(distributed_render_test PRIVATE LUMIGRAPH_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
if(LUMIGRAPH_WITH_GL)
  lumigraph_test(gl_renderer_test gl)
  lumigraph_test(gl_s3tc_textures_test gl)
  lumigraph_test(gl_depth_test gl)
endif()
lumigraph_test(import_test fast RUNS_CLI)
lumigraph_test(hci_import_test fast)
lumigraph_test(parallel_axis_views_test fast)
lumigraph_test(disparity_scores_test fast RUNS_CLI)
lumigraph_test(evaluate_test slow RUNS_CLI)
lumigraph_test(determinism_test fast RUNS_CLI)
lumigraph_test(renderer_interface_test fast)
lumigraph_test(method_agreement_test fast)
lumigraph_test(simd_limit_test fast RUNS_CLI)
lumigraph_test(fuzz_regression_test fast)
target_compile_definitions(fuzz_regression_test PRIVATE LUMIGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fuzz_regression_test PRIVATE hdf5::hdf5)
lumigraph_test(hostile_input_test fast RUNS_CLI)
lumigraph_test(compress_test fast RUNS_CLI)
lumigraph_test(s3tc_block_decoder_test fast)
target_link_libraries(s3tc_block_decoder_test PRIVATE squish::squish)
lumigraph_test(s3tc_block_rows_test fast)
lumigraph_test(decoded_tile_cache_test fast)
lumigraph_test(decode_rate_test fast)
target_link_libraries(compress_test PRIVATE hdf5::hdf5)

# The viewer (built where GLFW and Dear ImGui are found): its camera and rules alone, and the window under Xvfb.
if(LUMIGRAPH_HAVE_VIEWER)
  lumigraph_test(viewer_rules_test fast)
  target_link_libraries(viewer_rules_test PRIVATE lumigraph_viewer)
endif()
if(LUMIGRAPH_HAVE_VIEWER AND NOT LUMIGRAPH_SANITIZE)
  # One CTest test, all cases in one Xvfb server on a free display number (CI is headless). Label `window`, and not
  # built in the sanitizer passes: it runs once, in the release pass (Mesa's llvmpipe and X11 under ASan are slow).
  add_executable(viewer_test viewer_test.cpp)
  target_link_libraries(viewer_test PRIVATE lumigraph::lumigraph lumigraph_test_support lumigraph_warnings
                        GTest::gtest_main)
  add_dependencies(viewer_test lumigraph_cli)
  target_compile_definitions(viewer_test PRIVATE LUMIGRAPH_CLI="$<TARGET_FILE:lumigraph_cli>")
  add_test(NAME viewer_test COMMAND ${PROJECT_SOURCE_DIR}/scripts/with-xvfb.sh $<TARGET_FILE:viewer_test>)
  set_tests_properties(viewer_test PROPERTIES LABELS "fast;window" TIMEOUT 180)
endif()
lumigraph_test(lens_test fast RUNS_CLI)
