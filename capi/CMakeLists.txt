# mcl_c: the C API (include/mcl/mcl.h) as the shared library libmcl.so, on top of the project,
# engine and lang libraries. Only the mcl_* functions of mcl.h are exported (libmcl.map): the
# C++ code linked into it (ours, the C++ standard library's inline code) stays
# hidden. The ANTLR runtime is the one shared object it needs (libantlr4-runtime.so.4.9).
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/mcl_version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/mcl/mcl_version.h @ONLY)

file(GLOB MCL_C_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mcl_c SHARED ${MCL_C_SOURCES})
target_include_directories(mcl_c PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mcl_c PRIVATE mcl_project mcl_engine mcl_lang $<BUILD_INTERFACE:mcl_warnings>)
target_compile_definitions(mcl_c PRIVATE MCL_BUILDING_LIBRARY)
set_target_properties(mcl_c PROPERTIES
  MCL_SHARED_ANTLR4 ON  # lang/CMakeLists.txt: a shared object cannot hold the static ANTLR runtime
  OUTPUT_NAME mcl
  EXPORT_NAME c
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  C_VISIBILITY_PRESET hidden
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/libmcl.map)
target_link_options(mcl_c PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/libmcl.map -Wl,--exclude-libs,ALL)
