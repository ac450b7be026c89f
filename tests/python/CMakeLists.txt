# The Python package against the mrcov program (module_test.py), run with the system Python the
# package was built for and the package's build folder on its path.
add_test(NAME PythonModuleTest
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/module_test.py
                 $<TARGET_FILE:mrcov> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp)
set_tests_properties(PythonModuleTest PROPERTIES LABELS unit TIMEOUT 300
                     ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
