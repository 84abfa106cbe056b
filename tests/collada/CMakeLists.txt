# COLLADA part loader: per-feature tests on hand-written fixtures, the conformance comparisons
# against the Khronos suite's baked references, the whole-corpus robustness sweep, bad input,
# the part cache behind mcl::ModelProvider, the metadata path against the full loader, and the
# mcl-part command line.
mcl_add_test(collada_tests
  SOURCES collada_test_support.cpp test_features.cpp test_bad_input.cpp test_conformance.cpp test_corpus.cpp
          test_part_cache.cpp test_mcl_part.cpp test_metadata.cpp test_number_text.cpp test_xml_reader.cpp
  LIBS mcl_engine)
if(TARGET mcl-part)
  add_dependencies(collada_tests mcl-part)
  target_compile_definitions(collada_tests PRIVATE MCL_PART_EXE="$<TARGET_FILE:mcl-part>")
endif()
# The number readers are internal to the engine.
target_include_directories(collada_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
