# The Python package mrcov: engine/python/mrcov/ (Python) around mrcov._core (pybind11), laid out
# in <build>/python/mrcov/ so that `PYTHONPATH=<build>/python python3 -c "import mrcov"` works;
# scripts/setup puts that folder on the system Python's path. Python and pybind11 are found by
# the top-level CMakeLists.txt.
set(MRCOV_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/mrcov)
# NO_EXTRAS: no link-time optimisation of the whole engine again (the module is a thin layer).
pybind11_add_module(mrcov_python MODULE NO_EXTRAS core.cc in_process_sweep.cc)
target_link_libraries(mrcov_python PRIVATE mrcov_io)
mrcov_precompile(mrcov_python <Eigen/Core> <nlohmann/json.hpp> <pybind11/pybind11.h>)
set_target_properties(mrcov_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY
                                                                ${MRCOV_PYTHON_DIR})
# The package's Python files, copied beside the module whenever they change.
add_custom_command(
  OUTPUT ${MRCOV_PYTHON_DIR}/__init__.py
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/mrcov/__init__.py
          ${MRCOV_PYTHON_DIR}/__init__.py
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mrcov/__init__.py)
add_custom_target(mrcov_python_files ALL DEPENDS ${MRCOV_PYTHON_DIR}/__init__.py)
add_dependencies(mrcov_python mrcov_python_files)
