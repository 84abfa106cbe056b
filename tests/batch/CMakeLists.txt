# mcl-gen --shard, run as schedulers run it (pytest over processes; GNU parallel).
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "python3 not found: batch_tests are not registered (scripts/setup.sh installs it)")
  return()
endif()
mcl_add_pytest(batch_tests)
