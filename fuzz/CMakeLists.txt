# libFuzzer targets (MCL_FUZZ=ON, clang only): fuzz/fuzz_<name>.cpp → executable fuzz_<name>.
# The project's libraries are compiled here with coverage instrumentation and ASan + UBSan;
# each target gets a CTest test that fuzzes it for a short, bounded time (docs/hacking.md shows
# the long run). Seeds: fuzz/corpus/<name>/ plus the seeds gathered below at configure time.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MCL_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++ or the fuzz preset")
endif()

# Debian's ANTLR 4.9 runtime headers do not compile with clang (misc/InterpreterDataReader.h
# calls a deleted constructor; gcc accepts it). The fuzz build uses a copy with that one line
# fixed, found before the system headers; the runtime library itself is unchanged.
find_path(MCL_ANTLR4_HEADERS antlr4-runtime.h PATH_SUFFIXES antlr4-runtime REQUIRED)
set(MCL_ANTLR4_SHIM ${CMAKE_CURRENT_BINARY_DIR}/antlr4-shim)
if(NOT EXISTS ${MCL_ANTLR4_SHIM}/antlr4-runtime.h)
  file(COPY ${MCL_ANTLR4_HEADERS}/ DESTINATION ${MCL_ANTLR4_SHIM})
  file(READ ${MCL_ANTLR4_SHIM}/misc/InterpreterDataReader.h header)
  string(REPLACE "InterpreterData() {};" "InterpreterData() = delete;" header "${header}")
  file(WRITE ${MCL_ANTLR4_SHIM}/misc/InterpreterDataReader.h "${header}")
endif()
foreach(lib mcl_grammar mcl_lang)
  target_include_directories(${lib} SYSTEM BEFORE PRIVATE ${MCL_ANTLR4_SHIM})
endforeach()

set(MCL_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
set(MCL_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs in its CTest test")
set(MCL_FUZZ_RSS_MB 2048 CACHE STRING "Memory limit (MB) of one fuzz run")

foreach(lib mcl_grammar mcl_lang mcl_project mcl_engine mcl_checker mcl_lsp)
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${MCL_FUZZ_SANITIZERS})
    target_link_options(${lib} INTERFACE -fsanitize=address,undefined)
  endif()
endforeach()

# Seeds written for the targets are in the repository; the rest are gathered from the tests,
# the examples and (small files only) the shared public corpus into the build tree.
set(MCL_FUZZ_SEEDS ${CMAKE_CURRENT_BINARY_DIR}/seeds)
function(mcl_fuzz_gather target max_bytes)
  file(MAKE_DIRECTORY ${MCL_FUZZ_SEEDS}/${target})
  foreach(file ${ARGN})
    file(SIZE ${file} bytes)
    if(bytes LESS_EQUAL max_bytes)
      string(MD5 key ${file})
      get_filename_component(name ${file} NAME)
      configure_file(${file} ${MCL_FUZZ_SEEDS}/${target}/${key}-${name} COPYONLY)
    endif()
  endforeach()
endfunction()

file(GLOB_RECURSE mcl_sources ${PROJECT_SOURCE_DIR}/examples/*.mcl ${PROJECT_SOURCE_DIR}/tests/*.mcl)
mcl_fuzz_gather(frontend 65536 ${mcl_sources})
file(GLOB_RECURSE dae_files ${PROJECT_SOURCE_DIR}/tests/*.dae)
get_filename_component(MCL_FUZZ_SHARED_CORPUS ${PROJECT_SOURCE_DIR}/../shared/corpus ABSOLUTE)
if(IS_DIRECTORY ${MCL_FUZZ_SHARED_CORPUS})
  file(GLOB_RECURSE shared_dae ${MCL_FUZZ_SHARED_CORPUS}/*.dae ${MCL_FUZZ_SHARED_CORPUS}/*.DAE)
  list(APPEND dae_files ${shared_dae})
endif()
mcl_fuzz_gather(collada 65536 ${dae_files})
file(GLOB_RECURSE gltf_files ${PROJECT_SOURCE_DIR}/tests/*.glb ${PROJECT_SOURCE_DIR}/tests/*.gltf)
if(IS_DIRECTORY ${MCL_FUZZ_SHARED_CORPUS})
  file(GLOB_RECURSE shared_gltf ${MCL_FUZZ_SHARED_CORPUS}/*.glb ${MCL_FUZZ_SHARED_CORPUS}/*.gltf)
  list(APPEND gltf_files ${shared_gltf})
endif()
mcl_fuzz_gather(gltf 65536 ${gltf_files})
mcl_fuzz_gather(generator 0)
mcl_fuzz_gather(lsp 0)

if(NOT MCL_BUILD_TESTS)
  enable_testing()  # ctest --test-dir <build>/fuzz runs the short fuzz runs alone
endif()

file(GLOB MCL_FUZZ_TARGETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${MCL_FUZZ_TARGETS})
  get_filename_component(name ${src} NAME_WE)
  string(REPLACE "fuzz_" "" short ${name})
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${MCL_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${MCL_FUZZ_SANITIZERS})
  target_link_libraries(${name} PRIVATE mcl_warnings mcl_lang mcl_engine mcl_lsp)
  target_compile_definitions(${name} PRIVATE MCL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  # New inputs go to work/<name>, never into the source tree; crashes to artifacts/.
  set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${short})
  set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
  file(MAKE_DIRECTORY ${work} ${artifacts})
  set(options -max_total_time=${MCL_FUZZ_SECONDS} -rss_limit_mb=${MCL_FUZZ_RSS_MB} -timeout=10
              -artifact_prefix=${artifacts}/${short}- -print_final_stats=1)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dict/${short}.dict)
    list(APPEND options -dict=${CMAKE_CURRENT_SOURCE_DIR}/dict/${short}.dict)
  endif()
  add_test(NAME ${name} COMMAND ${name} ${options} ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${short}
                                ${MCL_FUZZ_SEEDS}/${short})
  set_tests_properties(${name} PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} LABELS fuzz
                       TIMEOUT 300 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1")
endforeach()
