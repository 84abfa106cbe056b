# Google Benchmark programs: bench/<name>.cpp → executable <name>. Run them all with bench/run.sh.
find_package(benchmark REQUIRED)
file(GLOB MCL_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${MCL_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE benchmark::benchmark mcl_warnings mcl_lang)
  # bench_embed links what an embedding application links: the engine and the C API.
  set(libs mcl_engine mcl_engine_meshopt mcl_checker mcl_lsp)
  if(name STREQUAL "bench_embed")
    set(libs mcl_engine mcl_c)
    # One ANTLR runtime in a process with libmcl.so (docs/embedding.md, "C and C++ in one program").
    set_target_properties(${name} PROPERTIES MCL_SHARED_ANTLR4 ON)
  endif()
  foreach(lib ${libs})
    if(TARGET ${lib})
      target_link_libraries(${name} PRIVATE ${lib})
    endif()
  endforeach()
  target_compile_definitions(${name} PRIVATE MCL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MCL_BINARY_DIR="${PROJECT_BINARY_DIR}")
endforeach()
