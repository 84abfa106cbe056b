file(GLOB LSP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mcl_add_test(lsp_tests SOURCES ${LSP_TEST_SOURCES} LIBS mcl_lsp mcl_checker mcl_engine)
# The scripted-client tests drive the real server binary over pipes.
add_dependencies(lsp_tests mcl-lsp)
target_compile_definitions(lsp_tests PRIVATE MCL_LSP_BINARY="$<TARGET_FILE:mcl-lsp>")
