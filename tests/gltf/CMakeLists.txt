# glTF 2.0 part reader: per-feature tests on synthetic fixtures (synthetic/make_synthetic.py),
# the Khronos morph samples against values computed independently of the reader
# (expected/make_morph_expected.py), the shared corpus sweep, bad input and limits, and the
# Blender-made fixtures against Blender's own figures when they are present.
mcl_add_test(gltf_tests
  SOURCES gltf_test_support.cpp test_features.cpp test_bad_input.cpp test_corpus.cpp test_morph_samples.cpp
          test_blender_fixtures.cpp test_quick_json.cpp
  LIBS mcl_engine)
# The naming convention shared by the reader and the writer is internal to the engine.
target_include_directories(gltf_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
