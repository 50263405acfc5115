# SPDX-License-Identifier: MIT
# GoogleTest suite: one test file per source file, CTest labels fast / slow / gl.
find_package(GTest REQUIRED)
include(GoogleTest)

# lumigraph_test(NAME LABEL [extra sources...]): one executable per test file, its cases discovered by CTest.
function(lumigraph_test name label)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE lumigraph::lumigraph lumigraph_warnings GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    LUMIGRAPH_CLI="$<TARGET_FILE:lumigraph_cli>"
    LUMIGRAPH_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 30)
endfunction()

lumigraph_test(basis_test fast)
lumigraph_test(camera_test fast)
lumigraph_test(container_test fast)
target_link_libraries(container_test PRIVATE hdf5::hdf5)
add_dependencies(container_test lumigraph_cli)
