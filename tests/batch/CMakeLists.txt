# mcl-gen --shard, run as schedulers run it (pytest over processes; GNU parallel).
# pytest exits 5 when it collects no test, which CTest counts as a failure like any other.
if(NOT Python3_Interpreter_FOUND)
  message(WARNING "python3 not found: batch_tests are not registered")
  return()
endif()
add_test(NAME batch_tests
         COMMAND ${Python3_EXECUTABLE} -B -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(batch_tests PROPERTIES
  ENVIRONMENT "MCL_GEN=$<TARGET_FILE:mcl-gen>;MCL_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
