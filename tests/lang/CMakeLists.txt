file(GLOB LANG_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The typo corpus needs the real parts (mcl_engine); the other lang tests use the front end alone.
list(REMOVE_ITEM LANG_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/typo_mutation_test.cpp)
mcl_add_test(lang_tests SOURCES ${LANG_TEST_SOURCES} LIBS mcl_lang)
# The lexer test compares the hand lexer with the generated ANTLR lexer.
target_include_directories(lang_tests SYSTEM PRIVATE ${PROJECT_SOURCE_DIR}/lang/src
  $<TARGET_PROPERTY:mcl_grammar,INTERFACE_INCLUDE_DIRECTORIES>)
mcl_add_test(lang_typo_tests SOURCES typo_mutation_test.cpp LIBS mcl_lang mcl_engine)
