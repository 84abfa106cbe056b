# The example rule sets and parts (issue 4): they check clean, and generate valid, grounded,
# connected and varied vehicles across their attribute space.
mcl_add_test(examples_tests
  SOURCES examples_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../generator/gltf_validator.cpp
  LIBS mcl_engine mcl_engine_meshopt)

# The 1.2 rewrites of the examples against their 1.1 versions (tests/examples/v1_1/).
mcl_add_test(examples_rewrite_tests SOURCES rewrite_equivalence_test.cpp LIBS mcl_engine)
