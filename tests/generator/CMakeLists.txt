file(GLOB GENERATOR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mcl_add_test(generator_tests SOURCES ${GENERATOR_TEST_SOURCES} LIBS mcl_engine mcl_engine_meshopt)
# The command-line tests run the mcl-gen executable of this build.
add_dependencies(generator_tests mcl-gen)
target_compile_definitions(generator_tests PRIVATE MCL_GEN_EXECUTABLE="$<TARGET_FILE:mcl-gen>")
