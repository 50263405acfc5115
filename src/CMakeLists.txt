# SPDX-License-Identifier: MIT
# The lumigraph library. Everything below render/ knows nothing of the CLI.
add_library(lumigraph
  lumigraph/core/atomic_file.cpp
  lumigraph/core/camera.cpp
  lumigraph/core/camera_json.cpp
  lumigraph/core/error.cpp
  lumigraph/core/transform.cpp
  lumigraph/io/container.cpp
  lumigraph/io/hdf5_handle.cpp
  lumigraph/io/mapped_file.cpp
  lumigraph/lightfield/basis.cpp
  lumigraph/lightfield/light_field.cpp
  lumigraph/lightfield/slab.cpp
)
add_library(lumigraph::lumigraph ALIAS lumigraph)
target_include_directories(lumigraph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lumigraph
  PUBLIC fmt::fmt nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE lumigraph_warnings PNG::PNG JPEG::JPEG hdf5::hdf5 hwy::hwy)
