mcl_add_test(fmt_tests SOURCES fmt_test.cpp LIBS mcl_lang)
target_compile_definitions(fmt_tests PRIVATE MCL_FMT_BINARY="$<TARGET_FILE:mcl-fmt>")
add_dependencies(fmt_tests mcl-fmt)
