cmake_minimum_required(VERSION 3.20)
project(mcl LANGUAGES CXX VERSION 1.1.0)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(MCL_BUILD_TESTS "Build the Catch2 test suite" ON)
option(MCL_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(MCL_FUZZ "Build libFuzzer targets (needs clang)" OFF)

# Warnings apply to our own targets only, never to generated ANTLR code.
add_library(mcl_warnings INTERFACE)
target_compile_options(mcl_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)

find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The command-line tools are linked statically where the toolchain can: a short-lived process
# (`mcl-check` in a pre-commit hook, `mcl-part --json` in a script) otherwise spends more time
# loading and relocating the C++ runtime than checking (docs/architecture.md, "Static tools").
# Sanitizer builds cannot link statically and keep the shared runtime.
include(CheckCXXSourceCompiles)
set(MCL_STATIC_TOOLS_DEFAULT OFF)
if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize" AND NOT MCL_FUZZ)
  set(CMAKE_REQUIRED_LINK_OPTIONS -static)
  check_cxx_source_compiles("#include <thread>\nint main() { std::thread t([] {}); t.join(); }" MCL_CAN_LINK_STATIC)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  set(MCL_STATIC_TOOLS_DEFAULT ${MCL_CAN_LINK_STATIC})
endif()
option(MCL_STATIC_TOOLS "Link the command-line tools statically" ${MCL_STATIC_TOOLS_DEFAULT})
add_library(mcl_tool_linking INTERFACE)
if(MCL_STATIC_TOOLS)
  target_link_options(mcl_tool_linking INTERFACE -static)
endif()

# One library target per top-level folder: mcl_lang, mcl_project (what every tool shares), mcl_engine,
# mcl_checker, mcl_lsp.
add_subdirectory(lang)
add_subdirectory(project)
foreach(dir engine checker lsp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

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
