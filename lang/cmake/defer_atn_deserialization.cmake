# Run after ANTLR generates the parser (lang/CMakeLists.txt). The C++ target of ANTLR 4.9
# deserializes the lexer's and the parser's ATN in a static initializer, so every program that
# links mcl_lang pays for it at start-up — even `mcl-check --version`, and every check of files
# that the direct parser reads alone, which is nearly all of them. This moves the initializer
# into the constructors, where a function-local static runs it once, thread-safely, the first time
# a file needs the ANTLR parser. It fails the build if the generated code no longer has the shape
# it expects, rather than leaving the start-up cost silently in place.
#   cmake "-DSOURCES=<the generated lexer and parser .cpp files>" -P defer_atn_deserialization.cmake
foreach(source ${SOURCES})
  get_filename_component(class ${source} NAME_WE)
  file(READ ${source} text)
  set(eager "${class}::Initializer ${class}::_init;")
  string(FIND "${text}" "${eager}" eagerAt)
  string(REGEX MATCH "${class}::${class}\\([A-Za-z]+ \\*input\\) : [A-Za-z]+\\(input\\) {\n  _interpreter = new" constructor "${text}")
  if(eagerAt EQUAL -1 OR NOT constructor)
    message(FATAL_ERROR "${source}: the generated code has changed shape; cannot defer its ATN deserialization")
  endif()
  string(REPLACE "${eager}" "// ${class}::_init: deserialized on first construction (defer_atn_deserialization.cmake)" text "${text}")
  string(REPLACE "{\n  _interpreter = new" "{\n  static const Initializer deserializeOnce;\n  (void)deserializeOnce;\n  _interpreter = new" replaced "${constructor}")
  string(REPLACE "${constructor}" "${replaced}" text "${text}")
  file(WRITE ${source} "${text}")
endforeach()
