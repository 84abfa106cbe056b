file(GLOB LANG_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mcl_add_test(lang_tests SOURCES ${LANG_TEST_SOURCES} LIBS mcl_lang)
# The lexer test compares the hand lexer with the generated ANTLR lexer.
target_include_directories(lang_tests SYSTEM PRIVATE ${PROJECT_SOURCE_DIR}/lang/src
  $<TARGET_PROPERTY:mcl_grammar,INTERFACE_INCLUDE_DIRECTORIES>)
