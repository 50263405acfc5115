# SPDX-License-Identifier: MIT
add_executable(lumigraph_cli
  lumigraph/main.cpp
  lumigraph/camera_options.cpp
  lumigraph/info_command.cpp
)
set_target_properties(lumigraph_cli PROPERTIES OUTPUT_NAME lumigraph)
target_link_libraries(lumigraph_cli PRIVATE lumigraph::lumigraph lumigraph_warnings CLI11::CLI11)
