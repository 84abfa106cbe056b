# Size limits of the C++ sources (no file over 800 lines, no function over 150) and the
# scanner that measures them, tested on its own against snippets that mislead brace counting.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME structure_limits
         COMMAND ${Python3_EXECUTABLE} -B ${CMAKE_CURRENT_SOURCE_DIR}/cpp_structure.py ${PROJECT_SOURCE_DIR}
                 lang project engine checker lsp --exceptions ${CMAKE_CURRENT_SOURCE_DIR}/size_exceptions.txt)
add_test(NAME structure_scanner
         COMMAND ${Python3_EXECUTABLE} -B -m unittest -q test_cpp_structure
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
