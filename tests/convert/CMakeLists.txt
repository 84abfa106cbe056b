# mcl-part --convert: every bundled COLLADA part, converted to glTF through the command line,
# reads back as the same part (mcl-part --json and the loader, at several weight sets), and the
# converted files pass Khronos glTF-Validator.
mcl_add_test(convert_tests
  SOURCES convert_test.cpp bundled_gltf_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../generator/gltf_validator.cpp
  LIBS mcl_engine nlohmann_json::nlohmann_json)
target_include_directories(convert_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/generator)
add_dependencies(convert_tests mcl-part)
target_compile_definitions(convert_tests PRIVATE MCL_PART_EXE="$<TARGET_FILE:mcl-part>")
