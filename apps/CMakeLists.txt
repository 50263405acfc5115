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

# The commit `bench --json` records, refreshed at every build (the header changes only with the commit).
set(LUMIGRAPH_COMMIT_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/lumigraph_commit.h)
add_custom_target(lumigraph_commit_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${LUMIGRAPH_COMMIT_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/write_commit_header.cmake
  BYPRODUCTS ${LUMIGRAPH_COMMIT_HEADER}
  COMMENT "commit id for bench")
add_dependencies(lumigraph_cli lumigraph_commit_header)
target_include_directories(lumigraph_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
