# Google Benchmark programs: bench/<name>.cpp → executable <name>. Run them all with bench/run.sh.
find_package(benchmark REQUIRED)
file(GLOB MCL_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${MCL_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE benchmark::benchmark mcl_warnings mcl_lang)
  foreach(lib mcl_engine mcl_checker mcl_lsp)
    if(TARGET ${lib})
      target_link_libraries(${name} PRIVATE ${lib})
    endif()
  endforeach()
  target_compile_definitions(${name} PRIVATE MCL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MCL_BINARY_DIR="${PROJECT_BINARY_DIR}")
endforeach()
# bench_embed compares the C++ library with the C API (libmcl.so) in one process.
if(TARGET bench_embed AND TARGET mcl_c)
  target_link_libraries(bench_embed PRIVATE mcl_c)
endif()
