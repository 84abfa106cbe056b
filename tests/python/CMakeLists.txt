# The Python module's tests (pytest), against the package assembled in <build>/python.
# pytest exits 5 when it collects no test, which CTest counts as a failure like any other.
if(NOT TARGET mcl_python)
  return()
endif()
add_test(NAME python_tests
         COMMAND ${Python3_EXECUTABLE} -B -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_tests PROPERTIES
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MCL_GEN=$<TARGET_FILE:mcl-gen>;MCL_CHECK=$<TARGET_FILE:mcl-check>;MCL_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
