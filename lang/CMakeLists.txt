# mcl_lang: grammar → syntax tree → AST → semantic model → diagnostics.
find_package(antlr4-runtime 4.9 REQUIRED)
find_package(Java COMPONENTS Runtime REQUIRED)
find_program(ANTLR4_TOOL antlr4 REQUIRED)
# The runtime is linked statically when Debian ships the archive: a short-lived `mcl-check`
# otherwise spends about a millisecond binding the shared runtime's symbols at start-up.
if(TARGET antlr4_static)
  get_target_property(MCL_ANTLR4_ARCHIVE antlr4_static IMPORTED_LOCATION_NONE)
endif()
if(MCL_ANTLR4_ARCHIVE AND EXISTS "${MCL_ANTLR4_ARCHIVE}")
  # Debian's archive is not position independent, so a shared object that links mcl_lang (the
  # Python module) takes the shared runtime; executables keep the archive.
  set(MCL_ANTLR4_RUNTIME
      "$<IF:$<IN_LIST:$<TARGET_PROPERTY:TYPE>,SHARED_LIBRARY;MODULE_LIBRARY>,antlr4_shared,antlr4_static>")
else()
  set(MCL_ANTLR4_RUNTIME antlr4_shared)
endif()

# The parser is generated once per build, into the build tree, and compiled into one object
# library that every consumer reuses. Generated code is never committed.
set(MCL_GRAMMAR ${CMAKE_CURRENT_SOURCE_DIR}/grammar/MCL.g4)
set(MCL_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(MCL_GEN_SOURCES ${MCL_GEN_DIR}/MCLLexer.cpp ${MCL_GEN_DIR}/MCLParser.cpp)
add_custom_command(
  OUTPUT ${MCL_GEN_SOURCES} ${MCL_GEN_DIR}/MCLLexer.h ${MCL_GEN_DIR}/MCLParser.h
  COMMAND ${ANTLR4_TOOL} -Dlanguage=Cpp -no-listener -no-visitor -package mcl::grammar
          -o ${MCL_GEN_DIR} -Xexact-output-dir ${MCL_GRAMMAR}
  COMMAND ${CMAKE_COMMAND} "-DSOURCES=${MCL_GEN_SOURCES}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/defer_atn_deserialization.cmake
  DEPENDS ${MCL_GRAMMAR} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/defer_atn_deserialization.cmake
  COMMENT "Generating the MCL parser with ANTLR"
  VERBATIM)

add_library(mcl_grammar OBJECT ${MCL_GEN_SOURCES})
target_include_directories(mcl_grammar SYSTEM PUBLIC ${MCL_GEN_DIR} ${ANTLR4_INCLUDE_DIR})
target_link_libraries(mcl_grammar PUBLIC ${MCL_ANTLR4_RUNTIME})
# Generated code: silence its warnings, keep ours strict.
target_compile_options(mcl_grammar PRIVATE -w)
set_target_properties(mcl_grammar PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB MCL_LANG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/passes/*.cpp)
add_library(mcl_lang STATIC ${MCL_LANG_SOURCES} $<TARGET_OBJECTS:mcl_grammar>)
target_include_directories(mcl_lang PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(mcl_lang SYSTEM PRIVATE ${MCL_GEN_DIR} ${ANTLR4_INCLUDE_DIR})
# A shared library built on mcl_lang (libmcl.so, capi/) sets the property MCL_SHARED_ANTLR4 on
# itself and gets the shared runtime: the thread-locals of Debian's static archive use the
# local-exec TLS model, which a shared object cannot contain.
set(MCL_ANTLR4_LINK "$<IF:$<BOOL:$<TARGET_PROPERTY:MCL_SHARED_ANTLR4>>,antlr4_shared,${MCL_ANTLR4_RUNTIME}>")
target_link_libraries(mcl_lang PUBLIC ${MCL_ANTLR4_LINK} Threads::Threads PRIVATE $<BUILD_INTERFACE:mcl_warnings>)
add_dependencies(mcl_lang mcl_grammar)
