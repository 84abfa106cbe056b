# The Python module's tests (pytest), against the package assembled in <build>/python.
if(NOT TARGET mcl_python)
  return()
endif()
mcl_add_pytest(python_tests ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "MCL_CHECK=$<TARGET_FILE:mcl-check>")
