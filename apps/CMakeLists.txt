# SPDX-License-Identifier: MIT
add_executable(lumigraph_cli
  lumigraph/main.cpp
  lumigraph/bench_command.cpp
  lumigraph/frame_sequence.cpp
  lumigraph/montage_command.cpp
  lumigraph/option_values.cpp
  lumigraph/path_command.cpp
  lumigraph/render_command.cpp
  lumigraph/camera_options.cpp
  lumigraph/compare_command.cpp
  lumigraph/compress_command.cpp
  lumigraph/synth_command.cpp
  lumigraph/depth_command.cpp
  lumigraph/truth_command.cpp
  lumigraph/info_command.cpp
  lumigraph/gl_analyze_command.cpp
  lumigraph/gl_bench_command.cpp
  lumigraph/gl_info_command.cpp
  lumigraph/import_command.cpp
  lumigraph/evaluate_command.cpp
)
set_target_properties(lumigraph_cli PROPERTIES OUTPUT_NAME lumigraph)
target_link_libraries(lumigraph_cli PRIVATE lumigraph::lumigraph lumigraph_warnings CLI11::CLI11)
if(LUMIGRAPH_WITH_MPI)
  target_sources(lumigraph_cli PRIVATE lumigraph/mpi_job.cpp lumigraph/mpi_bench_command.cpp)
endif()

# The commit `bench --json` records, refreshed at every build (the header changes only with the commit).
set(LUMIGRAPH_COMMIT_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/lumigraph_commit.h)
add_custom_target(lumigraph_commit_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${LUMIGRAPH_COMMIT_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/write_commit_header.cmake
  BYPRODUCTS ${LUMIGRAPH_COMMIT_HEADER}
  COMMENT "commit id for bench")
add_dependencies(lumigraph_cli lumigraph_commit_header)
target_include_directories(lumigraph_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# `lumigraph view`: built only where GLFW, Dear ImGui (Debian's libimgui-dev with its GLFW and OpenGL 3 back-ends)
# and libepoxy are found, with the gl method built. The library never depends on GLFW or ImGui.
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(VIEWER_GLFW IMPORTED_TARGET glfw3)
  pkg_check_modules(VIEWER_IMGUI IMPORTED_TARGET imgui)
  pkg_check_modules(VIEWER_EPOXY IMPORTED_TARGET epoxy)
endif()
if(LUMIGRAPH_WITH_GL AND VIEWER_GLFW_FOUND AND VIEWER_IMGUI_FOUND AND VIEWER_EPOXY_FOUND)
  set(LUMIGRAPH_HAVE_VIEWER ON CACHE INTERNAL "lumigraph view is built")
  add_library(lumigraph_viewer STATIC
    lumigraph/viewer/frame_display.cpp
    lumigraph/viewer/frame_history.cpp
    lumigraph/viewer/frame_worker.cpp
    lumigraph/viewer/motion_resolution.cpp
    lumigraph/viewer/panel.cpp
    lumigraph/viewer/panel_readout.cpp
    lumigraph/viewer/path_recorder.cpp
    lumigraph/viewer/slab_overlay.cpp
    lumigraph/viewer/timestamped_name.cpp
    lumigraph/viewer/view_camera.cpp
    lumigraph/viewer/viewer.cpp
    lumigraph/viewer/window.cpp
    lumigraph/viewer/window_capture.cpp)
  target_include_directories(lumigraph_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/lumigraph)
  target_link_libraries(lumigraph_viewer PUBLIC lumigraph::lumigraph PRIVATE lumigraph_warnings PkgConfig::VIEWER_GLFW
                        PkgConfig::VIEWER_IMGUI PkgConfig::VIEWER_EPOXY ${CMAKE_DL_LIBS})
  target_sources(lumigraph_cli PRIVATE lumigraph/view_command.cpp)
  target_compile_definitions(lumigraph_cli PRIVATE LUMIGRAPH_HAVE_VIEWER)
  target_link_libraries(lumigraph_cli PRIVATE lumigraph_viewer)
else()
  set(LUMIGRAPH_HAVE_VIEWER OFF CACHE INTERNAL "lumigraph view is built")
  message(STATUS "lumigraph view is not built: it needs LUMIGRAPH_WITH_GL and glfw3, imgui and epoxy (pkg-config)")
endif()
