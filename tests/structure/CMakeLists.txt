# Size limits of the C++ sources (no file over 800 lines, no function over 150) and the
# scanner that measures them, tested on its own against snippets that mislead brace counting.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME structure_limits
         COMMAND ${Python3_EXECUTABLE} -B ${CMAKE_CURRENT_SOURCE_DIR}/cpp_structure.py ${PROJECT_SOURCE_DIR}
                 lang project engine checker lsp)
add_test(NAME structure_scanner
         COMMAND ${Python3_EXECUTABLE} -B -m unittest -q test_cpp_structure
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})

# Every public header compiles on its own: each is the first (and, for its include guard, also
# the second) include of a file of its own. The check is this target's build, which the test
# build includes; the objects are never linked.
set(MCL_HEADER_CHECK_SOURCES)
foreach(layer lang project engine checker lsp)
  file(GLOB_RECURSE layer_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${layer}/include/*.h)
  foreach(header ${layer_headers})
    file(RELATIVE_PATH name ${PROJECT_SOURCE_DIR}/${layer}/include ${header})
    string(MAKE_C_IDENTIFIER ${name} id)
    set(source ${CMAKE_CURRENT_BINARY_DIR}/public_headers/${id}.cpp)
    file(CONFIGURE OUTPUT ${source} CONTENT "#include \"${name}\"\n#include \"${name}\"\n")
    list(APPEND MCL_HEADER_CHECK_SOURCES ${source})
  endforeach()
endforeach()
add_library(public_headers OBJECT ${MCL_HEADER_CHECK_SOURCES})
target_link_libraries(public_headers PRIVATE mcl_lang mcl_project mcl_engine mcl_checker mcl_lsp mcl_warnings)
