# Catch2 v2 tests, one executable per area, registered with CTest.
find_package(Catch2 2 REQUIRED)

add_library(mcl_catch_main OBJECT catch_main.cpp)
target_link_libraries(mcl_catch_main PUBLIC Catch2::Catch2)

# Paths the tests read: the project's own assets and the shared public COLLADA corpus.
set(MCL_SOURCE_DIR ${PROJECT_SOURCE_DIR})
get_filename_component(MCL_SHARED_CORPUS ${PROJECT_SOURCE_DIR}/../shared/corpus ABSOLUTE)

# mcl_add_test(NAME sources... LIBS libs...)
function(mcl_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES} $<TARGET_OBJECTS:mcl_catch_main>)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 mcl_warnings ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    MCL_SOURCE_DIR="${MCL_SOURCE_DIR}" MCL_SHARED_CORPUS="${MCL_SHARED_CORPUS}"
    MCL_BINARY_DIR="${PROJECT_BINARY_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/support)
  add_test(NAME ${name} COMMAND ${name} --reporter compact)
  set_tests_properties(${name} PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

# mcl_add_pytest(NAME ENVIRONMENT vars...): the pytest suite of this folder as one CTest test,
# with mcl-gen of this build in MCL_GEN. pytest exits 5 when it collects no test, which CTest
# counts as a failure like any other exit status but 0.
function(mcl_add_pytest name)
  cmake_parse_arguments(T "" "" "ENVIRONMENT" ${ARGN})
  add_test(NAME ${name}
           COMMAND ${Python3_EXECUTABLE} -B -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
  set(environment "MCL_GEN=$<TARGET_FILE:mcl-gen>" "MCL_SOURCE_DIR=${PROJECT_SOURCE_DIR}" ${T_ENVIRONMENT})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${environment}" WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

# Every subfolder with a CMakeLists.txt is a test area (lang, collada, generator, checker, lsp, ...).
file(GLOB MCL_TEST_AREAS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area ${MCL_TEST_AREAS})
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
