# The C API from plain C (compiled as C11): every function, every error path, the .glb against
# mcl-gen's for the same input. Runs in the ASan build like every other test.
add_executable(capi_test capi_test.c)
set_target_properties(capi_test PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(capi_test PRIVATE mcl_c Threads::Threads mcl_warnings)
target_compile_definitions(capi_test PRIVATE MCL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             MCL_GEN_BINARY="$<TARGET_FILE:mcl-gen>")
add_dependencies(capi_test mcl-gen)
add_test(NAME capi_test COMMAND capi_test)
set_tests_properties(capi_test PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
