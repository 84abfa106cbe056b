# The project layer: every tool gives the same verdict on the same program and configuration
# (mcl-check, mcl-gen and mcl-lsp run as processes, the C API in process), and no tool includes another tool's headers.
file(GLOB PROJECT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mcl_add_test(project_tests SOURCES ${PROJECT_TEST_SOURCES} LIBS mcl_project mcl_c nlohmann_json::nlohmann_json)
add_dependencies(project_tests mcl-check mcl-gen mcl-lsp)
# The test links libmcl.so (shared ANTLR runtime) and mcl_lang: one ANTLR runtime per process
# (docs/embedding.md, "C and C++ in one program").
set_target_properties(project_tests PROPERTIES MCL_SHARED_ANTLR4 ON)
target_include_directories(project_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/lsp)  # LspClient
target_compile_definitions(project_tests PRIVATE
  MCL_CHECK_BINARY="$<TARGET_FILE:mcl-check>"
  MCL_GEN_BINARY="$<TARGET_FILE:mcl-gen>"
  MCL_LSP_BINARY="$<TARGET_FILE:mcl-lsp>")
