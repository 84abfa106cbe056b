# Limits on everything a file controls, and regressions for what fuzzing found (fuzz/).
file(GLOB FUZZ_REGRESSION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mcl_add_test(fuzz_regression_tests SOURCES ${FUZZ_REGRESSION_SOURCES} LIBS mcl_engine mcl_lsp)
