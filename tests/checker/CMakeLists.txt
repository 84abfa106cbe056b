# mcl-check: unit tests of the shared lang pieces it relies on (code table, suppressions, fixes)
# and of its own library, plus end-to-end tests that run the real binary on fixtures/.
file(GLOB CHECKER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mcl_add_test(checker_tests SOURCES ${CHECKER_TEST_SOURCES} LIBS mcl_checker mcl_engine nlohmann_json::nlohmann_json)
target_compile_definitions(checker_tests PRIVATE
  MCL_CHECK_BINARY="$<TARGET_FILE:mcl-check>"
  MCL_CHECKER_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
  MCL_SARIF_TOOL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/sarif"
  MCL_CHECKER_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")
add_dependencies(checker_tests mcl-check)
