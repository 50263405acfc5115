# SPDX-License-Identifier: MIT
# The Python module `lumigraph` (pybind11): built into ${CMAKE_BINARY_DIR}/python (put that folder on PYTHONPATH),
# installed by `cmake --install` into LUMIGRAPH_PYTHON_INSTALL_DIR. Skipped with a note where pybind11 is missing.
if(LUMIGRAPH_SANITIZE)
  # A sanitized module cannot load into an unsanitized interpreter.
  message(STATUS "lumigraph: Python module not built in a sanitizer build")
  return()
endif()

# The module's packages are Debian's (python3-numpy, python3-pytest): build for Debian's interpreter, not another one
# first on PATH (pyenv, conda), unless -DPython3_EXECUTABLE names one.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "lumigraph: Python module not built (needs python3-dev and pybind11-dev)")
  return()
endif()

# The module links the static library into a shared object.
set_target_properties(lumigraph PROPERTIES POSITION_INDEPENDENT_CODE ON)

# NO_EXTRAS: no link-time optimisation (the library is not built for it) and no strip.
pybind11_add_module(lumigraph_python MODULE NO_EXTRAS
  src/module.cpp
  src/call_guard.cpp
  src/h5py_lock.cpp
  src/numpy_image.cpp
  src/camera_bindings.cpp
  src/light_field_bindings.cpp
  src/renderer_cache.cpp
  src/render_bindings.cpp
  src/workflow_bindings.cpp)
set_target_properties(lumigraph_python PROPERTIES
  OUTPUT_NAME lumigraph
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(lumigraph_python PRIVATE lumigraph::lumigraph lumigraph_warnings)

set(LUMIGRAPH_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the Python module (relative to CMAKE_INSTALL_PREFIX, or absolute)")
install(TARGETS lumigraph_python LIBRARY DESTINATION ${LUMIGRAPH_PYTHON_INSTALL_DIR})

# pytest against the built module, in the fast label (the release pass of `make test`).
if(LUMIGRAPH_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE lumigraph_pytest_missing
                  OUTPUT_QUIET ERROR_QUIET)
  if(lumigraph_pytest_missing)
    message(STATUS "lumigraph: Python tests not registered (needs python3-pytest and python3-numpy)")
  else()
    add_test(NAME Python.pytest
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(Python.pytest PROPERTIES
      LABELS fast
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;LUMIGRAPH_CLI=$<TARGET_FILE:lumigraph_cli>;LUMIGRAPH_SHARED_DATA=${PROJECT_SOURCE_DIR}/../shared/data")
  endif()
endif()
