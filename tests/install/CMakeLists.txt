# cmake --install into a temporary prefix, then a separate consumer project (consumer/) is
# configured, built and run against the installed tree only: find_package(MCL CONFIG) with
# MCL::engine from C++, MCL::c from C, and both in one C++ program. The consumer is built with this build's compilers and
# flags, so in the ASan build it is instrumented too. The test needs the whole build (every
# installed tool), as after `cmake --build build`.
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DMCL_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DMCL_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DGENERATOR=${CMAKE_GENERATOR}
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DC_COMPILER=${CMAKE_C_COMPILER}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    "-DC_FLAGS=${CMAKE_C_FLAGS}"
    "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
    "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
    "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
    -DNM=${CMAKE_NM}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.cmake)
set_tests_properties(install_consumer PROPERTIES RUN_SERIAL TRUE)
