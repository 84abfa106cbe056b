cmake_minimum_required(VERSION 3.20)
project(mcl LANGUAGES C CXX VERSION 1.1.0)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries are linked into shared ones: the C API's libmcl.so (capi/) and the
# Python module.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(MCL_BUILD_TESTS "Build the Catch2 test suite" ON)
option(MCL_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(MCL_FUZZ "Build libFuzzer targets (needs clang)" OFF)

# Warnings apply to our own targets only, never to generated ANTLR code.
add_library(mcl_warnings INTERFACE)
target_compile_options(mcl_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)

include(GNUInstallDirs)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# One library target per top-level folder: mcl_lang, mcl_project (what every tool shares), mcl_engine,
# mcl_checker, mcl_lsp, and mcl_c (the C API, libmcl.so).
add_subdirectory(lang)
add_subdirectory(project)
# The fuzz build (clang, sanitizer runtimes for executables only) has no use for libmcl.so.
set(MCL_LAYERS engine checker lsp)
if(NOT MCL_FUZZ)
  list(APPEND MCL_LAYERS capi)
endif()
foreach(dir ${MCL_LAYERS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# cmake --install: libraries, headers, tools and the CMake package MCL (docs/embedding.md).
include(cmake/MCLInstall.cmake)

if(MCL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MCL_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(MCL_FUZZ)
  add_subdirectory(fuzz)
endif()
