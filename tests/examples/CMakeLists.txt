# The example rule sets and parts (issue 4): they check clean, and generate valid, grounded,
# connected and varied vehicles across their attribute space.
mcl_add_test(examples_tests
  SOURCES examples_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../generator/gltf_validator.cpp
  LIBS mcl_engine mcl_engine_meshopt)
